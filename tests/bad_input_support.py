"""Helpers for the bad-input tests: what memory holds, to compare before and after."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from eli_kg.memory import Memory

ROOT = Path(__file__).resolve().parent.parent

_EVERY_QUAD = "SELECT ?g ?s ?p ?o WHERE { { ?s ?p ?o } UNION { GRAPH ?g { ?s ?p ?o } } }"


def all_quads(memory: Memory) -> set[tuple[str, ...]]:
    """Every triple of every graph (and the default graph), as text."""
    return {tuple(str(row.get(name, "")) for name in ("g", "s", "p", "o")) for row in memory.query(_EVERY_QUAD).rows}


def run_eli(*args: str, home: Path | None = None, data: Path, stdin: bytes = b"", **popen) -> subprocess.CompletedProcess:
    """Run `eli ARGS` from this source tree as its own process (ELI_HOME: a copy of the data
    folders; ELI_DATA_DIR: never the real home folder)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "ELI_DATA_DIR": str(data)}
    if home is not None:
        env["ELI_HOME"] = str(home)
    return subprocess.run([sys.executable, "-m", "eli_kg.cli", *args], input=stdin, capture_output=True,
                          timeout=180, env=env, cwd=ROOT, **popen)


def copy_home(into: Path) -> Path:
    """A copy of the project's data folders, to edit without touching the source tree."""
    for name in ("rules", "grammar", "ontology", "data"):
        shutil.copytree(ROOT / name, into / name, ignore=shutil.ignore_patterns("lifelog"))
    return into


def stored_quads(folder: Path) -> set[tuple[str, ...]]:
    """What an embedded store folder holds, opened without reloading the ontology."""
    with Memory.open(str(folder), ontology=None) as memory:
        return all_quads(memory)
