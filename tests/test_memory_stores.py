"""The same memory suite on every store: embedded Oxigraph, rdflib in-memory, and a real SPARQL
server (`oxigraph serve`, started by the `oxigraph` fixture in conftest.py).

Each test gets a fresh memory holding the test ontology (tests/data/memory/ontology).
"""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
from rdflib import BNode, Graph, Literal, Namespace, compare
from rdflib.collection import Collection
from rdflib.namespace import RDF, RDFS, SKOS, XSD

from eli_kg.memory import GraphName, Memory, MemoryInputError, OntologyError, QuerySyntaxError
from eli_kg.vocab import ELI

DATA = Path(__file__).parent / "data" / "memory"
STORES = ["embedded", "memory", "oxigraph", "virtuoso"]


@pytest.fixture
def ontology_dir(tmp_path: Path) -> Path:
    """A copy of the test ontology folder that a test may edit."""
    folder = tmp_path / "ontology"
    shutil.copytree(DATA / "ontology", folder)
    return folder


@pytest.fixture(params=STORES)
def memory(request: pytest.FixtureRequest, tmp_path: Path, ontology_dir: Path) -> Iterator[Memory]:
    """A fresh memory on each store: an embedded folder, rdflib in-memory, an Oxigraph server."""
    if request.param == "oxigraph":
        setting = request.getfixturevalue("oxigraph").setting
    elif request.param == "virtuoso":
        setting = request.getfixturevalue("virtuoso")
    else:
        setting = str(tmp_path / "store") if request.param == "embedded" else "memory:"
    mem = Memory.open(setting, ontology=ontology_dir)
    yield mem
    mem.close()


EX = Namespace("https://example.org/test#")
DIALOG, SCENE, LIFELOG = GraphName.DIALOG, GraphName.SCENE, GraphName.LIFELOG
HOSTILE = ['say "hi"', "a } b { c", "line one\nline two", "\\u0041 is not A", "'; DROP ALL ; SELECT * {",
           "\\\"\\", "INSERT DATA { <urn:x> <urn:y> <urn:z> }", "# not a comment", "<urn:not-an-iri>", "ünï©ødé ✓"]


def triples_of(memory: Memory, name: GraphName) -> set:
    return set(memory.graph(name))


def test_added_triples_are_read_back_by_query_and_by_graph_view(memory):
    memory.add(DIALOG, [(EX.u1, RDF.type, ELI.Utterance), (EX.u1, ELI.text, Literal("give me the aspirin"))])
    answer = memory.query("SELECT ?t WHERE { GRAPH eligraph:dialog { ?u eli:text ?t } }")
    assert answer.kind == "select" and answer.vars == ("t",)
    assert answer.rows == [{"t": Literal("give me the aspirin")}]
    assert (EX.u1, ELI.text, Literal("give me the aspirin")) in memory.graph(DIALOG)
    assert memory.count(DIALOG) == 2


def test_typed_and_language_literals_come_back_equal_to_what_went_in(memory):
    values = [Literal("0.50", datatype=XSD.double), Literal("007", datatype=XSD.integer),
              Literal("2026-01-01T09:00:00Z", datatype=XSD.dateTime), Literal("rouge", lang="fr"),
              Literal("true", datatype=XSD.boolean)]
    memory.add(SCENE, [(EX.o1, EX.value, v) for v in values])
    found = {row["v"] for row in memory.query("SELECT ?v WHERE { GRAPH eligraph:scene { ?o ?p ?v } }").rows}
    assert found == set(values)


def test_ask_construct_and_describe_answer_in_their_own_shape(memory):
    memory.add(SCENE, [(EX.o1, RDF.type, ELI.SceneObject), (EX.o1, ELI.dominantColor, ELI.red)])
    assert memory.query("ASK { GRAPH eligraph:scene { ?o eli:dominantColor eli:red } }").boolean is True
    assert memory.query("ASK { GRAPH eligraph:scene { ?o eli:dominantColor eli:blue } }").boolean is False
    built = memory.query("CONSTRUCT { ?o eli:color ?c } WHERE { GRAPH eligraph:scene { ?o eli:dominantColor ?c } }")
    assert built.kind == "graph" and set(built.graph) == {(EX.o1, ELI.color, ELI.red)}
    described = memory.query("DESCRIBE <https://example.org/test#o1>")
    assert described.kind == "graph" and (EX.o1, ELI.dominantColor, ELI.red) in set(described.graph)


def test_queries_without_graph_see_every_graph_at_once(memory):
    memory.add(SCENE, [(EX.o1, ELI.looksLike, EX.model1)])
    memory.add(GraphName.MODELS, [(EX.model1, ELI.namesWord, EX.cupWord)])
    rows = memory.query("SELECT ?w WHERE { ?o eli:looksLike ?m . ?m eli:namesWord ?w }").rows
    assert rows == [{"w": EX.cupWord}]


@pytest.mark.parametrize("text", HOSTILE)
def test_a_hostile_literal_round_trips_exactly_as_a_binding(memory, text):
    memory.add(DIALOG, [(EX.u1, ELI.text, Literal(text))])
    rows = memory.query("SELECT ?u WHERE { GRAPH eligraph:dialog { ?u eli:text ?t } }", {"t": Literal(text)}).rows
    assert rows == [{"u": EX.u1}]
    assert memory.query("SELECT ?t WHERE { GRAPH eligraph:dialog { ?u eli:text ?t } }").rows == [{"t": Literal(text)}]
    memory.update("INSERT { GRAPH eligraph:dialog { ?u eli:heard ?h } } WHERE { GRAPH eligraph:dialog { ?u eli:text ?t } }",
                  {"h": Literal(text), "t": Literal(text)})
    assert memory.graph(DIALOG).value(EX.u1, ELI.heard) == Literal(text)
    assert memory.count(DIALOG) == 2  # nothing else was written: the value never became syntax


def test_an_update_with_a_bound_iri_touches_only_that_subject(memory):
    memory.add(DIALOG, [(EX.s1, ELI.focusOrder, Literal(1)), (EX.s2, ELI.focusOrder, Literal(2))])
    memory.update("DELETE { GRAPH eligraph:dialog { ?s eli:focusOrder ?n } } WHERE { GRAPH eligraph:dialog { ?s eli:focusOrder ?n } }",
                  {"s": EX.s1})
    assert triples_of(memory, DIALOG) == {(EX.s2, ELI.focusOrder, Literal(2))}


def test_remove_takes_out_only_what_matches_the_pattern(memory):
    memory.add(SCENE, [(EX.o1, ELI.tableX, Literal(0.1)), (EX.o1, ELI.tableY, Literal(0.2)),
                       (EX.o2, ELI.tableX, Literal(0.3))])
    memory.remove(SCENE, (EX.o1, None, None))
    assert triples_of(memory, SCENE) == {(EX.o2, ELI.tableX, Literal(0.3))}


def test_replace_graph_swaps_one_graph_and_leaves_the_others(memory):
    memory.add(SCENE, [(EX.old, RDF.type, ELI.SceneObject)])
    memory.add(DIALOG, [(EX.u1, ELI.text, Literal("hello"))])
    memory.replace_graph(SCENE, [(EX.new, RDF.type, ELI.SceneObject), (EX.new, ELI.pixelCount, Literal(400))])
    assert triples_of(memory, SCENE) == {(EX.new, RDF.type, ELI.SceneObject), (EX.new, ELI.pixelCount, Literal(400))}
    assert triples_of(memory, DIALOG) == {(EX.u1, ELI.text, Literal("hello"))}


def test_a_transaction_that_fails_leaves_memory_as_it_was(memory):
    memory.add(DIALOG, [(EX.state, ELI.pendingQuestion, Literal("which-one"))])
    memory.add(SCENE, [(EX.o1, RDF.type, ELI.SceneObject)])
    before = {name: triples_of(memory, name) for name in (DIALOG, SCENE, LIFELOG)}
    with pytest.raises(RuntimeError):
        with memory.transaction():
            memory.add(DIALOG, [(EX.state, ELI.focus, EX.o1), (EX.state, ELI.pendingQuestion, Literal("which-one"))])
            memory.remove(DIALOG, (EX.state, ELI.pendingQuestion, None))
            memory.replace_graph(SCENE, [(EX.o9, RDF.type, ELI.SceneObject)])
            memory.update("INSERT DATA { GRAPH eligraph:lifelog { <urn:dose:1> a eli:DoseEvent } }")
            with memory.transaction():
                memory.add(LIFELOG, [(EX.dose2, RDF.type, ELI.DoseEvent)])
            assert memory.count(LIFELOG) == 2  # changes are visible inside the transaction
            raise RuntimeError("the turn failed")
    assert {name: triples_of(memory, name) for name in (DIALOG, SCENE, LIFELOG)} == before


def test_a_transaction_that_succeeds_keeps_every_change(memory):
    with memory.transaction():
        memory.add(DIALOG, [(EX.state, ELI.focus, EX.o1)])
        memory.replace_graph(SCENE, [(EX.o1, RDF.type, ELI.SceneObject)])
    assert memory.count(DIALOG) == 1 and memory.count(SCENE) == 1


@pytest.mark.parametrize("bad", ["SELECT * WHERE { ?s ?p }", "SELEC ?x WHERE { ?x ?y ?z }",
                                 "SELECT ?x WHERE {\n  ?x a nope:Thing }",
                                 "INSERT DATA { GRAPH eligraph:dialog { <urn:a> <urn:b> } }",
                                 "DELETE WHERE { GRAPH eligraph:dialog { ?s ?p ?o } } ; INSERT DATA {"])
def test_a_malformed_request_says_where_and_changes_nothing(memory, bad):
    memory.add(DIALOG, [(EX.u1, ELI.text, Literal("keep me"))])
    with pytest.raises(QuerySyntaxError) as caught:
        (memory.query if bad.startswith("SELE") else memory.update)(bad)
    message = str(caught.value)
    assert "\n" not in message and f"line {caught.value.line}, column {caught.value.column}" in message
    assert 0 <= caught.value.position <= len(bad)
    assert triples_of(memory, DIALOG) == {(EX.u1, ELI.text, Literal("keep me"))}


def test_blank_nodes_and_rdf_lists_of_steps_round_trip(memory):
    steps, step = BNode(), BNode()
    triples = [(EX.wave, RDF.type, ELI.Procedure), (EX.wave, ELI.steps, steps)]
    collection = Collection(Graph(), steps, [step])
    triples += list(collection.graph) + [(step, ELI.routine, Literal("TablePoint"))]
    memory.add(GraphName.PROCEDURES, triples)
    rows = memory.query("SELECT ?r WHERE { GRAPH eligraph:procedures { ?p eli:steps/rdf:rest*/rdf:first ?s . ?s eli:routine ?r } }").rows
    assert rows == [{"r": Literal("TablePoint")}]
    assert isomorphic(memory.graph(GraphName.PROCEDURES), triples)


def test_the_ontology_graph_holds_every_file_in_the_folder(memory):
    ontology = memory.graph(GraphName.ONTOLOGY)
    assert (ELI.red, SKOS.prefLabel, Literal("red")) in ontology  # from core.ttl
    assert (EX.Antacid, RDFS.label, Literal("antacid")) in ontology  # from kinds.owl (RDF/XML)
    assert memory.query("ASK { GRAPH eligraph:ontology { ex:Cup rdfs:subClassOf ex:Thing } }".replace(
        "ex:", "<https://example.org/test#").replace("Cup ", "Cup> ").replace("Thing ", "Thing> ")).boolean
    assert memory.ontology_problems == ()


def test_reloading_an_edited_file_replaces_only_that_files_triples(memory, ontology_dir):
    core = ontology_dir / "core.ttl"
    core.write_text(core.read_text().replace('skos:prefLabel "blue"', 'skos:prefLabel "bleu"').replace(
        'ex:shared rdfs:label "said by both files" .', ""))
    memory.reload_ontology_file(core)
    ontology = memory.graph(GraphName.ONTOLOGY)
    assert (ELI.blue, SKOS.prefLabel, Literal("bleu")) in ontology
    assert (ELI.blue, SKOS.prefLabel, Literal("blue")) not in ontology
    assert (EX.shared, RDFS.label, Literal("said by both files")) in ontology  # kinds.owl still says it
    assert (EX.Antacid, RDFS.label, Literal("antacid")) in ontology


@pytest.mark.parametrize("broken, line", [("broken.ttl", 4), ("broken.owl", 5)])
def test_a_malformed_ontology_file_names_file_and_line_and_the_old_graph_stays(memory, ontology_dir, broken, line):
    target = ontology_dir / ("core.ttl" if broken.endswith(".ttl") else "kinds.owl")
    before = triples_of(memory, GraphName.ONTOLOGY)
    shutil.copy(DATA / broken, target)
    with pytest.raises(OntologyError) as caught:
        memory.reload_ontology_file(target)
    assert caught.value.path == target and caught.value.line == line
    assert str(caught.value).startswith(f"{target}:{line}: ")
    assert isomorphic(memory.graph(GraphName.ONTOLOGY), before)
    assert [p.line for p in memory.load_ontology(ontology_dir)] == [line]
    assert isomorphic(memory.graph(GraphName.ONTOLOGY), before)


def test_export_then_import_into_a_fresh_memory_restores_every_graph(memory, tmp_path, ontology_dir):
    memory.import_file(DATA / "lifelog.trig")
    memory.add(DIALOG, [(EX.u1, ELI.text, Literal(HOSTILE[2])), (EX.u1, ELI.slot, BNode())])
    backup = tmp_path / "backup.trig"
    memory.export_trig(backup)
    with Memory.open("memory:", ontology=None) as fresh:
        fresh.import_file(backup)
        for name in GraphName:
            assert isomorphic(fresh.graph(name), memory.graph(name)), name
        assert fresh.count() == memory.count()


def test_importing_a_backup_replaces_the_graphs_it_holds(memory):
    memory.add(LIFELOG, [(EX.stale, RDF.type, ELI.DoseEvent)])
    memory.add(SCENE, [(EX.o1, RDF.type, ELI.SceneObject)])
    assert memory.import_file(DATA / "lifelog.trig") == 12
    assert (EX.stale, RDF.type, ELI.DoseEvent) not in memory.graph(LIFELOG)
    assert memory.count(LIFELOG) == 8 and memory.count(GraphName.LEXICON) == 4 and memory.count(SCENE) == 1


def test_a_malformed_backup_is_refused_with_its_line_and_nothing_changes(memory, tmp_path):
    memory.add(LIFELOG, [(EX.kept, RDF.type, ELI.DoseEvent)])
    bad = tmp_path / "bad.trig"
    bad.write_text("<https://w3id.org/eli-kg/graph/lifelog> {\n <urn:a> <urn:b> <urn:c> .\n <urn:a> <urn:b> .\n}\n")
    with pytest.raises(MemoryInputError, match=r"bad.trig:3"):
        memory.import_file(bad)
    assert triples_of(memory, LIFELOG) == {(EX.kept, RDF.type, ELI.DoseEvent)}


def isomorphic(graph, triples) -> bool:
    left, right = Graph(), Graph()
    for t in graph:
        left.add(t)
    for t in triples:
        right.add(t)
    return compare.isomorphic(left, right)
