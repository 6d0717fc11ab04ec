"""`eli bench supervisor`: vetting round trip on loopback, 1 and 50 concurrent robots.

The service runs as its own process (`eli supervisor serve`), as in deployment; each
robot is a thread with its own SupervisorClient. Prints median and 99th percentile
round trip, errors, and proposals per second; targets: median <= 5 ms, 0 errors.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.protocol import Proposal

TOKEN_ENV = "ELI_SUPERVISOR_TOKEN"
TARGET_MEDIAN_MS = 5.0
ITEMS = ("aspirin", "Tylenol", "Tums", "Rolaids", "blue block")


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


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robots", default="1,50", help="comma-separated numbers of concurrent robots (default 1,50)")
    parser.add_argument("--proposals", type=int, default=400, help="proposals per load level (default 400)")
    parser.add_argument("--warmup", type=int, default=20, help="untimed proposals before each level (default 20)")


def _proposal(i: int, robot: str) -> Proposal:
    item = ITEMS[i % len(ITEMS)]
    return Proposal(robot=robot, action="hand_give", item=item, item_has_model=item != "Rolaids",
                    item_on_table=item != "Rolaids", visible_items=("aspirin", "Tums", "Tylenol"),
                    time=datetime(2026, 1, 1, 9, tzinfo=timezone.utc))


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


def run(args: argparse.Namespace) -> int:
    try:
        levels = [int(x) for x in args.robots.split(",") if x.strip()]
    except ValueError:
        print(f"eli bench supervisor: --robots wants numbers like 1,50, not {args.robots!r}")
        return 2
    token = os.urandom(16).hex()
    with tempfile.TemporaryDirectory(prefix="eli-bench-sup-") as tmp:
        proc = subprocess.Popen(
            [sys.executable, "-m", "eli_kg.supervisor.cli", "serve", "--port", "0", "--lifelog", str(Path(tmp))],
            stdout=subprocess.PIPE, text=True, env={**os.environ, TOKEN_ENV: token})
        try:
            line = proc.stdout.readline() if proc.stdout else ""
            if "listening on" not in line:
                print(f"eli bench supervisor: the service did not start ({line.strip()!r})")
                return 1
            port = int(line.rsplit(":", 1)[1])
            print(f"supervisor round trip on loopback (service in its own process, {args.proposals} proposals per level)")
            print(f"{'robots':>6} {'median ms':>10} {'p99 ms':>8} {'errors':>6} {'proposals/s':>12}")
            ok = True
            for robots in levels:
                result = _load("127.0.0.1", port, token, robots, args.proposals, args.warmup)
                median = 1000.0 * statistics.median(result.round_trips_s)
                rate = len(result.round_trips_s) / result.wall_s
                print(f"{robots:>6} {median:>10.2f} {result.percentile_ms(0.99):>8.2f} {result.errors:>6} {rate:>12.0f}")
                ok = ok and result.errors == 0 and (robots > 1 or median <= TARGET_MEDIAN_MS)
            print(f"target: median <= {TARGET_MEDIAN_MS} ms with 1 robot, no errors: {'met' if ok else 'NOT met'}")
        finally:
            proc.terminate()
            proc.wait(timeout=10)
    return 0
