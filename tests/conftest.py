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
