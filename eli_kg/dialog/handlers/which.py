"""'Which is bigger, the red one or the blue one?': the rules compare the two
(rules/relations.lp); the robot points at the one that is and names it."""

from __future__ import annotations

from eli_kg.dialog import spatial
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.handover import run_routine
from eli_kg.dialog.state import StateChange


class Which(Handler):
    asks_when_unsure = False  # pointing harms nothing

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        facts = services.facts.build(ctx.utterance, ("unique",))
        decision = services.reasoner.decide(facts)
        unclear = spatial.unclear_landmark(services, ctx, decision)
        if unclear is not None:
            return unclear
        verdict = services.reasoner.verdict(facts, (f"asked_compare({ctx.request.compare}).",))
        if verdict.which is None:
            return TurnOutcome(say=(services.replies.say("which_same", dimension=verdict.dimension or "size"),),
                           decision=DecisionCode.ANSWER_SAME)
        pointing = run_routine(services, ctx, "Point", verdict.which).action
        said = spatial.sentence(services.replies.say("which_is", what=spatial.listing(services, ctx, [verdict.which]),
                                                     comparative=ctx.request.compare or ""))
        return TurnOutcome(say=(said,), actions=(pointing,), decision=DecisionCode.ANSWER,
                       change=StateChange(focus=verdict.which))
