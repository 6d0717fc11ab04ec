"""`eli bench fleet`: N robot processes on one Oxigraph server, each teaching names and asking.

Each robot is its own process (`python -m eli_kg.bench.fleet --robot-process ...`): a full
simulated session on fig19 that replays a teaching-and-asking script, timing each turn from
utterance to reply (arm motion included: teaching points at the object), and the share of
each turn spent in memory calls (Memory's query, add, remove, replace_graph, count). The
baseline of the same run is the same N robot processes at once, each on its own embedded store:
on a small machine N simulations contend for the CPU whatever the memory, so only N against N
says what the server costs (the ratio line). The CPU each turn takes (the robot processes', and
oxigraph serve's over its run) is printed too: other work on the machine moves latency, not that.
A lesson is lost when the robot said
"Okay. This is NAME." but NAME is not in the lexicon (the server's, or that robot's own store's)
at the end.

With `--restarts N` a last run has the first count's robots teach name after name while the
server is killed (as a power cut would) and started again N times; lessons taught while it
is down wait in each robot's journal and must all be on the server at the end.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

SCRIPT = (
    "Eli, the object on the left is called {first}.",
    "Eli, what is the object on the left?",
    "Eli, the object on the right is called {second}.",
    "Eli, what color is the object in the middle?",
    "Eli, what is the object on the right?",
    "Eli, how many white things do you see?",
)
_SYLLABLES = ("ka", "lo", "mi", "ne", "ru", "so", "ta", "vi", "zo", "be", "du", "fa")
PLACES = ("left", "right", "middle")
RESTART_UP_SECONDS = (0.8, 2.0)  # how long the server stays up between two kills (random in this range)
RESTART_DOWN_SECONDS = 0.5  # how long it stays down
LABELS = "SELECT ?label WHERE { GRAPH eligraph:lexicon { ?w a eli:Word ; skos:prefLabel ?label } }"


def robot_names(index: int) -> tuple[str, str]:
    """Two names no other robot of the run is taught: made of syllables, so they are sayable."""
    def name(n: int) -> str:
        return (_SYLLABLES[n % 12] + _SYLLABLES[(n // 12) % 12] + _SYLLABLES[(n // 144) % 12]).capitalize()

    return name(2 * index + 13), name(2 * index + 14)


def lesson_name(robot: int, lesson: int) -> str:
    """The name robot `robot` is taught in its lesson `lesson` of the restart run: unique in the run."""
    n = 1000 * robot + lesson
    return "".join(_SYLLABLES[(n // 12 ** i) % 12] for i in range(4)).capitalize()


@dataclass(frozen=True)
class RobotRun:
    """What one robot process reported: its turns' seconds and the names it acknowledged."""

    seconds: tuple[float, ...]
    memory_seconds: tuple[float, ...]
    acknowledged: tuple[str, ...]
    cpu_seconds: tuple[float, ...] = ()  # the robot process's own CPU time in each turn


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robots", default="1,4,16", help="robot counts to run, comma-separated (default 1,4,16)")
    parser.add_argument("--restarts", type=int, default=0,
                        help="then kill and restart the server this many times while the first count's robots teach")
    parser.add_argument("--seed", type=int, default=0, help="random seed for the restart run's timing")


def _robot_process(setting: str, robot: str, index: int, data: Path, until: Path | None = None) -> subprocess.Popen[bytes]:
    env = {**os.environ, "ELI_DATA_DIR": str(data / robot), "PYTHONPATH": os.pathsep.join(sys.path)}
    return subprocess.Popen([sys.executable, "-m", "eli_kg.bench.fleet", "--robot-process", setting, robot, str(index),
                             str(data / robot / "lifelog"), str(until or "")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)


def _collect(process: subprocess.Popen[bytes], robot: str) -> RobotRun:
    out, err = process.communicate(timeout=1800)
    if process.returncode != 0:
        raise RuntimeError(f"robot {robot} failed: {err.decode().strip().splitlines()[-1:]}")
    report = json.loads(out.decode().strip().splitlines()[-1])
    return RobotRun(tuple(report["seconds"]), tuple(report["memory_seconds"]), tuple(report["acknowledged"]),
                    tuple(report.get("cpu_seconds", ())))


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(share * (len(ordered) - 1))))]


def _line(label: str, runs: list[RobotRun], lost: int | None) -> str:
    seconds = [s for run in runs for s in run.seconds]
    in_memory = [s for run in runs for s in run.memory_seconds]
    tail = "" if lost is None else f"   lessons lost {lost}"
    return (f"{label:<22} turns {len(seconds):>4}   median {statistics.median(seconds) * 1000:6.0f} ms"
            f"   p99 {_percentile(seconds, 0.99) * 1000:6.0f} ms   in memory: median "
            f"{statistics.median(in_memory) * 1000:5.0f} ms, p99 {_percentile(in_memory, 0.99) * 1000:5.0f} ms{tail}")


def run(args: argparse.Namespace) -> int:
    counts = [int(n) for n in str(args.robots).split(",") if n.strip()]
    with tempfile.TemporaryDirectory(prefix="eli-bench-fleet-") as scratch:
        data = Path(scratch)
        for count in counts:
            embedded = _embedded_run(data / f"embedded-{count}", count)
            served, lost, ready, server_cpu = _server_run(data / f"server-{count}", count)
            robots = f"{count} robot{'s' if count > 1 else ''}"
            print(_line(f"embedded, {robots}", embedded, _lost_embedded(data / f"embedded-{count}", embedded)))
            print(_line(f"oxigraph, {robots}", served, lost) + f"   (server ready in {ready:.2f} s)")
            print(f"{'':<22} server/embedded: median x{_median(served) / _median(embedded):.2f}, "
                  f"p99 x{_p99(served) / _p99(embedded):.2f}")
            turns = sum(len(run.seconds) for run in served)
            server_share = "" if server_cpu is None else f" + oxigraph serve {server_cpu / turns * 1000:.0f} ms (its whole run, opens too)"
            print(f"{'':<22} CPU per turn (mean, load-independent): embedded {_cpu(embedded) * 1000:.0f} ms; "
                  f"on the server {_cpu(served) * 1000:.0f} ms{server_share}")
        if args.restarts > 0 and counts:
            _restart_run(data / "restarts", counts[0], args.restarts, random.Random(args.seed))
    return 0


def _embedded_run(data: Path, count: int) -> list[RobotRun]:
    """`count` robot processes at once, each on its own embedded store folder."""
    robots = [f"robot-{i}" for i in range(count)]
    processes = [_robot_process(str(data / robot / "store"), robot, i, data) for i, robot in enumerate(robots)]
    return [_collect(p, robot) for p, robot in zip(processes, robots)]


def _lost_embedded(data: Path, runs: list[RobotRun]) -> int:
    from eli_kg.memory import Memory

    lost = 0
    for i, run in enumerate(runs):
        with Memory.open(str(data / f"robot-{i}" / "store"), ontology=None, robot=f"robot-{i}") as memory:
            kept = {str(row["label"]) for row in memory.query(LABELS).rows}
        lost += sum(1 for name in run.acknowledged if name not in kept)
    return lost


def _server_run(data: Path, count: int) -> tuple[list[RobotRun], int, float, float | None]:
    """`count` robot processes at once on one new Oxigraph server: their runs, lessons lost,
    the seconds the server took to answer after starting, and the CPU seconds it used."""
    from eli_kg.memory import Memory
    from eli_kg.memory.oxigraph_server import OxigraphServer

    server = OxigraphServer(data / "server")
    started = time.perf_counter()
    server.start()
    ready = time.perf_counter() - started
    try:
        robots = [f"robot-{i}" for i in range(count)]
        processes = [_robot_process(server.setting, robot, i, data) for i, robot in enumerate(robots)]
        runs = [_collect(p, robot) for p, robot in zip(processes, robots)]
        with Memory.open(server.setting, ontology=None, robot="bench-reader") as memory:
            kept = {str(row["label"]) for row in memory.query(LABELS).rows}
        cpu = _process_cpu(server.process.pid) if server.process is not None else None
    finally:
        server.stop()
    return runs, sum(1 for r in runs for name in r.acknowledged if name not in kept), ready, cpu


def _process_cpu(pid: int) -> float | None:
    """User + system CPU seconds of a running process, from /proc (None where there is none)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _cpu(runs: list[RobotRun]) -> float:
    """Mean CPU seconds of a robot process per turn: what the machine must find, whatever its load."""
    cpu = [s for run in runs for s in run.cpu_seconds]
    return statistics.fmean(cpu) if cpu else 0.0


def _median(runs: list[RobotRun]) -> float:
    return statistics.median(s for run in runs for s in run.seconds)


def _p99(runs: list[RobotRun]) -> float:
    return _percentile([s for run in runs for s in run.seconds], 0.99)


def _restart_run(data: Path, count: int, restarts: int, rng: random.Random) -> None:
    """`count` robots teach until the server has been killed and restarted `restarts` times."""
    from eli_kg.memory import Memory
    from eli_kg.memory.oxigraph_server import OxigraphServer

    server = OxigraphServer(data / "server").start()
    stop_file = data / "stop"
    try:
        robots = [f"robot-{i}" for i in range(count)]
        processes = [_robot_process(server.setting, robot, i, data, stop_file) for i, robot in enumerate(robots)]
        # a robot opens its memory on a server that answers (one down at start is another test)
        while not all((data / f"ready-{robot}").exists() for robot in robots):
            if any(p.poll() is not None for p in processes):
                break  # one failed to start: _collect says why
            time.sleep(0.1)
        for _ in range(restarts):
            time.sleep(rng.uniform(*RESTART_UP_SECONDS))
            server.kill()
            time.sleep(RESTART_DOWN_SECONDS)
            server.start()
        time.sleep(RESTART_UP_SECONDS[1])
        stop_file.touch()  # each robot finishes its lesson, asks once more (sending its journal) and stops
        runs = [_collect(p, robot) for p, robot in zip(processes, robots)]
        with Memory.open(server.setting, ontology=None, robot="bench-reader") as memory:
            kept = {str(row["label"]) for row in memory.query(LABELS).rows}
    finally:
        server.stop()
    taught = [name for run in runs for name in run.acknowledged]
    lost = sum(1 for name in taught if name not in kept)
    print(_line(f"oxigraph, {count} robot{'s' if count > 1 else ''}, {restarts} kills", runs, None)
          + f"   lessons acknowledged {len(taught)}, lost {lost}")


def _robot_main(setting: str, robot: str, index: int, lifelog: Path, until: Path | None = None) -> None:
    """One robot: the script on fig19 (or, with `until`, lessons until that file exists, then one
    question); prints one JSON line, its turn seconds and acknowledged names."""
    from eli_kg.clock import FixedClock
    from eli_kg.dialog.session import Session
    from eli_kg.memory import Memory
    from eli_kg.supervisor.local import open_supervisor

    first, second = robot_names(index)
    lifelog.mkdir(parents=True, exist_ok=True)
    seconds, memory_seconds, cpu_seconds, acknowledged = [], [], [], []
    with Memory.open(setting, robot=robot) as memory:
        spent = _time_memory_calls(memory)
        session = Session.open("fig19", memory, FixedClock(), open_supervisor(None, lifelog))
        if until is not None:
            (until.parent / f"ready-{robot}").touch()
        try:
            for text, names in _lines(index, until):
                spent[0] = 0.0
                began, began_cpu = time.perf_counter(), time.process_time()
                record = session.say(text)
                seconds.append(time.perf_counter() - began)
                cpu_seconds.append(time.process_time() - began_cpu)
                memory_seconds.append(spent[0])
                acknowledged += [name for name in names if record.say == f"Okay. This is {name}."]
        finally:
            session.close()
    print(json.dumps({"seconds": seconds, "memory_seconds": memory_seconds, "cpu_seconds": cpu_seconds,
                      "acknowledged": acknowledged}))


def _lines(index: int, until: Path | None) -> Iterator[tuple[str, tuple[str, ...]]]:
    """What robot `index` says, each line with the names it teaches."""
    if until is None:
        first, second = robot_names(index)
        for line in SCRIPT:
            yield line.format(first=first, second=second), (first, second)
        return
    lesson = 0
    while not until.exists():
        name = lesson_name(index, lesson)
        yield f"Eli, the object on the {PLACES[lesson % len(PLACES)]} is called {name}.", (name,)
        lesson += 1
    yield "Eli, what is the object on the left?", ()


def _time_memory_calls(memory: Any) -> list[float]:
    """Wrap this Memory's calls so their seconds add up in the returned one-item list."""
    spent = [0.0]
    for name in ("query", "add", "remove", "replace_graph", "count", "update"):
        call = getattr(memory, name)

        def timed(*args: Any, _call: Any = call, **kwargs: Any) -> Any:
            began = time.perf_counter()
            try:
                return _call(*args, **kwargs)
            finally:
                spent[0] += time.perf_counter() - began

        setattr(memory, name, timed)
    return spent


if __name__ == "__main__" and len(sys.argv) == 7 and sys.argv[1] == "--robot-process":
    _robot_main(sys.argv[2], sys.argv[3], int(sys.argv[4]), Path(sys.argv[5]), Path(sys.argv[6]) if sys.argv[6] else None)
