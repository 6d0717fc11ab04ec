"""What a request handler is and what it gets (issue 16): one small object per kind of request.

The agent asks the request's handler whether it needs a fresh look at the table, then hands
it the turn. A handler about one object says what that object must be (`referent_needs`:
unique, graspable, reachable ...) and how to act on it once the rules have picked it
(`act_on`); `referent.resolve` is that shared decide stage, the vetting and acting happen in
`dialog/acting.py` and `dialog/handover.py`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Protocol

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.interpret import Request, RequestKind
from eli_kg.language import Parser
from eli_kg.scene_bridge import SceneSnapshot


class DialogHistory(Protocol):
    """Earlier utterances, so that an answer can carry out what a question was about."""

    def request_of(self, utterance: URIRef) -> Request: ...


@dataclass(frozen=True)
class Turn:
    """One turn as a handler sees it: the services, the utterance's context, the registry."""

    services: Services
    ctx: TurnContext
    reserved: frozenset[str]  # words a name may not be: the grammar's own
    handlers: Mapping[RequestKind, "Handler"]
    history: DialogHistory
    look: Callable[[], SceneSnapshot]  # look at the table again (after the arm moved things)
    parser: Parser | None = None  # the live grammar and learned words (help draws its examples from them)

    def about(self, ctx: TurnContext) -> Turn:
        """The same turn about another request (the one a pending question is about)."""
        return replace(self, ctx=ctx)

    def rerun_pending(self) -> TurnOutcome:
        """Carry out the request the pending question was about, as if it had just been said."""
        utterance = self.ctx.state.pending_utterance
        assert utterance is not None
        pending = self.history.request_of(utterance)
        again = self.about(replace(self.ctx, request=pending, utterance=utterance))
        return self.handlers[pending.kind].handle(again)


class Handler(ABC):
    """One kind of request. `handle` is the one method to write; the rest have common answers."""

    asks_when_unsure = True  # speech heard only on a second hearing is confirmed first

    def looks_at_table(self, request: Request, services: Services) -> bool:
        """Whether the request is about the table, so the robot looks (parking the arm) first."""
        return True

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        """What the object the request is about must be, for the rules (data/commands.toml)."""
        return ("unique",)

    @abstractmethod
    def handle(self, turn: Turn) -> TurnOutcome:
        """Decide, vet and act on the request; what to say and how the dialog state changes."""

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        """Do the request to the object the rules picked (handlers about an object override this)."""
        return TurnOutcome(say=(turn.services.replies.say("cant_do"),), decision=DecisionCode.UNSUPPORTED)
