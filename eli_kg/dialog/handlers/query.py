"""A question about the table: what colour, what is it, where is it, how many."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog import asking
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import Request


class Query(Handler):
    asks_when_unsure = False  # a wrong answer harms nothing

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        return services.commands.query_needs.get(request.query or "", ("unique",))

    def handle(self, turn: Turn) -> TurnOutcome:
        return referent.resolve(turn, self, turn.ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        return asking.answer_about(turn.services, turn.ctx, target)
