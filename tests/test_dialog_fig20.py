"""Fig. 20 end to end in simulation: a verb taught by walking through its steps."""

from __future__ import annotations

import pytest

from conftest import replay_transcript

PREAMBLE = 1  # the transcript first teaches Tylenol, as before the video


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    return replay_transcript("fig20", tmp_path_factory.mktemp("lifelog"))[PREAMBLE:]


def poke_truths(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions]


def test_an_unknown_verb_opens_a_lesson(records):
    assert records[0].say == "I don't know how to poke something."
    assert records[0].actions == ()


def test_the_steps_run_as_they_are_taught(records):
    assert poke_truths(records[1]) == [("TablePoint", "red_block")]
    assert [a.routine for a in records[2].actions] == ["ExtendHand"]
    assert records[2].actions[0].truth == "red_block"  # the extended hand touches the object
    assert [a.routine for a in records[3].actions] == ["ExtendHand"]


def test_closing_the_lesson_binds_the_verb(records):
    assert records[4].say == "Okay. Now I know how to poke something."


@pytest.mark.parametrize("index, target", [(5, "red_block"), (6, "blue_block"), (7, "tylenol")])
def test_the_learned_verb_pokes_whatever_it_is_given(records, index, target):
    actions = records[index].actions
    assert [a.routine for a in actions] == ["TablePoint", "ExtendHand", "ExtendHand"]
    assert [a.numbers for a in actions] == [(1.0,), (1.0,), (-1.0,)]
    assert actions[0].truth == target and actions[1].truth == target
