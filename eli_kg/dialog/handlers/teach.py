"""Teaching a verb (Figs. 11, 20): an unknown verb or "let me show you how to ..." opens a
lesson; "that is how you ..." closes it; "X means Y" corrects a misheard word."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog import teaching
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import Request


class UnknownVerb(Handler):
    """'Poke the thing in the middle' before poke was taught: the lesson opens."""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return not request.noun_phrase.is_empty

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        if ctx.request.noun_phrase.is_empty:
            return teaching.open_procedure(services, ctx, ctx.request.verb, None, 0, "dont_know_verb0")
        return self.act_on_or_none(turn, referent.target_if_unique(turn))

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        return self.act_on_or_none(turn, target)

    def act_on_or_none(self, turn: Turn, target: URIRef | None) -> TurnOutcome:
        return teaching.open_procedure(turn.services, turn.ctx, turn.ctx.request.verb, target, 1, "dont_know_verb")


class TeachOpen(Handler):
    """'Let me show you how to poke something.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return not request.noun_phrase.is_empty

    def handle(self, turn: Turn) -> TurnOutcome:
        request = turn.ctx.request
        target = referent.target_if_unique(turn) if not request.noun_phrase.is_empty else None
        arity = 1 if request.takes_object else 0
        return teaching.open_procedure(turn.services, turn.ctx, request.verb, target, arity,
                                       "teach_open" if arity else "teach_open0")


class TeachFinish(Handler):
    """'That is how you poke something.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return teaching.finish_procedure(turn.services, turn.ctx, turn.reserved)


class Correct(Handler):
    """'Offering means aspirin.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return teaching.correct_word(turn.services, turn.ctx)
