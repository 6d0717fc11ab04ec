"""Shared fixtures: a fresh in-process memory, a fixed clock, a session on a scene, a real
Oxigraph SPARQL server (one `oxigraph serve` process for the test run, emptied for each test)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
import gc
import math
import os
from contextlib import contextmanager
from pathlib import Path

import pytest

from perception.types import COLOR_CLASSES, BBox, ColorHistogram, ColorTableModel, DetectedObject, Percept, VisualFeatures

from eli_kg.clock import FixedClock
from eli_kg.memory import Memory


@pytest.fixture
def memory() -> Iterator[Memory]:
    with Memory.open("memory:") as mem:
        yield mem


@pytest.fixture(scope="session")
def oxigraph_process(tmp_path_factory: pytest.TempPathFactory) -> Iterator:
    """`oxigraph serve` on a free loopback port with a temporary folder, stopped after the run."""
    from eli_kg.memory.oxigraph_server import OxigraphServer, oxigraph_command

    if oxigraph_command() is None:
        pytest.fail("the oxigraph server is not installed: pip install -e '.[test]' (make test does)")
    with OxigraphServer(tmp_path_factory.mktemp("oxigraph") / "store") as server:
        yield server


@pytest.fixture
def oxigraph(oxigraph_process, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator:
    """The running Oxigraph server, emptied before the test (its `.setting` is a memory setting);
    robots' journals go to the test's own user data folder."""
    import urllib.request

    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "eli-data"))
    if oxigraph_process.process is None:  # a test stopped it: start it again
        oxigraph_process.start()
    request = urllib.request.Request(f"{oxigraph_process.base}/update", data=b"update=DROP%20ALL",
                                     headers={"Content-Type": "application/x-www-form-urlencoded"})
    urllib.request.urlopen(request, timeout=10).close()
    yield oxigraph_process


@pytest.fixture(scope="session")
def virtuoso_process(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """Virtuoso 7 (Debian's virtuoso-opensource) started by tools/virtuoso_serve.sh on free loopback
    ports in a temporary folder, stopped after the run; its memory setting. Skipped where not installed."""
    import shutil
    import signal
    import subprocess

    from eli_kg.memory.oxigraph_server import free_port

    if shutil.which("virtuoso-t") is None:
        pytest.skip("Virtuoso is not installed (tools/install_debs.sh installs virtuoso-opensource)")
    folder = tmp_path_factory.mktemp("virtuoso")
    http_port, sql_port = free_port(), free_port()
    script = Path(__file__).parent.parent / "tools" / "virtuoso_serve.sh"
    subprocess.run([str(script), str(folder), str(http_port), str(sql_port)], check=True, capture_output=True, timeout=120)
    try:
        yield f"sparql:http://127.0.0.1:{http_port}/sparql"
    finally:
        pid = int((folder / "virtuoso.pid").read_text())
        os.kill(pid, signal.SIGTERM)


@pytest.fixture
def virtuoso(virtuoso_process: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    """The running Virtuoso, with every ELI graph (and the tests' own) dropped before the test."""
    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "eli-data"))
    with Memory.open(virtuoso_process, ontology=None) as memory:
        for row in memory.query("SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } "
                                "FILTER(STRSTARTS(STR(?g), 'https://w3id.org/eli-kg/')) }").rows:
            memory.update(f"DROP SILENT GRAPH <{row['g']}>")
    return virtuoso_process


@pytest.fixture
def clock() -> FixedClock:
    return FixedClock()


@pytest.fixture
def lifelog_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "lifelog"
    folder.mkdir()
    return folder


@contextmanager
def chat_session(scene: str, store: str, lifelog: Path) -> Iterator:
    """A Session on a scene with a local supervisor logging to `lifelog`, as `eli chat` opens one."""
    from eli_kg.dialog.session import Session
    from eli_kg.supervisor.local import open_supervisor

    with Memory.open(store) as memory:
        session = Session.open(scene, memory, FixedClock(), open_supervisor(None, lifelog))
        try:
            yield session
        finally:
            session.close()
    # the store's lock goes with its last reference; one may sit in a reference cycle of the
    # session's, so collect it now: a test may open the same folder again (a restart)
    gc.collect()


TEST_SCENES = Path(__file__).parent / "data" / "scenes"


def session_on(scene: str) -> Iterator:
    """A session on one of the tests' own scenes (tests/data/scenes), on a memory of its own."""
    from actuation.scene import load_scene
    from eli_kg.dialog.session import Session
    from eli_kg.paths import SCENES_DIR

    with Memory.open("memory:") as memory:
        session = Session.open(load_scene(TEST_SCENES / f"{scene}.toml", SCENES_DIR), memory, FixedClock(), None)
        try:
            yield session
        finally:
            session.close()


def places(session) -> dict[str, tuple[float, float, bool]]:
    """Where the physics has each object, and whether it stands."""
    world = session.robot.world
    return {oid: (world.pose(oid).x, world.pose(oid).y, world.upright(oid)) for oid in world.object_ids}


def moved(before: dict, after: dict) -> list[str]:
    """The objects that moved over 1 cm or fell, by the physics."""
    return sorted(oid for oid, (x, y, up) in before.items()
                  if math.hypot(after[oid][0] - x, after[oid][1] - y) > 0.01 or up != after[oid][2])


def say_all(session, lines: Iterable[str]) -> list:
    """Say each line in turn; the turn records."""
    return [session.say(line) for line in lines]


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


# Synthetic percepts: objects with exact properties, for tests that need no camera.
def detected(index: int, x_px: float, table_xy: tuple[float, float], colors: dict[str, float],
             size: float = 4.0) -> DetectedObject:
    fractions = tuple(colors.get(c, 0.0) for c in COLOR_CLASSES)
    histogram = ColorHistogram(fractions, max(colors, key=colors.get))
    return DetectedObject(index=index, pixels=900 + index, bbox=BBox(int(x_px) - 10, 100, int(x_px) + 10, 130),
                          centroid_px=(x_px, 115.0), axis_angle=0.0, base_px=(x_px, 128.0), table_xy=table_xy,
                          approach_angle=-1.57, width_m=0.05, colors=histogram,
                          features=VisualFeatures(size, 1.2, 0.8, fractions))


def percept(*objects: DetectedObject) -> Percept:
    return Percept(objects=objects, table=ColorTableModel(0, -1, 1, 0, -1, 1), width=640, height=480,
                   table_pixels=100000)
