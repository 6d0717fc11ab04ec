"""A step of a sequence that asks a question (issue 22): "grab the white thing and then give it
to me" with two white things asks "Do you mean this one?"; the answer does that step and then
the steps after it, judged by the physics; an answer that does not settle the step makes the
robot say plainly where it stopped, and nothing after it moves."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    folder = tmp_path_factory.mktemp("step_questions")
    with chat_session("fig14", str(folder / "memory"), folder) as session:
        return say_all(session, [
            "Eli, grab the white thing and then give it to me.",                  # 0: which one?
            "Eli, no, the other one.",                                            # 1: the box, then handed over
            "Eli, point at the white thing and then point at the blue object.",  # 2: which one?
            "Eli, no.",                                                           # 3: stopped
            "Eli, extend your hand and then point at the white thing and then point at the blue object.",  # 4
            "Eli, yes.",                                                          # 5
        ])


def done(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


def test_the_question_is_asked_and_the_rest_waits(records):
    assert records[0].say == "Do you mean this one?" and records[0].decision == "suggest"
    assert done(records[0]) == [("Point", "white_bottle")]  # it shows which one it means, and grabs nothing


def test_after_the_answer_the_step_and_then_the_rest_are_done(records):
    assert done(records[1]) == [("GrabCycle", "white_box"), ("HandOff", "white_box")]  # "it" is the one chosen
    assert records[1].decision == "act"


def test_an_answer_that_declines_says_where_it_stopped_and_moves_nothing_after(records):
    assert records[2].say == "Do you mean this one?"
    assert records[3].say == 'Okay, never mind. I stopped before "point at the white thing".'
    assert records[3].actions == ()  # the blue object is never pointed at


def test_a_question_after_steps_already_done_then_the_rest(records):
    assert done(records[4])[0] == ("ExtendHand", None)
    assert records[4].say == "Do you mean this one?"  # no "stopped" while the question waits
    asked = done(records[4])[1][1]
    assert done(records[5]) == [("TablePoint", asked), ("TablePoint", "blue_block")]
