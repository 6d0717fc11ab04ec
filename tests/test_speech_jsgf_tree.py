"""The JSGF reader behind the n-gram search: sentences drawn from a grammar are in it, others are not."""

import pytest

from eli_kg.speech.jsgf_tree import JsgfGrammar, JsgfSyntaxError, UsagePrior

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
    drawn = list(grammar.sentences(400, seed=3, usage=UsagePrior({"dictation": 0.05})))
    assert drawn == list(grammar.sentences(400, seed=3, usage=UsagePrior({"dictation": 0.05})))
    assert all(grammar.accepts(s) for s in drawn)
    with_filler = sum(1 for s in drawn if {"apple", "pear"} & set(s))
    assert 0 < with_filler < 0.15 * len(drawn)


def test_an_option_people_usually_say_is_drawn_as_often_as_its_chance():
    grammar = JsgfGrammar.parse("public <top> = grab [<det>] cup; <det> = the | a;")
    default = list(grammar.sentences(1000, seed=5))
    usual = list(grammar.sentences(1000, seed=5, usage=UsagePrior({"det": 0.9})))
    assert 0.15 < sum(len(s) == 3 for s in default) / 1000 < 0.25     # OPTION_CHANCE 0.2
    assert 0.85 < sum(len(s) == 3 for s in usual) / 1000 < 0.95


def test_alternatives_are_drawn_as_often_as_their_weights_say():
    grammar = JsgfGrammar.parse("public <top> = grab <spec> cup; <spec> = <det> the | <point> that; "
                                "<det> = go; <point> = go;")
    ranked = [s[2] for s in grammar.sentences(2000, seed=6)]
    weighted = [s[2] for s in grammar.sentences(2000, seed=6, usage=UsagePrior({}, {"spec": {"det": 9}}))]
    assert 1.6 < ranked.count("the") / ranked.count("that") < 2.5        # 1 / rank: 2 to 1
    assert 7.0 < weighted.count("the") / weighted.count("that") < 11.5   # 9 to 1 (point unlisted: 1)


def test_rule_references_are_drawn_by_rank_and_a_class_listed_evenly_is_drawn_evenly():
    # "<grab> | <stop>": the usual command is listed first; "<red> | <green> | <white>": no
    # colour is the usual one, which only the usage prior can say
    grammar = JsgfGrammar.parse("public <top> = grab the <color> cup; <color> = <red> | <green> | <white>; "
                                "<red> = red; <green> = green; <white> = white;")
    ranked = [s[2] for s in grammar.sentences(3000, seed=6)]
    even = [s[2] for s in grammar.sentences(3000, seed=6, usage=UsagePrior({}, {"color": {"red": 1}}))]
    assert ranked.count("red") > 1.6 * ranked.count("green") > 1.6 * 1.2 * ranked.count("white")
    assert all(900 < even.count(colour) < 1100 for colour in ("red", "green", "white"))


def test_weights_for_a_rule_without_such_an_alternative_are_refused_by_name():
    grammar = JsgfGrammar.parse("public <top> = grab <spec> cup; <spec> = <det> | that; <det> = the;")
    with pytest.raises(JsgfSyntaxError, match="<spec> has no alternative starting with <pointing>"):
        list(grammar.sentences(1, seed=1, usage=UsagePrior({}, {"spec": {"pointing": 3}})))
    with pytest.raises(JsgfSyntaxError, match="<top> has no alternatives"):
        list(grammar.sentences(1, seed=1, usage=UsagePrior({}, {"top": {"det": 3}})))


def test_a_prior_for_rules_the_grammar_lacks_does_not_apply():
    grammar = JsgfGrammar.parse(SMALL)
    usage = UsagePrior({"spec": 0.5}, {"spec": {"det": 12}})
    assert list(grammar.sentences(50, seed=2, usage=usage)) == list(grammar.sentences(50, seed=2))


def test_an_undefined_rule_is_named():
    with pytest.raises(JsgfSyntaxError, match="<nowhere>"):
        JsgfGrammar.parse("public <top> = eli <nowhere>;")


GROWING = """#JSGF V1.0;
grammar growing;
public <top> = <attn> <request>;
<attn> = eli | robot;
<request> = (<grab> <obj>) | (<look> <obj>) %s;
<grab> = grab | take;
<look> = look at;
<obj> = it | the (red | blue) thing;
<forget> = forget | never mind;
<wash> = wash | clean;
"""


def test_a_seldom_request_kind_added_to_the_grammar_leaves_the_usual_sentences_as_they_were():
    # as a part adding a request kind does: a grammar file, a line in <request>, a weight of 0.05
    weights = {"request": {"grab": 2.0, "look": 1.0, "forget": 0.05}}
    grown = {"request": {**weights["request"], "wash": 0.05}}
    before = JsgfGrammar.parse(GROWING % "| (<forget> <obj>)")
    after = JsgfGrammar.parse(GROWING % "| (<forget> <obj>) | (<wash> <obj>)")
    drawn = list(before.sentences(500, seed=4, usage=UsagePrior({}, weights, seldom=0.1).without_seldom()))
    assert drawn == list(after.sentences(500, seed=4, usage=UsagePrior({}, grown, seldom=0.1).without_seldom()))
    assert not {"forget", "never", "wash", "clean"} & {w for s in drawn for w in s}
    everything = [w for s in after.sentences(2000, seed=4, usage=UsagePrior({}, grown)) for w in s]
    assert "wash" in everything or "clean" in everything   # the model of every sentence still says them


def test_a_rule_left_silent_says_nothing():
    grammar = JsgfGrammar.parse(SMALL)
    drawn = list(grammar.sentences(200, seed=2, silent=frozenset({"attn"})))
    assert not {"eli", "robot"} & {w for s in drawn for w in s}
    assert any(s[0] == "grab" for s in drawn)
