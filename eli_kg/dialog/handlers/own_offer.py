"""The person's answer to an own-accord offer, and what it teaches the motivation graph.

"Yes" carries the offer out as the command it stands for (vetted again, at the moment of the
hand-over) and raises the triple's interest; "no, thanks" lowers it; "no thanks, don't
offer that again" stops the triple from ever leading to an offer.
"""

from __future__ import annotations

from dataclasses import replace
from datetime import datetime

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.handover import releases_to_person
from eli_kg.interpret import NounPhrase
from eli_kg.memory import GraphName
from eli_kg.motivation.graph import MotivationGraph
from eli_kg.motivation.terms import MOTIVE
from eli_kg.motivation.timeband import band_day
from eli_kg.clingo_runner import name_term

OWN_OFFER_QUESTION = "own_offer"  # eli:pendingQuestion of the robot's own offer


def offer_triple(services: Services, utterance: URIRef | None) -> URIRef | None:
    """The S-E-A triple an own-accord offer (its utterance node) came from."""
    if utterance is None:
        return None
    found = services.memory.graph(GraphName.DIALOG).value(utterance, MOTIVE.offerOf)
    return URIRef(str(found)) if found is not None else None


def answer_own_offer(turn: Turn, handler: Handler) -> TurnOutcome:
    services, ctx = turn.services, turn.ctx
    state, replies, motivation = ctx.state, services.replies, services.motivation
    triple = offer_triple(services, state.pending_utterance)
    now = services.clock.now().astimezone()
    if ctx.request.answer == "yes" and state.offered_item and state.pending_utterance is not None:
        pending = turn.history.request_of(state.pending_utterance)
        offered = turn.about(replace(ctx, request=replace(pending, noun_phrase=NounPhrase(name=state.offered_item))))
        outcome = referent.resolve(offered, handler, state.pending_utterance,
                                   extra=(f"want(name,{name_term(state.offered_item)}).",), from_utterance=False)
        taken = any(releases_to_person(a.routine) and a.status == "done" for a in outcome.actions)
        if motivation is not None and triple is not None and taken:
            adjust(motivation.graph, triple, now, add=motivation.settings.approval.accepted, seen_today=True)
        return outcome
    if motivation is not None and triple is not None:
        adjust(motivation.graph, triple, now, scale=motivation.settings.approval.refused, refused=True,
               not_again=ctx.request.feedback == "not_again")
    if ctx.request.feedback == "not_again":
        return TurnOutcome(say=(replies.say("not_again"),), decision=DecisionCode.NOT_AGAIN)
    return TurnOutcome(say=(replies.say("never_mind"),), decision=DecisionCode.DECLINED)


def adjust(graph: MotivationGraph, triple: URIRef, now: datetime, add: float = 0.0, scale: float = 1.0,
           refused: bool = False, not_again: bool = False, seen_today: bool = False) -> None:
    """Change a triple's interest by the person's approval (written in the turn's transaction)."""
    old = graph.triples.get(triple)
    if old is None:
        return
    days, day = old.situation.days, band_day(now, old.situation.minute)  # 00:05 in a 23:50 band: the evening's
    if seen_today and day not in days:
        days = tuple(sorted(days + (day,)))
    graph.put(replace(old, interest=min(1.0, max(0.0, old.interest * scale + add)), last_seen=now if add > 0 else old.last_seen,
                      refused=old.refused + (1 if refused else 0), not_again=old.not_again or not_again,
                      count=old.count + (1 if seen_today else 0), situation=replace(old.situation, days=days)))

