"""Answering questions about the scene: what colour, what is it, how many, where."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode, counted
from eli_kg.dialog.handover import run_routine
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.reasoning.decide import Decision


def answer_about(services: Services, ctx: TurnContext, target: URIRef) -> TurnOutcome:
    """A question about one object that the rules picked out."""
    replies = services.replies
    view = ctx.scene.objects[target]
    query = ctx.request.query
    if query == "what_color":
        return TurnOutcome(say=(replies.say("color_is", color=view.detected.colors.description),),
                       decision=DecisionCode.ANSWER, change=StateChange(focus=target))
    if query == "what_is":
        if view.model is None:
            return TurnOutcome(say=(replies.say("dont_know"),),
                               decision=DecisionCode.ANSWER_UNKNOWN, change=StateChange(focus=target))
        return TurnOutcome(say=(replies.say("name_is", name=view.model.name),), decision=DecisionCode.ANSWER,
                       change=StateChange(focus=target))
    if query == "where":
        pointing = run_routine(services, ctx, services.commands.pointing.routine, target).action
        return TurnOutcome(say=(replies.say("here"),), actions=(pointing,), decision=DecisionCode.ANSWER,
                       change=StateChange(focus=target))
    return TurnOutcome(say=(replies.say("cant_do"),), decision=DecisionCode.UNSUPPORTED)


def answer_count(services: Services, ctx: TurnContext, decision: Decision) -> TurnOutcome:
    """'How many Advil do you see?' -> 'I see two.'"""
    replies = services.replies
    np = ctx.request.noun_phrase
    name = np.name or np.dictated
    if name and not any(m.name.lower() == name.lower() for m in services.nouns.models()):
        return TurnOutcome(say=(replies.say("no_model", name=name),), decision=DecisionCode.ANSWER_UNKNOWN)
    count = decision.count or 0
    if count == 0:
        what = name or replies.phrase("things", adjectives=" ".join(w for w in (np.size, np.color) if w))
        return TurnOutcome(say=(replies.say("count_none", what=what),), decision=counted(0))
    focus = decision.candidates[0] if count == 1 else None
    return TurnOutcome(say=(replies.say("count_is", count=replies.number(count)),), decision=counted(count),
                   change=StateChange(focus=focus))
