"""'What can you do?' / 'help': example sentences from the live grammar and what was learned."""

from __future__ import annotations

from eli_kg.dialog import help as help_examples
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome, Services
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request


class Help(Handler):
    asks_when_unsure = False

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False  # the table as last seen is enough for a colour in an example

    def handle(self, turn: Turn) -> TurnOutcome:
        replies = turn.services.replies
        if turn.parser is None:
            return TurnOutcome(say=(replies.say("cant_do"),), decision=DecisionCode.UNSUPPORTED)
        said = help_examples.examples(help_examples.HelpTemplates.load(), turn.parser, turn.ctx.scene)
        return TurnOutcome(say=(replies.say("help", examples="; ".join(said)),), decision=DecisionCode.HELP,
                       change=StateChange(keep_pending=True))
