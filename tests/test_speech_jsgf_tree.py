"""The JSGF reader behind the n-gram search: sentences drawn from a grammar are in it, others are not."""

import pytest

from eli_kg.speech.jsgf_tree import JsgfGrammar, JsgfSyntaxError

SMALL = """#JSGF V1.0;
grammar small; // a comment
public <top> = <attn> [please] <cmd> [<dictation> [<dictation>]] | yes;
<attn> = eli | robot;
<cmd> = grab <obj> | give me <obj>+ ;
<obj> = it | the (red | blue) thing;
<dictation> = apple | pear;
"""


def test_words_of_the_grammar_in_first_seen_order():
    assert JsgfGrammar.parse(SMALL).words()[:4] == ("please", "yes", "eli", "robot")


@pytest.mark.parametrize("text", ["eli grab it", "robot please give me it the red thing", "yes",
                                  "eli grab the blue thing apple pear"])
def test_sentences_of_the_grammar_are_accepted(text):
    assert JsgfGrammar.parse(SMALL).accepts(tuple(text.split()))


@pytest.mark.parametrize("text", ["eli grab", "grab it", "eli grab the thing", "yes yes", "",
                                  "eli grab it apple pear apple"])
def test_other_word_strings_are_not(text):
    assert not JsgfGrammar.parse(SMALL).accepts(tuple(text.split()))


def test_drawn_sentences_are_accepted_repeatable_and_fillers_are_rare():
    grammar = JsgfGrammar.parse(SMALL)
    drawn = list(grammar.sentences(400, seed=3, rare_rules=frozenset({"dictation"})))
    assert drawn == list(grammar.sentences(400, seed=3, rare_rules=frozenset({"dictation"})))
    assert all(grammar.accepts(s) for s in drawn)
    with_filler = sum(1 for s in drawn if {"apple", "pear"} & set(s))
    assert 0 < with_filler < 0.15 * len(drawn)


def test_an_undefined_rule_is_named():
    with pytest.raises(JsgfSyntaxError, match="<nowhere>"):
        JsgfGrammar.parse("public <top> = eli <nowhere>;")
