"""Slots by the paper's rule (Fig. 10): each capitalized category in the parse tree is a
slot whose value is the name of the expansion used; dictated and learned words are
carried as their text. Lowercase categories are fillers and give nothing.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from eli_kg.language.grammar import is_slot_name

if TYPE_CHECKING:
    from eli_kg.language.parser import ParseTree


def extract_slots(tree: "ParseTree") -> dict[str, str]:
    """Slot name to value, outermost and leftmost first; a repeated slot keeps its first value.

    A slot whose expansion is just another slot ("=[KIND]" as "<NAME>") carries that slot's
    words, so "Excedrin is a kind of aspirin" keeps both names.
    """
    slots: dict[str, str] = {}
    stack = [tree]
    while stack:
        node = stack.pop()
        if is_slot_name(node.label) and node.label not in slots:
            slots[node.label] = _value(node)
        stack.extend(reversed(node.children))
    return slots


def _value(node: "ParseTree") -> str:
    if node.value is None:
        return " ".join(node.words)
    if is_slot_name(node.value):
        for child in node.children:
            if child.label == node.value:
                return " ".join(child.words)
    return node.value
