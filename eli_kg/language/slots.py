"""Slots by the paper's rule (Fig. 10): each capitalized category in the parse tree is a
slot whose value is the name of the expansion used; dictated and learned words are
carried as their text. Lowercase categories are fillers and give nothing.

A noun phrase that another is placed against ("next to the blue block") is a landmark:
the slots inside a LANDMARK or LANDMARK2 node are named with that node's name in front
(LANDMARK-COLOR), so the two noun phrases of one utterance keep their own colours. A
landmark's own landmark is a rule named for where it is (LANDMARK-LANDMARK), since a
grammar for speech cannot nest a rule inside itself except at its end.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from eli_kg.language.grammar import is_slot_name

if TYPE_CHECKING:
    from eli_kg.language.parser import ParseTree

LANDMARK_SLOTS = ("LANDMARK", "LANDMARK2")  # slots whose inner slots are named after them
# Slots that may come several times in one utterance, each time with slots of its own (issue 22,
# grammar/procedures.grammar): the steps of a sequence are numbered in order, STEP1, STEP2 ...,
# and what a step is done to in turn ("each bottle") is its SET; their inner slots are named
# after them (STEP2-CMD, STEP1-SET-COLOR), so one command's slots never mix with another's.
# The numbered node gives no slot of its own, only its inner ones. A learned verb named in a
# definition (NEWVERB, VERBNAME) scopes its ACT-0/ACT-1 so that they are not read as a step's,
# and what "no, don't grab it, ..." says not to do (UNDONE) keeps its command from the step after.
NUMBERED_SLOTS = ("STEP", "THEN")
SCOPING_SLOTS = ("SET", "NEWVERB", "VERBNAME", "NAMED", "CLAIM", "UNDONE")
TEXT_SLOTS = ("DO", "NEWVERB", "VERBNAME", "TASK", "DOING", "NAMED", "CLAIM", "POINTED_AT", "THEN_DO")  # slots whose value is the words
# they cover (a step, a verb as said, a reminder's task or what to do when the person points: grammar/orders.grammar,
# a name holding a grammar word: grammar/facts.grammar, what "how do you know" asks: grammar/taught_rules.grammar)
SCOPE_SEPARATOR = "-"
NOUN_FEATURES = {"shape": "SHAPE"}  # lowercase rule -> the name interpretation reads it under
# A slot the meaning keeps a second time, as DICT2: "the green mug is Anna's" dictates both the
# noun and the possessive, and the name a naming gives is the second (issue 21).
SECOND_SLOTS = ("DICT",)




def extract_slots(tree: "ParseTree") -> dict[str, str]:
    """Slot name to value, outermost and leftmost first; a repeated slot keeps its first value.

    A slot whose expansion is just another slot ("=[KIND]" as "<NAME>") carries that slot's
    words, so "Excedrin is a kind of aspirin" keeps both names.
    """
    return _walk(tree, {})


def extract_meaning(tree: "ParseTree") -> dict[str, str]:
    """The slots plus the noun features (SHAPE, LANDMARK-SHAPE): what interpretation reads."""
    return _walk(tree, NOUN_FEATURES, SECOND_SLOTS)


def extract_nouns(tree: "ParseTree") -> dict[str, str]:
    """The shape nouns as said, under the SHAPE slots they fill ("cup" for SHAPE=round): a
    question back to the person uses their word, while the meaning stays the shape."""
    nouns = set(NOUN_FEATURES.values())
    return {name: words for name, words in _walk(tree, NOUN_FEATURES, said=True).items()
            if name.rsplit(SCOPE_SEPARATOR, 1)[-1] in nouns}


def _walk(tree: "ParseTree", features: Mapping[str, str], second: tuple[str, ...] = (),
          said: bool = False) -> dict[str, str]:
    slots: dict[str, str] = {}
    numbered: dict[tuple[str, str], int] = {}  # (scope, slot) -> how many so far
    # each node with its scope and the scope of the step it is in (a landmark's own rule,
    # LANDMARK-LANDMARK, is named whole but still within its step)
    stack: list[tuple["ParseTree", str, str]] = [(tree, "", "")]
    while stack:
        node, scope, step = stack.pop()
        inner, inner_step = scope, step
        if node.label in features:
            name = scope + features[node.label]
            if name not in slots and node.value is not None:
                slots[name] = " ".join(node.words) if said else node.value
        elif is_slot_name(node.label):
            landmark = node.label.rsplit(SCOPE_SEPARATOR, 1)[-1] in LANDMARK_SLOTS
            name = step + node.label if landmark and SCOPE_SEPARATOR in node.label else scope + node.label
            if node.label in NUMBERED_SLOTS:
                count = numbered.get((scope, node.label), 0) + 1
                numbered[(scope, node.label)] = count
                inner = inner_step = f"{scope}{node.label}{count}{SCOPE_SEPARATOR}"
                stack.extend((child, inner, inner_step) for child in reversed(node.children))
                continue
            if node.label in SCOPING_SLOTS:
                inner = inner_step = name + SCOPE_SEPARATOR
            elif landmark:
                inner = name + SCOPE_SEPARATOR
            if name not in slots:
                slots[name] = " ".join(node.words) if node.label in TEXT_SLOTS else _value(node)
            elif node.label in second:
                slots.setdefault(name + "2", _value(node))
        stack.extend((child, inner, inner_step) for child in reversed(node.children))
    return slots


def scoped(slots: Mapping[str, str], landmark: str) -> dict[str, str]:
    """The slots of one landmark ('LANDMARK'), named as the main noun phrase's are."""
    scope = landmark + SCOPE_SEPARATOR
    return {name[len(scope):]: value for name, value in slots.items() if name.startswith(scope)}


def _value(node: "ParseTree") -> str:
    if node.value is None:
        return " ".join(node.words)
    if is_slot_name(node.value):
        for child in node.children:
            if child.label == node.value:
                return " ".join(child.words)
    return node.value
