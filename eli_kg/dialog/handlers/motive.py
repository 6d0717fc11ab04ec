"""Talk about the robot's own offers (issue 17): "why are you asking?", "what do you expect me
to want?", switching its offers off and on, and thanks (which raise a triple's interest)."""

from __future__ import annotations

from dataclasses import replace
from datetime import date, datetime, timedelta

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import NounPhrase, Request, RequestKind
from eli_kg.dialog.handlers.own_offer import OWN_OFFER_QUESTION, adjust, offer_triple
from eli_kg.motivation.graph import Action, Event, SEATriple
from eli_kg.motivation.initiative import clock_words
from eli_kg.motivation.timeband import DAY_MINUTES, band_day, minute_of, offset

_KEEP = StateChange(keep_pending=True)  # talk about an offer leaves it waiting for its answer


class Motive(Handler):
    asks_when_unsure = False  # nothing here moves the arm

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        services, motive = turn.services, turn.ctx.request.motive
        replies, motivation = services.replies, services.motivation
        if motive == "why_asking":  # about the own offer that waits; any other question is the Why handler's
            if turn.ctx.state.pending == OWN_OFFER_QUESTION and motivation is not None:
                return why_own_offer(turn)
            why = Request(RequestKind.WHY, NounPhrase(), why="why_ask")
            return turn.handlers[RequestKind.WHY].handle(turn.about(replace(turn.ctx, request=why)))
        if motivation is None:
            return TurnOutcome(say=(replies.say("offers_unavailable"),), decision=DecisionCode.OFFERS_OFF, change=_KEEP)
        graph, now = motivation.graph, services.clock.now().astimezone()
        if motive == "expect_want":
            return _expect(turn)
        if motive in ("offers_off", "offers_on"):
            graph.switch(motive == "offers_on")
            key, code = ("offers_on", DecisionCode.OFFERS_ON) if motive == "offers_on" else ("offers_off", DecisionCode.OFFERS_OFF)
            return TurnOutcome(say=(replies.say(key),), decision=code, change=_KEEP)
        # thanks: the last thing handed over is worth offering again (rises with approval)
        wanted = [t for t in graph.triples.values() if motivation.settings.events[t.event.kind].wanted]
        last = max(wanted, key=lambda t: t.last_seen, default=None)
        helpful = motive == "thanks_helpful"
        if last is not None:
            approval = motivation.settings.approval
            adjust(graph, last.iri, now, add=approval.helpful if helpful else approval.accepted)
            motivation.record_events([(Event("thanks", last.event.item), Action("none", None, None))],
                                     turn.ctx.utterance, frozenset(), now)
        return TurnOutcome(say=(replies.say("glad_helpful" if helpful else "welcome"),), decision=DecisionCode.THANKED,
                           change=_KEEP)


def why_own_offer(turn: Turn) -> TurnOutcome:
    """'Why are you asking?' of an own offer: the provenance of the desire behind it."""
    services, state = turn.services, turn.ctx.state
    replies, motivation = services.replies, services.motivation
    assert motivation is not None
    triple_iri = offer_triple(services, state.pending_utterance) if state.pending == OWN_OFFER_QUESTION else None
    now = services.clock.now().astimezone()
    graph = motivation.graph
    if triple_iri is None:  # the latest own offer of its band's day (at 00:05 a 23:50 habit's is yesterday's)
        offered = [d for d in graph.desires.values() if d.offered is not None and d.triple in graph.triples
                   and d.day == band_day(now, graph.triples[d.triple].situation.minute)]
        triple_iri = max(offered, key=lambda d: d.offered or d.at).triple if offered else None
    triple = graph.triples.get(triple_iri) if triple_iri is not None else None
    if triple is None or triple.situation.minute is None:
        return TurnOutcome(say=(replies.say("why_no_offer"),), decision=DecisionCode.MOTIVE_WHY, change=_KEEP)
    today = band_day(now, triple.situation.minute)  # the nights of a 23:50 habit are counted as their evenings
    days = [d for d in triple.situation.days if d < today]
    hour = clock_words(triple.situation.minute)["hour"]
    return TurnOutcome(say=(replies.say("why_habit", hour=hour, days=_days_words(turn, days, today)),),
                       decision=DecisionCode.MOTIVE_WHY, change=_KEEP)


def _days_words(turn: Turn, days: list[date], today: date) -> str:
    replies = turn.services.replies
    count = replies.number(len(days))
    consecutive = days == [today - timedelta(days=n) for n in range(len(days), 0, -1)]
    return replies.say("why_days_last" if consecutive else "why_days_some", count=count)


def _expect(turn: Turn) -> TurnOutcome:
    services = turn.services
    replies, motivation = services.replies, services.motivation
    assert motivation is not None
    graph, habit = motivation.graph, motivation.settings.habit
    now = services.clock.now().astimezone()
    wanted: list[SEATriple] = sorted(
        (t for t in graph.triples.values() if motivation.settings.events[t.event.kind].wanted and not t.not_again
         and len(t.situation.days) >= habit.min_days and t.situation.minute is not None),
        key=lambda t: _minutes_until(t, now, habit.similar_minutes))
    if not wanted:
        return TurnOutcome(say=(replies.say("expect_nothing"),), decision=DecisionCode.EXPECT, change=_KEEP)
    wants = [replies.say("expect_want", item=t.event.item, hour=clock_words(t.situation.minute or 0)["hour"])
             for t in wanted]
    joined = replies.listed(tuple(wants))
    return TurnOutcome(say=(replies.say("expect_list", wants=joined),), decision=DecisionCode.EXPECT, change=_KEEP)


def _minutes_until(triple: SEATriple, now: datetime, similar: int) -> int:
    """How long until the habit is wanted next, round the clock: 0 while its time is near and
    the person has not had it yet (at 00:05 a 23:50 habit is wanted now, before the 09:00 one);
    had already, or its time long past, the next day's occurrence."""
    band = triple.situation.minute or 0
    after = offset(minute_of(now), band)
    if band_day(now, band) not in triple.situation.days and after <= similar:
        return max(-after, 0)
    return DAY_MINUTES - after
