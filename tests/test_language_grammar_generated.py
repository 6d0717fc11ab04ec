"""Sentences generated from the grammar always parse (hypothesis walks the rules)."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser, load_dictation_words
from eli_kg.language.grammar import REPLY_RULE, START_RULE, Dictation, FreeWords, OneWord, Opt, Ref, Word, is_slot_name

GRAMMAR = Grammar.load()
LEXICON = (
    Lexicon()
    .with_word(LearnedWord("aspirin", "NAME"))
    .with_word(LearnedWord("head of lettuce", "NAME"))
    .with_word(LearnedWord("poke", "ACT-1"))
    .with_word(LearnedWord("wave", "ACT-0"))
)
PARSER = Parser(GRAMMAR, LEXICON)
UNKNOWN = sorted({w for w in load_dictation_words() if w.lower() not in GRAMMAR.vocabulary})
LEARNED = {cat: [w.label for w in words] for cat, words in LEXICON.by_category().items()}


def sentence(draw, name: str, depth: int = 0) -> list[str]:
    rule = GRAMMAR.rules[name]
    choices = [("expansion", e) for e in rule.expansions] + [("learned", w) for w in LEARNED.get(name, [])]
    kind, choice = draw(st.sampled_from(choices))
    if kind == "learned":
        return choice.split()
    words: list[str] = []
    for item in choice.items:
        words.extend(element(draw, item, depth))
    return words


def element(draw, item, depth: int) -> list[str]:
    if isinstance(item, Word):
        return [item.spelling]
    if isinstance(item, Ref):
        return sentence(draw, item.name, depth + 1)
    if isinstance(item, Opt):
        if draw(st.booleans()):
            return [w for sub in item.items for w in element(draw, sub, depth)]
        return []
    if isinstance(item, Dictation):
        return draw(st.lists(st.sampled_from(UNKNOWN), min_size=1, max_size=3))
    if isinstance(item, OneWord):
        return [draw(st.sampled_from(UNKNOWN))]
    if isinstance(item, FreeWords):
        return draw(st.lists(st.sampled_from(UNKNOWN), max_size=2))
    raise AssertionError(item)


@st.composite
def utterances(draw):
    start = draw(st.sampled_from([START_RULE, REPLY_RULE]))
    words = sentence(draw, start)
    separators = draw(st.lists(st.sampled_from([" ", ", ", " ... ", "! "]), min_size=len(words), max_size=len(words)))
    shout = draw(st.booleans())
    text = "".join(w + s for w, s in zip(words, separators)).strip() + draw(st.sampled_from(["", ".", "?", "!"]))
    return text.upper() if shout else text


@settings(max_examples=400, deadline=None)
@given(utterances())
def test_every_sentence_the_grammar_generates_parses_to_capitalized_slots(text):
    result = PARSER.parse(text, expecting_answer=True)
    assert result.ok, f"{text!r}: {result.error}"
    assert all(is_slot_name(name) and rule_of(name) in GRAMMAR.rules for name in result.slots)


def rule_of(slot: str) -> str:
    """The rule a slot comes from: a landmark's slots are named after it (LANDMARK-COLOR)."""
    while slot not in GRAMMAR.rules and "-" in slot:
        slot = slot.split("-", 1)[1]
    return slot
