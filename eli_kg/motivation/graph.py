"""The motivation graph: <S, E, A> triples and the desires they latch, as RDF.

`MotivationGraph` is the one reader and writer of the motivation graph in a session. It
reads the graph once when opened and keeps what it wrote since, so a perception cycle
costs no query; every change is written to memory at once (a restart reads it back). On a
fleet's shared server (`sparql:`) each write also moves a stamp, and `refresh` (at each
own-accord chance) reads the graph again only when another robot moved it.
"""

from __future__ import annotations

import hashlib
import uuid
from dataclasses import dataclass
from datetime import date, datetime

from rdflib import Graph, Literal, URIRef
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.memory import GraphName, Memory
from eli_kg.motivation.timeband import weekdays
from eli_kg.motivation.terms import DESIRE_NS, MOTIVE, SETTINGS_IRI, TRIPLE_NS
from eli_kg.vocab import ELI


@dataclass(frozen=True)
class Situation:
    """S: when (usual minute of the day on a circle, the days seen and so their weekdays), what was on the table, who spoke, what came before."""

    minute: int | None
    days: tuple[date, ...]
    on_table: frozenset[str]
    speaker: str
    last_request: str | None


@dataclass(frozen=True)
class Event:
    """E: an interesting event (a key of data/motivation.toml) about one learned object."""

    kind: str
    item: str


@dataclass(frozen=True)
class Action:
    """A: the routine the robot ran (or "none") on which object, and the command that asks for it."""

    routine: str
    item: str | None
    command: str | None


@dataclass(frozen=True)
class SEATriple:
    iri: URIRef
    situation: Situation
    event: Event
    action: Action
    count: int
    first_seen: datetime
    last_seen: datetime
    interest: float
    refused: int = 0
    not_again: bool = False
    turns: tuple[URIRef, ...] = ()  # prov:wasGeneratedBy: the turns it was recorded in


@dataclass(frozen=True)
class Desire:
    """D(E): latched for one day's time band of its triple; what came of it."""

    iri: URIRef
    triple: URIRef
    day: date
    at: datetime
    reason: str
    offered: datetime | None = None
    attended: datetime | None = None
    held_back: str | None = None


def _part(triple: URIRef, name: str) -> URIRef:
    return URIRef(f"{triple}/{name}")


def desire_iri(triple: URIRef, day: date) -> URIRef:
    return URIRef(f"{DESIRE_NS}{str(triple).rsplit('/', 1)[-1]}/{day.isoformat()}")


def triple_iri(event: Event, action: Action, minute: int | None, first: datetime) -> URIRef:
    key = f"{event.kind}|{event.item}|{action.routine}|{action.item}|{minute}|{first.isoformat()}"
    return URIRef(TRIPLE_NS + hashlib.sha1(key.encode()).hexdigest()[:16])


class MotivationGraph:
    """The session's view of the motivation graph (memory stays the truth)."""

    def __init__(self, memory: Memory):
        self.memory = memory
        self.triples: dict[URIRef, SEATriple] = {}
        self.desires: dict[URIRef, Desire] = {}
        self.off = False
        self.stamp: str | None = None  # the graph's change stamp as last read or written here
        self.shared = memory.setting.kind == "sparql"  # a fleet's server: others write it too
        self._read()

    def _read(self) -> None:
        graph = self.memory.graph(GraphName.MOTIVATION)
        triples: dict[URIRef, SEATriple] = {}
        desires: dict[URIRef, Desire] = {}
        self.off = any(o == Literal(True) for o in graph.objects(SETTINGS_IRI, MOTIVE.motivationOff))
        for node in graph.subjects(RDF.type, ELI.SEATriple):
            found = _read_triple(graph, URIRef(str(node)))
            if found is not None:
                triples[found.iri] = found
        for node in graph.subjects(RDF.type, MOTIVE.Desire):
            desire = _read_desire(graph, URIRef(str(node)))
            if desire is not None:
                desires[desire.iri] = desire
        self.triples, self.desires = triples, desires
        self.stamp = _stamp(graph)

    def refresh(self) -> bool:
        """On a fleet's shared server: read the graph again if another robot changed it (one
        small query for its stamp; the whole graph only when the stamp moved). True if re-read."""
        if not self.shared or _stamp(self.memory.graph(GraphName.MOTIVATION)) == self.stamp:
            return False
        self._read()
        return True

    def _stamped(self) -> None:
        """Every write moves the stamp, so the fleet's other robots know to read again."""
        self.stamp = uuid.uuid4().hex
        self.memory.remove(GraphName.MOTIVATION, (SETTINGS_IRI, MOTIVE.graphStamp, None))
        self.memory.add(GraphName.MOTIVATION, [(SETTINGS_IRI, MOTIVE.graphStamp, Literal(self.stamp))])

    # -- writing -------------------------------------------------------------------
    def put(self, triple: SEATriple) -> None:
        """Write (or rewrite) one triple with its S, E and A nodes."""
        graph = GraphName.MOTIVATION
        t, s, e, a = triple.iri, _part(triple.iri, "s"), _part(triple.iri, "e"), _part(triple.iri, "a")
        for node in (t, s, e, a):
            self.memory.remove(graph, (node, None, None))
        sit, ev, act = triple.situation, triple.event, triple.action
        rows: list[tuple[URIRef, URIRef, URIRef | Literal]] = [
            (t, RDF.type, ELI.SEATriple), (t, ELI.situation, s), (t, ELI.event, e), (t, ELI.action, a),
            (t, MOTIVE.timesSeen, Literal(triple.count)),
            (t, MOTIVE.firstSeen, Literal(triple.first_seen, datatype=XSD.dateTime)),
            (t, MOTIVE.lastSeen, Literal(triple.last_seen, datatype=XSD.dateTime)),
            (t, ELI.interest, Literal(round(triple.interest, 4), datatype=XSD.double)),
            (t, MOTIVE.offersRefused, Literal(triple.refused)),
            (t, MOTIVE.notAgain, Literal(triple.not_again)),
            (s, RDF.type, MOTIVE.Situation), (s, MOTIVE.speaker, Literal(sit.speaker)),
            (e, RDF.type, MOTIVE.Event), (e, MOTIVE.eventKind, Literal(ev.kind)), (e, MOTIVE.eventItem, Literal(ev.item)),
            (a, RDF.type, MOTIVE.Action), (a, MOTIVE.actionRoutine, Literal(act.routine)),
        ]
        if sit.minute is not None:
            rows.append((s, MOTIVE.timeBand, Literal(sit.minute)))
        rows += [(s, MOTIVE.onDay, Literal(day, datatype=XSD.date)) for day in sit.days]
        rows += [(s, MOTIVE.onWeekday, Literal(name)) for name in weekdays(sit.days)]  # for queries; days decide
        rows += [(s, MOTIVE.onTable, Literal(name)) for name in sorted(sit.on_table)]
        if sit.last_request is not None:
            rows.append((s, MOTIVE.lastRequest, Literal(sit.last_request)))
        if act.item is not None:
            rows.append((a, MOTIVE.targetItem, Literal(act.item)))
        if act.command is not None:
            rows.append((a, MOTIVE.commandWord, Literal(act.command)))
        rows += [(t, PROV.wasGeneratedBy, turn) for turn in triple.turns]
        self.memory.add(graph, rows)
        self.triples[t] = triple
        self._stamped()

    def put_desire(self, desire: Desire) -> None:
        graph, d = GraphName.MOTIVATION, desire.iri
        self.memory.remove(graph, (d, None, None))
        rows: list[tuple[URIRef, URIRef, URIRef | Literal]] = [
            (d, RDF.type, MOTIVE.Desire), (d, MOTIVE.desireFor, desire.triple), (d, PROV.wasDerivedFrom, desire.triple),
            (d, MOTIVE.latchedOn, Literal(desire.day, datatype=XSD.date)),
            (d, PROV.generatedAtTime, Literal(desire.at, datatype=XSD.dateTime)),
            (d, MOTIVE.latchReason, Literal(desire.reason)),
        ]
        for prop, when in ((MOTIVE.offeredOn, desire.offered), (MOTIVE.attendedOn, desire.attended)):
            if when is not None:
                rows.append((d, prop, Literal(when, datatype=XSD.dateTime)))
        if desire.held_back is not None:
            rows.append((d, MOTIVE.heldBack, Literal(desire.held_back)))
        self.memory.add(graph, rows)
        self.desires[d] = desire
        self._stamped()

    def switch(self, on: bool) -> None:
        """The person switched own-accord offers off or on; kept in memory across sessions."""
        self.memory.remove(GraphName.MOTIVATION, (SETTINGS_IRI, MOTIVE.motivationOff, None))
        self.memory.add(GraphName.MOTIVATION, [(SETTINGS_IRI, MOTIVE.motivationOff, Literal(not on))])
        self.off = not on
        self._stamped()

    # -- reading -------------------------------------------------------------------
    def desire_on(self, triple: URIRef, day: date) -> Desire | None:
        return self.desires.get(desire_iri(triple, day))

    def desires_on(self, day: date) -> list[Desire]:
        return sorted((d for d in self.desires.values() if d.day == day), key=lambda d: d.at)


def _stamp(graph: Graph) -> str | None:
    value = graph.value(SETTINGS_IRI, MOTIVE.graphStamp)
    return str(value) if value is not None else None


def _one(graph: Graph, node: URIRef, prop: URIRef) -> object | None:
    value = graph.value(node, prop)
    return value.toPython() if isinstance(value, Literal) else value


def _read_triple(graph: Graph, t: URIRef) -> SEATriple | None:
    s, e, a = _part(t, "s"), _part(t, "e"), _part(t, "a")
    kind, item, routine = _one(graph, e, MOTIVE.eventKind), _one(graph, e, MOTIVE.eventItem), _one(graph, a, MOTIVE.actionRoutine)
    first, last = _one(graph, t, MOTIVE.firstSeen), _one(graph, t, MOTIVE.lastSeen)
    if not (isinstance(kind, str) and isinstance(item, str) and isinstance(routine, str)
            and isinstance(first, datetime) and isinstance(last, datetime)):
        return None  # not written by this module (or damaged): left alone
    minute = _one(graph, s, MOTIVE.timeBand)
    days = sorted(v.toPython() for v in graph.objects(s, MOTIVE.onDay) if isinstance(v, Literal))
    target, command, last_request = _one(graph, a, MOTIVE.targetItem), _one(graph, a, MOTIVE.commandWord), \
        _one(graph, s, MOTIVE.lastRequest)
    situation = Situation(int(minute) if isinstance(minute, int) else None, tuple(d for d in days if isinstance(d, date)),
                          frozenset(str(v) for v in graph.objects(s, MOTIVE.onTable)),
                          str(_one(graph, s, MOTIVE.speaker) or "patient"),
                          last_request if isinstance(last_request, str) else None)
    count, interest, refused = _one(graph, t, MOTIVE.timesSeen), _one(graph, t, ELI.interest), _one(graph, t, MOTIVE.offersRefused)
    return SEATriple(t, situation, Event(kind, item),
                     Action(routine, target if isinstance(target, str) else None, command if isinstance(command, str) else None),
                     int(count) if isinstance(count, int) else 1, first, last,
                     float(interest) if isinstance(interest, (int, float)) else 0.0,
                     int(refused) if isinstance(refused, int) else 0, _one(graph, t, MOTIVE.notAgain) is True,
                     tuple(URIRef(str(v)) for v in graph.objects(t, PROV.wasGeneratedBy)))


def _read_desire(graph: Graph, d: URIRef) -> Desire | None:
    triple, day, at = graph.value(d, MOTIVE.desireFor), _one(graph, d, MOTIVE.latchedOn), _one(graph, d, PROV.generatedAtTime)
    if not isinstance(triple, URIRef) or not isinstance(day, date) or not isinstance(at, datetime):
        return None
    offered, attended, held = _one(graph, d, MOTIVE.offeredOn), _one(graph, d, MOTIVE.attendedOn), _one(graph, d, MOTIVE.heldBack)
    return Desire(d, triple, day, at, str(_one(graph, d, MOTIVE.latchReason) or ""),
                  offered if isinstance(offered, datetime) else None, attended if isinstance(attended, datetime) else None,
                  held if isinstance(held, str) else None)


