"""Properties of names (hypothesis): normalizing is idempotent, a name survives the round
trip through memory and the parser as its NFC form, and a hostile dictated name never
changes memory beyond the literal that holds it (DESIGN: values from people are literals)."""

from __future__ import annotations

import contextlib
import unicodedata
from collections.abc import Iterator

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from rdflib import Literal
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.clock import FixedClock
from eli_kg.language import Grammar, LearnedWord, Parser, lexicon_from_graph, word_triples
from eli_kg.language.lexicon import name_key, normalize_name
from eli_kg.language.parser import tokenize
from eli_kg.learning.nouns import MAX_NAME_CHARS, Nouns
from eli_kg.memory import GraphName, Memory
from eli_kg.vocab import ELI, robot_iri
from perception.types import VisualFeatures

GRAMMAR = Grammar.load()
PARSER = Parser(GRAMMAR)
VIEW = VisualFeatures(4.0, 1.2, 0.8, (0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0))
AT = Literal(FixedClock().now(), datatype=XSD.dateTime)

letters = st.characters(categories=("Lu", "Ll", "Lt", "Lo"))
marks = st.characters(categories=("Mn",))
# a letter with its combining marks; words of such clusters joined inside by ' or -
cluster = st.builds(lambda first, rest: first + "".join(rest), letters, st.lists(marks, max_size=2))
part = st.lists(cluster, min_size=1, max_size=5).map("".join)
word = st.builds(lambda head, tail: head + "".join(j + p for j, p in tail), part,
                 st.lists(st.tuples(st.sampled_from(["'", "-", "\u2019"]), part), max_size=2))
names = st.lists(word, min_size=1, max_size=4).map(" ".join).filter(lambda n: len(normalize_name(n)) <= MAX_NAME_CHARS)
PIECES = list("\"'<>{}();.,#?$@\\\n\t :-^*\u00e9") + [
    "DROP", "INSERT DATA", "GRAPH", "eli:", "<http://x/y>", "}}", '"""', "Advil", "\\u0022", "] ."]
hostile = st.lists(st.sampled_from(PIECES), min_size=1, max_size=15).map("".join)


@contextlib.contextmanager
def fresh_memory() -> Iterator[Memory]:
    """An in-process memory of its own for one example (a name taught twice is one word)."""
    with Memory.open("memory:", ontology=None) as mem:
        yield mem


@pytest.fixture(scope="module")
def embedded(tmp_path_factory) -> Iterator[Memory]:
    """The embedded Oxigraph store, opened once for all examples (it is slower to open)."""
    with Memory.open(str(tmp_path_factory.mktemp("names") / "memory"), ontology=None) as mem:
        yield mem


def nfc(text: str) -> str:
    return unicodedata.normalize("NFC", text)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=60))
def test_normalizing_is_idempotent(text):
    once = normalize_name(text)
    assert normalize_name(once) == once
    assert name_key(name_key(text)) == name_key(text)
    typed = " ".join(tokenize(text)[1])
    assert " ".join(tokenize(typed)[1]) == typed
    assert typed == nfc(typed)


def all_triples(memory: Memory) -> set[tuple]:
    """Every triple of the graphs a person's words could reach, with its graph."""
    return {(name, *triple) for name in GraphName if name is not GraphName.ONTOLOGY
            for triple in memory.graph(name)}


@settings(max_examples=60, deadline=None)
@given(names, st.sampled_from(["NFC", "NFD"]), st.booleans())
def test_a_taught_name_comes_back_from_memory_as_said_in_nfc(name, form, shout):
    tokens, typed = tokenize(name)
    assume(not set(tokens) & GRAMMAR.vocabulary)  # a grammar word keeps its grammar meaning
    said = unicodedata.normalize(form, name)
    dictated = PARSER.parse(f"Eli, the object on the left is called {said}.")
    assert dictated.ok and dictated.slots["DICT"] == nfc(name)
    with fresh_memory() as memory:
        taught = Nouns(memory).teach_name(dictated.slots["DICT"], VIEW, AT)
        assert taught.word.label == nfc(name)
        parser = PARSER.with_lexicon(lexicon_from_graph(memory.graph(GraphName.LEXICON)))
    asked = said.upper() if shout and name_key(said.upper()) == name_key(said) else said  # "ı".upper() is "I"
    found = parser.parse(f"Eli, give me the {asked}, please.")
    assert found.ok and found.slots.get("NAME") == nfc(name)


@settings(max_examples=40, deadline=None)
@given(name=hostile)
def test_a_hostile_name_changes_memory_only_by_its_literal(name):
    with fresh_memory() as memory:
        hostile_name_changes_only_its_literal(memory, name)


@settings(max_examples=25, deadline=None)
@given(name=hostile)
def test_a_hostile_name_changes_the_embedded_store_only_by_its_literal(embedded, name):
    hostile_name_changes_only_its_literal(embedded, name)


def hostile_name_changes_only_its_literal(memory: Memory, name: str) -> None:
    assume(0 < len(normalize_name(name)) <= MAX_NAME_CHARS and Nouns(memory).find_word(name) is None)
    before = all_triples(memory)
    taught = Nouns(memory).teach_name(name, VIEW, AT)
    after = all_triples(memory)
    assert before <= after  # nothing removed
    added = after - before
    word = LearnedWord(normalize_name(name), "NAME", learned_at=AT.toPython())
    assert {t[1:] for t in added if t[0] is GraphName.LEXICON} == set(word_triples(word, taught.word.iri))
    models = {t[1:] for t in added if t[0] is GraphName.MODELS}
    assert {(p, o) for _s, p, o in models} == {
        (RDF.type, ELI.VisualModel), (ELI.namesWord, taught.word.iri), (PROV.generatedAtTime, AT),
        (ELI.featureVector, Literal(" ".join(f"{v:.6g}" for v in VIEW.vector))),
        (PROV.wasAttributedTo, robot_iri(memory.robot))}  # which robot of a fleet taught it
    assert {t[0] for t in added} == {GraphName.LEXICON, GraphName.MODELS}
    assert Nouns(memory).find_word(name).iri == taught.word.iri  # and it reads back as that word


@settings(max_examples=150, deadline=None)
@given(hostile)
def test_a_hostile_dictated_name_parses_to_words_only(name):
    result = PARSER.parse(f"Eli, this is {name}")
    if result.ok and "DICT" in result.slots:
        dictated = result.slots["DICT"]
        assert set(dictated.split()) <= set(tokenize(name)[1])  # its words, and nothing else
        assert not set(dictated) & set("\"<>{}();.,#?$@\\\n\t:^*")


def test_a_name_too_long_is_refused_and_memory_is_unchanged():
    with fresh_memory() as memory:
        too_long_is_refused(memory)


def too_long_is_refused(memory: Memory) -> None:
    before = all_triples(memory)
    with pytest.raises(ValueError, match="name_too_long"):
        Nouns(memory).teach_name("Very " * 12 + "Long", VIEW, AT)
    assert all_triples(memory) == before
