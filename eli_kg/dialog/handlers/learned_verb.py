"""A verb the robot was taught ("poke the red object"): its procedure, step by step."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import Request


class LearnedVerb(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        procedure = services.procedures.by_verb(request.verb or "")
        return procedure is not None and procedure.arity > 0

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        return ("unique", "reach")

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        procedure = services.procedures.by_verb(ctx.request.verb or "")
        if procedure is None:
            return _unknown(turn)
        if procedure.arity == 0:
            return acting.perform_learned(services, ctx, procedure, None)
        return referent.resolve(turn, self, ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        procedure = turn.services.procedures.by_verb(turn.ctx.request.verb or "")
        if procedure is None:
            return _unknown(turn)
        return acting.perform_learned(turn.services, turn.ctx, procedure, target)


def _unknown(turn: Turn) -> TurnOutcome:
    return TurnOutcome(say=(turn.services.replies.say("dont_know_verb", verb=turn.ctx.request.verb),),
                   decision=DecisionCode.UNKNOWN_VERB)
