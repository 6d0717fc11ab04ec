"""Teaching verbs in simulation: nested verbs, verbs without an object, and bad lessons."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all
from eli_kg.memory import GraphName

POKE_LESSON = ["Eli, poke the thing in the middle.", "Eli, point at it.", "Eli, extend your hand.",
               "Eli, retract your hand.", "Eli, that is how you poke something."]


@pytest.fixture
def session(tmp_path):
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as s:
        yield s



def routines(record):
    return [(a.routine, a.numbers) for a in record.actions]


def test_a_learned_verb_can_be_a_step_of_another(session):
    say_all(session, POKE_LESSON)
    opened = session.say("Eli, let me show you how to nudge something.")
    assert opened.say == "Okay. Show me how to nudge something."
    poked = session.say("Eli, poke the red object.")
    assert [a.truth for a in poked.actions][:1] == ["red_block"]
    session.say("Eli, extend your hand.")
    done = session.say("Eli, that is how you nudge something.")
    assert done.say == "Okay. Now I know how to nudge something."
    nudged = session.say("Eli, nudge the blue object.")
    assert routines(nudged) == [("TablePoint", (1.0,)), ("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,)),
                                ("ExtendHand", (1.0,))]
    assert nudged.actions[0].truth == "blue_block"


def test_a_verb_without_an_object(session):
    assert session.say("Eli, let me show you how to wave.").say == "Okay. Show me how to wave."
    say_all(session, ["Eli, extend your hand.", "Eli, retract your hand."])
    assert session.say("Eli, that's how you wave.").say == "Okay. Now I know how to wave."
    waved = session.say("Eli, wave.")
    assert routines(waved) == [("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,))]


def procedures_triples(session) -> int:
    return session.memory.count(GraphName.PROCEDURES)


def test_finishing_a_lesson_that_was_never_opened_changes_nothing(session):
    before = procedures_triples(session)
    record = session.say("Eli, that is how you poke something.")
    assert record.say == "I wasn't learning anything. Say \"let me show you how to\" first."
    assert procedures_triples(session) == before


def test_an_empty_lesson_is_refused_and_stays_open(session):
    session.say("Eli, let me show you how to wave.")
    assert session.say("Eli, that's how you wave.").say == "You haven't shown me any steps yet."
    session.say("Eli, extend your hand.")
    assert session.say("Eli, that's how you wave.").say == "Okay. Now I know how to wave."


def test_a_verb_that_would_call_itself_is_refused_and_the_old_one_stays(session):
    say_all(session, POKE_LESSON)
    session.say("Eli, let me show you how to poke something.")
    session.say("Eli, poke the red object.")
    refused = session.say("Eli, that is how you poke something.")
    assert refused.say == "I can't use poke to poke something."
    again = session.say("Eli, poke the object on the left.")
    assert routines(again) == [("TablePoint", (1.0,)), ("ExtendHand", (1.0,)), ("ExtendHand", (-1.0,))]


def test_a_command_word_cannot_become_a_name(session):
    before = session.memory.count(GraphName.LEXICON)
    record = session.say("Eli, the object on the left is called grab.")
    assert record.decision in ("refuse:reserved", "not_understood")
    assert session.memory.count(GraphName.LEXICON) == before
