"""Only utterances addressed to the robot are acted on (section 2.4): the attention word."""

from __future__ import annotations

import pytest

from eli_kg.language import Grammar, Parser

PARSER = Parser(Grammar.load())


@pytest.mark.parametrize(
    "text",
    [
        "grab the blue bottle",
        "what color is the object on the left?",
        "give me the Tylenol",
        "that is aspirin",
        "I told Eli to grab it yesterday",
        "yes",
    ],
)
def test_an_utterance_without_the_attention_word_is_ignored(text):
    result = PARSER.parse(text)
    assert result.ignored and not result.ok and not result.attention
    assert dict(result.slots) == {}
    assert "Eli" in (result.error or "")


@pytest.mark.parametrize("text", ["Eli, grab it.", "Grab it, Eli.", "robot grab it", "grab it robot"])
def test_the_attention_word_may_open_or_close_the_utterance(text):
    result = PARSER.parse(text)
    assert result.ok and result.attention and not result.ignored
    assert dict(result.slots) == {"CMD": "hand_grab", "PRON": "it"}


def test_an_answer_needs_no_attention_word_only_while_a_question_is_pending():
    assert PARSER.parse("No, the other one.").ignored
    pending = PARSER.parse("No, the other one.", expecting_answer=True)
    assert pending.ok and not pending.ignored and not pending.attention


def test_a_command_still_needs_the_attention_word_while_a_question_is_pending():
    result = PARSER.parse("grab the blue bottle", expecting_answer=True)
    assert result.ignored and not result.ok
    assert PARSER.parse("Eli, grab the blue bottle", expecting_answer=True).ok
