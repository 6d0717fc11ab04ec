"""Talk about the robot's own offers (issue 17): "why are you asking?", "what do you expect me
to want?", switching its offers off and on, and thanks (which raise a triple's interest)."""

from __future__ import annotations

from dataclasses import replace
from datetime import date, timedelta

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import NounPhrase, Request, RequestKind
from eli_kg.dialog.handlers.own_offer import OWN_OFFER_QUESTION, adjust, offer_triple
from eli_kg.motivation.graph import Action, Event, SEATriple
from eli_kg.motivation.initiative import clock_words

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
    if triple_iri is None:  # the latest own offer today, when none waits
        today = services.clock.now().astimezone().date()
        offered = [d for d in motivation.graph.desires_on(today) if d.offered is not None]
        triple_iri = offered[-1].triple if offered else None
    triple = motivation.graph.triples.get(triple_iri) if triple_iri is not None else None
    if triple is None or triple.situation.minute is None:
        return TurnOutcome(say=(replies.say("why_no_offer"),), decision=DecisionCode.MOTIVE_WHY, change=_KEEP)
    today = services.clock.now().astimezone().date()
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
    wanted: list[SEATriple] = sorted(
        (t for t in graph.triples.values() if motivation.settings.events[t.event.kind].wanted and not t.not_again
         and len(t.situation.days) >= habit.min_days and t.situation.minute is not None),
        key=lambda t: t.situation.minute or 0)
    if not wanted:
        return TurnOutcome(say=(replies.say("expect_nothing"),), decision=DecisionCode.EXPECT, change=_KEEP)
    wants = [replies.say("expect_want", item=t.event.item, hour=clock_words(t.situation.minute or 0)["hour"])
             for t in wanted]
    joined = replies.listed(tuple(wants))
    return TurnOutcome(say=(replies.say("expect_list", wants=joined),), decision=DecisionCode.EXPECT, change=_KEEP)
