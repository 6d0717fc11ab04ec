"""What one process writes to the embedded store, the next one reads; the default folder is the
user's data directory, never the source tree; a folder already open is refused plainly."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
from rdflib import Literal, URIRef

from eli_kg.memory import GraphName, Memory, MemoryInputError, default_folder
from eli_kg.paths import PROJECT_ROOT
from eli_kg.vocab import ELI

WRITE = """
import sys
from rdflib import Literal, URIRef
from eli_kg.memory import GraphName, Memory
from eli_kg.vocab import ELI
with Memory.open(sys.argv[1]) as memory:
    memory.add(GraphName.LEXICON, [(URIRef("urn:word:aspirin"), ELI.category, Literal(sys.argv[2]))])
"""
READ = """
import sys
from eli_kg.memory import Memory
with Memory.open(sys.argv[1]) as memory:
    rows = memory.query("SELECT ?c WHERE { GRAPH eligraph:lexicon { ?w eli:category ?c } }").rows
    print([str(r["c"]) for r in rows])
"""


def python(code: str, *args: str, env: dict | None = None) -> str:
    done = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, timeout=60,
                          env={**os.environ, **(env or {})}, check=True)
    return done.stdout.strip()


def test_memory_written_by_one_process_is_read_by_the_next(tmp_path):
    folder = str(tmp_path / "store")
    python(WRITE, folder, 'NAME "quoted" {braced}\nline')
    assert python(READ, folder) == repr(['NAME "quoted" {braced}\nline'])


def test_eli_memory_names_the_store_when_no_setting_is_given(tmp_path):
    folder = tmp_path / "from-env"
    python(WRITE.replace("sys.argv[1]", "None"), "", "ACT-1", env={"ELI_MEMORY": str(folder)})
    assert folder.is_dir()
    assert python(READ, str(folder)) == repr(["ACT-1"])


def test_the_default_folder_is_under_the_users_data_directory(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    assert default_folder() == tmp_path / "xdg" / "eli-kg" / "memory"
    monkeypatch.delenv("XDG_DATA_HOME")
    assert PROJECT_ROOT.resolve() not in default_folder().resolve().parents


def test_a_folder_that_is_already_open_is_refused_with_a_message(tmp_path):
    folder = str(tmp_path / "store")
    with Memory.open(folder, ontology=None) as first:
        first.add(GraphName.DIALOG, [(URIRef("urn:u"), ELI.text, Literal("hi"))])
        with pytest.raises(MemoryInputError, match="already open"):
            Memory.open(folder, ontology=None)
        assert first.count(GraphName.DIALOG) == 1


def test_the_ontology_is_loaded_at_start_and_its_edits_survive_a_restart(tmp_path):
    folder, onto = str(tmp_path / "store"), tmp_path / "ontology"
    onto.mkdir()
    (onto / "a.ttl").write_text('<urn:a> <urn:label> "first" .\n')
    with Memory.open(folder, ontology=onto) as memory:
        assert memory.count(GraphName.ONTOLOGY) == 1
    (onto / "a.ttl").write_text('<urn:a> <urn:label> "second" .\n<urn:a> <urn:label> .\n')  # now broken
    (onto / "b.ttl").write_text('<urn:b> <urn:label> "new file" .\n')
    with Memory.open(folder, ontology=onto) as memory:
        assert [(Path(p.path).name, p.line) for p in memory.ontology_problems] == [("a.ttl", 2)]
        labels = {str(o) for o in memory.graph(GraphName.ONTOLOGY).objects()}
        assert labels == {"first", "new file"}  # a.ttl's last good triples stayed across the restart
