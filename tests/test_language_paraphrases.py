"""The paraphrase classes the paper names give identical slots (Fig. 10 and section 2.4)."""

from __future__ import annotations

import pytest

from eli_kg.language import Grammar, Parser

PARSER = Parser(Grammar.load())

CLASSES = {
    "grab and its synonyms": [
        "Eli, grab the blue bottle.",
        "Eli, grasp the blue bottle.",
        "Eli, lift the blue bottle.",
        "Eli, pick up the blue bottle.",
        "Eli, please pick the blue bottle.",
        "Eli, take the blue bottle now.",
        "Quickly pick up a dark blue thing, robot",
        "Eli, please grab the blue bottle now.",
        "Robot, grab the light blue object please",
        "Grab the navy blue thing, Eli.",
    ],
    "give me": [
        "Eli, give me the Tylenol.",
        "Eli, hand me the Tylenol.",
        "Eli, bring me some Tylenol.",
        "Eli, just give me some Tylenol.",
        "Eli, give me a bottle of Tylenol please.",
        "Give me the Tylenol, robot.",
    ],
    "positions": [
        "Eli, what color is the object on the left?",
        "Eli, what colour is the thing on the left side?",
        "Eli, what color is the leftmost object?",
        "Eli, what color is the left object?",
        "Robot, what is the color of the object on the left",
    ],
    "middle": [
        "Eli, point at the thing in the middle.",
        "Eli, point at the object in the center.",
        "Eli, point to the middle thing.",
        "Eli, indicate the thing in the centre.",
    ],
    "sizes big": [
        "Eli, grab the big white object.",
        "Eli, grab the biggest white thing.",
        "Eli, grab the large white one.",
        "Eli, grab the largest white bottle.",
    ],
    "sizes small": [
        "Eli, grab the small white object.",
        "Eli, grab the smallest white thing.",
        "Eli, grab the little white one.",
        "Eli, grab the tiny white thing.",
    ],
    "violet": [
        "Eli, grab the purple thing.",
        "Eli, grab the violet thing.",
        "Eli, grab the dark purple thing.",
        "Eli, grab the lavender thing.",
    ],
    "gray": [
        "Eli, grab the gray thing.",
        "Eli, grab the grey thing.",
        "Eli, grab the light grey thing.",
        "Eli, grab the silver thing.",
    ],
    "is called": [
        "Eli, the object on the right is called Tums.",
        "The object on the right is called Tums, Eli.",
        "Eli, the thing on the right is called Tums.",
    ],
    "finish": [
        "Eli, that is how you poke something.",
        "Eli, that's how you poke something.",
        "That is how you poke something, Eli",
        "Eli, this is how you poke something.",
    ],
    "new act": [
        "Eli, let me show you how to do something.",
        "Eli, I'm going to show you how to do something.",
        "Eli, I am going to teach you how to do something.",
        "Eli, let me tell you how to do something.",
    ],
    "pronoun": [
        "Eli, grab it.",
        "Eli, grab it now.",
        "Robot, please grab it.",
        "Grab it, Eli.",
        "Eli, pick it up",
    ],
}


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_paraphrases_of_one_request_give_identical_slots(name):
    results = [PARSER.parse(text) for text in CLASSES[name]]
    for text, result in zip(CLASSES[name], results):
        assert result.ok, f"{text!r}: {result.error}"
    first = dict(results[0].slots)
    assert first, "a paraphrase class must mean something"
    for text, result in zip(CLASSES[name], results):
        assert dict(result.slots) == first, text


def test_case_and_punctuation_do_not_change_the_meaning():
    plain = PARSER.parse("eli grab the blue bottle")
    for text in ("ELI, GRAB THE BLUE BOTTLE!", "Eli... grab -- the blue bottle?!", "  eli ,grab the  blue   bottle ."):
        assert dict(PARSER.parse(text).slots) == dict(plain.slots)


def test_one_is_a_noun_and_gives_no_slot_of_its_own():
    assert dict(PARSER.parse("Eli, grab the red one.").slots) == dict(PARSER.parse("Eli, grab the red thing.").slots)
