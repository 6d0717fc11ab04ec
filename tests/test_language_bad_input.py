"""Bad input gets a result that says so and names the first word that did not fit; never a raise."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.language import Grammar, Parser
from eli_kg.language.messages import MESSAGES, message

PARSER = Parser(Grammar.load())
EXAMPLES = [(key, text) for key, (_template, examples) in MESSAGES.items() for text in examples]


@pytest.mark.parametrize(("key", "text"), EXAMPLES, ids=[f"{k}:{t!r}" for k, t in EXAMPLES])
def test_every_message_is_what_its_example_utterances_get(key, text):
    result = PARSER.parse(text)
    assert not result.ok
    assert result.error == message(key, result.first_bad_word or (text.split() or [""])[-1].strip(",.?!"))


@pytest.mark.parametrize(
    ("text", "word"),
    [
        ("Eli, grab the red is", "is"),
        ("Eli, is is is", "is"),
        ("Eli, grab the blue the bottle", "the"),
        ("Robot, what color what is it", "what"),
        ("Eli, give me the Tylenol and the aspirin", "and"),
    ],
)
def test_the_first_word_that_did_not_fit_is_named(text, word):
    result = PARSER.parse(text)
    assert not result.ok and not result.ignored
    assert result.first_bad_word == word
    assert repr(word) in (result.error or "")


def test_parsing_bad_input_changes_nothing():
    before = PARSER.parse("Eli, grab the blue bottle")
    PARSER.parse("Eli, grab the red is")
    assert PARSER.parse("Eli, grab the blue bottle") == before


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=120), st.booleans())
def test_arbitrary_text_never_raises_and_says_what_happened(text, expecting):
    result = PARSER.parse(text, expecting_answer=expecting)
    assert result.ok == (result.error is None)
    assert result.ok == (result.tree is not None)
    if result.ignored:
        assert not result.ok and not result.attention


WORDS = sorted(PARSER.grammar.vocabulary) + ["aspirin", "Rolaids", "poke", ",", "?", "Eli"]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=16))
def test_random_grammar_words_never_raise(words):
    result = PARSER.parse("Eli " + " ".join(words))
    assert result.attention
    if not result.ok and result.first_bad_word is not None:
        assert result.first_bad_word.lower() in {w.lower() for w in words}
