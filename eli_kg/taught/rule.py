"""A taught rule as a value: what it is about (a condition over objects) and what follows.

Built from a request said in words (`rule_from_request`), kept as RDF (taught/store.py) and
compiled to clingo (taught/compile.py). A condition is a set of (feature, value) pairs every
one of which must hold of an object; features are generic, so a rule scoped to a name, a
kind, an owner, a colour, a shape, a place on the table or a taught quality is one shape.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, replace
from datetime import datetime

from rdflib import URIRef

from eli_kg.interpret import NounPhrase, Request

FEATURES = ("color", "name", "shape", "position", "quality", "owner", "kind")  # taught:color ...
GRADE_WEIGHTS = {"always": 100, "never": 100, "usually": 80, "normally": 80, "generally": 80, "often": 60,
                 "sometimes": 30, "rarely": 10, "usually_not": 80}
ABSOLUTE = 100
HOLDS_FROM = 50  # a quality a general rule gives holds when the rule's weight is at least this


class RuleKind(enum.StrEnum):
    FORBID = "forbid"
    PERMIT = "permit"
    PROPERTY = "property"


@dataclass(frozen=True)
class Condition:
    """What an object must be: (feature, value) pairs, sorted, all of which must hold."""

    pairs: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        for feature, _ in self.pairs:
            if feature not in FEATURES:
                raise ValueError(f"not a rule condition feature: {feature!r} (one of {', '.join(FEATURES)})")
        object.__setattr__(self, "pairs", tuple(sorted(set(self.pairs))))

    def value(self, feature: str) -> str | None:
        return next((v for f, v in self.pairs if f == feature), None)

    def folded(self) -> tuple[tuple[str, str], ...]:
        """The pairs with values casefolded: names match whatever their case ('Tylenol', 'tylenol')."""
        return tuple(sorted((f, v.casefold()) for f, v in self.pairs))

    def same_as(self, other: "Condition") -> bool:
        return self.folded() == other.folded()

    def overlaps(self, other: "Condition") -> bool:
        """Some object could fit both: no feature both give has two different values."""
        mine = dict(self.folded())
        return all(mine.get(f, v) == v for f, v in other.folded())


@dataclass(frozen=True)
class TaughtRule:
    """One rule: a prohibition or permission of an action, or a quality things have."""

    kind: RuleKind
    condition: Condition
    action: str | None = None  # FORBID / PERMIT: a command name (data/commands.toml)
    quality: str | None = None  # PROPERTY: the quality given
    holds: bool = True  # PROPERTY: "... is never fragile" denies it
    weight: int = ABSOLUTE
    sentence: str = ""
    iri: URIRef | None = None
    order: int = 0
    at: datetime | None = None
    protects: URIRef | None = None  # whom a prohibition was said for: the speaker
    awaiting: bool = False  # a conflict with an earlier rule is being asked about
    exception_to: URIRef | None = None
    noun: str | None = None  # the noun said ("cup" of "never touch Anna's cup"): how it is said back
    owner_label: str | None = None  # the owner's name as memory has it ("me": the patient); read, not stored

    @property
    def absolute(self) -> bool:
        return self.weight >= ABSOLUTE

    def same_scope(self, other: "TaughtRule") -> bool:
        return self.condition.same_as(other.condition) and self.action == other.action and self.quality == other.quality

    def disagrees(self, other: "TaughtRule", covers: "ActionCover") -> bool:
        """The two rules say opposite things about some object (one forbids what the other
        permits, or one gives a quality the other denies)."""
        if not self.condition.overlaps(other.condition):
            return False
        if self.kind is RuleKind.PROPERTY or other.kind is RuleKind.PROPERTY:
            return self.kind is other.kind and self.quality == other.quality and self.holds != other.holds
        deontic = {self.kind, other.kind} == {RuleKind.FORBID, RuleKind.PERMIT}
        return deontic and covers.related(self.action or "", other.action or "")


@dataclass(frozen=True)
class ActionCover:
    """Which commands a rule about an action is about: touching (grab) covers giving and placing."""

    covered: dict[str, tuple[str, ...]]

    def covers(self, action: str) -> tuple[str, ...]:
        return (action, *self.covered.get(action, ()))

    def related(self, first: str, second: str) -> bool:
        return second in self.covers(first) or first in self.covers(second)


def condition_of(np: NounPhrase) -> Condition:
    """A noun phrase's features as a rule condition ('the glass things on the right')."""
    pairs = [(f, v) for f, v in (("color", np.color), ("name", np.name or np.dictated),
                                 ("shape", np.shape), ("position", np.position), ("quality", np.quality)) if v]
    return Condition(tuple(pairs))


def rule_from_request(request: Request, sentence: str) -> TaughtRule:
    """The rule a TAUGHT_RULE request says (not 'forget that rule')."""
    condition = condition_of(request.noun_phrase)
    if request.rule == "property":
        grade = request.grade or "always"
        return TaughtRule(RuleKind.PROPERTY, condition, quality=request.quality, holds=grade != "never",
                          weight=GRADE_WEIGHTS.get(grade, ABSOLUTE), sentence=sentence)
    kind = RuleKind.FORBID if request.rule == "forbid" else RuleKind.PERMIT
    weight = GRADE_WEIGHTS.get(request.grade or "", ABSOLUTE) if kind is RuleKind.FORBID else ABSOLUTE
    return TaughtRule(kind, condition, action=request.command, weight=weight, sentence=sentence)


def as_confirmed(rule: TaughtRule, exception_to: URIRef | None) -> TaughtRule:
    return replace(rule, awaiting=False, exception_to=exception_to)
