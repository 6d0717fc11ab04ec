"""The live grammar exported as JSGF is what pocketsphinx 5 accepts and can hear."""

from __future__ import annotations

import re
from pathlib import Path

import pocketsphinx
import pytest

from eli_kg.language import (
    Grammar,
    LearnedWord,
    Lexicon,
    export_jsgf,
    load_dictation_pronunciations,
    load_dictation_words,
    load_pronouncing_words,
)
from eli_kg.language.jsgf import missing_words
from eli_kg.speech.jsgf_tree import JsgfGrammar

GRAMMAR = Grammar.load()
DICTIONARY = load_pronouncing_words()
DICTATION = load_dictation_words()


def recognizer_accepts(tmp_path: Path, jsgf: str, sentences: list[str]) -> list[bool]:
    """Compile the JSGF with pocketsphinx's own parser and ask its FSG which sentences it accepts."""
    path = tmp_path / "eli.gram"
    path.write_text(jsgf, encoding="utf-8")
    parsed = pocketsphinx.Jsgf(str(path))
    fsg = parsed.build_fsg(parsed.get_rule("eli.top"), pocketsphinx.LogMath(), 7.5)
    return [fsg.accept(s) for s in sentences]


def test_the_recognizer_accepts_the_papers_commands_procedures_learned_words_and_nothing_unaddressed(tmp_path):
    # pocketsphinx's FSG of the whole grammar copies every rule at each use (minutes to
    # build, and past 10 GB with the procedures), and nothing builds it: the recognizer
    # decodes the live grammar with n-gram models. Its parser reads the whole grammar; the
    # FSG is built of the part these sentences' words can say (export_jsgf leaves out what
    # needs other words), which accepts a sentence of those words exactly when the whole does.
    lexicon = Lexicon().with_word(LearnedWord("Teapot", "NAME")).with_word(LearnedWord("poke", "ACT-1")).with_word(
        LearnedWord("Mister Robert Smith", "NAME"))
    sentences = [
        "eli please grab the blue bottle now",
        "quickly pick up a dark blue thing robot",
        "eli what color is the object on the left",
        "eli that is aspirin",
        "eli the object on the right is called tums",
        "eli give me some tylenol instead",
        "eli that is how you nudge something",
        "eli poke the teapot",
        "no the other one",
        "eli give me mister robert smith",
        "eli extend your hand and then retract your hand twice",
        "eli grab the blue bottle and then give it to me",
        "grab the blue bottle",
        "eli grab the blue the bottle",
        "eli give me mister robert",
        "eli extend your hand twice and",
    ]
    right = [True] * 12 + [False] * 4
    dictation = ["aspirin", "Tums", "nudge"]
    whole = export_jsgf(GRAMMAR, lexicon, dictation, dictionary=DICTIONARY, max_free_words=1)
    (tmp_path / "whole.gram").write_text(whole, encoding="utf-8")
    assert pocketsphinx.Jsgf(str(tmp_path / "whole.gram")).get_rule("eli.top") is not None
    assert [JsgfGrammar.parse(whole).accepts(tuple(s.split())) for s in sentences] == right
    said = {word for sentence in sentences for word in sentence.split()}
    part = export_jsgf(GRAMMAR, lexicon, dictation, dictionary=DICTIONARY & said, max_free_words=1)
    assert recognizer_accepts(tmp_path, part, sentences) == right


def test_learned_words_are_in_the_exported_grammar():
    def name_rule(lexicon: Lexicon) -> str:
        jsgf = export_jsgf(GRAMMAR, lexicon, DICTATION, dictionary=DICTIONARY)
        return next(line for line in jsgf.splitlines() if line.startswith("<NAME> ="))

    assert "teapot" not in name_rule(Lexicon())
    assert "( teapot )" in name_rule(Lexicon().with_word(LearnedWord("Teapot", "NAME")))


def test_words_are_lowercased_and_those_the_recognizer_cannot_say_are_left_out():
    jsgf = export_jsgf(GRAMMAR, Lexicon().with_word(LearnedWord("WD-40", "NAME")), DICTATION, dictionary=DICTIONARY)
    body = re.sub(r"<[^>]*>", " ", jsgf.split("grammar eli;", 1)[1])
    words = set(re.findall(r"[^\s()\[\]|;=+]+", body))
    assert words and all(w == w.lower() for w in words)
    missing = missing_words(GRAMMAR, Lexicon().with_word(LearnedWord("WD-40", "NAME")), DICTATION, DICTIONARY)
    assert "wd-40" in missing and "rolaids" in missing
    assert not words & set(missing)
    assert "tylenol" in words and "aspirin" in words


def test_without_a_dictionary_every_usable_word_is_exported():
    jsgf = export_jsgf(GRAMMAR, Lexicon(), DICTATION)
    dictation = next(line for line in jsgf.splitlines() if line.startswith("<dictation> ="))
    assert "rolaids" in dictation and "leftmost" in jsgf
    assert " orange " not in dictation  # a grammar word is never offered as dictation
    assert jsgf.startswith("#JSGF V1.0;") and "public <top> =" in jsgf


@pytest.mark.parametrize("word", ["poke", "aspirin", "Advil", "Rolaids", "nudge", "wave"])
def test_the_dictation_list_holds_the_papers_unknown_words(word):
    assert word in DICTATION


def test_words_cmudict_lacks_come_with_pronunciations_the_recognizer_can_use():
    pronunciations = load_dictation_pronunciations()
    assert pronunciations["rolaids"] == "R OW L EY D Z"
    model = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
    phones = {p for line in model.read_text(encoding="utf-8", errors="replace").splitlines() for p in line.split()[1:]}
    assert all(p in phones for spelled in pronunciations.values() for p in spelled.split())
    hearable = DICTIONARY | set(pronunciations)
    assert "rolaids" in export_jsgf(GRAMMAR, Lexicon(), DICTATION, dictionary=hearable)
    assert missing_words(GRAMMAR, Lexicon(), DICTATION, hearable) == ["leftmost", "rightmost"]
