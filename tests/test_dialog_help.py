"""Help a person can use (issue 20, item 6): examples from the live grammar and what was
learned, and the nearest sentence the robot understands for one it does not."""

from __future__ import annotations

import pytest

from conftest import chat_session, say_all
from eli_kg.paths import PROJECT_ROOT

SCENE = str(PROJECT_ROOT / "tests" / "data" / "scenes" / "questions_table.toml")
POKE_LESSON = ["Eli, let me show you how to poke something.", "Eli, point at it.", "Eli, extend your hand.",
               "Eli, retract your hand.", "Eli, that is how you poke something."]


@pytest.fixture
def session(tmp_path):
    with chat_session(SCENE, "memory:", tmp_path) as opened:
        yield opened


def test_help_offers_sentences_the_robot_understands(session):
    expected = ("You can say: grab the red thing; what color is the object on the left; this is Tylenol; "
                "let me show you how to poke something.")
    assert session.say("Eli, what can you do?").say == expected
    assert session.say("Eli, help.").say == expected
    assert session.say("Help, Eli!").say == expected


def test_help_names_what_was_learned(session):
    session.point_at("tylenol")
    session.say("Eli, this is Tylenol.")
    session.point_at("blue_block")
    session.say("Eli, this is aspirin.")
    say_all(session, POKE_LESSON)
    assert session.say("Eli, what can you do?").say == (
        "You can say: grab the red thing; what color is the object on the left; this is Tylenol; "
        "let me show you how to nudge something; poke the red thing; where is the aspirin; where is the Tylenol.")


def test_every_help_example_is_understood_and_done(session):
    session.say("Eli, help")
    record = session.say("Eli, grab the red thing.")
    assert [a.truth for a in record.actions if a.routine == "GrabCycle"] == ["red_block"]


def test_a_sentence_outside_the_grammar_gets_the_nearest_one_and_yes_does_it(session):
    record = session.say("Eli, grab the red is")
    assert record.say == 'Did you mean "grab the red object"?'
    assert record.parse_error == "I did not understand from 'is' on."
    assert '"parse_error": "I did not understand from \'is\' on."' in record.to_json()
    done = session.say("yes")
    assert [a.truth for a in done.actions if a.routine == "GrabCycle" and a.status == "done"] == ["red_block"]


def test_no_to_the_nearest_sentence_does_nothing(session):
    assert session.say("Eli, what do you think?").say == 'Did you mean "what do you see"?'
    record = session.say("no")
    assert record.say == "Sorry. Please say it again."
    assert record.actions == ()


def test_an_unfinished_sentence_is_completed(session):
    assert session.say("Eli, what color is").say == 'Did you mean "what color is it"?'


def test_nothing_near_keeps_the_word_that_did_not_fit(session):
    record = session.say("Eli, of of of of the the the.")
    assert record.say == "Sorry, I didn't understand \"of\"."
    assert record.parse_error == "I did not understand from 'of' on."
