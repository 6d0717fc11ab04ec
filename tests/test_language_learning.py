"""Words learned at run time parse in the very next utterance, and after a restart."""

from __future__ import annotations

from datetime import datetime, timezone

import pytest
from rdflib import Graph, URIRef

from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser, lexicon_from_graph, word_triples

PARSER = Parser(Grammar.load())
LEXICON_GRAPH = URIRef("https://w3id.org/eli-kg/graph/lexicon")


def test_a_name_learned_in_one_utterance_parses_as_a_name_in_the_next():
    heard = PARSER.parse("Eli, this object is Motrin.")
    assert dict(heard.slots) == {"POINT": "this", "FACT": "is", "DICT": "Motrin"}
    taught = PARSER.with_lexicon(PARSER.lexicon.with_word(LearnedWord(heard.slots["DICT"], "NAME")))
    assert dict(taught.parse("Eli, give me the motrin.").slots) == {"CMD": "hand_give", "NAME": "Motrin"}
    assert dict(taught.parse("Eli, how many Motrin do you see?").slots) == {"QUERY": "how_many", "NAME": "Motrin"}


def test_a_verb_learned_with_an_argument_is_an_act_1_command():
    finished = PARSER.parse("Eli, that is how you nudge something.")
    assert dict(finished.slots) == {"FINISH": "that_is_how_you", "VERB": "nudge", "ARG": "something"}
    taught = PARSER.with_lexicon(Lexicon().with_word(LearnedWord(finished.slots["VERB"], "ACT-1")))
    assert dict(taught.parse("Eli, nudge the red object.").slots) == {"ACT-1": "nudge", "COLOR": "red"}


def test_a_verb_learned_without_an_argument_is_an_act_0_command():
    taught = PARSER.with_lexicon(Lexicon().with_word(LearnedWord("wave", "ACT-0")))
    assert dict(taught.parse("Eli, wave.").slots) == {"ACT-0": "wave"}


def test_a_learned_name_of_several_words_parses_whole():
    taught = PARSER.with_lexicon(Lexicon().with_word(LearnedWord("head of lettuce", "NAME")))
    assert dict(taught.parse("Eli, grab the head of lettuce").slots) == {"CMD": "hand_grab", "NAME": "head of lettuce"}


def test_known_words_are_never_taken_for_an_unknown_verb():
    taught = PARSER.with_lexicon(Lexicon().with_word(LearnedWord("grab", "ACT-1")))
    assert "VERB" not in taught.parse("Eli, grab the red thing").slots
    assert "VERB" not in PARSER.parse("Eli, grab the red thing").slots


def test_five_hundred_learned_names_all_parse_as_names():
    names = [f"Zorb{i:03d}" for i in range(500)]
    taught = PARSER.with_lexicon(Lexicon(names=tuple(LearnedWord(n, "NAME") for n in names)))
    for name in names[::37]:
        assert dict(taught.parse(f"Eli, give me the {name.lower()}").slots) == {"CMD": "hand_give", "NAME": name}


def test_learning_a_word_again_replaces_it_instead_of_duplicating():
    lexicon = Lexicon().with_word(LearnedWord("aspirin", "NAME")).with_word(LearnedWord("Aspirin", "NAME"))
    assert [w.label for w in lexicon.names] == ["Aspirin"]


def test_an_unknown_category_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="NAME, ACT-0, ACT-1"):
        Lexicon().with_word(LearnedWord("poke", "VERBS"))


def test_lexicon_triples_round_trip_through_a_graph():
    when = datetime(2026, 12, 14, 9, 30, tzinfo=timezone.utc)
    words = [
        LearnedWord("aspirin", "NAME", ("offering",), when),
        LearnedWord("poke", "ACT-1", (), when),
        LearnedWord("wave", "ACT-0"),
    ]
    graph = Graph()
    for i, word in enumerate(words):
        for triple in word_triples(word, URIRef(f"urn:eli:word:{i}")):
            graph.add(triple)
    lexicon = lexicon_from_graph(graph)
    assert set(lexicon.words) == set(words)
    assert dict(lexicon.misheard) == {"offering": "aspirin"}


def test_a_learned_word_still_parses_after_a_restart(tmp_path):
    store = tmp_path / "memory"
    graph = Graph(store="Oxigraph", identifier=LEXICON_GRAPH)
    graph.open(str(store))
    for triple in word_triples(LearnedWord("Rolaids", "NAME"), URIRef("urn:eli:word:rolaids")):
        graph.add(triple)
    graph.close()

    reopened = Graph(store="Oxigraph", identifier=LEXICON_GRAPH)
    reopened.open(str(store))
    try:
        parser = Parser(Grammar.load(), lexicon_from_graph(reopened))
    finally:
        reopened.close()
    assert dict(parser.parse("Eli, give me some Rolaids.").slots) == {"CMD": "hand_give", "NAME": "Rolaids"}
