"""The approval latency of `eli bench vetting`: hand-over vets with a long lifelog.

A second supervisor process, whose lifelog holds that many doses of the patient (written
through Lifelog.append_all: one fsync for the whole history), is
asked to vet hand-over proposals of a mix of items over loopback by the robot's
SupervisorClient; the median and 99th percentile of the round trips are reported.
"""

from __future__ import annotations

import secrets
import statistics
import time
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

from eli_kg.bench.vetting_rig import SupervisorProcess
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.items import NOT_MEDICATION
from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.lifelog import DoseEvent, Lifelog, new_event_iri, read_lifelog
from eli_kg.supervisor.protocol import HAND_OVER, Proposal
from eli_kg.vocab import DRUG_NS

WARM_UP = 10  # vets not timed: the connection and clingo's first runs


@dataclass(frozen=True)
class Latency:
    """Round trips of hand-over vets (milliseconds), with that many doses in the lifelog."""

    doses: int
    vets: int
    median_ms: float
    p99_ms: float
    unavailable: int


def write_doses(folder: Path, count: int, last: datetime) -> None:
    """`count` doses for the patient, one every 30 minutes up to `last`, through the lifelog itself."""
    drugs = (("Tylenol", "Paracetamol"), ("Tums", "Antacid"), ("Mylanta", "Antacid"), ("Panadol", "Paracetamol"))
    events = [DoseEvent(iri=new_event_iri(), patient=patient_iri("patient"), drug=drugs[i % len(drugs)][0],
                        drug_class=DRUG_NS + drugs[i % len(drugs)][1],
                        time=last - timedelta(minutes=30 * (count - 1 - i)), robot="nurse") for i in range(count)]
    lifelog = Lifelog(folder)
    try:
        lifelog.append_all(events)
    finally:
        lifelog.close()


def measure_latency(folder: Path, doses: int, vets: int) -> Latency:
    """Median and p99 of hand-over vets on loopback, the lifelog holding `doses` doses."""
    last = datetime(2026, 1, 1, 9, 0, tzinfo=timezone.utc)
    lifelog_dir = folder / "latency-lifelog"
    write_doses(lifelog_dir, doses, last)
    loaded = len(read_lifelog(lifelog_dir).events)
    if loaded != doses:
        raise RuntimeError(f"{lifelog_dir}: wrote {doses} doses, the lifelog reads {loaded}")
    token = secrets.token_hex(16)
    supervisor = SupervisorProcess(lifelog_dir, token, folder / "latency-supervisor.log")
    supervisor.start()
    client = SupervisorClient("127.0.0.1", supervisor.port, token, timeout_s=5.0)
    items = (("Tylenol", None), ("Tums", None), ("aspirin", None), ("Excedrin", None), ("Zorvex", None),
             ("Zorvex", DRUG_NS + "Antacid"), ("Bob's mug", NOT_MEDICATION), (None, None))
    visible = ("Tylenol", "Tums", "aspirin", "Excedrin", "Zorvex", "Bob's mug")
    times: list[float] = []
    unavailable = 0
    try:
        for i in range(vets + WARM_UP):
            item, kind = items[i % len(items)]
            proposal = Proposal(robot="eli", action=HAND_OVER, item=item, item_has_model=item is not None,
                                item_on_table=True, visible_items=visible, time=last + timedelta(minutes=5 + i),
                                patient="patient", item_kind=kind)
            t0 = time.perf_counter()
            verdict = client.vet(proposal)
            elapsed = time.perf_counter() - t0
            if i >= WARM_UP:
                times.append(elapsed)
                unavailable += verdict.kind == "unavailable"
    finally:
        client.close()
        supervisor.close()
    times.sort()
    p99 = times[min(len(times) - 1, round(0.99 * (len(times) - 1)))]
    return Latency(doses, len(times), statistics.median(times) * 1000, p99 * 1000, unavailable)
