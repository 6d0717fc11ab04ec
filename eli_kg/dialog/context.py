"""What every turn handler gets (TurnContext, Services) and gives back (TurnOutcome)."""

from __future__ import annotations

from dataclasses import dataclass, field
from collections.abc import Callable
from datetime import datetime
from typing import TYPE_CHECKING, Protocol

from rdflib import Literal, URIRef

from actuation.body import Target
from actuation.obstacles import Obstacle
from eli_kg.clock import Clock
from eli_kg.commands import CommandTable
from eli_kg.decisions import DecisionCode
from eli_kg.replies import Replies
from eli_kg.dialog.state import DialogState, StateChange
from eli_kg.embodiment import ActionRecord
from eli_kg.interpret import Request
from eli_kg.language.lexicon import LearnedWord
from eli_kg.learning.nouns import Nouns
from eli_kg.learning.procedures import ProcedureStore
from eli_kg.memory import Memory
from eli_kg.orders.store import ConditionCache
from eli_kg.reasoning.decide import Reasoner
from eli_kg.reasoning.facts import FactBuilder, RuleLimits
from eli_kg.scene_bridge import SceneSnapshot
from eli_kg.supervisor.protocol import Proposal, Verdict
from eli_kg.taught.because import Because

if TYPE_CHECKING:  # the motivation engine builds on the dialog: imported for its type only
    from eli_kg.dialog.own_accord import Motivation


class Robot(Protocol):
    """The body as the dialog sees it: run a routine, report what physically happened."""

    limits: RuleLimits

    @property
    def holding(self) -> Obstacle | None:
        """What the hand holds now, as perceived before it was taken (None: nothing)."""

    def run(self, routine: str, target: Target | None, numbers: tuple[float, ...],
            target_iri: URIRef | None = None, may_release: Callable[[], bool] = ...) -> ActionRecord: ...


class Vetter(Protocol):
    """The supervisor as the dialog sees it (eli_kg.supervisor.client.SupervisorClient)."""

    def vet(self, proposal: Proposal) -> Verdict: ...

    def record_dose(self, patient: str, drug: str, time: datetime, robot: str, item_kind: str | None = None) -> bool: ...


@dataclass(frozen=True)
class Services:
    """Everything a handler may use; built once per Agent, passed explicitly."""

    memory: Memory
    robot: Robot
    clock: Clock
    vetter: Vetter | None
    reasoner: Reasoner
    facts: FactBuilder
    replies: Replies
    commands: CommandTable
    nouns: Nouns
    procedures: ProcedureStore
    robot_id: str = "eli"
    patient: str = "patient"
    motivation: "Motivation | None" = None  # own-accord offers (issue 17); None: switched off
    order_conditions: ConditionCache = field(default_factory=ConditionCache)  # standing orders read once per change


@dataclass(frozen=True)
class TurnContext:
    """One utterance being handled."""

    utterance: URIRef
    request: Request
    state: DialogState
    scene: SceneSnapshot
    at: Literal  # the clock's time as an xsd:dateTime literal


@dataclass(frozen=True)
class TurnOutcome:
    """A handler's result: words to say, routines run, the decision, the state change."""

    say: tuple[str, ...] = ()
    actions: tuple[ActionRecord, ...] = ()
    decision: str = DecisionCode.NONE  # eli_kg/decisions.py; its replies are in replies.toml
    change: StateChange = field(default_factory=StateChange)
    lexicon_changed: bool = False
    models_changed: bool = False
    because: Because | None = None  # why it was decided, recorded for "why?" (eli_kg/taught/because.py)
    # the words this turn added to the lexicon, when it knows them all: the parser takes them
    # without reading the whole lexicon again (a verb defined in words, issue 22)
    learned_words: tuple[LearnedWord, ...] = ()
