"""The usage prior (eli_kg/speech/data/usage.toml): how often people say optional parts and alternatives."""

import pytest

from eli_kg.bench.asr import figure_lexicon
from eli_kg.language import Grammar, export_jsgf, load_dictation_words
from eli_kg.speech.asr import USAGE_FILE, GrammarError, load_usage, lowercase_words
from eli_kg.speech.jsgf_tree import JsgfGrammar


def live_jsgf() -> JsgfGrammar:
    return JsgfGrammar.parse(lowercase_words(export_jsgf(Grammar.load(), figure_lexicon(), load_dictation_words())))


def test_the_shipped_prior_names_only_rules_of_the_live_grammar():
    usage = load_usage()
    assert usage.option_chances["spec"] == 0.5 and usage.option_chances["dictation"] < 0.1
    assert usage.alternative_weights["spec"] == {"det": 12.0, "point": 1.0, "owned_by": 0.05}
    grammar = live_jsgf()
    named = set(usage.option_chances) | set(usage.alternative_weights)
    named |= {first for weights in usage.alternative_weights.values() for first in weights}
    assert named <= set(grammar.rules), "a rule was renamed in grammar/ but not in usage.toml"
    assert len(list(grammar.sentences(10, seed=1, usage=usage))) == 10


def test_a_malformed_prior_is_refused_with_its_file_and_line(tmp_path):
    path = tmp_path / "usage.toml"
    path.write_text("[optional_chance]\nspec = 0.5\ndictation = = 1\n")
    with pytest.raises(GrammarError, match=r"usage\.toml.*line 3"):
        load_usage(path)


@pytest.mark.parametrize("value", ["1.5", "-0.1", '"often"', "true"])
def test_a_chance_that_is_not_a_probability_is_refused_by_name(tmp_path, value):
    path = tmp_path / "usage.toml"
    path.write_text(f"[optional_chance]\nspec = {value}\n")
    with pytest.raises(GrammarError, match=r"optional_chance\.spec must be a number from 0 to 1"):
        load_usage(path)


@pytest.mark.parametrize("table, message", [
    ("spec = 12", r"alternative_weight\.spec must be a table"),
    ("spec = { det = 0 }", r"alternative_weight\.spec\.det must be a number above 0"),
    ('spec = { det = "many" }', r"alternative_weight\.spec\.det must be a number"),
])
def test_a_weight_that_is_not_a_number_is_refused_by_name(tmp_path, table, message):
    path = tmp_path / "usage.toml"
    path.write_text(f"[alternative_weight]\n{table}\n")
    with pytest.raises(GrammarError, match=message):
        load_usage(path)


def test_the_shipped_file_is_the_default():
    assert load_usage(USAGE_FILE) == load_usage()


def test_a_prior_naming_an_alternative_the_grammar_lacks_is_refused_with_its_file(tmp_path):
    from eli_kg.speech.asr import Recognizer

    path = tmp_path / "usage.toml"
    path.write_text("[alternative_weight]\nnp = { spec = 3, pron = 2, pointing = 1 }\n")
    jsgf = "#JSGF V1.0;\ngrammar t;\npublic <np> = (<pron>) | (the <obj>);\n<pron> = it | them;\n<obj> = cup | box;\n"
    with pytest.raises(GrammarError, match=r"usage\.toml: <np> has no alternative starting with <pointing>"):
        Recognizer(jsgf, search="ngram", usage_file=path)


@pytest.mark.parametrize("table, message", [
    ("seldom = -1", r"listening\.seldom must be a number above 0"),
    ("unaddressed = 2", r"listening\.unaddressed must be a number from 0 to 1"),
])
def test_a_listening_setting_out_of_range_is_refused_by_name(tmp_path, table, message):
    path = tmp_path / "usage.toml"
    path.write_text(f"[listening]\n{table}\n")
    with pytest.raises(GrammarError, match=message):
        load_usage(path)


def test_the_shipped_prior_leaves_the_issue_20_kinds_out_of_the_usual_sentences():
    usage = load_usage()
    usual = usage.without_seldom()
    drawn = {w for s in live_jsgf().sentences(3000, seed=1, usage=usual) for w in s}
    assert "grab" in drawn and not {"beside", "tallest", "reddest", "between"} & drawn
    assert not {"twice", "afterwards"} & drawn   # procedures by talk


def test_the_usual_sentences_say_every_colour_alike_and_the_first_command_most():
    usual = load_usage().without_seldom()
    drawn = [" ".join(s) for s in live_jsgf().sentences(6000, seed=2, usage=usual)]
    colours = [sum(f" {c} " in f" {s} " for s in drawn) for c in ("red", "green", "white")]
    assert max(colours) < 1.5 * min(colours)
    said = {word: sum(f" {word} " in f" {s} " for s in drawn) for word in ("grab", "stop")}
    assert said["grab"] > 2 * said["stop"]
