"""Initiative sources: what may prompt the robot to act of its own accord, one registry by name.

At every clock step and perception cycle the session asks each source in
`INITIATIVE_SOURCES` (name -> callable) for proposals over an `InitiativeContext`; the
session vets them (an offer to hand something over goes to the supervisor first) and
says at most one, never while its own question waits for an answer. A new source (e.g.
standing orders) is a function `(InitiativeContext) -> tuple[OwnAct, ...]` and one line
in the dict; it may keep what it needs in memory through `ctx.memory`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from datetime import date, datetime

from rdflib import URIRef

from eli_kg.clingo_runner import RuleText
from eli_kg.decisions import DecisionCode
from eli_kg.memory import Memory
from eli_kg.motivation.graph import Desire, MotivationGraph, SEATriple, desire_iri
from eli_kg.motivation.cycle import CycleSolver
from eli_kg.motivation.rules import Moment, conclude, facts, triple_facts
from eli_kg.motivation.settings import MotivationSettings
from eli_kg.motivation.timeband import band_day, distance, minute_of, offset
from eli_kg.orders.source import due_now
from eli_kg.orders.store import ConditionCache

OFFER = "offer"  # a question the person answers yes or no ("Would you like your Tylenol?")
NOTICE = "notice"  # a remark, nothing asked ("I don't see the Tylenol; it's nearly nine.")


@dataclass(frozen=True)
class InitiativeContext:
    """The moment a source judges: local time, the learned objects on the table, the graphs."""

    now: datetime  # local time
    on_table: frozenset[str]
    pending: bool  # the robot's question waits: nothing may be offered now
    memory: Memory
    motivation: MotivationGraph
    settings: MotivationSettings
    program: RuleText
    appeared: tuple[str, ...] = ()  # learned objects that came onto the table since the last cycle
    solver: CycleSolver | None = None  # the session's program kept grounded (None: one fresh solve)
    orders: ConditionCache | None = None  # the session's read of the standing orders (None: read now)


@dataclass(frozen=True)
class OwnAct:
    """One thing a source proposes the robot says or offers of its own accord."""

    source: str
    kind: str  # OFFER | NOTICE
    reply: str  # the reply key in data/templates/replies.toml
    fields: Mapping[str, str] = field(default_factory=dict)
    item: str | None = None  # the learned name of the object the offer is about
    command: str | None = None  # the CMD an accepted offer is carried out as (hand_give); of a notice, the
    # CMD the habit asks for (a notice about a dose the supervisor would veto is not said)
    triple: URIRef | None = None  # the S-E-A triple it came from, if any
    desire: URIRef | None = None
    decision: str | None = None  # the turn record's decision, when not plain offer/notice (a standing order's)
    look_first: bool = False  # about an object missing: the robot looks again before it says so


InitiativeSource = Callable[[InitiativeContext], tuple[OwnAct, ...]]


def clock_words(minute: int) -> dict[str, str]:
    """A minute of the day as the fields of the time phrases: hour words and which phrase."""
    hour, past = divmod(minute, 60)
    if past > 37:  # "quarter to ten", "nearly ten"
        hour, past = (hour + 1) % 24, past - 60
    word = _HOURS[hour % 12]
    if past == 0:
        return {"time": "time_oclock", "hour": word}
    if -15 < past < 0:
        return {"time": "time_nearly", "hour": word}
    if past == -15 or past == 15:
        return {"time": "time_quarter_to" if past < 0 else "time_quarter_past", "hour": word}
    if 0 < past < 15:
        return {"time": "time_just_after", "hour": word}
    if 25 <= past <= 35:
        return {"time": "time_half_past", "hour": word}
    return {"time": "time_about", "hour": word}


_HOURS = ("twelve", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven")


def habit_reason(triple: SEATriple) -> str:
    """Why a desire was latched, kept with it: the event, and on which days at about what time."""
    days = ",".join(day.isoformat() for day in triple.situation.days)
    return f"{triple.event.kind} {triple.event.item} at minute {triple.situation.minute} on {days}"


def habits(ctx: InitiativeContext) -> tuple[OwnAct, ...]:
    """The paper's four rules over the S-E-A triples: latch desires, propose offers, attend."""
    graph = ctx.motivation
    if graph.off:
        return ()  # "stop offering things": no offers or remarks from habits (standing orders still hold)
    awake = awake_triples(graph, _minute(ctx.now), ctx.settings)
    if not awake:
        return ()  # no triple's time is near: the rules could conclude nothing (no solve this cycle)
    moment = Moment(ctx.now, ctx.on_table, ctx.pending)
    if ctx.solver is None:
        found = conclude(ctx.program, facts(graph, moment, ctx.settings, awake), ctx.settings)
    else:
        bands = frozenset(t.situation.minute for t in awake if t.situation.minute is not None)
        needs = frozenset(name for t in awake for name in t.situation.on_table)
        found = ctx.solver.conclude(triple_facts(graph, moment, ctx.settings, awake), bands, needs,
                                    _minute(ctx.now), ctx.on_table, ctx.pending)

    def day_of(triple: SEATriple) -> date:
        return band_day(ctx.now, triple.situation.minute)

    for iri in found.latch:
        triple = graph.triples[URIRef(iri)]
        graph.put_desire(Desire(desire_iri(triple.iri, day_of(triple)), triple.iri, day_of(triple), ctx.now,
                                habit_reason(triple)))
    acts: list[OwnAct] = []
    for iri, _routine, item in found.propose:
        triple = graph.triples[URIRef(iri)]
        acts.append(OwnAct("habits", OFFER, "own_offer", {**clock_words(_minute(ctx.now)), "item": item}, item=item,
                           command=triple.action.command, triple=triple.iri, desire=desire_iri(triple.iri, day_of(triple))))
    for iri, item in found.attend:
        triple = graph.triples[URIRef(iri)]
        usual = triple.situation.minute if triple.situation.minute is not None else _minute(ctx.now)
        when = clock_words(_minute(ctx.now))
        if offset(_minute(ctx.now), usual) < 0:  # before the usual time: "it's nearly nine"
            when = {"time": "time_nearly", "hour": clock_words(usual)["hour"]}
        acts.append(OwnAct("habits", NOTICE, "own_attend", {**when, "item": item}, item=item,
                           command=triple.action.command, triple=triple.iri, desire=desire_iri(triple.iri, day_of(triple)), look_first=True))
    return tuple(acts)


def awake_triples(graph: MotivationGraph, minute: int, settings: MotivationSettings) -> list[SEATriple]:
    """The triples the rules may conclude something from now: those whose time is near
    enough for rules 2-4 (or that have no time), and the triples sharing their event (rule 4)."""
    habit = settings.habit
    reach = habit.similar_minutes + habit.lead_minutes + habit.attend_minutes
    near = [t for t in graph.triples.values()
            if t.situation.minute is None or distance(minute, t.situation.minute) <= reach]
    events = {t.event for t in near if settings.events[t.event.kind].wanted} if near else set()
    return near + [t for t in graph.triples.values() if t.event in events and t not in near]


_minute = minute_of


def mark(graph: MotivationGraph, act: OwnAct, at: datetime, day: date, held_back: str | None = None) -> None:
    """Note on the act's desire that it was made (or held back by the supervisor)."""
    if act.desire is None or act.desire not in graph.desires:
        return
    desire = graph.desires[act.desire]
    if held_back is not None:
        graph.put_desire(replace(desire, held_back=held_back))
    elif act.kind == OFFER:
        graph.put_desire(replace(desire, offered=at))
    else:
        graph.put_desire(replace(desire, attended=at))


def standing_orders(ctx: InitiativeContext) -> tuple[OwnAct, ...]:
    """Orders the person set ("if you see the Tylenol, tell me"), decided by rules/standing_orders.lp."""
    if ctx.pending:
        return ()  # a question waits: nothing may be said now (no solve this cycle)
    due = due_now(ctx.memory, ctx.now, ctx.orders)
    if due is None:
        return ()
    return (OwnAct("standing", NOTICE, due.reply, due.fields, decision=DecisionCode.ORDER_DUE),)


INITIATIVE_SOURCES: dict[str, InitiativeSource] = {
    "habits": habits,  # motivation from S-E-A triples (issue 17)
    "standing": standing_orders,  # standing orders the person set (issue 22 item 3)
}

