"""Names that hold a word the grammar knows (issue 21): "this is a juice box", "the object on the
left is called pill box" teach the whole name, and later requests find it by that name, across a
restart. Every figure sentence parses to the same slots as without these name forms."""

from __future__ import annotations

import shutil

import pytest

from eli_kg.interpret import RequestKind, request_from_slots
from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser
from eli_kg.paths import GRAMMAR_DIR, TRANSCRIPTS_DIR
from tests.test_knowledge_facts import grabbed, robot

PARSER = Parser(Grammar.load())
NAMED_LINE = "<desc> <FACT> <NAMED>"


def _figure_sentences() -> list[str]:
    return [line.strip() for path in sorted(TRANSCRIPTS_DIR.glob("*.txt"))
            for line in path.read_text(encoding="utf-8").splitlines()
            if line.strip() and not line.lstrip().startswith(("#", "@"))]


@pytest.mark.parametrize("sentence, name", [
    ("Eli, this is a juice box.", "juice box"),
    ("Eli, this is the pill box.", "pill box"),
    ("Eli, the object on the left is called pill box.", "pill box"),
    ("Eli, that is green tea.", "green tea"),
])
def test_a_name_holding_a_grammar_word_is_a_naming_of_the_whole_name(sentence, name):
    request = request_from_slots(PARSER.parse(sentence).meaning)
    assert (request.kind, request.asserted_name) == (RequestKind.FACT, name)
    assert request.noun_phrase.shape is None  # "box" is the name's, not what the object must be


@pytest.mark.parametrize("sentence", ["Eli, this is a box.", "Eli, that is the big bottle.", "Eli, this is a red box."])
def test_grammar_words_alone_never_become_a_name(sentence):
    assert not PARSER.parse(sentence).ok


def test_the_figures_sentences_parse_to_the_same_slots_without_the_new_name_form(tmp_path):
    folder = tmp_path / "grammar"
    shutil.copytree(GRAMMAR_DIR, folder)
    top = folder / "top.grammar"
    text = top.read_text(encoding="utf-8")
    assert NAMED_LINE in text
    top.write_text(text.replace(NAMED_LINE + "\n", ""), encoding="utf-8")
    lexicon = Lexicon().with_word(LearnedWord("aspirin", "NAME")).with_word(LearnedWord("Tums", "NAME"))
    before, now = Parser(Grammar.load(folder), lexicon), PARSER.with_lexicon(lexicon)
    sentences = _figure_sentences()
    assert len(sentences) > 20
    for sentence in sentences:
        old, new = before.parse(sentence), now.parse(sentence)
        assert (old.ok, dict(old.slots), old.meaning) == (new.ok, dict(new.slots), new.meaning), sentence


def test_a_juice_box_is_taught_found_after_a_restart_and_given_a_colour(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named = eli.say("Eli, the object on the left is called juice box.")
        assert (named.decision, named.say) == ("learn:noun", "Okay. This is juice box.")
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab the juice box.")) == ["blue_cup"]
        assert eli.say("Eli, the juice box has to be blue.").decision == "learn:condition"
        assert eli.say("Eli, what is the object on the left?").say == "It's juice box."
