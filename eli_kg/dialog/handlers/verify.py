"""Yes/no about a relation or a comparison: "is the blue block next to the cup?",
"is it taller than the green thing?" -> "Yes." / "No, it's behind the cup." The rules
(rules/relations.lp) judge; the subject is resolved as any referent, the landmark must be one.
"""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog import acting, spatial
from eli_kg.dialog.describe import OPPOSITE_PHRASES
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.reasoning.decide import DecisionKind


class Verify(Handler):
    asks_when_unsure = False  # a wrong answer harms nothing

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",)))
        if decision.kind is DecisionKind.ACT and decision.target is not None:
            return self.act_on(turn, decision.target)
        return acting.unresolved(services, ctx, decision, ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request = ctx.request
        utterance = ctx.state.pending_utterance if ctx.state.pending_utterance is not None else ctx.utterance
        facts = services.facts.build(utterance, ("unique",))
        decision = services.reasoner.decide(facts)
        between = request.relation == "between"
        unclear = spatial.unclear_landmark(services, ctx, decision, plural_ok=between)
        if unclear is not None:
            return unclear
        asked = f"asked_compare({request.compare})." if request.compare else f"asked({request.relation})."
        verdict = services.reasoner.verdict(facts, (f"subject({spatial.constant_of(facts.objects, target)}).", asked))
        landmark = " and ".join(spatial.landmark_words(services, ctx, lm, found)
                                for lm, found in zip(request.noun_phrase.landmarks, decision.grounds))
        replies = services.replies
        if verdict.yes:
            say = replies.say("yes")
        elif request.compare and verdict.reason == "same":
            say = replies.say("compare_same", dimension=verdict.dimension or "size")
        elif request.compare:
            say = replies.say("compare_no", comparative=replies.phrase(OPPOSITE_PHRASES[request.compare or "bigger"]), landmark=landmark)
        elif between or verdict.reason in (None, "between"):
            say = replies.say("not_between")
        else:
            say = replies.say("relation_no", relation=spatial.relation_words(services, verdict.reason),
                              landmark=landmark)
        return TurnOutcome(say=(say,), decision=DecisionCode.ANSWER_YES if verdict.yes else DecisionCode.ANSWER_NO,
                       change=StateChange(focus=target))
