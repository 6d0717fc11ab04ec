"""Shared fixtures: a fresh in-process memory, a fixed clock, a session on a scene."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from eli_kg.clock import FixedClock
from eli_kg.memory import Memory


@pytest.fixture
def memory() -> Iterator[Memory]:
    with Memory.open("memory:") as mem:
        yield mem


@pytest.fixture
def clock() -> FixedClock:
    return FixedClock()


@pytest.fixture
def lifelog_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "lifelog"
    folder.mkdir()
    return folder


def replay_transcript(name: str, lifelog: Path, memory_setting: str | None = None, clock=None) -> list:
    """Replay data/transcripts/NAME.txt in simulation on the embedded store; the turn records."""
    from eli_kg.dialog.script import load_script
    from eli_kg.dialog.session import Session
    from eli_kg.paths import TRANSCRIPTS_DIR
    from eli_kg.supervisor.local import open_supervisor

    with Memory.open(memory_setting or str(lifelog.parent / f"memory-{name}")) as memory:
        session = Session.open("fig14_one", memory, clock or FixedClock(), open_supervisor(None, lifelog))
        try:
            return list(session.run_script(load_script(TRANSCRIPTS_DIR / f"{name}.txt")))
        finally:
            session.close()
