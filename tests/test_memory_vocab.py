"""The closed namespace ELI and ontology/eli.ttl define the same terms, each labelled and explained."""

import pytest
from rdflib import Graph, Literal, URIRef
from rdflib.namespace import RDFS, SKOS

from eli_kg.memory import GraphName
from eli_kg.paths import ONTOLOGY_DIR
from eli_kg.vocab import ELI, ELI_NS, ELIGRAPH

CORE = Graph().parse(ONTOLOGY_DIR / "eli.ttl", format="turtle")
PYTHON_TERMS = {URIRef(ELI_NS + name) for name in ELI.__annotations__}
TURTLE_TERMS = {s for s in CORE.subjects() if isinstance(s, URIRef) and s.startswith(ELI_NS)}
COLOURS = ["red", "orange", "yellow", "green", "blue", "violet", "black", "gray", "white"]


def test_every_python_term_is_defined_in_the_turtle_file():
    assert PYTHON_TERMS - TURTLE_TERMS == set()


def test_every_turtle_term_is_in_the_python_namespace():
    assert TURTLE_TERMS - PYTHON_TERMS == set()


@pytest.mark.parametrize("term", sorted(TURTLE_TERMS))
def test_every_term_has_a_label_and_a_comment(term):
    assert CORE.value(term, RDFS.label) is not None
    assert len(str(CORE.value(term, RDFS.comment) or "")) > 10


def test_a_misspelled_term_raises_instead_of_minting_an_iri():
    with pytest.raises(AttributeError):
        ELI.colour  # noqa: B018 - the attribute access is the test


@pytest.mark.parametrize("colour", COLOURS)
def test_the_nine_colour_classes_are_named_by_their_word(colour):
    term = getattr(ELI, colour)
    assert (term, SKOS.prefLabel, Literal(colour)) in CORE
    assert CORE.value(term, URIRef("http://www.w3.org/1999/02/22-rdf-syntax-ns#type")) == ELI.ColorClass


def test_graph_names_and_the_graph_namespace_agree():
    assert {name.iri for name in GraphName} == {URIRef(str(ELIGRAPH) + n) for n in ELIGRAPH.__annotations__}
    assert GraphName.LIFELOG.iri == URIRef("https://w3id.org/eli-kg/graph/lifelog")


def test_reused_w3c_vocabularies_give_percepts_and_words_their_parents():
    assert (ELI.Percept, RDFS.subClassOf, URIRef("http://www.w3.org/ns/sosa/Observation")) in CORE
    assert (ELI.Word, RDFS.subClassOf, SKOS.Concept) in CORE
    assert (ELI.DoseEvent, RDFS.subClassOf, ELI.LifelogEvent) in CORE
