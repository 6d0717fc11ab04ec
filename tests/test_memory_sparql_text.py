"""Values bound into SPARQL text stay values: whatever a person says, the request keeps its shape."""

import pyoxigraph as ox
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rdflib import Literal, URIRef

from eli_kg.memory import QuerySyntaxError
from eli_kg.memory.sparql_text import graphs_named, inject_into_query, inject_into_where, is_query, reads_only_graphs
from eli_kg.memory.terms import from_ox, to_ox

STORE = ox.Store()
STORE.add(ox.Quad(ox.NamedNode("urn:u"), ox.NamedNode("urn:text"), ox.Literal("x")))
texts = st.text(alphabet=st.characters(blacklist_categories=["Cs"]), max_size=60)


@settings(max_examples=150, deadline=None)
@given(texts)
def test_any_text_bound_into_a_query_comes_back_as_the_same_literal(text):
    query = inject_into_query("SELECT ?v ?u WHERE { ?u <urn:text> ?o }", {"v": Literal(text)})
    rows = list(STORE.query(query))
    assert len(rows) == 1 and from_ox(rows[0]["v"]) == Literal(text)


@settings(max_examples=100, deadline=None)
@given(texts)
def test_any_text_bound_into_an_update_is_written_as_one_literal(text):
    store = ox.Store()
    store.add(ox.Quad(ox.NamedNode("urn:u"), ox.NamedNode("urn:text"), ox.Literal("x")))
    store.update(inject_into_where("INSERT { ?u <urn:heard> ?h } WHERE { ?u <urn:text> ?o }", {"h": Literal(text)}))
    heard = [q.object for q in store.quads_for_pattern(None, ox.NamedNode("urn:heard"), None)]
    assert heard == [to_ox(Literal(text))] and len(store) == 2


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(["?x", "{", "}", '"a{"', "<urn:a>", "WHERE", "# c {\n", "'}'", " "]), max_size=12))
def test_finding_the_where_group_never_crashes_on_odd_text(pieces):
    text = "DELETE { ?s ?p ?o } WHERE { " + " ".join(pieces)
    try:
        inject_into_where(text, {"s": URIRef("urn:s")})
    except QuerySyntaxError:
        pass
    inject_into_query("SELECT * WHERE { " + " ".join(pieces), {"s": URIRef("urn:s")})


def test_an_update_without_a_where_clause_cannot_take_bindings():
    with pytest.raises(QuerySyntaxError, match="WHERE"):
        inject_into_where("INSERT DATA { <urn:a> <urn:b> <urn:c> }", {"x": Literal("1")})


@pytest.mark.parametrize("name", ["x y", "x}", "?", "1x; DROP"])
def test_a_binding_name_must_be_a_variable_name(name):
    with pytest.raises(ValueError, match="variable name"):
        inject_into_query("SELECT * WHERE { ?s ?p ?o }", {name: Literal("v")})


def test_the_graphs_an_update_writes_are_found_through_prefixes():
    update = "PREFIX g: <https://w3id.org/eli-kg/graph/> INSERT DATA { GRAPH g:dialog { <urn:a> <urn:b> 'GRAPH ?x' } }"
    assert "https://w3id.org/eli-kg/graph/dialog" in graphs_named(update)
    assert graphs_named("DELETE { GRAPH ?g { ?s ?p ?o } } WHERE { GRAPH ?g { ?s ?p ?o } }") is None
    assert graphs_named("CLEAR ALL") is None


@pytest.mark.parametrize("text, query", [("PREFIX a: <urn:a#> SELECT * {}", True), ("ask {}", True),
                                         ("# comment\nDESCRIBE <urn:x>", True), ("INSERT DATA {}", False),
                                         ("PREFIX s: <urn:select> DELETE WHERE { ?s ?p ?o }", False)])
def test_queries_are_told_from_updates(text, query):
    assert is_query(text) is query


SCENE_IRI = "https://w3id.org/eli-kg/graph/scene"
OWN = {SCENE_IRI: "https://w3id.org/eli-kg/graph/robot/room-a/scene"}


@pytest.mark.parametrize("written", ["<https://w3id.org/eli-kg/graph/scene>", "eligraph:scene", "g:scene"])
def test_a_robot_graph_is_renamed_however_it_is_written(written):
    from eli_kg.memory.sparql_text import rename_graphs
    from eli_kg.vocab import PREFIXES

    text = f"PREFIX g: <https://w3id.org/eli-kg/graph/>\nASK {{ GRAPH {written} {{ ?s ?p ?o }} . ?s ?p {written}. }}"
    renamed = rename_graphs(text, OWN, PREFIXES)
    assert renamed.count("<https://w3id.org/eli-kg/graph/robot/room-a/scene>") == 2
    assert renamed.endswith("<https://w3id.org/eli-kg/graph/robot/room-a/scene>. }")  # the triple's dot stays
    assert "PREFIX g: <https://w3id.org/eli-kg/graph/>" in renamed


@settings(max_examples=100, deadline=None)
@given(texts)
def test_renaming_leaves_strings_and_comments_alone(text):
    from eli_kg.memory.sparql_text import rename_graphs

    literal = str(to_ox(Literal(text + " <" + SCENE_IRI + "> eligraph:scene")))
    query = f"SELECT ?v WHERE {{ GRAPH <{SCENE_IRI}> {{ ?s ?p ?o }} BIND({literal} AS ?v) }} # eligraph:scene\n"
    renamed = rename_graphs(query, OWN, {"eligraph": "https://w3id.org/eli-kg/graph/"})
    assert renamed == query.replace(f"GRAPH <{SCENE_IRI}>", f"GRAPH <{OWN[SCENE_IRI]}>", 1)


ROBOT_A = {"urn:robot/a/scene", "urn:robot/a/dialog"}


@pytest.mark.parametrize("text", [
    "SELECT ?o WHERE { GRAPH <urn:robot/a/scene> { ?o a <urn:Cup> } }",
    "PREFIX r: <urn:robot/a/> ASK { GRAPH r:dialog { ?s ?p ?o } }",
    "SELECT ?o ?n WHERE { GRAPH <urn:robot/a/scene> { ?o <urn:x> ?x } FILTER(?x > 1) BIND(1 AS ?n) "
    "OPTIONAL { GRAPH <urn:robot/a/dialog> { ?o <urn:focus> ?f FILTER NOT EXISTS { ?o <urn:gone> true } } } } "
    "ORDER BY DESC(?n) LIMIT 1",
    "CONSTRUCT { ?s ?p ?o } WHERE { VALUES ?s { <urn:s> } { GRAPH <urn:robot/a/scene> { ?s ?p ?o } } "
    "UNION { GRAPH <urn:robot/a/dialog> { ?s ?p ?o } } }",
])
def test_a_query_reading_only_the_robots_own_graphs_is_known_as_such(text):
    assert reads_only_graphs(text, ROBOT_A)


@pytest.mark.parametrize("text", [
    "SELECT ?o WHERE { ?o a <urn:Cup> }",  # the default graph: every robot's and the shared ones
    "SELECT ?o WHERE { GRAPH <urn:robot/a/scene> { ?o <urn:word> ?w } GRAPH <urn:lexicon> { ?w ?p ?l } }",
    "SELECT ?o WHERE { GRAPH ?g { ?o ?p ?v } }",
    "SELECT ?o WHERE { GRAPH <urn:robot/b/scene> { ?o ?p ?v } }",  # another robot's
    "SELECT ?o WHERE { GRAPH <urn:robot/a/scene> { ?o ?p ?v } FILTER EXISTS { ?o <urn:named> ?n } }",
    "SELECT ?o WHERE { GRAPH <urn:robot/a/scene> { ?o ?p ?v } FILTER(EXISTS { ?o <urn:named> ?n }) }",
    "SELECT ?o FROM <urn:robot/a/scene> WHERE { ?o ?p ?v }",
    "SELECT ?o WHERE { GRAPH <urn:robot/a/scene> { { SELECT ?o WHERE { ?o ?p ?v } } } }",
    "SELECT ?o WHERE { SERVICE <http://elsewhere/sparql> { GRAPH <urn:robot/a/scene> { ?o ?p ?v } } }",
    "DESCRIBE <urn:cup>",
    "CONSTRUCT WHERE { GRAPH <urn:robot/a/scene> { ?s ?p ?o } }",
])
def test_a_query_that_may_read_any_other_graph_is_not_taken_for_the_robots_own(text):
    assert not reads_only_graphs(text, ROBOT_A)
