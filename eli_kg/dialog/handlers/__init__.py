"""The request handlers, one registry: a new kind of request is one handler module and one line here."""

from __future__ import annotations

from eli_kg.dialog.handlers.amend import Amend, Forget, Undo
from eli_kg.dialog.handlers.answer import Answer
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.handlers.command import Command
from eli_kg.dialog.handlers.help import Help
from eli_kg.dialog.handlers.kind import Kind
from eli_kg.dialog.handlers.knowledge import KnowQuestion, Tell
from eli_kg.dialog.handlers.learned_verb import LearnedVerb
from eli_kg.dialog.handlers.motive import Motive
from eli_kg.dialog.handlers.naming import Naming
from eli_kg.dialog.handlers.orders import Orders
from eli_kg.dialog.handlers.place import Place
from eli_kg.dialog.handlers.procedure import AddStep, Define, Instead, Meaning, Say, Sequence, UndoChange
from eli_kg.dialog.handlers.question import Question
from eli_kg.dialog.handlers.query import Query
from eli_kg.dialog.handlers.related import Related
from eli_kg.dialog.handlers.stop import Stop
from eli_kg.dialog.handlers.taught_rule import TaughtRuleHandler
from eli_kg.dialog.handlers.why import Why
from eli_kg.dialog.handlers.teach import Correct, TeachFinish, TeachOpen, UnknownVerb
from eli_kg.dialog.handlers.verify import Verify
from eli_kg.dialog.handlers.which import Which
from eli_kg.interpret import RequestKind

HANDLERS: dict[RequestKind, Handler] = {
    RequestKind.COMMAND: Command(),
    RequestKind.QUERY: Query(),
    RequestKind.FACT: Naming(),
    RequestKind.ANSWER: Answer(),
    RequestKind.LEARNED_VERB: LearnedVerb(),
    RequestKind.UNKNOWN_VERB: UnknownVerb(),
    RequestKind.TEACH_OPEN: TeachOpen(),
    RequestKind.TEACH_FINISH: TeachFinish(),
    RequestKind.CORRECT: Correct(),
    RequestKind.KIND: Kind(),
    RequestKind.STOP: Stop(),
    RequestKind.RELATED: Related(),
    RequestKind.VERIFY: Verify(),
    RequestKind.WHICH: Which(),
    RequestKind.QUESTION: Question(),
    RequestKind.HELP: Help(),
    RequestKind.PLACE: Place(),
    RequestKind.TAUGHT_RULE: TaughtRuleHandler(),
    RequestKind.WHY: Why(),
    RequestKind.TELL: Tell(),
    RequestKind.KNOW_QUESTION: KnowQuestion(),
    RequestKind.AMEND: Amend(),
    RequestKind.FORGET: Forget(),
    RequestKind.UNDO: Undo(),
    RequestKind.SEQUENCE: Sequence(),
    RequestKind.DEFINE: Define(),
    RequestKind.ADD_STEP: AddStep(),
    RequestKind.MEANING: Meaning(),
    RequestKind.UNDO_CHANGE: UndoChange(),
    RequestKind.INSTEAD: Instead(),
    RequestKind.SAY: Say(),
    RequestKind.MOTIVE: Motive(),
    RequestKind.STANDING: Orders(),  # standing orders (issue 22 item 3)
}

__all__ = ["HANDLERS", "Handler", "Turn"]
