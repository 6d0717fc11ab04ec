"""`eli memory export` and `import` back up and restore every graph; `info` shows what is where."""

from pathlib import Path

from rdflib import Dataset, Literal, URIRef, compare

from eli_kg import cli
from eli_kg.memory import GraphName, Memory
from eli_kg.vocab import ELI

DATA = Path(__file__).parent / "data" / "memory"


def eli_memory(capsys, *args):
    status = cli.main(["memory", *args])
    out, err = capsys.readouterr()
    return status, out, err


def graphs_of(trig: Path) -> dict:
    dataset = Dataset()
    dataset.parse(trig, format="trig")
    return {g.identifier: g for g in dataset.graphs() if len(g)}


def test_an_exported_backup_restores_into_another_store_graph_for_graph(capsys, tmp_path):
    source, target = str(tmp_path / "a"), str(tmp_path / "b")
    assert eli_memory(capsys, "--memory", source, "import", str(DATA / "lifelog.trig"))[0] == 0
    with Memory.open(source) as memory:
        memory.add(GraphName.DIALOG, [(URIRef("urn:u"), ELI.text, Literal('a "quoted" {line}\nnext'))])
    status, out, _ = eli_memory(capsys, "--memory", source, "export", str(tmp_path / "one.trig"))
    assert status == 0 and "exported" in out
    assert eli_memory(capsys, "--memory", target, "import", str(tmp_path / "one.trig"))[0] == 0
    assert eli_memory(capsys, "export", str(tmp_path / "two.trig"), "--memory", target)[0] == 0
    first, second = graphs_of(tmp_path / "one.trig"), graphs_of(tmp_path / "two.trig")
    assert set(first) == set(second) and GraphName.LIFELOG.iri in first
    for name in first:
        assert compare.isomorphic(first[name], second[name]), name


def test_info_lists_every_graph_with_its_size(capsys, tmp_path):
    store = str(tmp_path / "a")
    eli_memory(capsys, "--memory", store, "import", str(DATA / "lifelog.trig"))
    status, out, _ = eli_memory(capsys, "--memory", store, "info")
    sizes = dict(line.split() for line in out.splitlines()[1:] if len(line.split()) == 2)
    assert status == 0 and out.startswith("embedded store in ")
    assert sizes["lifelog"] == "8" and sizes["lexicon"] == "4" and set(sizes) == {n.value for n in GraphName}


def test_turtle_needs_a_graph_to_go_into(capsys, tmp_path):
    store, turtle = str(tmp_path / "a"), tmp_path / "words.ttl"
    turtle.write_text('<urn:word:cup> <http://www.w3.org/2004/02/skos/core#prefLabel> "cup" .\n')
    status, _, err = eli_memory(capsys, "--memory", store, "import", str(turtle))
    assert status == 2 and "outside any named graph" in err
    assert eli_memory(capsys, "--memory", store, "import", "--into", "lexicon", str(turtle))[0] == 0
    with Memory.open(store, ontology=None) as memory:
        assert memory.count(GraphName.LEXICON) == 1


def test_bad_files_and_graph_names_are_refused_with_status_2(capsys, tmp_path):
    store = str(tmp_path / "a")
    for args, says in [(["import", str(tmp_path / "missing.trig")], "cannot read"),
                       (["import", str(DATA / "broken.ttl"), "--into", "lexicon"], "broken.ttl:4"),
                       (["import", "--into", "attic", str(DATA / "lifelog.trig")], "no graph 'attic'"),
                       (["export", str(tmp_path / "no" / "such" / "dir.trig")], "cannot write")]:
        status, _, err = eli_memory(capsys, "--memory", store, *args)
        assert status == 2 and says in err and "Traceback" not in err, args
