"""Several steps in one utterance (issue 22), judged by the physics: what was pointed at or
grabbed, in which order; each step vetted as if said alone, a failure stopping the rest."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sequences")
    with chat_session("fig20", str(folder / "memory"), folder) as session:
        return say_all(session, [
            "Eli, grab the red object and then point at the blue object.",   # 0
            "Eli, point at each object.",                                      # 1
            "Eli, point at all the objects from right to left.",              # 2
            "Eli, pick up all the green things.",                             # 3
            "Eli, point at the red object, then give me the Tylenol and then point at the blue object.",  # 4
            "Eli, for each object, tell me if it is a box.",                  # 5
            "Eli, extend your hand twice.",                                   # 6
            "Eli, point at the blue object and then poke it.",                # 7
            "Eli, the object on the right is called Tylenol.",               # 8
            "Eli, give me the Tylenol and then point at the red object.",     # 9
            "Eli, give me the Tylenol and then point at the red object.",     # 10: too soon for another
        ])


def truths(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions]


def test_and_then_does_both_in_order(records):
    assert truths(records[0]) == [("GrabCycle", "red_block"), ("TablePoint", "blue_block")]
    assert records[0].decision == "act"


def test_each_object_in_turn_left_to_right_unless_said_otherwise(records):
    assert truths(records[1]) == [("TablePoint", "blue_block"), ("TablePoint", "red_block"), ("TablePoint", "tylenol")]
    assert truths(records[2]) == [("TablePoint", "tylenol"), ("TablePoint", "red_block"), ("TablePoint", "blue_block")]


def test_an_empty_set_is_said_and_nothing_moves(records):
    assert records[3].say == "I don't see any green things."
    assert records[3].actions == ()


def test_a_failure_midway_stops_the_rest_and_says_where(records):
    assert truths(records[4]) == [("TablePoint", "red_block")]  # the blue object is never pointed at
    assert records[4].say == ("I don't know what Tylenol looks like. "
                              "I stopped before \"give me the Tylenol\".")
    assert records[4].decision == "stopped:midway"


def test_a_question_for_each_object(records):
    assert records[5].say == "Yes. Yes. No, it's a bottle."  # two blocks, then the Tylenol bottle: the shape seen instead


def test_a_repeated_command(records):
    assert [(a.routine, a.numbers) for a in records[6].actions] == [("ExtendHand", (1.0,))] * 2


def test_an_unknown_verb_in_a_sequence_moves_nothing(records):
    assert records[7].say == "I don't know how to poke yet, so I can't do that."
    assert records[7].actions == ()


def test_every_hand_over_in_a_sequence_goes_to_the_supervisor(records):
    assert truths(records[9]) == [("HandOff", "tylenol"), ("TablePoint", "red_block")]
    vetoed = records[10]
    assert vetoed.decision.startswith("veto:")  # too soon after the last dose
    assert vetoed.actions == ()  # the arm did not move for it, and the red object was not pointed at


def test_a_taught_prohibition_stops_a_sequence_and_a_spoken_verb_at_its_step(tmp_path):
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as session:
        say_all(session, ["Eli, never grab the red things.",
                          "Eli, to fetch something, grab it and then give it to me."])
        stopped = session.say("Eli, point at the blue object and then grab the red object and then point at it.")
        assert truths(stopped) == [("TablePoint", "blue_block")]  # the red object is never touched
        assert stopped.say == ("You told me never to touch the red things. "
                               "I stopped before \"grab the red object\".")
        fetched = session.say("Eli, fetch the red object.")
        assert fetched.actions == () and fetched.say == "You told me never to touch the red things."
