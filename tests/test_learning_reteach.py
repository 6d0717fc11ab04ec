"""Teaching a verb again that other learned verbs use: the robot asks first, and a "yes"
changes the callers too, a "no" keeps the old way; a verb whose step is gone says so."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all
from eli_kg.memory import GraphName

DANCE = ["Eli, let me show you how to dance.", "Eli, extend your hand.", "Eli, retract your hand.",
         "Eli, that's how you dance."]
WIGGLE = ["Eli, let me show you how to wiggle.", "Eli, dance.", "Eli, go home.", "Eli, that's how you wiggle."]
NEW_DANCE = ["Eli, let me show you how to dance.", "Eli, go home.", "Eli, extend your hand."]
OLD_DANCE_MOVES = [("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,))]
NEW_DANCE_MOVES = [("GoHome", ()), ("ExtendHand", (1.0,))]

POKE = ["Eli, poke the thing in the middle.", "Eli, point at it.", "Eli, extend your hand.",
        "Eli, retract your hand.", "Eli, that is how you poke something."]
JAB = ["Eli, let me show you how to jab something.", "Eli, poke the red object.", "Eli, go home.",
       "Eli, that is how you jab something."]
NEW_POKE = ["Eli, let me show you how to poke something.", "Eli, point at the red object.",
            "Eli, extend your hand."]


@pytest.fixture
def session(tmp_path):
    with chat_session("fig20", "memory:", tmp_path) as s:
        yield s



def moves(record):
    return [(a.routine, a.numbers) for a in record.actions]


def taught_dance_and_wiggle(session):
    say_all(session, DANCE + WIGGLE)
    assert moves(session.say("Eli, wiggle.")) == OLD_DANCE_MOVES + [("GoHome", ())]
    say_all(session, NEW_DANCE)


def test_re_teaching_a_verb_another_verb_uses_asks_first(session):
    taught_dance_and_wiggle(session)
    asked = session.say("Eli, that's how you dance.")
    assert asked.say == "wiggle uses dance. Change dance anyway?"
    assert asked.actions == ()


def test_yes_changes_the_verb_in_place_so_its_callers_do_the_new_way(session):
    taught_dance_and_wiggle(session)
    session.say("Eli, that's how you dance.")
    changed = session.say("yes")
    assert changed.say == "Okay. I changed how to dance; wiggle will do it the new way too."
    assert moves(session.say("Eli, dance.")) == NEW_DANCE_MOVES
    wiggled = session.say("Eli, wiggle.")
    assert moves(wiggled) == NEW_DANCE_MOVES + [("GoHome", ())]
    assert all(a.status == "done" for a in wiggled.actions)
    # one procedure per verb: the old steps were replaced, not left behind
    rows = session.memory.query("SELECT ?p WHERE { GRAPH eligraph:procedures { ?p a eli:Procedure } }").rows
    assert len(rows) == 2


def test_no_keeps_the_old_verb_and_drops_the_new_lesson(session):
    taught_dance_and_wiggle(session)
    session.say("Eli, that's how you dance.")
    kept = session.say("no")
    assert kept.say == "Okay, dance stays as it was."
    assert moves(session.say("Eli, dance.")) == OLD_DANCE_MOVES
    assert moves(session.say("Eli, wiggle.")) == OLD_DANCE_MOVES + [("GoHome", ())]
    # the lesson is closed: nothing is being taught any more
    assert session.say("Eli, that's how you dance.").say.startswith("I wasn't learning anything.")


def test_a_verb_nobody_uses_is_re_taught_without_asking(session):
    say_all(session, DANCE + NEW_DANCE)
    assert session.say("Eli, that's how you dance.").say == "Okay. Now I know how to dance."
    assert moves(session.say("Eli, dance.")) == NEW_DANCE_MOVES


def test_every_caller_is_named(session):
    say_all(session, DANCE + WIGGLE)
    say_all(session, ["Eli, let me show you how to twirl.", "Eli, dance.", "Eli, that's how you twirl."])
    say_all(session, NEW_DANCE)
    assert session.say("Eli, that's how you dance.").say == "twirl and wiggle use dance. Change dance anyway?"


def test_a_re_taught_verb_with_an_object_passes_it_on_in_the_physics(session):
    say_all(session, POKE + JAB)
    say_all(session, NEW_POKE)
    assert session.say("Eli, that is how you poke something.").say == "jab uses poke. Change poke anyway?"
    assert session.say("yes").say == "Okay. I changed how to poke; jab will do it the new way too."
    jabbed = session.say("Eli, jab the object on the left.")
    assert [a.routine for a in jabbed.actions] == ["TablePoint", "ExtendHand", "GoHome"]
    assert [a.truth for a in jabbed.actions[:2]] == ["blue_block", "blue_block"]  # the new poke, on the object given


def test_a_verb_whose_called_verb_is_gone_says_so_and_does_nothing(session):
    say_all(session, DANCE + WIGGLE)
    dance = session.agent.services.procedures.by_verb("dance")
    session.agent.services.procedures.discard(dance.iri)  # e.g. a memory from before re-teaching kept verbs
    before = session.memory.count(GraphName.PROCEDURES)
    record = session.say("Eli, wiggle.")
    assert record.say == "I no longer know how to dance."
    assert record.actions == ()
    assert session.memory.count(GraphName.PROCEDURES) == before
