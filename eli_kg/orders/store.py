"""Standing orders in memory (the motivation graph): write one, read the active ones, end one.

Memory is the truth: every cycle reads the orders again, so an order set in one session
holds in the next on the same memory folder, and nothing is kept in a module global.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass, field, replace
from datetime import datetime

from rdflib import Graph, Literal, URIRef
from rdflib.collection import Collection
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.memory import GraphName, Memory
from eli_kg.memory.backend import Triple
from eli_kg.orders.terms import ORDER, ORDER_NS, PATIENT

SEES = "sees"  # an object fitting the description is on the table
CLOCK = "clock"  # the clock reaches the due time
POINTED = "pointed"  # the person points at an object
TELL = "tell"
REMIND = "remind"
DO = "do"  # carry out the pointed action on the object pointed at


@dataclass(frozen=True)
class Watched:
    """What a "sees" order looks for; None fields are not asked for."""

    words: str  # "the red block", as the robot says it back
    name: str | None = None
    color: str | None = None
    shape: str | None = None  # box | round


@dataclass(frozen=True)
class ThenStep:
    """A later step of a pointing order ("... and give it to me"): a command done to "it"."""

    command: str  # CMD, "hand_give"
    words: str  # as the person said it, "give it to me"


@dataclass(frozen=True)
class StandingOrder:
    iri: URIRef
    condition: str  # SEES | CLOCK
    action: str  # TELL | REMIND
    set_at: datetime | None  # None only when read for its condition alone (`conditions`)
    watched: Watched | None = None  # SEES: what to look for; POINTED: what the gesture must pick out (None: anything)
    due: datetime | None = None
    hour: str | None = None  # "nine", as said
    task: str | None = None  # "take your pills"
    one_shot: bool = True
    by: URIRef = PATIENT
    utterance: URIRef | None = None
    number: int = 0  # eli:orderNumber: its place among all orders set on this memory
    pointed_action: str | None = None  # POINTED orders: tell_color | tell_name | it_command
    pointed_command: str | None = None  # ... and for it_command, the CMD ("hand_grab")
    doing: str | None = None  # ... what it does, in the robot's words ("grab it")
    then: tuple[ThenStep, ...] = ()  # ... the steps after pointed_command, in order (read whole only)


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
    rows += [(o, p, Literal(v)) for p, v in ((ORDER.dueHour, order.hour), (ORDER.reminderTask, order.task),
                                              (ORDER.pointedAction, order.pointed_action),
                                              (ORDER.pointedCommand, order.pointed_command),
                                              (ORDER.doingWords, order.doing)) if v is not None]
    if order.then:  # an rdf:List of the later steps, each a node named after the order
        nodes = [URIRef(f"{o}/then/{n}") for n in range(1, len(order.then) + 1)]
        links = [URIRef(f"{node}/list") for node in nodes]
        rows.append((o, ORDER.thenSteps, links[0]))
        for node, link, after, step in zip(nodes, links, links[1:] + [RDF.nil], order.then):
            rows += [(link, RDF.first, node), (link, RDF.rest, after), (node, RDF.type, ORDER.OrderStep),
                     (node, ORDER.stepCommand, Literal(step.command)), (node, ORDER.stepWords, Literal(step.words))]
    memory.add(GraphName.MOTIVATION, rows)


def active(memory: Memory) -> list[StandingOrder]:
    """The orders neither done nor cancelled, in the order they were set, read whole."""
    return _read(memory, _READ)


def conditions(memory: Memory) -> list[StandingOrder]:
    """The active orders with only what their conditions need (what to watch for, when due):
    read at every perception cycle, where reading 50 orders whole costs milliseconds in rdflib."""
    return _read(memory, _CONDITION)


@dataclass
class ConditionCache:
    """The active orders' conditions, read again only once this process has written the
    motivation graph since (`Memory.changes`; a store other processes also write, a SPARQL
    server, is read every time): the read is most of what 50 orders cost a perception cycle,
    and orders change only when set, carried out or cancelled. One per session, never shared."""

    _stamp: tuple[int, int] | None = None  # (which memory, its change count) of the read kept
    _orders: list[StandingOrder] = field(default_factory=list)

    def conditions(self, memory: Memory) -> list[StandingOrder]:
        changes = memory.changes(GraphName.MOTIVATION)
        stamp = None if changes is None else (id(memory), changes)
        if stamp is None or stamp != self._stamp:
            self._orders, self._stamp = conditions(memory), stamp
        return list(self._orders)


def _read(memory: Memory, props: tuple[URIRef, ...]) -> list[StandingOrder]:
    # one property at a time over all orders (an index lookup each), not order by order
    graph = memory.graph(GraphName.MOTIVATION)
    ended = {s for p in _ENDED for s in graph.subjects(p, None)}
    live = [s for s in graph.subjects(RDF.type, _ORDER_CLASS) if s not in ended]
    if not live:
        return []
    values: dict[object, dict[URIRef, object]] = {s: {} for s in live}  # rdflib's own terms: no copies
    for prop in props:
        for subject, value in graph.subject_objects(prop):
            row = values.get(subject)
            if row is not None:
                row[prop] = value.toPython() if isinstance(value, Literal) else URIRef(str(value))
    found = [order for o, row in values.items() if (order := _order(URIRef(str(o)), row)) is not None]
    if _THEN_P in props:
        found = [_with_then(graph, order, values[order.iri].get(_THEN_P)) for order in found]
    return sorted(found, key=lambda order: order.number)


def _with_then(graph: Graph, order: StandingOrder, head: object) -> StandingOrder:
    """The order with its later steps, read from their rdf:List (most orders have none)."""
    if not isinstance(head, URIRef):
        return order
    steps: list[ThenStep] = []
    for node in Collection(graph, head):
        command, words = graph.value(node, ORDER.stepCommand), graph.value(node, ORDER.stepWords)
        if command is not None:
            steps.append(ThenStep(str(command), str(words or "")))
    return replace(order, then=tuple(steps))


_ENDED, _ORDER_CLASS = (ORDER.doneAt, ORDER.cancelledAt), ORDER.StandingOrder
_CONDITION = (ORDER.orderCondition, ORDER.watchedName, ORDER.watchedColor, ORDER.watchedShape, ORDER.dueAt,
              ORDER.orderNumber)
_READ = (ORDER.orderCondition, ORDER.orderAction, PROV.generatedAtTime, ORDER.watchedWords, ORDER.watchedName,
         ORDER.watchedColor, ORDER.watchedShape, ORDER.dueAt, ORDER.dueHour, ORDER.reminderTask, ORDER.oneShot,
         ORDER.orderedBy, PROV.wasGeneratedBy, ORDER.orderNumber, ORDER.pointedAction, ORDER.pointedCommand,
         ORDER.doingWords, ORDER.thenSteps)


# the terms as plain URIRefs: a closed namespace's attribute lookup is slow, and this runs every cycle
(_CONDITION_P, _ACTION_P, _SET_AT_P, _WORDS_P, _NAME_P, _COLOR_P, _SHAPE_P, _DUE_P, _HOUR_P, _TASK_P, _ONE_SHOT_P,
 _BY_P, _SAID_P, _NUMBER_P, _POINTED_P, _POINTED_CMD_P, _DOING_P, _THEN_P) = _READ


_WATCHED = (_WORDS_P, _NAME_P, _COLOR_P, _SHAPE_P)  # a pointing order with any of these is about a described object


def _order(o: URIRef, values: dict[URIRef, object]) -> StandingOrder | None:
    condition = values.get(_CONDITION_P)
    if condition not in (SEES, CLOCK, POINTED):
        return None  # not an order this code wrote
    set_at, due, by, said, number = (values.get(p) for p in (_SET_AT_P, _DUE_P, _BY_P, _SAID_P, _NUMBER_P))
    watched = Watched(str(values.get(_WORDS_P) or ""), _text(values.get(_NAME_P)), _text(values.get(_COLOR_P)),
                      _text(values.get(_SHAPE_P))) if condition == SEES or any(p in values for p in _WATCHED) else None
    return StandingOrder(o, str(condition), str(values.get(_ACTION_P)), set_at if isinstance(set_at, datetime) else None,
                         watched, due if isinstance(due, datetime) else None, _text(values.get(_HOUR_P)),
                         _text(values.get(_TASK_P)), values.get(_ONE_SHOT_P) is not False,
                         by if isinstance(by, URIRef) else PATIENT, said if isinstance(said, URIRef) else None,
                         number if isinstance(number, int) else 0, _text(values.get(_POINTED_P)),
                         _text(values.get(_POINTED_CMD_P)), _text(values.get(_DOING_P)))


def end(memory: Memory, order: URIRef, at: datetime, cancelled: bool = False) -> None:
    """A one-shot order carried out (doneAt), or one the person cancelled (cancelledAt)."""
    memory.add(GraphName.MOTIVATION, [(order, ORDER.cancelledAt if cancelled else ORDER.doneAt,
                                       Literal(at, datatype=XSD.dateTime))])


def _text(value: object) -> str | None:
    return None if value is None else str(value)
