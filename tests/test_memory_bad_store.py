"""A store that is in use, read-only or on a full disk: `eli chat` says so in one line and
exits 2, memory is as it was, and a read-only store still answers `eli sparql` queries."""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from pathlib import Path

import pytest
from rdflib import Literal, URIRef

from bad_input_support import ROOT, all_quads, run_eli, stored_quads
from eli_kg.memory import GraphName, Memory
from eli_kg.memory.errors import StoreFull
from eli_kg.vocab import ELI

PR_CAPBSET_DROP, CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH = 24, 1, 2
ASK = "Eli, what color is the object on the left?\n"


def make_store(folder: Path) -> set[tuple[str, ...]]:
    with Memory.open(str(folder)) as memory:
        memory.add(GraphName.DIALOG, [(URIRef("urn:eli:test"), ELI.text, Literal("before"))])
    return stored_quads(folder)


def chat(tmp_path: Path, store: Path, **popen) -> subprocess.CompletedProcess:
    return run_eli("chat", "--memory", str(store), "--lifelog", str(tmp_path / "lifelog"),
                   data=tmp_path / "data", stdin=ASK.encode(), **popen)


def test_a_store_another_process_holds_is_refused_in_one_line(tmp_path):
    store = tmp_path / "store"
    before = make_store(store)
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, pyoxigraph; s = pyoxigraph.Store(sys.argv[1]); print('open', flush=True); "
                               "sys.stdin.read()", str(store)],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "open"
        result = chat(tmp_path, store)
    finally:
        holder.communicate("", timeout=30)
    assert result.returncode == 2
    assert result.stderr.decode().strip().splitlines()[-1] == (
        f"eli chat: memory folder {store} is already open (by another ELI process?): cannot open it "
        "until the other eli chat, sparql or memory command ends")
    assert b"Traceback" not in result.stderr
    assert stored_quads(store) == before


def _cannot_override_permissions() -> None:
    """Root passes permission checks; without these capabilities it is held to them."""
    libc = ctypes.CDLL(None, use_errno=True)
    for capability in (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH):
        if libc.prctl(PR_CAPBSET_DROP, capability, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_CAPBSET_DROP) failed")


def test_a_read_only_store_refuses_a_chat_but_answers_queries(tmp_path):
    store = tmp_path / "store"
    before = make_store(store)
    (tmp_path / "lifelog").mkdir()
    for path in (store, *store.iterdir()):
        path.chmod(0o555 if path.is_dir() else 0o444)
    limited = {"preexec_fn": _cannot_override_permissions} if os.geteuid() == 0 else {}
    try:
        result = chat(tmp_path, store, **limited)
        assert result.returncode == 2, result.stderr.decode()
        assert result.stderr.decode().strip().splitlines()[-1] == (
            f"eli chat: memory folder {store} is read-only: cannot open it (eli sparql can still query it)")
        query = run_eli("sparql", "--memory", str(store), "--format", "csv",
                        "SELECT ?text WHERE { <urn:eli:test> eli:text ?text }", data=tmp_path / "data", **limited)
        assert query.returncode == 0, query.stderr.decode()
        assert query.stdout.decode().split() == ["text", "before"]
        assert "is read-only: answering from it as stored" in query.stderr.decode()
        update = run_eli("sparql", "--memory", str(store), "INSERT DATA { <urn:a> <urn:b> <urn:c> }",
                         data=tmp_path / "data", **limited)
        assert update.returncode == 2 and "is read-only" in update.stderr.decode()
        assert b"Traceback" not in result.stderr + query.stderr + update.stderr
    finally:
        for path in (store, *store.iterdir()):
            path.chmod(0o755 if path.is_dir() else 0o644)
    assert stored_quads(store) == before


@pytest.fixture
def tiny_disk(tmp_path):
    """A 4 MB tmpfs, where mounting is allowed (root); skipped elsewhere."""
    disk = tmp_path / "disk"
    disk.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(disk)], capture_output=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {mounted.stderr.decode().strip()}")
    try:
        yield disk
    finally:
        subprocess.run(["umount", "--lazy", str(disk)], check=True)  # lazy: even if a test left a file open


def fill(disk: Path) -> Path:
    """Write zeros until the disk has no byte left."""
    filler = disk / "filler"
    descriptor = os.open(filler, os.O_WRONLY | os.O_CREAT)
    try:
        while os.write(descriptor, b"\0" * 4096):
            pass
    except OSError:
        pass
    finally:
        os.close(descriptor)
    return filler


def test_a_chat_on_a_full_disk_is_refused_in_one_line(tmp_path, tiny_disk):
    fill(tiny_disk)
    store = tiny_disk / "store"
    result = chat(tmp_path, store)
    assert result.returncode == 2
    assert result.stderr.decode().strip().splitlines()[-1] == (
        f"eli chat: the disk holding memory folder {store} is full: cannot open it (free some space)")
    assert b"Traceback" not in result.stderr


def test_a_turn_when_the_disk_fills_is_refused_and_leaves_memory_as_it_was(tmp_path, tiny_disk, lifelog_dir, clock):
    from eli_kg.dialog.session import Session
    from eli_kg.supervisor.local import open_supervisor

    store = tiny_disk / "store"
    memory = Memory.open(str(store))
    session = Session.open("fig14", memory, clock, open_supervisor(None, lifelog_dir))
    try:
        assert session.say(ASK.strip()).say == "It's blue."
        before = all_quads(memory)
        filler = fill(tiny_disk)
        with pytest.raises(StoreFull, match="is full: cannot write to it"):
            session.say("Eli, what color is the object on the right?")
        filler.unlink()
        assert all_quads(memory) == before
    finally:
        session.close()
    with pytest.raises(StoreFull, match="cannot save it"):  # RocksDB stays stopped after a full disk
        memory.close()
    assert stored_quads(store) == before  # and what is on disk is what was there before the turn
