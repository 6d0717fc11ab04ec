"""`eli bench supervisor`: vetting round trip on loopback, with a long lifelog and under a flood.

The service runs as its own process (`eli supervisor serve`), as in deployment, over a
lifelog already holding --doses doses of the patient (20,000 by default: years of care);
each robot is a thread with its own SupervisorClient. Prints median and 99th percentile
round trip, errors and proposals per second for 1 and 50 concurrent robots. Then a
flood process opens --flood idle connections without a token and reopens each one the
service closes (the lock-out attack of issue 15); meanwhile one robot that had already
connected keeps vetting, and fresh robots connect and vet one proposal each.
Targets: median <= 2 ms with 1 robot, and no errors, also under the flood.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import resource
import selectors
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

from eli_kg.commands import CommandTable
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.knowledge import Knowledge, patient_iri
from eli_kg.supervisor.lifelog import DoseEvent, Lifelog, new_event_iri
from eli_kg.supervisor.protocol import Proposal
from eli_kg.vocab import DRUG_NS

TOKEN_ENV = "ELI_SUPERVISOR_TOKEN"
TARGET_MEDIAN_MS = 2.0
ITEMS = ("aspirin", "Tylenol", "Tums", "Rolaids", "blue block")
HISTORY_DRUGS = ("Tylenol", "Panadol", "Tums", "Rolaids", "Maalox")
PROPOSAL_TIME = datetime(2026, 1, 1, 9, tzinfo=timezone.utc)
GIVING = CommandTable.load().giving.name  # every proposal asks to hand the item over


@dataclass(frozen=True)
class RunResult:
    """One load level: how many robots, every round trip in seconds, and the failures."""

    robots: int
    round_trips_s: tuple[float, ...]
    errors: int
    wall_s: float

    def percentile_ms(self, q: float) -> float:
        ordered = sorted(self.round_trips_s)
        return 1000.0 * ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")

    def median_ms(self) -> float:
        return 1000.0 * statistics.median(self.round_trips_s) if self.round_trips_s else float("nan")


@dataclass(frozen=True)
class FloodReport:
    """What the flood process saw: connections it opened and how many the service closed."""

    opened: int
    closed_by_service: int
    open_at_end: int
    seconds: float


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robots", default="1,50", help="comma-separated numbers of concurrent robots (default 1,50)")
    parser.add_argument("--proposals", type=int, default=400, help="proposals per load level (default 400)")
    parser.add_argument("--warmup", type=int, default=20, help="untimed proposals before each level (default 20)")
    parser.add_argument("--doses", type=int, default=20000, help="doses in the patient's lifelog (default 20000)")
    parser.add_argument("--flood", type=int, default=1024,
                        help="idle connections without a token held open during the flood run; 0 skips it (default 1024)")
    parser.add_argument("--fresh", type=int, default=100, help="robots that connect afresh during the flood (default 100)")


def _proposal(i: int, robot: str) -> Proposal:
    item = ITEMS[i % len(ITEMS)]
    return Proposal(robot=robot, action=GIVING, item=item, item_has_model=item != "Rolaids",
                    item_on_table=item != "Rolaids", visible_items=("aspirin", "Tums", "Tylenol"), time=PROPOSAL_TIME)


def _write_history(directory: Path, doses: int) -> None:
    """`doses` doses of the patient, one every 30 minutes up to 5 hours before the proposals."""
    taxonomy = Knowledge.load().taxonomy
    events = []
    for i in range(doses):
        drug = HISTORY_DRUGS[i % len(HISTORY_DRUGS)]
        entry = taxonomy.lookup(drug)
        assert entry is not None, f"{drug} is not in the taxonomy"
        events.append(DoseEvent(iri=new_event_iri(), patient=patient_iri("patient"), drug=drug,
                                drug_class=DRUG_NS + entry.most_specific,
                                time=PROPOSAL_TIME - timedelta(hours=5, minutes=30 * (doses - i)), robot="history"))
    log = Lifelog(directory)
    try:
        log.append_all(events)
    finally:
        log.close()


def _load(host: str, port: int, token: str, robots: int, proposals: int, warmup: int) -> RunResult:
    per_robot = max(1, proposals // robots)
    samples: list[list[float]] = [[] for _ in range(robots)]
    errors = [0] * robots
    start = threading.Barrier(robots + 1)

    def robot(k: int) -> None:
        client = SupervisorClient(host, port, token, timeout_s=5.0)
        for i in range(max(1, warmup // robots)):
            client.vet(_proposal(i, f"r{k}"))
        start.wait()
        for i in range(per_robot):
            t0 = time.perf_counter()
            verdict = client.vet(_proposal(i + k, f"r{k}"))
            samples[k].append(time.perf_counter() - t0)
            errors[k] += verdict.kind == "unavailable"
        client.close()

    threads = [threading.Thread(target=robot, args=(k,)) for k in range(robots)]
    for t in threads:
        t.start()
    start.wait()
    t0 = time.perf_counter()
    for t in threads:
        t.join()
    wall = time.perf_counter() - t0
    return RunResult(robots, tuple(s for per in samples for s in per), sum(errors), wall)


def _flood(host: str, port: int, size: int, ready: multiprocessing.synchronize.Event,
           stop: multiprocessing.synchronize.Event, report: multiprocessing.Queue[FloodReport]) -> None:
    """In its own process: hold `size` idle connections without a token, reopening each one closed."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft != resource.RLIM_INFINITY and soft < size + 64:
        resource.setrlimit(resource.RLIMIT_NOFILE, (size + 64 if hard == resource.RLIM_INFINITY else min(size + 64, hard), hard))
    selector = selectors.DefaultSelector()
    opened = closed = 0

    def open_one() -> None:
        nonlocal opened
        try:
            sock = socket.create_connection((host, port), timeout=5)
        except OSError:
            return
        selector.register(sock, selectors.EVENT_READ)
        opened += 1

    t0 = time.perf_counter()
    for _ in range(size):
        open_one()
    ready.set()
    while not stop.is_set():
        for key, _events in selector.select(0.01):  # readable: the service closed it
            selector.unregister(key.fileobj)
            assert isinstance(key.fileobj, socket.socket)  # only sockets are registered
            key.fileobj.close()
            closed += 1
            open_one()
    report.put(FloodReport(opened, closed, len(selector.get_map()), time.perf_counter() - t0))
    for key in list(selector.get_map().values()):
        assert isinstance(key.fileobj, socket.socket)
        key.fileobj.close()


def _under_flood(host: str, port: int, token: str, size: int, proposals: int, fresh: int) -> tuple[RunResult, RunResult, FloodReport]:
    """An authenticated robot's round trips and fresh robots' first verdicts while the flood runs."""
    spawn = multiprocessing.get_context("spawn")
    ready, stop, report = spawn.Event(), spawn.Event(), spawn.Queue()
    robot = SupervisorClient(host, port, token)  # the default 1 s timeout: what a robot waits
    for i in range(20):
        robot.vet(_proposal(i, "steady"))
    flood = spawn.Process(target=_flood, args=(host, port, size, ready, stop, report), daemon=True)
    flood.start()
    try:
        ready.wait(timeout=60)
        steady, steady_errors = [], 0
        t_start = time.perf_counter()
        for i in range(proposals):
            t0 = time.perf_counter()
            steady_errors += robot.vet(_proposal(i, "steady")).kind == "unavailable"
            steady.append(time.perf_counter() - t0)
        steady_wall = time.perf_counter() - t_start
        firsts, first_errors = [], 0
        t_start = time.perf_counter()
        for i in range(fresh):
            newcomer = SupervisorClient(host, port, token)
            t0 = time.perf_counter()
            first_errors += newcomer.vet(_proposal(i, f"fresh{i}")).kind == "unavailable"
            firsts.append(time.perf_counter() - t0)
            newcomer.close()
        fresh_wall = time.perf_counter() - t_start
    finally:
        stop.set()
        robot.close()
    seen = report.get(timeout=30)
    flood.join(timeout=30)
    return (RunResult(1, tuple(steady), steady_errors, steady_wall), RunResult(1, tuple(firsts), first_errors, fresh_wall), seen)


def run(args: argparse.Namespace) -> int:
    try:
        levels = [int(x) for x in args.robots.split(",") if x.strip()]
    except ValueError:
        print(f"eli bench supervisor: --robots wants numbers like 1,50, not {args.robots!r}")
        return 2
    token = os.urandom(16).hex()
    with tempfile.TemporaryDirectory(prefix="eli-bench-sup-") as tmp:
        if args.doses > 0:
            _write_history(Path(tmp), args.doses)
        proc = subprocess.Popen(
            [sys.executable, "-m", "eli_kg.supervisor.cli", "serve", "--port", "0", "--lifelog", str(Path(tmp))],
            stdout=subprocess.PIPE, text=True, env={**os.environ, TOKEN_ENV: token})
        try:
            line = proc.stdout.readline() if proc.stdout else ""
            if "listening on" not in line:
                print(f"eli bench supervisor: the service did not start ({line.strip()!r})")
                return 1
            port = int(line.rsplit(":", 1)[1])
            print(f"supervisor round trip on loopback (service in its own process, {args.doses} doses in the lifelog, "
                  f"{args.proposals} proposals per level)")
            print(f"{'robots':>6} {'median ms':>10} {'p99 ms':>8} {'errors':>6} {'proposals/s':>12}")
            ok = True
            for robots in levels:
                result = _load("127.0.0.1", port, token, robots, args.proposals, args.warmup)
                rate = len(result.round_trips_s) / result.wall_s
                print(f"{robots:>6} {result.median_ms():>10.2f} {result.percentile_ms(0.99):>8.2f} {result.errors:>6} {rate:>12.0f}")
                ok = ok and result.errors == 0 and (robots > 1 or result.median_ms() <= TARGET_MEDIAN_MS)
            if args.flood > 0:
                steady, firsts, seen = _under_flood("127.0.0.1", port, token, args.flood, args.proposals, args.fresh)
                print(f"under a flood of {args.flood} idle connections without a token, each reopened when closed "
                      f"(client timeout 1 s):")
                print(f"{'robot':>22} {'median ms':>10} {'p99 ms':>8} {'max ms':>8} {'errors':>6}")
                for name, result in (("already connected", steady), ("connecting afresh", firsts)):
                    print(f"{name:>22} {result.median_ms():>10.2f} {result.percentile_ms(0.99):>8.2f} "
                          f"{result.percentile_ms(1.0):>8.2f} {result.errors:>6}")
                print(f"flood: opened {seen.opened} connections in {seen.seconds:.1f} s, the service closed "
                      f"{seen.closed_by_service}; {seen.open_at_end} open at the end")
                ok = ok and steady.errors == 0 and firsts.errors == 0
            print(f"target: median <= {TARGET_MEDIAN_MS} ms with 1 robot, no errors: {'met' if ok else 'NOT met'}")
        finally:
            proc.terminate()
            proc.wait(timeout=10)
    return 0
