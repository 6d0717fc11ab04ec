"""The usage prior (eli_kg/speech/data/usage.toml): how often people say optional parts."""

import pytest

from eli_kg.bench.asr import figure_lexicon
from eli_kg.language import Grammar, export_jsgf, load_dictation_words
from eli_kg.speech.asr import USAGE_FILE, GrammarError, load_rule_chances, lowercase_words
from eli_kg.speech.jsgf_tree import JsgfGrammar


def test_the_shipped_prior_names_only_rules_of_the_live_grammar():
    chances = load_rule_chances()
    assert chances["spec"] == 0.5 and chances["dictation"] < 0.1
    jsgf = JsgfGrammar.parse(lowercase_words(export_jsgf(Grammar.load(), figure_lexicon(), load_dictation_words())))
    assert set(chances) <= set(jsgf.rules), "a rule was renamed in grammar/ but not in usage.toml"


def test_a_malformed_prior_is_refused_with_its_file_and_line(tmp_path):
    path = tmp_path / "usage.toml"
    path.write_text("[optional_chance]\nspec = 0.5\ndictation = = 1\n")
    with pytest.raises(GrammarError, match=r"usage\.toml.*line 3"):
        load_rule_chances(path)


@pytest.mark.parametrize("value", ["1.5", "-0.1", '"often"', "true"])
def test_a_chance_that_is_not_a_probability_is_refused_by_name(tmp_path, value):
    path = tmp_path / "usage.toml"
    path.write_text(f"[optional_chance]\nspec = {value}\n")
    with pytest.raises(GrammarError, match=r"optional_chance\.spec must be a number from 0 to 1"):
        load_rule_chances(path)


def test_the_shipped_file_is_the_default():
    assert load_rule_chances(USAGE_FILE) == load_rule_chances()
