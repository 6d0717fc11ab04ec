"""A question about the whole table (issue 20): "is there a red thing?", "what do you see?",
"which object is the biggest?", "what color are the big ones?", "is it big?"."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog import scene_questions
from eli_kg.dialog.context import TurnOutcome, Services
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.taught_questions import answer_quality
from eli_kg.interpret import Request
from eli_kg.reasoning.decide import DecisionKind


class Question(Handler):
    asks_when_unsure = False  # a wrong answer harms nothing

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        return services.commands.query_needs.get(request.query or "", ("plural",))

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request = ctx.request
        if request.query == "check":  # about one object: resolved (and asked about) first
            return referent.resolve(turn, self, ctx.utterance)
        unknown = scene_questions.unknown_name(services, request.noun_phrase)
        if unknown is not None:
            return unknown
        decision = services.reasoner.decide(services.facts.build(ctx.utterance, self.referent_needs(request, services)))
        if decision.kind in (DecisionKind.YES, DecisionKind.NO):
            return scene_questions.answer_exists(services, ctx, decision)
        if request.query == "which":
            return scene_questions.answer_which(services, ctx, decision)
        return scene_questions.answer_list(services, ctx, decision)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        if turn.ctx.request.quality:  # "is the cup fragile?": what the taught rules say of it
            return answer_quality(turn.services, turn.ctx, target)
        return scene_questions.answer_check(turn.services, turn.ctx, target)
