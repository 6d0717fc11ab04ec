"""A step done to each of several objects that asks a question about one of them (issue 22):
with "usually don't point at the bottles", "point at each white thing and then extend your hand"
asks about the bottle (the leftmost white thing) and waits; "yes" points at it, then at the
other white thing, then extends the hand; "no" leaves the bottle out and the others are still
done. Judged by the physics: what was pointed at, in which order."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    folder = tmp_path_factory.mktemp("each_questions")
    with chat_session("fig14", str(folder / "memory"), folder) as session:
        return say_all(session, [
            "Eli, usually don't point at the bottles.",                    # 0
            "Eli, point at each white thing and then extend your hand.",   # 1: asks about the bottle
            "Eli, yes.",                                                   # 2: the bottle, the box, the hand
            "Eli, point at each white thing.",                             # 3: asks again
            "Eli, no.",                                                    # 4: the box alone
            "Eli, yes.",                                                   # 5: nothing is asked any more
        ])


def done(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


CAUTION = "You told me usually not to point at the round things. Shall I do it anyway?"


def test_the_question_about_one_object_waits_with_the_others(records):
    assert records[1].say == CAUTION
    assert done(records[1]) == []  # nothing pointed at before the answer


def test_yes_does_that_object_then_the_others_then_the_steps_after(records):
    moved = done(records[2])
    assert moved[:2] == [("TablePoint", "white_bottle"), ("TablePoint", "white_box")]  # left to right
    assert [routine for routine, _ in moved[2:]] == ["ExtendHand"]
    assert records[2].decision == "act"


def test_no_leaves_that_object_out_and_the_others_are_done(records):
    assert records[3].say == CAUTION
    assert done(records[4]) == [("TablePoint", "white_box")]
    assert records[4].say == "Okay, never mind."
    assert (records[5].say, done(records[5])) == ("I didn't ask anything.", [])
