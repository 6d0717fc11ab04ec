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
    """Slot name to value, outermost and leftmost first; a repeated slot keeps its first value."""
    slots: dict[str, str] = {}
    stack = [tree]
    while stack:
        node = stack.pop()
        if is_slot_name(node.label) and node.label not in slots:
            slots[node.label] = node.value if node.value is not None else " ".join(node.words)
        stack.extend(reversed(node.children))
    return slots
