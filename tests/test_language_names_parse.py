"""Names are kept as said: several words stay one name, Unicode spellings are one word,
and the learned name is heard again, by the parser and by the speech grammar."""

from __future__ import annotations

import unicodedata
from pathlib import Path

import pytest

from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser, export_jsgf, load_pronouncing_words
from eli_kg.language.lexicon import name_key
from eli_kg.speech.jsgf_tree import JsgfGrammar

PARSER = Parser(Grammar.load())


def slots(text: str, parser: Parser = PARSER) -> dict[str, str]:
    result = parser.parse(text)
    assert result.ok, (text, result.error)
    return dict(result.slots)


@pytest.mark.parametrize("text, name", [
    ("Eli, this is Pepto Bismol.", "Pepto Bismol"),
    ("Eli, the object on the right is called Mister Robert Smith.", "Mister Robert Smith"),
    ("Eli, that is Pepto Bismol now.", "Pepto Bismol"),  # the outro is not part of the name
    ("Eli, this is Pepto Bismol, Eli.", "Pepto Bismol"),
    ("Eli, this is Doctor Who's Sonic Screw-Driver Mark Fifty.", "Doctor Who's Sonic Screw-Driver Mark Fifty"),
])
def test_a_name_of_several_words_is_dictated_whole(text, name):
    assert slots(text)["DICT"] == name


@pytest.mark.parametrize("text, expected", [
    ("Eli, please grab the blue bottle now.", {"CMD": "hand_grab", "COLOR": "blue"}),
    ("Eli, grab the blue bottle thingamajig.", {"CMD": "hand_grab", "COLOR": "blue"}),  # still a filler
    ("Eli, poke the thing in the middle.", {"VERB": "poke", "POSITION": "middle"}),
])
def test_fillers_still_take_what_no_dictation_can(text, expected):
    assert slots(text) == expected


def test_a_taught_name_of_several_words_is_found_again():
    taught = slots("Eli, this is Pepto Bismol.")["DICT"]
    parser = PARSER.with_lexicon(Lexicon().with_word(LearnedWord(taught, "NAME")))
    assert slots("Eli, give me the Pepto Bismol.", parser) == {"CMD": "hand_give", "NAME": "Pepto Bismol"}
    assert slots("Eli, where is the pepto bismol?", parser)["NAME"] == "Pepto Bismol"


def test_a_name_typed_precomposed_or_decomposed_is_one_word_and_one_entry():
    composed, decomposed = "\u00c9clair", "E\u0301clair"
    assert slots(f"Eli, this is {decomposed}.")["DICT"] == composed
    lexicon = Lexicon().with_word(LearnedWord(decomposed, "NAME")).with_word(LearnedWord(composed, "NAME"))
    assert [w.label for w in lexicon.names] == [composed]
    parser = PARSER.with_lexicon(lexicon)
    for typed in (composed, decomposed, "\u00c9CLAIR", "e\u0301clair"):
        assert slots(f"Eli, give me the {typed}.", parser)["NAME"] == composed


def test_a_combining_mark_with_no_precomposed_form_stays_in_its_word():
    name = "Aq\u0301ua"  # q + combining acute: NFC keeps the mark
    assert unicodedata.normalize("NFC", name) == name
    assert slots(f"Eli, this is {name} Vita.")["DICT"] == f"{name} Vita"


def test_names_compare_casefolded():
    assert name_key("STRASSE") == name_key("Straße")
    parser = PARSER.with_lexicon(Lexicon().with_word(LearnedWord("Straße", "NAME")))
    assert slots("Eli, give me the STRASSE.", parser)["NAME"] == "Straße"


def test_the_speech_grammar_holds_a_learned_name_of_several_words():
    lexicon = Lexicon().with_word(LearnedWord("Mister Robert Smith", "NAME")).with_word(
        LearnedWord("Pepto Bismol", "NAME")).with_word(LearnedWord("\u00c9clair", "NAME"))
    heard = "eli give me the pepto bismol".split()
    # without a dictionary every ASCII word is usable; a name it cannot write is left out
    tree = JsgfGrammar.parse(export_jsgf(Grammar.load(), lexicon, ["aspirin"], max_free_words=1))
    assert tree.accepts(tuple(heard))
    assert not any("clair" in w for w in tree.words())
    # with its dictionary, the words pocketsphinx can say are there whole (its own parser
    # accepts "mister robert smith" and not "mister robert": tests/test_language_jsgf.py)
    spoken = JsgfGrammar.parse(export_jsgf(Grammar.load(), lexicon, ["aspirin"], dictionary=load_pronouncing_words(),
                                           max_free_words=1))
    assert spoken.accepts(tuple("eli give me mister robert smith".split()))
    assert not spoken.accepts(tuple("eli give me mister robert".split()))
    parser = PARSER.with_lexicon(lexicon)
    assert slots("eli give me mister robert smith", parser)["NAME"] == "Mister Robert Smith"
