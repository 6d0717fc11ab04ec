"""Standing orders in memory (the motivation graph): write one, read the active ones, end one.

Memory is the truth: every cycle reads the orders again, so an order set in one session
holds in the next on the same memory folder, and nothing is kept in a module global.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from datetime import datetime

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.memory import GraphName, Memory
from eli_kg.memory.backend import Triple
from eli_kg.orders.terms import ORDER, ORDER_NS, PATIENT

SEES = "sees"  # an object fitting the description is on the table
CLOCK = "clock"  # the clock reaches the due time
TELL = "tell"
REMIND = "remind"


@dataclass(frozen=True)
class Watched:
    """What a "sees" order looks for; None fields are not asked for."""

    words: str  # "the red block", as the robot says it back
    name: str | None = None
    color: str | None = None
    shape: str | None = None  # box | round


@dataclass(frozen=True)
class StandingOrder:
    iri: URIRef
    condition: str  # SEES | CLOCK
    action: str  # TELL | REMIND
    set_at: datetime
    watched: Watched | None = None
    due: datetime | None = None
    hour: str | None = None  # "nine", as said
    task: str | None = None  # "take your pills"
    one_shot: bool = True
    by: URIRef = PATIENT
    utterance: URIRef | None = None
    number: int = 0  # eli:orderNumber: its place among all orders set on this memory


def new_iri() -> URIRef:
    return URIRef(ORDER_NS + uuid.uuid4().hex)


def put(memory: Memory, order: StandingOrder) -> None:
    """Write a new order, numbered after every order set before it on this memory."""
    o, graph = order.iri, memory.graph(GraphName.MOTIVATION)
    number = 1 + max((v.toPython() for v in graph.objects(None, ORDER.orderNumber) if isinstance(v, Literal)), default=0)
    rows: list[Triple] = [
        (o, ORDER.orderNumber, Literal(number)),
        (o, RDF.type, ORDER.StandingOrder), (o, ORDER.orderCondition, Literal(order.condition)),
        (o, ORDER.orderAction, Literal(order.action)), (o, ORDER.orderedBy, order.by),
        (o, PROV.generatedAtTime, Literal(order.set_at, datatype=XSD.dateTime)),
        (o, ORDER.oneShot, Literal(order.one_shot)),
        (o, ORDER.activeUntil, Literal("done" if order.one_shot else "cancelled")),
    ]
    if order.utterance is not None:
        rows.append((o, PROV.wasGeneratedBy, order.utterance))
    w = order.watched
    if w is not None:
        rows.append((o, ORDER.watchedWords, Literal(w.words)))
        rows += [(o, p, Literal(v)) for p, v in ((ORDER.watchedName, w.name), (ORDER.watchedColor, w.color),
                                                  (ORDER.watchedShape, w.shape)) if v is not None]
    if order.due is not None:
        rows.append((o, ORDER.dueAt, Literal(order.due, datatype=XSD.dateTime)))
    rows += [(o, p, Literal(v)) for p, v in ((ORDER.dueHour, order.hour), (ORDER.reminderTask, order.task))
             if v is not None]
    memory.add(GraphName.MOTIVATION, rows)


def active(memory: Memory) -> list[StandingOrder]:
    """The orders neither done nor cancelled, oldest first."""
    graph = memory.graph(GraphName.MOTIVATION)
    found: list[StandingOrder] = []
    for node in graph.subjects(RDF.type, ORDER.StandingOrder):
        o = URIRef(str(node))
        values = {p: v.toPython() for p, v in graph.predicate_objects(o) if isinstance(v, Literal)}
        if ORDER.doneAt in values or ORDER.cancelledAt in values:
            continue
        words = values.get(ORDER.watchedWords)
        watched = Watched(str(words), _text(values.get(ORDER.watchedName)), _text(values.get(ORDER.watchedColor)),
                          _text(values.get(ORDER.watchedShape))) if words is not None else None
        due, set_at = values.get(ORDER.dueAt), values.get(PROV.generatedAtTime)
        if not isinstance(set_at, datetime):
            continue  # not an order this code wrote
        by = graph.value(o, ORDER.orderedBy)
        said = graph.value(o, PROV.wasGeneratedBy)
        found.append(StandingOrder(o, str(values.get(ORDER.orderCondition)), str(values.get(ORDER.orderAction)),
                                   set_at, watched, due if isinstance(due, datetime) else None,
                                   _text(values.get(ORDER.dueHour)), _text(values.get(ORDER.reminderTask)),
                                   values.get(ORDER.oneShot) is not False,
                                   URIRef(str(by)) if by is not None else PATIENT,
                                   URIRef(str(said)) if said is not None else None,
                                   int(values.get(ORDER.orderNumber, 0))))
    return sorted(found, key=lambda order: order.number)


def end(memory: Memory, order: URIRef, at: datetime, cancelled: bool = False) -> None:
    """A one-shot order carried out (doneAt), or one the person cancelled (cancelledAt)."""
    memory.add(GraphName.MOTIVATION, [(order, ORDER.cancelledAt if cancelled else ORDER.doneAt,
                                       Literal(at, datatype=XSD.dateTime))])


def _text(value: object) -> str | None:
    return None if value is None else str(value)
