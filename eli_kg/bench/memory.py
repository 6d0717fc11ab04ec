"""`eli bench memory`: "when did patient P last take drug D" on lifelog-shaped data.

Dose events (type, patient, drug, time, robot: five triples each) at 10^3..10^6 triples go
into the embedded store and rdflib's in-memory store through the same Memory API; the table
gives the median query time of each and their ratio, then the time from process start to
the first answered query (rdflib's first SPARQL parse costs seconds; Oxigraph's does not).
"""

from __future__ import annotations

import argparse
import random
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.memory import GraphName, Memory
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import DOSE_EVENT_NS, ELI, PATIENT_NS

LAST_DOSE = read_query(__file__, "last_dose")
DRUGS = ("aspirin", "tylenol", "tums", "advil", "aleve", "maalox", "rolaids", "panadol", "motrin", "bayer")
TRIPLES_PER_EVENT = 5
START = datetime(2020, 1, 1, tzinfo=timezone.utc)


@dataclass(frozen=True)
class Lifelog:
    """Generated dose events as triples, and the question asked of them."""

    triples: list[tuple[URIRef, URIRef, URIRef | Literal]]
    patient: URIRef
    drug: Literal


@dataclass(frozen=True)
class SizeResult:
    """One row of the table: load seconds and median query milliseconds on each store."""

    triples: int
    load_embedded_s: float
    load_rdflib_s: float
    query_embedded_ms: float
    query_rdflib_ms: float
    answer: str

    @property
    def ratio(self) -> float:
        return self.query_rdflib_ms / self.query_embedded_ms if self.query_embedded_ms else float("inf")


def lifelog(n_triples: int, patients: int, seed: int = 7) -> Lifelog:
    """About n_triples of dose events: random patient and drug, one event every 7 minutes."""
    rng = random.Random(seed)
    people = [URIRef(f"{PATIENT_NS}p{i}") for i in range(patients)]
    drugs = [Literal(d) for d in DRUGS]
    robot = Literal("eli-1")
    triples: list[tuple[URIRef, URIRef, URIRef | Literal]] = []
    for i in range(max(1, n_triples // TRIPLES_PER_EVENT)):
        event = URIRef(f"{DOSE_EVENT_NS}{i}")
        when = Literal((START + timedelta(minutes=7 * i)).strftime("%Y-%m-%dT%H:%M:%SZ"), datatype=XSD.dateTime)
        triples += [(event, RDF.type, ELI.DoseEvent), (event, ELI.patient, rng.choice(people)),
                    (event, ELI.drug, rng.choice(drugs)), (event, PROV.atTime, when), (event, ELI.givenBy, robot)]
    return Lifelog(triples, people[0], drugs[0])


def median_ms(memory: Memory, log: Lifelog, repeats: int, budget_s: float) -> tuple[float, str]:
    """Median milliseconds of the last-dose query over `repeats` runs (fewer if over budget, at least 3)."""
    bindings = {"patient": log.patient, "drug": log.drug}
    answer = memory.query(LAST_DOSE, bindings)  # warm-up: parse caches, page cache
    times: list[float] = []
    started = time.perf_counter()
    while len(times) < repeats and (len(times) < 3 or time.perf_counter() - started < budget_s):
        t0 = time.perf_counter()
        answer = memory.query(LAST_DOSE, bindings)
        times.append((time.perf_counter() - t0) * 1000)
    return statistics.median(times), str(answer.rows[0]["t"]) if answer.rows else "none"


def measure_size(n: int, patients: int, repeats: int, budget_s: float, folder: Path) -> SizeResult:
    log = lifelog(n, patients)
    loads, queries, answers = [], [], []
    for setting in (str(folder / f"store-{n}"), "memory:"):
        with Memory.open(setting, ontology=None) as memory:
            t0 = time.perf_counter()
            memory.add(GraphName.LIFELOG, log.triples)
            loads.append(time.perf_counter() - t0)
            ms, answer = median_ms(memory, log, repeats, budget_s)
            queries.append(ms)
            answers.append(answer)
    if answers[0] != answers[1]:
        raise RuntimeError(f"the stores disagree at {n} triples: {answers[0]} vs {answers[1]}")
    return SizeResult(len(log.triples), loads[0], loads[1], queries[0], queries[1], answers[0])


_FIRST_QUERY = """
import sys, time
from rdflib import Literal, URIRef
from eli_kg.bench.memory import LAST_DOSE, PATIENT_NS
from eli_kg.memory import GraphName, Memory
setting = sys.argv[1]
memory = Memory.open(setting)
if setting == "memory:":
    from eli_kg.bench.memory import lifelog
    memory.add(GraphName.LIFELOG, lifelog(1000, 10).triples)
answer = memory.query(LAST_DOSE, {"patient": URIRef(PATIENT_NS + "p0"), "drug": Literal("aspirin")})
print(answer.rows[0]["t"] if answer.rows else "none", flush=True)
"""


def first_query_s(setting: str) -> float:
    """Seconds from starting a fresh Python process to its first answered query (ontology loaded)."""
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", _FIRST_QUERY, setting], capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError(f"first-query process failed: {done.stderr.strip().splitlines()[-1:]}")
    return elapsed


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sizes", default="1000,10000,100000,1000000",
                        help="comma-separated triple counts (default 10^3..10^6; e.g. --sizes 1000,10000)")
    parser.add_argument("--patients", type=int, default=1000, help="distinct patients in the lifelog")
    parser.add_argument("--repeats", type=int, default=31, help="query runs per store and size (median)")
    parser.add_argument("--budget", type=float, default=10.0, help="seconds at most per store and size for repeats")


def run(args: argparse.Namespace) -> int:
    try:
        sizes = [int(s.replace("_", "")) for s in args.sizes.split(",") if s.strip()]
    except ValueError:
        print(f"eli bench memory: --sizes takes numbers separated by commas, not {args.sizes!r}", file=sys.stderr)
        return 2
    if not sizes or min(sizes) < TRIPLES_PER_EVENT or args.patients < 1 or args.repeats < 1:
        print("eli bench memory: sizes must be at least 5 triples; patients and repeats at least 1", file=sys.stderr)
        return 2
    print(f"last-dose query, {args.patients} patients, {len(DRUGS)} drugs; median of up to {args.repeats} runs")
    print(f"{'triples':>9} | {'load emb s':>10} | {'load rdflib s':>13} | {'embedded ms':>11} | "
          f"{'rdflib ms':>10} | {'ratio':>7}")
    with tempfile.TemporaryDirectory(prefix="eli-bench-memory-") as tmp:
        folder = Path(tmp)
        for n in sizes:
            r = measure_size(n, args.patients, args.repeats, args.budget, folder)
            print(f"{r.triples:>9} | {r.load_embedded_s:>10.2f} | {r.load_rdflib_s:>13.2f} | "
                  f"{r.query_embedded_ms:>11.3f} | {r.query_rdflib_ms:>10.2f} | {r.ratio:>6.0f}x", flush=True)
        embedded = str(folder / f"store-{sizes[-1]}")
        print(f"start to first answered query: embedded ({sizes[-1]} triples) {first_query_s(embedded):.2f} s, "
              f"rdflib in-memory (1000 triples) {first_query_s('memory:'):.2f} s")
    return 0
