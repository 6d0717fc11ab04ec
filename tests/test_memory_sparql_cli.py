"""`eli sparql` answers queries as a table or for programs, runs updates, and refuses bad input plainly."""

import csv
import io
import json
import os
import subprocess
import sys

import pytest
from rdflib import Graph

from eli_kg import cli
from eli_kg.memory import GraphName, Memory

LABELS = "SELECT ?c ?l WHERE { GRAPH eligraph:ontology { ?c a eli:ColorClass ; skos:prefLabel ?l } } ORDER BY ?l"


@pytest.fixture
def store(tmp_path):
    return str(tmp_path / "store")


def eli_sparql(capsys, *args):
    status = cli.main(["sparql", *args])
    out, err = capsys.readouterr()
    return status, out, err


def test_a_select_prints_a_table_with_a_row_count(capsys, store):
    status, out, _ = eli_sparql(capsys, "--memory", store, LABELS)
    lines = out.splitlines()
    assert status == 0
    assert lines[0].split(" | ")[0].strip() == "c" and lines[0].split(" | ")[1].strip() == "l"
    assert "eli:black" in lines[2] and "black" in lines[2]
    assert lines[-1] == "(9 rows)"


def test_json_and_csv_follow_the_sparql_results_formats(capsys, store):
    _, out, _ = eli_sparql(capsys, "--memory", store, "--format", "json", LABELS)
    results = json.loads(out)
    assert results["head"]["vars"] == ["c", "l"]
    assert results["results"]["bindings"][0]["c"] == {"type": "uri", "value": "https://w3id.org/eli-kg/ns#black"}
    _, out, _ = eli_sparql(capsys, "--memory", store, "--format", "csv", LABELS)
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["c", "l"] and rows[1] == ["https://w3id.org/eli-kg/ns#black", "black"] and len(rows) == 10


def test_construct_prints_turtle_and_ask_prints_true_or_false(capsys, store):
    _, out, _ = eli_sparql(capsys, "--memory", store, "CONSTRUCT { ?c a eli:ColorClass } WHERE { ?c a eli:ColorClass }")
    assert len(Graph().parse(data=out, format="turtle")) == 9
    assert eli_sparql(capsys, "--memory", store, "ASK { eli:red a eli:ColorClass }")[1] == "true\n"
    assert eli_sparql(capsys, "--memory", store, "ASK { eli:red a eli:Word }")[1] == "false\n"


def test_an_update_is_kept_and_seen_by_the_next_command(capsys, store):
    status, out, _ = eli_sparql(capsys, "--memory", store,
                                'INSERT DATA { GRAPH eligraph:lexicon { <urn:w:cup> skos:prefLabel "cup" } }')
    assert status == 0 and "(+1)" in out
    _, out, _ = eli_sparql(capsys, "--memory", store, "SELECT ?l WHERE { GRAPH eligraph:lexicon { ?w skos:prefLabel ?l } }")
    assert "cup" in out and out.splitlines()[-1] == "(1 row)"


def test_a_query_can_come_from_a_file(capsys, store, tmp_path):
    query = tmp_path / "colours.rq"
    query.write_text(LABELS)
    assert eli_sparql(capsys, "--memory", store, "-f", str(query))[1].splitlines()[-1] == "(9 rows)"


@pytest.mark.parametrize("bad", ["SELECT ?x WHERE { ?x ?y }", "DELETE DATA { GRAPH eligraph:lexicon { ?x ?y ?z } }",
                                 "SELECT ?x WHERE {\n ?x a nope:Thing }"])
def test_a_malformed_request_gives_one_line_with_its_position_and_status_2(capsys, store, bad):
    status, out, err = eli_sparql(capsys, "--memory", store, bad)
    assert status == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "syntax error at line" in err and "Traceback" not in err
    with Memory.open(store, ontology=None) as memory:
        assert memory.count(GraphName.LEXICON) == 0


@pytest.mark.parametrize("args, says", [
    ([], "say what to run"),
    (["--format", "csv", "CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }"], "use --format ttl or json"),
    (["--format", "ttl", "SELECT * WHERE { ?s ?p ?o }"], "use --format table, json or csv"),
    (["-f", "/nonexistent/query.rq"], "cannot read /nonexistent/query.rq"),
    (["--memory", "sparql:ftp://example.org", "ASK {}"], "sparql:http://HOST/PATH"),
])
def test_requests_that_cannot_run_are_refused_with_a_reason(capsys, store, args, says):
    status, _, err = eli_sparql(capsys, *(["--memory", store] if "--memory" not in args else []), *args)
    assert status == 2 and says in err and len(err.strip().splitlines()) == 1


def test_a_broken_ontology_file_is_reported_and_queries_still_run(store, tmp_path):
    home = tmp_path / "home"
    (home / "ontology").mkdir(parents=True)
    (home / "ontology" / "bad.ttl").write_text('<urn:a> <urn:b> "ok" .\n<urn:a> <urn:b> .\n')
    done = subprocess.run([sys.executable, "-m", "eli_kg.cli", "sparql", "--memory", store, "ASK { ?s ?p ?o }"],
                          capture_output=True, text=True, timeout=60, env={**os.environ, "ELI_HOME": str(home)})
    assert done.returncode == 0 and done.stdout == "false\n"
    assert f"{home / 'ontology' / 'bad.ttl'}:2:" in done.stderr and "previous triples are kept" in done.stderr
