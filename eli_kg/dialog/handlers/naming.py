"""Naming an object: "this object is aspirin", "the object on the right is called Tums"."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.dialog import teaching
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn


class Naming(Handler):
    def handle(self, turn: Turn) -> TurnOutcome:
        refused = teaching.refuse_name(turn.services, turn.ctx.request.asserted_name or "", turn.reserved)
        return refused if refused is not None else referent.resolve(turn, self, turn.ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        return teaching.name_object(turn.services, turn.ctx, target, turn.reserved)
