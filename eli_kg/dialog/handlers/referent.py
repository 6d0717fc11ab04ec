"""The decide stage for requests about one object: the clingo rules pick it, or say why not.

Then the request's handler acts on it; a named item that is not seen is put to the
supervisor, which may offer another ("Do you want another antacid, Tums?").
"""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting, asking, handover, spatial
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.reasoning.decide import Decision, DecisionKind
from eli_kg.dialog.taught_explained import explained


def resolve(turn: Turn, handler: Handler, pending_utterance: URIRef, extra: tuple[str, ...] = (),
            from_utterance: bool = True) -> TurnOutcome:
    """Resolve the object the request is about, then act on it or say why not."""
    services, ctx = turn.services, turn.ctx
    needs = handler.referent_needs(ctx.request, services)
    facts = services.facts.build(ctx.utterance if from_utterance else None, needs, extra)
    decision = services.reasoner.decide(facts)
    return explained(services, ctx, decision, facts, _decided(turn, handler, decision, pending_utterance))


def _decided(turn: Turn, handler: Handler, decision: Decision, pending_utterance: URIRef) -> TurnOutcome:
    services, ctx = turn.services, turn.ctx
    if decision.kind is DecisionKind.ACT and decision.target is not None:
        return handler.act_on(turn, decision.target)
    if decision.kind is DecisionKind.COUNT:
        return asking.answer_count(services, ctx, decision)
    np = ctx.request.noun_phrase
    if decision.kind in (DecisionKind.CONFUSED, DecisionKind.SUGGEST):  # unsure which landmark? ask that first
        asked = spatial.ask_landmark(services, ctx, decision, pending_utterance, plural_ok=np.relation == "between")
        if asked is not None:
            return asked
    if decision.kind is DecisionKind.NONE and (np.name or np.dictated):
        return missing_item(turn, np.name or np.dictated or "")
    return acting.unresolved(services, ctx, decision, pending_utterance)


def target_if_unique(turn: Turn) -> URIRef | None:
    """The one object the utterance means, if the rules can tell; else None (no questions asked)."""
    services = turn.services
    decision = services.reasoner.decide(services.facts.build(turn.ctx.utterance, ("unique",)))
    return decision.target if decision.kind in (DecisionKind.ACT, DecisionKind.CONFIRM_NAME) else None


def missing_item(turn: Turn, name: str) -> TurnOutcome:
    """A named item that is not seen: say so, and let the supervisor offer another."""
    services, ctx = turn.services, turn.ctx
    has_model = any(m.name.lower() == name.lower() for m in services.nouns.models())
    first = services.replies.say("no_model", name=name) if not has_model else \
        services.replies.say("none_seen", description=services.replies.phrase("np_named", name=name))
    action = ctx.request.command or ctx.request.verb or services.commands.giving.name
    verdict = handover.vet(services, acting.proposal(services, ctx, action, name, None))
    if verdict.kind == "counter" and verdict.alternative:
        drug_class = verdict.drug_class or services.replies.phrase("drug_class_unnamed")
        offer = services.replies.say("counter", drug_class=drug_class, alternative=verdict.alternative)
        return TurnOutcome(say=(first, offer), decision=DecisionCode.COUNTER,
                       change=StateChange(ask="offer", ask_utterance=ctx.utterance, offered_item=verdict.alternative))
    return TurnOutcome(say=(first,), decision=DecisionCode.NONE)
