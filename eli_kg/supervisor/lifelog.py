"""The patient's lifelog: every dose given, appended durably as N-Triples (Fig. 19).

Each dose is one block of lines written with a single write, then flushed and
fsync'ed before the supervisor acknowledges it. Reading skips (and reports) a torn
last line or an incomplete block left by a crash; earlier events are never lost.
"""

from __future__ import annotations

import os
import uuid
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from urllib.parse import quote

import pyoxigraph as ox
import rdflib

from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.protocol import parse_time

LIFELOG_FILE = "doses.nt"
ELI = "https://w3id.org/eli-kg/ns#"
PROV_AT_TIME = "http://www.w3.org/ns/prov#atTime"
RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
RDFS_LABEL = "http://www.w3.org/2000/01/rdf-schema#label"
XSD_DATETIME = "http://www.w3.org/2001/XMLSchema#dateTime"
EVENT_NS = "https://w3id.org/eli-kg/lifelog/dose/"
ROBOT_NS = "https://w3id.org/eli-kg/robot/"


@dataclass(frozen=True)
class DoseEvent:
    """One dose handed over: patient, drug, class and robot as IRIs; the name as given."""

    iri: str
    patient: str
    drug_name: str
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
        ox.Triple(node, ox.NamedNode(RDF_TYPE), ox.NamedNode(ELI + "DoseEvent")),
        ox.Triple(node, ox.NamedNode(ELI + "patient"), ox.NamedNode(event.patient)),
        ox.Triple(node, ox.NamedNode(ELI + "drug"), ox.NamedNode(event.drug)),
        ox.Triple(node, ox.NamedNode(ELI + "drugClass"), ox.NamedNode(event.drug_class)),
        ox.Triple(node, ox.NamedNode(RDFS_LABEL), ox.Literal(event.drug_name)),
        ox.Triple(node, ox.NamedNode(PROV_AT_TIME), ox.Literal(event.time.isoformat(), datatype=ox.NamedNode(XSD_DATETIME))),
        ox.Triple(node, ox.NamedNode(ELI + "givenBy"), ox.NamedNode(event.robot)),
    ]


def robot_iri(name: str) -> str:
    """The IRI of a robot by the name it reports."""
    return ROBOT_NS + quote(name, safe="")


def new_event_iri() -> str:
    """A fresh, globally unique IRI for a dose event."""
    return EVENT_NS + uuid.uuid4().hex


def read_lifelog(directory: Path) -> LifelogReading:
    """Read every complete dose event in a folder; torn or incomplete lines are reported."""
    good: list[str] = []
    skipped: list[SkippedLine] = []
    fields: dict[str, dict[str, ox.Term]] = {}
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
        except (SyntaxError, ValueError, UnicodeError):
            skipped.append(SkippedLine(path, number, chunk.decode("utf-8", "replace")[:200]))
            continue
        key = quad.subject.value
        fields.setdefault(key, {})[quad.predicate.value] = quad.object
        lines_of.setdefault(key, []).append((number, text))
    events: list[DoseEvent] = []
    needed = (ELI + "patient", ELI + "drug", ELI + "drugClass", RDFS_LABEL, PROV_AT_TIME, ELI + "givenBy")
    for key, props in fields.items():
        complete = props.get(RDF_TYPE) == ox.NamedNode(ELI + "DoseEvent") and all(p in props for p in needed)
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
            patient=props[ELI + "patient"].value,
            drug_name=props[RDFS_LABEL].value,
            drug=props[ELI + "drug"].value,
            drug_class=props[ELI + "drugClass"].value,
            time=time,
            robot=props[ELI + "givenBy"].value,
        ))
    events.sort(key=lambda e: e.time)
    return LifelogReading(tuple(events), tuple(sorted(skipped, key=lambda s: s.line)), "\n".join(good) + ("\n" if good else ""))


def load_lifelog(directory: Path) -> rdflib.Graph:
    """The lifelog folder as an rdflib Graph (complete events only), for `eli sparql`."""
    graph = rdflib.Graph()
    graph.bind("eli", ELI)
    graph.bind("prov", "http://www.w3.org/ns/prov#")
    reading = read_lifelog(directory)
    if reading.ntriples:
        graph.parse(data=reading.ntriples, format="nt")
    return graph


class Lifelog:
    """An append-only, fsync'ed dose log in one folder; one writer (the supervisor)."""

    def __init__(self, directory: Path) -> None:
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.path = self.directory / LIFELOG_FILE
        reading = read_lifelog(self.directory)
        self.events: list[DoseEvent] = list(reading.events)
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
        self._write(body)
        self.events.append(event)
        self.events.sort(key=lambda e: e.time)

    def doses_for(self, patient: str) -> tuple[DoseEvent, ...]:
        """The patient's doses, oldest first (the patient named as robots name them)."""
        wanted = patient_iri(patient)
        return tuple(e for e in self.events if e.patient == wanted)

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
