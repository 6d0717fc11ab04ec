"""The motivation engine of a session: notices interesting events, records <S, E, A> triples,
and gives the robot its own-accord turn (one TurnRecord with "utterance": null).

`observe` runs after each of the person's turns (rule 1 on what happened in it);
`own_accord_turn` runs at every clock step and perception cycle: the initiative sources
(eli_kg/motivation/initiative.py) propose, an offer to hand something over is vetted by
the supervisor first (a dose it would veto is never offered), and at most one is said.
"""

from __future__ import annotations

import time
import uuid
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from datetime import datetime, timedelta

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, XSD

from eli_kg.clingo_runner import RuleText
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext
from eli_kg.dialog.handover import hand_over_proposal, item_of, named_item, releases_to_person, vet
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.state import DialogState, StateChange, apply_change
from eli_kg.interpret import RequestKind, request_from_slots, utterance_triples
from eli_kg.memory import GraphName, Memory
from eli_kg.motivation.cycle import CycleSolver
from eli_kg.motivation.graph import Action, Event, MotivationGraph, SEATriple, Situation, triple_iri
from eli_kg.motivation.initiative import INITIATIVE_SOURCES, NOTICE, OFFER, InitiativeContext, InitiativeSource, OwnAct, mark
from eli_kg.motivation.rules import Moment, conclude, load_program
from eli_kg.motivation.timeband import band_day, distance, mean_minute, minute_of
from eli_kg.motivation.settings import EventInterest, MotivationSettings
from eli_kg.motivation.terms import MOTIVE
from eli_kg.scene_bridge import SceneSnapshot
from eli_kg.vocab import UTTERANCE_NS

from eli_kg.dialog.handlers.own_offer import OWN_OFFER_QUESTION


@dataclass
class Tally:
    """What the engine did in this session (for `eli bench motivation`)."""

    offers: int = 0
    notices: int = 0
    held_back: int = 0  # offers the supervisor would have vetoed, so never made
    cycle_seconds: list[float] = field(default_factory=list)  # wall time of each own-accord chance
    cycle_cpu_seconds: list[float] = field(default_factory=list)  # ... and this thread's CPU time


def learned_on_table(scene: SceneSnapshot) -> frozenset[str]:
    return frozenset(v.model.name for v in scene.objects.values() if v.model is not None)


class Motivation:
    """One session's motivation: the graph, the settings, the rules and the initiative sources."""

    def __init__(self, memory: Memory, settings: MotivationSettings | None = None, program: RuleText | None = None,
                 sources: Mapping[str, InitiativeSource] = INITIATIVE_SOURCES):
        self.graph = MotivationGraph(memory)
        self.settings = settings or MotivationSettings.load()
        self.program = program or load_program()
        self.sources = sources
        self.solver = CycleSolver(self.program, self.settings)  # grounded once, solved each cycle
        self.tally = Tally()
        self._table: frozenset[str] | None = None  # learned objects at the last cycle
        self._last_request: str | None = None

    # -- rule 1: notice and record -------------------------------------------------
    def observe(self, record: TurnRecord, turn: URIRef | None, on_table: frozenset[str], now: datetime) -> None:
        """After one of the person's turns: record what in it was interesting."""
        if record.decision in (DecisionCode.IGNORED, DecisionCode.NOT_UNDERSTOOD) or record.utterance is None:
            return
        slots, seen = record.slots, []
        name = slots.get("NAME")
        command = slots.get("CMD")
        handed = [a for a in record.actions if releases_to_person(a.routine)]
        if command and name:  # asked for by name: the same request at similar times makes a habit
            routine = record.actions[0].routine if record.actions else "none"
            seen.append((Event("request", name), Action(routine, name, command)))
        if name and any(a.status == "done" and a.truth for a in handed):
            seen.append((Event("handover_accepted", name), Action(handed[0].routine, name, command)))
        if str(record.decision).startswith("veto:") and name:
            seen.append((Event("veto", name), Action(handed[0].routine if handed else "HandOff", name, command)))
        if seen:
            self.record_events(seen, turn, on_table, now)
        self._last_request = request_from_slots(slots).kind.value if slots else self._last_request

    def record_events(self, seen: list[tuple[Event, Action]], turn: URIRef | None, on_table: frozenset[str],
                      now: datetime, speaker: str = "patient") -> None:
        moment = Moment(now, on_table, False, tuple((e.kind, e.item) for e, _ in seen))
        facts = "\n".join([f"now({minute_of(now)})."] + _base_facts(self.settings, moment))
        recorded = set(conclude(self.program, facts, self.settings).record)
        for event, action in seen:
            if (event.kind, event.item) in recorded:
                self._record(event, action, turn, on_table, now, speaker)

    def _record(self, event: Event, action: Action, turn: URIRef | None, on_table: frozenset[str],
                now: datetime, speaker: str) -> SEATriple:
        minute, today, habit = minute_of(now), now.date(), self.settings.habit
        kind = self.settings.events[event.kind]
        for old in self.graph.triples.values():
            sit = old.situation
            # the same event and action (by its command: a vetoed request ran no routine) at a similar time
            if old.event == event and old.action.item == action.item and old.action.command == action.command \
                    and sit.minute is not None and distance(minute, sit.minute) <= habit.similar_minutes:
                day = band_day(now, sit.minute)  # 00:15 in a 23:50 band: the evening before's
                days = sit.days if day in sit.days else tuple(sorted(sit.days + (day,)))
                mean = mean_minute(sit.minute, old.count, minute)
                situation = replace(sit, minute=mean, days=days, on_table=sit.on_table & on_table,
                                    last_request=sit.last_request if sit.last_request == self._last_request else None)
                updated = replace(old, situation=situation, count=old.count + 1, last_seen=now,
                                  interest=_again(old.interest, kind),
                                  action=old.action if action.routine == "none" else action,
                                  turns=old.turns + ((turn,) if turn is not None else ()))
                self.graph.put(updated)
                return updated
        fresh = SEATriple(triple_iri(event, action, minute, now),
                          Situation(minute, (today,), on_table, speaker, self._last_request), event, action,
                          1, now, now, kind.interest, turns=(turn,) if turn is not None else ())
        self.graph.put(fresh)
        return fresh

    # -- the own-accord turn -------------------------------------------------------
    def own_accord_turn(self, services: Services, scene: SceneSnapshot, state: DialogState,
                        look: Callable[[], SceneSnapshot] | None = None) -> TurnRecord | None:
        """The robot's chance to act of its own accord now; None when it has nothing to say.
        `look` is a fresh perception: before saying an object it expects is missing, the robot
        looks again (the first look may have missed it), and says nothing if it is there."""
        started, cpu = time.perf_counter(), time.thread_time()
        try:
            return self._own_accord_turn(services, scene, state, look)
        finally:
            self.tally.cycle_seconds.append(time.perf_counter() - started)
            self.tally.cycle_cpu_seconds.append(time.thread_time() - cpu)

    def _own_accord_turn(self, services: Services, scene: SceneSnapshot, state: DialogState,
                         look: Callable[[], SceneSnapshot] | None) -> TurnRecord | None:
        now = services.clock.now().astimezone()
        self.graph.refresh()  # a fleet's server: what the other robots learned since (one small query)
        on_table = learned_on_table(scene)
        appeared = tuple(sorted(on_table - self._table)) if self._table is not None else ()
        self._table = on_table
        if appeared:  # a learned object came onto the table: interesting (rule 1)
            self.record_events([(Event("new_object", name), Action("none", None, None)) for name in appeared],
                               None, on_table, now, speaker="robot")
        state = self._expire_own_offer(services, state, now)
        ctx = InitiativeContext(now, on_table, state.pending is not None, services.memory, self.graph, self.settings,
                                self.program, appeared, self.solver, services.order_conditions)
        for source in self.sources.values():
            for act in source(ctx):
                if ctx.pending:
                    break  # never interrupt a question that waits for its answer
                if act.kind == OFFER and not self._may_offer(services, scene, act, now):
                    continue
                if act.look_first and not self._may_hand(services, scene, act):
                    # "I don't see your Tylenol; it's nearly nine" of a dose it may not give now would
                    # say it wants to give it: attended to, nothing said (an offer may still come later)
                    with services.memory.transaction():
                        mark(self.graph, act, now, now.date())
                    continue
                if act.look_first and look is not None:
                    scene = look()  # the robot's own look for the sub-problem: is it really missing?
                    if act.item in learned_on_table(scene):
                        continue  # there after all: nothing to tell
                return self._say(services, scene, state, act, now)
        return None

    def _expire_own_offer(self, services: Services, state: DialogState, now: datetime) -> DialogState:
        """An own offer nobody answered lapses after a while (no "yes" tomorrow hands it over)."""
        if state.pending != OWN_OFFER_QUESTION or state.pending_utterance is None:
            return state
        made = services.memory.graph(GraphName.DIALOG).value(state.pending_utterance, PROV.generatedAtTime)
        made_at = made.toPython() if isinstance(made, Literal) else None
        if isinstance(made_at, datetime) and now - made_at <= timedelta(minutes=self.settings.habit.similar_minutes):
            return state
        with services.memory.transaction():
            apply_change(services.memory, state, StateChange())
        return replace(state, pending=None, pending_utterance=None, offered_item=None)

    def _may_offer(self, services: Services, scene: SceneSnapshot, act: OwnAct, now: datetime) -> bool:
        """An offer to hand an object over is put to the supervisor first, as the hand-over itself."""
        spec = services.commands.commands.get(act.command or "")
        if spec is None or act.item is None:
            return False
        if not spec.releases_to_person:
            return True
        target = next((iri for iri, v in scene.objects.items() if v.model is not None and v.model.name == act.item), None)
        ctx = TurnContext(URIRef(UTTERANCE_NS + "own-check"), request_from_slots({"CMD": spec.name, "NAME": act.item}),
                          DialogState(), scene, Literal(services.clock.now(), datatype=XSD.dateTime))
        verdict = vet(services, hand_over_proposal(services, ctx, item_of(services, ctx, target)))
        if verdict.allows:
            return True
        self.tally.held_back += 1
        with services.memory.transaction():
            mark(self.graph, act, now, now.date(), held_back=f"{verdict.kind}:{verdict.reason}")
        return False

    def _may_hand(self, services: Services, scene: SceneSnapshot, act: OwnAct) -> bool:
        """Would the supervisor let the object a notice is about be handed over now, were it on
        the table? (Asked of the learned name: the object is missing.)"""
        spec = services.commands.commands.get(act.command or "")
        if spec is None or not spec.releases_to_person or act.item is None:
            return True
        ctx = TurnContext(URIRef(UTTERANCE_NS + "own-check"), request_from_slots({"CMD": spec.name, "NAME": act.item}),
                          DialogState(), scene, Literal(services.clock.now(), datatype=XSD.dateTime))
        return vet(services, hand_over_proposal(services, ctx, named_item(services, act.item))).allows

    def _say(self, services: Services, scene: SceneSnapshot, state: DialogState, act: OwnAct,
             now: datetime) -> TurnRecord:
        replies = services.replies
        fields = dict(act.fields)
        when = replies.say(fields.pop("time"), hour=fields.pop("hour")) if "time" in fields else ""
        say = replies.say(act.reply, when=when, **fields)
        with services.memory.transaction():
            if act.kind == OFFER:
                iri = URIRef(UTTERANCE_NS + uuid.uuid4().hex)
                slots = {"CMD": act.command or "", "NAME": act.item or ""}
                at = Literal(services.clock.now(), datatype=XSD.dateTime)
                request = request_from_slots(slots)
                assert request.kind is RequestKind.COMMAND
                rows = utterance_triples(iri, say, "", slots, request, at)
                if act.triple is not None:
                    rows.append((iri, MOTIVE.offerOf, act.triple))
                services.memory.add(GraphName.DIALOG, rows)
                apply_change(services.memory, state, StateChange(ask=OWN_OFFER_QUESTION, ask_utterance=iri,
                                                                 offered_item=act.item))
                self.tally.offers += 1
            else:
                self.tally.notices += 1
                if act.item is not None:  # an object the person often asks for is missing: interesting
                    self.record_events([(Event("missing_object", act.item), Action("none", None, None))], None,
                                       learned_on_table(scene), now, speaker="robot")
            mark(self.graph, act, now, now.date())
        decision = act.decision or (DecisionCode.OFFER if act.kind == OFFER else DecisionCode.NOTICE)
        assert act.kind in (OFFER, NOTICE)
        return TurnRecord(None, "", {}, say, (), decision)


def _again(interest: float, kind: EventInterest) -> float:
    """I(E) when the event is seen again: worn by repetition; but the person asking again for
    what they want is approval too (what one "no, thanks" on an off day took away comes back)."""
    worn = interest * kind.repeat
    return min(1.0, max(worn, kind.interest if kind.wanted else 0.0, 0.0))


def _base_facts(settings: MotivationSettings, moment: Moment) -> list[str]:
    from eli_kg.clingo_runner import clingo_string

    lines = [f"happening({clingo_string(k)},{clingo_string(x)})." for k, x in moment.happening]
    lines += [f"base_interest({clingo_string(k)},{round(e.interest * 1000)})." for k, e in settings.events.items()]
    return lines
