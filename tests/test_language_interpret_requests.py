"""Slot frames become typed requests: what is asked and what is asserted."""

from __future__ import annotations

import pytest

from eli_kg.interpret import NounPhrase, RequestKind, request_from_slots


@pytest.mark.parametrize("slots, kind", [
    ({"CMD": "hand_grab", "PRON": "it"}, RequestKind.COMMAND),
    ({"QUERY": "what_color", "POSITION": "left"}, RequestKind.QUERY),
    ({"POINT": "that", "FACT": "is", "DICT": "aspirin"}, RequestKind.FACT),
    ({"ANSWER": "no", "REF": "other"}, RequestKind.ANSWER),
    ({"VERB": "poke", "POSITION": "middle"}, RequestKind.UNKNOWN_VERB),
    ({"FINISH": "that_is_how_you", "VERB": "poke"}, RequestKind.TEACH_FINISH),
    ({"NEW-ACT": "teach", "VERB": "nudge"}, RequestKind.TEACH_OPEN),
    ({"ACT-1": "poke", "COLOR": "red"}, RequestKind.LEARNED_VERB),
    ({"ACT-0": "wave"}, RequestKind.LEARNED_VERB),
    ({"CORRECT": "means", "NAME": "offering", "DICT": "aspirin"}, RequestKind.CORRECT),
    ({"CMD": "stop"}, RequestKind.STOP),
])
def test_each_slot_frame_has_its_kind(slots, kind):
    assert request_from_slots(slots).kind is kind


def test_a_noun_phrase_carries_colour_position_size_and_reference():
    np = request_from_slots({"CMD": "hand_grab", "COLOR": "white", "SIZE": "big", "POSITION": "left"}).noun_phrase
    assert np == NounPhrase(color="white", size="big", position="left")


def test_naming_asserts_the_name_and_does_not_ask_for_it():
    request = request_from_slots({"POSITION": "right", "FACT": "is_called", "DICT": "Tums"})
    assert request.asserted_name == "Tums" and request.noun_phrase.name is None and request.noun_phrase.dictated is None


def test_the_other_one_is_a_no_with_a_reference_to_the_rest():
    request = request_from_slots({"ANSWER": "no", "REF": "other"})
    assert request.answer == "no" and request.noun_phrase.other and not request.noun_phrase.yes


def test_a_correction_names_both_spellings():
    request = request_from_slots({"CORRECT": "means", "NAME": "offering", "DICT": "aspirin"})
    assert (request.misheard, request.asserted_name) == ("offering", "aspirin")
