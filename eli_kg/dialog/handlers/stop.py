"""'Stop': never held up, never asked about."""

from __future__ import annotations

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import Request


class Stop(Handler):
    asks_when_unsure = False

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return TurnOutcome(say=(turn.services.replies.say("stopped"),), decision=DecisionCode.STOP)
