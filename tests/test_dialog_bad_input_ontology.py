"""The ontology files are watched like rules and grammar: an edit is picked up between turns,
and a broken edit is named by file and line while the last good triples (or, in the
supervisor, the last good drug taxonomy) stay in use."""

from __future__ import annotations

import logging
import os
import shutil
from pathlib import Path

import pytest

from bad_input_support import all_quads
from eli_kg.memory import GraphName, Memory
from eli_kg.paths import GRAMMAR_DIR, ONTOLOGY_DIR, RULES_DIR
from eli_kg.supervisor.knowledge import DRUGS_PATH, PATIENTS_PATH, DrugTaxonomy, Knowledge, KnowledgeError
from eli_kg.supervisor.lifelog import Lifelog
from eli_kg.supervisor.protocol import ItemQuery
from eli_kg.supervisor.rules import SupervisorRules
from eli_kg.supervisor.server import Supervisor
from test_dialog_edits import make_agent

LEFT = "Eli, what color is the object on the left?"
ZANTAC = """
  <owl:NamedIndividual rdf:about="#Zantac">
    <rdf:type rdf:resource="#Antacid"/>
    <rdfs:label>Zantac</rdfs:label>
  </owl:NamedIndividual>
</rdf:RDF>"""


def edit(path: Path, text: str) -> None:
    """Write a new version whose timestamp surely differs from the last one's."""
    previous = path.stat().st_mtime_ns
    path.write_text(text)
    os.utime(path, ns=(previous + 10**9, previous + 10**9))


def test_an_ontology_edit_is_picked_up_and_a_broken_one_named_while_the_robot_runs(tmp_path):
    folder = tmp_path / "ontology"
    shutil.copytree(ONTOLOGY_DIR, folder)
    turtle = folder / "eli.ttl"
    with Memory.open("memory:", ontology=folder) as memory:
        agent = make_agent(memory, RULES_DIR, GRAMMAR_DIR)
        assert agent.turn(LEFT).say == "It's blue."
        edit(turtle, turtle.read_text() + "\n<urn:eli:test> <urn:eli:says> \"added\" .\n")
        record = agent.turn(LEFT)
        assert record.warnings == ()
        assert any(str(o) == "added" for o in memory.graph(GraphName.ONTOLOGY).objects())
        before = set(memory.graph(GraphName.ONTOLOGY))
        lines = turtle.read_text().splitlines()
        edit(turtle, "\n".join(lines + ["eli:Broken a ."]) + "\n")
        record = agent.turn(LEFT)
        assert record.say == "It's blue."
        assert [w for w in record.warnings if f"{turtle}:{len(lines) + 1}:" in w and "keeping its previous triples" in w]
        assert set(memory.graph(GraphName.ONTOLOGY)) == before
        quads = all_quads(memory)
        assert agent.turn(LEFT).warnings == ()  # said once, not at every turn
        assert {q for q in all_quads(memory) if q[0] == str(GraphName.ONTOLOGY.iri)} == \
            {q for q in quads if q[0] == str(GraphName.ONTOLOGY.iri)}


@pytest.mark.parametrize("line, broken", [
    (113, '    <rdf:type rdf:resource="#Antacid"/></rdfs:label>'),  # XML that is not well-formed
    (113, '    <rdf:type rdf:nodeID="1x x"/>'),              # well-formed, but not RDF
])
def test_a_broken_drug_taxonomy_is_named_by_the_line_of_the_break(tmp_path, line, broken):
    path = tmp_path / "drugs.owl"
    lines = DRUGS_PATH.read_text().splitlines()
    assert "Antacid" in lines[line - 1]
    lines[line - 1] = broken
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(KnowledgeError) as err:
        DrugTaxonomy.load(path)
    assert str(err.value).startswith(f"{path}:{line}: ")


def test_the_supervisor_picks_up_a_taxonomy_edit_and_keeps_the_last_good_one(tmp_path, caplog):
    drugs = tmp_path / "drugs.owl"
    shutil.copy(DRUGS_PATH, drugs)
    supervisor = Supervisor(Knowledge.load(drugs, PATIENTS_PATH), SupervisorRules(), Lifelog(tmp_path / "log"))
    try:
        assert not supervisor.query(ItemQuery("Zantac")).is_medication
        edit(drugs, drugs.read_text().replace("</rdf:RDF>", ZANTAC))
        assert supervisor.query(ItemQuery("Zantac")).is_medication
        good = drugs.read_text()
        lines = good.splitlines()
        edit(drugs, good.replace("<rdfs:label>Zantac</rdfs:label>", "<rdfs:label>Zantac</rdfs:labl>"))
        broken_line = next(n for n, text in enumerate(lines, start=1) if "<rdfs:label>Zantac" in text)
        with caplog.at_level(logging.WARNING, logger="eli.supervisor"):
            assert supervisor.query(ItemQuery("Zantac")).is_medication
            assert supervisor.query(ItemQuery("Tums")).is_medication
        assert [r.getMessage() for r in caplog.records
                if r.getMessage().startswith(f"{drugs}:{broken_line}: ") and "keeping the previous drug taxonomy" in r.getMessage()]
    finally:
        supervisor.lifelog.close()
