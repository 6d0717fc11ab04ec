"""Verbs defined in words (issue 22), end to end in simulation: stored as a demonstration
stores them, run on the arm (the physics says what was pointed at and grabbed), kept
across a restart, and refused at definition time when they cannot be learned."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all
from eli_kg.memory import GraphName

POKE_SHOWN = ["Eli, poke the thing in the middle.", "Eli, point at it.", "Eli, extend your hand.",
              "Eli, retract your hand.", "Eli, that is how you poke something."]
POKE_SAID = "Eli, to poke something, point at it, then extend your hand and then retract your hand."


def routines(record) -> list[tuple[str, tuple[float, ...]]]:
    return [(a.routine, a.numbers) for a in record.actions]


def stored(session, verb: str):
    procedure = session.agent.services.procedures.by_verb(verb)
    assert procedure is not None
    return procedure


def test_a_demonstrated_and_a_spoken_definition_store_the_same_steps(tmp_path):
    with chat_session("fig20", str(tmp_path / "shown"), tmp_path) as shown:
        say_all(shown, POKE_SHOWN)
        by_demonstration = stored(shown, "poke")
    with chat_session("fig20", str(tmp_path / "said"), tmp_path) as said:
        assert said.say(POKE_SAID).say == "Okay. Now I know how to poke something."
        in_words = stored(said, "poke")
        assert in_words.steps == by_demonstration.steps
        assert in_words.arity == by_demonstration.arity == 1
        poked = said.say("Eli, poke the object on the left.")
    assert routines(poked) == [("TablePoint", (1.0,)), ("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,))]
    assert poked.actions[0].truth == "blue_block"


@pytest.fixture(scope="module")
def knocked(tmp_path_factory):
    """Knock, wave and fetch defined in words, then run after a restart on the same memory."""
    folder = tmp_path_factory.mktemp("spoken")
    with chat_session("fig20", str(folder / "memory"), folder) as first:
        taught = say_all(first, ["Eli, to knock on something, point at it and then extend your hand twice.",
                                 "Eli, to wave, extend your hand and retract it three times.",
                                 "Eli, to fetch something, grab it and then give it to me."])
    with chat_session("fig20", str(folder / "memory"), folder) as again:  # a restart
        ran = say_all(again, ["Eli, knock on the object on the right.", "Eli, wave.",
                              "Eli, fetch the blue object.", "Eli, what does knock on mean?"])
    return taught, ran


def test_definitions_in_words_are_acknowledged(knocked):
    taught, _ = knocked
    assert [r.say for r in taught] == ["Okay. Now I know how to knock on something.",
                                       "Okay. Now I know how to wave.", "Okay. Now I know how to fetch something."]


def test_knock_points_at_its_object_then_extends_twice_after_a_restart(knocked):
    _, ran = knocked
    assert routines(ran[0]) == [("TablePoint", (1.0,)), ("ExtendHand", (1.0,)), ("ExtendHand", (1.0,))]
    assert [a.status for a in ran[0].actions] == ["done"] * 3  # the extends pass the red box (issue 22)
    assert ran[0].actions[0].truth == "tylenol"


def test_a_repeat_at_the_end_of_an_and_group_repeats_the_group(knocked):
    _, ran = knocked
    assert routines(ran[1]) == [("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,))] * 3


def test_a_verb_composed_of_built_in_verbs_grabs_then_hands_over_its_object(knocked):
    _, ran = knocked
    assert [(a.routine, a.truth, a.status) for a in ran[2].actions] == [("GrabCycle", "blue_block", "done"),
                                                                         ("HandOff", "blue_block", "done")]
    assert ran[2].say == "Here you go Thanks."


def test_the_steps_are_said_in_words(knocked):
    _, ran = knocked
    assert ran[3].say == "To knock on something, I point at it, then extend my hand, then extend my hand."


@pytest.mark.parametrize("definition, reply", [
    ("Eli, to poke something, point at it and then poke it.", "I can't use poke to poke something."),
    ("Eli, to wave, extend your hand forever.", "I won't do that without end. Please say how many times, up to six."),
    ("Eli, to wave, extend your hand and then blorp.", "I don't know how to blorp yet, so I can't do that."),
    ("Eli, to poke something, point at the red object.",
     "In a step, please say \"it\" for the thing: I can't learn \"point at the red object\"."),
    ("Eli, to tidy, point at each object.", "I can only learn steps done to one thing, not to each of several."),
])
def test_what_cannot_be_learned_is_refused_with_the_reason_and_nothing_is_stored(tmp_path, definition, reply):
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as session:
        before = session.memory.count(GraphName.PROCEDURES)
        record = session.say(definition)
        assert record.say == reply
        assert record.actions == ()
        assert session.memory.count(GraphName.PROCEDURES) == before


def test_a_verb_that_would_call_itself_through_another_is_refused(tmp_path):
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as session:
        say_all(session, [POKE_SAID, "Eli, to nudge something, poke it and then extend your hand."])
        record = session.say("Eli, when you poke something, nudge it.")
        assert record.say == "I can't use poke to poke something."
        assert stored(session, "poke").steps[0].routine == "TablePoint"  # unchanged
