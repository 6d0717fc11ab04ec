"""'How do you know Excedrin is aspirin?' asks about the name after 'is' (the claim), of the thing
named before it: answered from the lesson that taught it (who said it, when), across a restart."""

from __future__ import annotations

from datetime import timedelta

from eli_kg.interpret import RequestKind, request_from_slots
from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser
from tests.conftest import chat_session

PARSER = Parser(Grammar.load(), Lexicon().with_word(LearnedWord("Excedrin", "NAME")))


def test_the_claim_is_the_name_after_is_and_the_subject_keeps_its_own_name():
    asked = request_from_slots(PARSER.parse("Eli, how do you know Excedrin is aspirin?").meaning)
    assert (asked.kind, asked.why, asked.asserted_name, asked.noun_phrase.name) == \
        (RequestKind.WHY, "how_know", "aspirin", "Excedrin")
    pronoun = request_from_slots(PARSER.parse("Eli, how do you know it's Excedrin?").meaning)
    assert (pronoun.asserted_name, pronoun.noun_phrase.pronoun, pronoun.noun_phrase.name) == ("Excedrin", True, None)


def test_how_do_you_know_names_the_kind_lesson_who_said_it_and_when_after_a_restart(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Excedrin.").decision == "learn:noun"
        assert session.say("Eli, Excedrin is a kind of aspirin.").decision == "learn:kind"
    with chat_session("fig19", store, lifelog_dir) as session:
        session.clock.advance(timedelta(days=1))
        assert session.say("Eli, how do you know Excedrin is aspirin?").say == \
            "You told me yesterday at 9 am that Excedrin is a kind of aspirin."
        assert session.say("Eli, how do you know the yellow thing is Excedrin?").say == \
            "It looks like the Excedrin you showed me yesterday at 9 am."
        assert session.say("Eli, how do you know Excedrin is Tylenol?").say == "I don't know that it is Tylenol."
        assert session.say("Eli, that's wrong.").decision == "undone"  # the kind lesson, the latest
        assert session.say("Eli, how do you know Excedrin is aspirin?").say == "I don't know that it is aspirin."
