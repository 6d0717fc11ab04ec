"""The patient's lifelog: every dose given, appended durably as N-Triples (Fig. 19).

Each dose is one block of lines written with a single write, then flushed and
fsync'ed before the supervisor acknowledges it. Reading skips (and reports) a torn
last line or an incomplete block left by a crash; earlier events are never lost.

In memory the events are also indexed by (patient, most specific drug class), each
list in log order (time, then order of logging), so vetting finds "the latest dose of
each class at or before T" by bisection instead of scanning every dose ever given.
"""

from __future__ import annotations

import bisect
import os
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import pyoxigraph as ox
import rdflib

from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.protocol import parse_time
from eli_kg.vocab import DOSE_EVENT_NS, ELI

LIFELOG_FILE = "doses.nt"
PROV_AT_TIME = "http://www.w3.org/ns/prov#atTime"
RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
XSD_DATETIME = "http://www.w3.org/2001/XMLSchema#dateTime"
DOSE_EVENT, PATIENT, DRUG, DRUG_CLASS, GIVEN_BY = (str(t) for t in (ELI.DoseEvent, ELI.patient, ELI.drug, ELI.drugClass, ELI.givenBy))


@dataclass(frozen=True)
class DoseEvent:
    """One dose handed over: the patient's IRI, the drug as named, its class IRI, when, which robot."""

    iri: str
    patient: str
    drug: str
    drug_class: str
    time: datetime
    robot: str


@dataclass(frozen=True)
class SkippedLine:
    """A line that could not be used (torn by a crash, or part of an incomplete event)."""

    file: Path
    line: int
    text: str


@dataclass(frozen=True)
class LifelogReading:
    """Everything read back from a lifelog folder: the events and what had to be skipped."""

    events: tuple[DoseEvent, ...]
    skipped: tuple[SkippedLine, ...]
    ntriples: str


def _event_triples(event: DoseEvent) -> list[ox.Triple]:
    node = ox.NamedNode(event.iri)
    return [
        ox.Triple(node, ox.NamedNode(RDF_TYPE), ox.NamedNode(DOSE_EVENT)),
        ox.Triple(node, ox.NamedNode(PATIENT), ox.NamedNode(event.patient)),
        ox.Triple(node, ox.NamedNode(DRUG), ox.Literal(event.drug)),
        ox.Triple(node, ox.NamedNode(DRUG_CLASS), ox.NamedNode(event.drug_class)),
        ox.Triple(node, ox.NamedNode(PROV_AT_TIME), ox.Literal(event.time.astimezone(timezone.utc).isoformat(), datatype=ox.NamedNode(XSD_DATETIME))),
        ox.Triple(node, ox.NamedNode(GIVEN_BY), ox.Literal(event.robot)),
    ]


def new_event_iri() -> str:
    """A fresh, globally unique IRI for a dose event."""
    return DOSE_EVENT_NS + uuid.uuid4().hex


def read_lifelog(directory: Path) -> LifelogReading:
    """Read every complete dose event in a folder; torn or incomplete lines are reported."""
    good: list[str] = []
    skipped: list[SkippedLine] = []
    fields: dict[str, dict[str, ox.NamedNode | ox.BlankNode | ox.Literal]] = {}
    lines_of: dict[str, list[tuple[int, str]]] = {}
    path = Path(directory) / LIFELOG_FILE
    if not path.exists():
        return LifelogReading((), (), "")
    raw = path.read_bytes()
    for number, chunk in enumerate(raw.split(b"\n"), start=1):
        if not chunk.strip():
            continue
        try:
            text = chunk.decode("utf-8")
            (quad,) = list(ox.parse(chunk + b"\n", format=ox.RdfFormat.N_TRIPLES))
            if isinstance(quad.object, ox.Triple):
                raise ValueError("a quoted triple is no field of a dose event")
        except (SyntaxError, ValueError, UnicodeError):
            skipped.append(SkippedLine(path, number, chunk.decode("utf-8", "replace")[:200]))
            continue
        key = quad.subject.value
        fields.setdefault(key, {})[quad.predicate.value] = quad.object
        lines_of.setdefault(key, []).append((number, text))
    events: list[DoseEvent] = []
    needed = (PATIENT, DRUG, DRUG_CLASS, PROV_AT_TIME, GIVEN_BY)
    for key, props in fields.items():
        complete = props.get(RDF_TYPE) == ox.NamedNode(DOSE_EVENT) and all(p in props for p in needed)
        try:
            time = parse_time(props[PROV_AT_TIME].value) if complete else None
        except ValueError:
            time = None
        if time is None:
            skipped.extend(SkippedLine(path, n, t[:200]) for n, t in lines_of[key])
            continue
        good.extend(t for _n, t in lines_of[key])
        events.append(DoseEvent(
            iri=key,
            patient=props[PATIENT].value,
            drug=props[DRUG].value,
            drug_class=props[DRUG_CLASS].value,
            time=time,
            robot=props[GIVEN_BY].value,
        ))
    events.sort(key=lambda e: e.time)
    return LifelogReading(tuple(events), tuple(sorted(skipped, key=lambda s: s.line)), "\n".join(good) + ("\n" if good else ""))


def load_lifelog(directory: Path) -> rdflib.Graph:
    """The lifelog folder as an rdflib Graph (complete events only), for `eli sparql`."""
    graph = rdflib.Graph()
    graph.bind("eli", str(ELI))
    graph.bind("prov", "http://www.w3.org/ns/prov#")
    reading = read_lifelog(directory)
    if reading.ntriples:
        graph.parse(data=reading.ntriples, format="nt")
    return graph


@dataclass
class _ClassDoses:
    """One patient's doses of one (most specific) drug class, in log order: time, then logging order."""

    times: list[datetime]
    events: list[DoseEvent]
    orders: list[int]  # position in the whole log's order, to merge classes as a full scan would

    def add(self, event: DoseEvent, order: int) -> None:
        at = bisect.bisect_right(self.times, event.time)  # after equal times: logged later, later in order
        self.times.insert(at, event.time)
        self.events.insert(at, event)
        self.orders.insert(at, order)

    def latest(self, time: datetime) -> tuple[int, DoseEvent] | None:
        at = bisect.bisect_right(self.times, time)
        return (self.orders[at - 1], self.events[at - 1]) if at else None


class Lifelog:
    """An append-only, fsync'ed dose log in one folder; one writer (the supervisor)."""

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.path = self.directory / LIFELOG_FILE
        reading = read_lifelog(self.directory)
        self.events: list[DoseEvent] = []
        self._by_class: dict[str, dict[str, _ClassDoses]] = {}  # patient IRI -> class IRI -> doses
        self._logged = 0
        for event in reading.events:
            self._remember(event)
        self.skipped: tuple[SkippedLine, ...] = reading.skipped
        existed = self.path.exists()
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o600)
        if not existed:
            dir_fd = os.open(self.directory, os.O_RDONLY)
            try:
                os.fsync(dir_fd)
            finally:
                os.close(dir_fd)
        elif self.path.stat().st_size and not self.path.read_bytes().endswith(b"\n"):
            self._write(b"\n")  # seal a torn last line so the next block starts clean

    def _write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            written = os.write(self._fd, view)
            view = view[written:]
        os.fsync(self._fd)

    def append(self, event: DoseEvent) -> None:
        """Write one event as a single block and fsync it; returns only once it is on disk."""
        body = ox.serialize(_event_triples(event), format=ox.RdfFormat.N_TRIPLES)
        self._write(body or b"")
        self._remember(event)

    def append_all(self, events: Sequence[DoseEvent]) -> None:
        """Write many events as one block with one fsync (an imported history, a benchmark's)."""
        body = ox.serialize([t for event in events for t in _event_triples(event)], format=ox.RdfFormat.N_TRIPLES)
        self._write(body or b"")
        for event in events:
            self._remember(event)

    def _remember(self, event: DoseEvent) -> None:
        bisect.insort_right(self.events, event, key=lambda e: e.time)  # as a stable sort by time would place it
        doses = self._by_class.setdefault(event.patient, {}).setdefault(event.drug_class, _ClassDoses([], [], []))
        # Orders only grow and an event logged later goes after equal-time ones, so sorting
        # by (time, order) gives the order of self.events.
        doses.add(event, self._logged)
        self._logged += 1

    def doses_for(self, patient: str) -> tuple[DoseEvent, ...]:
        """The patient's doses, oldest first (the patient named as robots name them)."""
        wanted = patient_iri(patient)
        return tuple(e for e in self.events if e.patient == wanted)

    def latest_doses(self, patient: str, time: datetime) -> tuple[DoseEvent, ...]:
        """For each drug class the patient was given, the latest dose at or before `time`, in log order.

        Per ancestor class, the last of these (in this order) is the last such dose a full
        scan of doses_for(patient) would find: the latest dose of an ancestor is the latest
        of some specific class, and this order is the log's."""
        classes = self._by_class.get(patient_iri(patient), {})
        found = [hit for doses in classes.values() if (hit := doses.latest(time)) is not None]
        return tuple(event for _order, event in sorted(found, key=lambda hit: (hit[1].time, hit[0])))

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
