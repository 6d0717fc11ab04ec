"""A built-in command ("grab the blue thing", "extend your hand"): its routine, from data/commands.toml."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import Request


class Command(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        spec = services.commands.commands.get(request.command or "")
        return spec is not None and spec.needs_object

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        spec = services.commands.commands.get(request.command or "")
        return spec.needs if spec else ()

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        spec = services.commands.commands.get(ctx.request.command or "")
        if spec is None:
            return TurnOutcome(say=(services.replies.say("cant_do"),), decision=DecisionCode.UNSUPPORTED)
        if not spec.needs_object:
            return acting.perform_command(services, ctx, spec, None)
        return referent.resolve(turn, self, ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        services = turn.services
        return acting.perform_command(services, turn.ctx, services.commands.commands[turn.ctx.request.command or ""],
                                      target)
