"""Fig. 16 end to end in simulation: new nouns taught by showing, then used."""

from __future__ import annotations

import pytest

from conftest import replay_transcript

PREAMBLE = 2  # the transcript first teaches Tylenol and one Advil, as before the video


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    return replay_transcript("fig16", tmp_path_factory.mktemp("lifelog"))[PREAMBLE:]


def test_an_unknown_object_is_not_named(records):
    assert records[0].say == "I don't know."


def test_that_is_aspirin_names_the_object_and_points_at_it(records):
    record = records[1]
    assert record.slots.get("DICT") == "aspirin"
    assert record.say == "Okay. This is aspirin."
    assert [(a.routine, a.truth) for a in record.actions] == [("Point", "aspirin")]


def test_the_pointed_second_advil_is_named_without_pointing_back(records):
    record = records[2]
    assert record.slots.get("NAME") == "Advil"
    assert record.say == "Okay. That is Advil."


def test_both_advil_are_counted_by_their_visual_model(records):
    assert records[3].say == "I see two."


def test_give_me_the_tylenol_hands_it_over_and_takes_it_back(records):
    record = records[4]
    assert record.say == "Here you go Thanks."
    assert [(a.routine, a.truth, a.status) for a in record.actions] == [("HandOff", "tylenol", "done")]


def test_where_is_the_aspirin_points_at_it(records):
    record = records[5]
    assert record.say == "Here."
    assert [(a.routine, a.truth) for a in record.actions] == [("Point", "aspirin")]
