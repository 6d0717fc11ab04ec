"""What a named item is: "Excedrin is a kind of aspirin", "it is a medicine" (dialog/item_kinds.py)."""

from __future__ import annotations

from eli_kg.dialog import item_kinds
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn


class Kind(Handler):
    def handle(self, turn: Turn) -> TurnOutcome:
        return item_kinds.tell_kind(turn.services, turn.ctx, turn.rerun_pending)
