"""One setting for a real SPARQL server, `sparql:QUERY_URL[,UPDATE_URL]`, in `--memory` and
$ELI_MEMORY for `eli sparql` and `eli memory`; a wrong URL or a server that is down is said in
one line, naming the URL, and changes nothing."""

from __future__ import annotations

import pytest

from eli_kg import cli
from eli_kg.memory import GraphName, Memory, MemoryInputError
from eli_kg.memory.oxigraph_server import free_port

WORD = 'INSERT DATA { GRAPH eligraph:lexicon { <urn:w:cup> a eli:Word ; skos:prefLabel "cup" } }'
WORDS = "SELECT ?l WHERE { GRAPH eligraph:lexicon { ?w skos:prefLabel ?l } }"


def eli(capsys, *args):
    status = cli.main(list(args))
    out, err = capsys.readouterr()
    return status, out, err


def lexicon_size(setting: str) -> int:
    with Memory.open(setting, ontology=None) as memory:
        return memory.count(GraphName.LEXICON)


def test_eli_sparql_writes_to_the_server_and_reads_back_through_the_environment(capsys, oxigraph, monkeypatch):
    status, out, err = eli(capsys, "sparql", "--memory", oxigraph.setting, WORD)
    assert status == 0 and "(+2)" in out, err
    monkeypatch.setenv("ELI_MEMORY", oxigraph.setting)
    status, out, _ = eli(capsys, "sparql", "--format", "csv", WORDS)
    assert status == 0 and out.split() == ["l", "cup"]


def test_one_url_serves_queries_and_updates_when_the_server_takes_both_there(capsys, oxigraph):
    # Oxigraph's / takes neither; its /query takes no updates: the update URL must be said.
    status, _, err = eli(capsys, "sparql", "--memory", f"sparql:{oxigraph.base}/query", WORD)
    assert status == 2 and len(err.strip().splitlines()) == 1
    assert f"SPARQL endpoint {oxigraph.base}/query refused the update" in err
    assert lexicon_size(oxigraph.setting) == 0


def test_eli_memory_info_names_the_server_and_the_robot(capsys, oxigraph):
    assert eli(capsys, "sparql", "--memory", oxigraph.setting, WORD)[0] == 0
    status, out, _ = eli(capsys, "memory", "info", "--memory", oxigraph.setting, "--robot", "room-7")
    assert status == 0
    assert out.splitlines()[0] == (f"SPARQL endpoint {oxigraph.base}/query (updates to {oxigraph.base}/update), "
                                   f"robot room-7")
    assert dict(line.split() for line in out.splitlines()[1:] if len(line.split()) == 2)["lexicon"] == "2"


@pytest.mark.parametrize("path, says", [("/nowhere", "refused the query: HTTP 404"),
                                        ("/store", "refused the query: HTTP")])
def test_a_url_that_is_not_an_endpoint_is_refused_in_one_line(capsys, oxigraph, path, says):
    status, out, err = eli(capsys, "sparql", "--memory", f"sparql:{oxigraph.base}{path}", WORD)
    assert status == 2 and out == "" and says in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err and lexicon_size(oxigraph.setting) == 0


def test_a_server_that_is_down_is_said_plainly(capsys):
    url = f"http://127.0.0.1:{free_port()}/query"
    for command in (["sparql", "--memory", f"sparql:{url}", WORDS], ["memory", "info", "--memory", f"sparql:{url}"]):
        status, _, err = eli(capsys, *command)
        assert status == 2 and f"cannot reach the SPARQL endpoint {url}" in err, command
        assert len(err.strip().splitlines()) == 1


def test_a_server_whose_default_graph_is_not_the_union_is_refused(tmp_path, monkeypatch):
    from eli_kg.memory.oxigraph_server import OxigraphServer

    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "data"))
    with OxigraphServer(tmp_path / "plain", union_default_graph=False) as server:
        with pytest.raises(MemoryInputError, match="start oxigraph serve with --union-default-graph"):
            Memory.open(server.setting)
