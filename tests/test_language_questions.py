"""The grown grammar (grammar/questions.grammar, issue 20): its questions parse to slots, the
paper's figures still parse to the same slots, the closest-sentence search and the JSGF export
follow it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.interpret import RequestKind, request_from_slots
from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser, export_jsgf, load_dictation_words
from eli_kg.language.closest import closest_sentence, edit_budget
from eli_kg.language.grammar import Dictation, OneWord, Opt, Ref, Word
from eli_kg.paths import GRAMMAR_DIR
from eli_kg.speech.asr import lowercase_words
from eli_kg.speech.jsgf_tree import JsgfGrammar
from test_language_paper_figures import ANSWERS, COMMANDS, EMPTY, TAUGHT

GROWN = Grammar.load()

QUESTIONS = [
    ("Eli, is there a red thing?", {"EXISTS": "is_there", "COLOR": "red"}, "exists"),
    ("Eli, are there two white things?", {"EXISTS": "are_there", "NUMBER": "two", "COLOR": "white"}, "exists"),
    ("Eli, do you see the Tylenol?", {"EXISTS": "do_you_see", "NAME": "Tylenol"}, "exists"),
    ("Eli, is it big?", {"CHECK": "is", "PRON": "it", "PROPERTY": "big"}, "check"),
    ("Eli, is the red block white?", {"CHECK": "is", "COLOR": "red", "PROPERTY": "white"}, "check"),
    ("Eli, is the Tylenol on the table?", {"CHECK": "is", "NAME": "Tylenol", "PROPERTY": "on_table"}, "exists"),
    ("Eli, what do you see?", {"SCENE": "what_do_you_see"}, "scene"),
    ("Eli, what is on the table?", {"SCENE": "what_is_on_the_table"}, "scene"),
    ("Eli, which object is the biggest?", {"WHICH": "which", "SIZE": "big"}, "which"),
    ("Eli, which one is the Tylenol?", {"WHICH": "which", "NAME": "Tylenol"}, "which"),
    ("Eli, what color are the big ones?", {"QUERY": "what_colors", "SIZE": "big"}, "what_colors"),
    ("Eli, what are the white things?", {"QUERY": "what_are", "COLOR": "white"}, "what_are"),
]


@pytest.mark.parametrize(("text", "slots", "query"), QUESTIONS, ids=[q[0] for q in QUESTIONS])
def test_each_question_parses_to_its_slots_and_request(text, slots, query):
    result = EMPTY.parse(text)
    assert result.ok, result.error
    assert dict(result.slots) == slots
    request = request_from_slots(result.slots)
    assert (request.kind, request.query) == (RequestKind.QUESTION, query)


@pytest.mark.parametrize("text", ["Eli, help", "Help, Eli", "Eli, what can you do?", "Robot, what can I say?"])
def test_help_is_a_request_of_its_own(text):
    assert request_from_slots(EMPTY.parse(text).slots).kind is RequestKind.HELP


def test_counting_still_counts():
    assert dict(EMPTY.parse("Eli, how many big things do you see?").slots) == {"QUERY": "how_many", "SIZE": "big"}


# --- the paper's figures, word for word, to the same slots, whatever else is learned
FIGURES = [(text, after if after is not None else before) for text, before, after in COMMANDS]
OTHER_NAMES = [w for w in load_dictation_words() if w.lower() not in GROWN.vocabulary][:80]


@st.composite
def figure_sentences(draw):
    text, slots = draw(st.sampled_from(FIGURES))
    words = {w.lower().strip(",.?!") for w in text.split()}
    extra = draw(st.lists(st.sampled_from([n for n in OTHER_NAMES if n.lower() not in words]), max_size=6))
    punctuation = draw(st.sampled_from(["", "?", "!", "..."]))
    return text.rstrip(".?!") + punctuation, slots, extra


@settings(max_examples=300, deadline=None)
@given(figure_sentences())
def test_every_figure_sentence_parses_to_the_same_slots_with_the_grown_grammar(case):
    text, slots, extra = case
    lexicon = TAUGHT.lexicon
    for name in extra:
        lexicon = lexicon.with_word(LearnedWord(name, "NAME"))
    result = TAUGHT.with_lexicon(lexicon).parse(text)
    assert result.ok, result.error
    assert dict(result.slots) == slots


@pytest.mark.parametrize(("text", "slots"), ANSWERS, ids=[a[0] for a in ANSWERS])
def test_answers_are_unchanged(text, slots):
    assert dict(EMPTY.parse(text, expecting_answer=True).slots) == slots


def paper_grammar() -> Grammar:
    """The grammar as it was before the questions of issue 20: without <question>, plurals."""
    texts: dict[Path, str] = {}
    for path in sorted(GRAMMAR_DIR.glob("*.grammar")):
        text = path.read_text(encoding="utf-8")
        if path.name == "questions.grammar":
            text = text.split("# Plural questions:")[0].replace("<what_colors>\n", "").replace("<what_are>\n", "")
            text = text.replace("what colour is\n", "what colour is\nwhat color are\nwhat colour are\n")
            text = text.replace("what's\nwhat do you call", "what's\nwhat are\nwhat do you call")
        if path.name == "top.grammar":
            text = text.replace("<question>\n", "")
        texts[path] = text
    return Grammar.from_texts(texts)


PAPER = Parser(paper_grammar(), TAUGHT.lexicon)
GROWN_PARSER = Parser(GROWN, TAUGHT.lexicon)
PLURAL_OF = {"what_color": "what_colors", "what_is": "what_are"}


UNKNOWN = sorted({w for w in load_dictation_words() if w.lower() not in GROWN.vocabulary})
LEARNED = {cat: [w.label for w in words] for cat, words in TAUGHT.lexicon.by_category().items()}


def walk(draw, grammar: Grammar, name: str) -> list[str]:
    """A sentence of one rule, its expansions and learned words drawn by hypothesis."""
    choices = [("expansion", e) for e in grammar.rules[name].expansions] + [("learned", w) for w in LEARNED.get(name, [])]
    kind, choice = draw(st.sampled_from(choices))
    if kind == "learned":
        return choice.split()
    return [w for item in choice.items for w in walk_element(draw, grammar, item)]


def walk_element(draw, grammar: Grammar, item) -> list[str]:
    if isinstance(item, Word):
        return [item.spelling]
    if isinstance(item, Ref):
        return walk(draw, grammar, item.name)
    if isinstance(item, Opt):
        return [w for sub in item.items for w in walk_element(draw, grammar, sub)] if draw(st.booleans()) else []
    if isinstance(item, Dictation):
        return draw(st.lists(st.sampled_from(UNKNOWN), min_size=1, max_size=2))
    if isinstance(item, OneWord):
        return [draw(st.sampled_from(UNKNOWN))]
    return []  # free words: none


@st.composite
def paper_sentences(draw):
    return " ".join(walk(draw, PAPER.grammar, "top_level"))


@settings(max_examples=300, deadline=None)
@given(paper_sentences())
def test_what_the_paper_grammar_understood_the_grown_one_understands_alike(text):
    before, after = PAPER.parse(text), GROWN_PARSER.parse(text)
    assert before.ok, before.error
    assert after.ok, after.error
    expected = dict(before.slots)
    plural = re.search(r"\bwhat (colou?r )?are\b", text, re.IGNORECASE)
    if plural and expected.get("QUERY") in PLURAL_OF:  # "what color are ..." is now plural
        expected["QUERY"] = PLURAL_OF[expected["QUERY"]]
    if plural and expected.get("RELATED") == "what_is":  # and so is "what are next to it"
        expected["RELATED"] = "what_are_there"
    assert dict(after.slots) == expected


# --- the closest sentence the robot understands
@pytest.mark.parametrize(("text", "closest", "edits"), [
    ("Eli, grab the red is", "grab the red object", 1),
    ("Eli, grab the", "grab the object", 1),
    ("Eli, what color is", "what color is it", 1),
    ("Eli, what do you think?", "what do you see", 1),
    ("Eli, how many red things are there on the table", "how many red things are on the table", 1),
    ("Eli, what is the color the object on the left", "what is the color of the object on the left", 1),
])
def test_the_closest_sentence_is_a_few_word_edits_away(text, closest, edits):
    found = closest_sentence(EMPTY, text)
    assert found is not None
    assert (found.sentence, found.edits) == (closest, edits)


def test_a_name_is_never_made_up_for_a_sentence():
    assert closest_sentence(EMPTY, "Eli, the object on the left is called grab.") is None


@settings(max_examples=150, deadline=None)
@given(paper_sentences(), st.data())
def test_a_sentence_with_a_word_lost_gets_one_that_parses_within_the_budget(text, data):
    words = text.split()
    drop = data.draw(st.integers(1, len(words) - 1)) if len(words) > 1 else 0
    damaged = " ".join(words[:drop] + words[drop + 1:])
    found = closest_sentence(GROWN_PARSER, damaged)
    if GROWN_PARSER.parse(damaged).ok:
        return
    if found is not None:
        assert GROWN_PARSER.parse(f"Eli, {found.sentence}").ok
        assert found.edits <= edit_budget(len(damaged.split()))


# --- the recognizer's grammar follows the grown one
def test_the_jsgf_export_accepts_the_questions():
    lexicon = Lexicon().with_word(LearnedWord("aspirin", "NAME"))
    jsgf = JsgfGrammar.parse(lowercase_words(export_jsgf(GROWN, lexicon, load_dictation_words())))
    for text, _slots, _query in QUESTIONS + [("Eli, what can you do?", {}, "")]:
        words = tuple(w.strip(",.?!").lower() for w in text.split())
        assert jsgf.accepts(words), text
