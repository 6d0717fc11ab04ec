"""Run the dialog rules over a turn's facts and read the decision back as atoms."""

from __future__ import annotations

import enum
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import clingo
from rdflib import URIRef

from eli_kg.clingo_runner import Solution, solve
from eli_kg.reasoning.facts import FactBase, Ground, rule_constants
from eli_kg.reasoning.relevance import Relevance
from eli_kg.reasoning.rulebook import RuleBook


class DecisionKind(enum.Enum):
    """What the rules decided for a request about objects."""

    ACT = "act"  # one referent, within the arm's limits
    SUGGEST = "suggest"  # two candidates: point at one, "Do you mean this one?"
    CONFIRM_NAME = "confirm_name"  # one, found by another robot's view of a name: "Is this the Tums?"
    CONFUSED = "confused"  # several: "Which of the N things do you mean?"
    NONE = "none"  # nothing fits what was said
    REFUSE = "refuse"  # one referent the arm cannot handle (too big, out of reach)
    COUNT = "count"  # how many fit
    YES = "yes"  # a yes/no question (rules/questions.lp): it is so
    CAUTION = "caution"  # one referent a graded taught rule ("usually don't") asks about first
    NO = "no"  # ... it is not: `count` is how many fit, or `reason` what the object is instead


@dataclass(frozen=True)
class Decision:
    kind: DecisionKind
    target: URIRef | None = None
    count: int | None = None
    reason: str | None = None  # for REFUSE: too_big | out_of_reach
    candidates: tuple[URIRef, ...] = ()
    solve_seconds: float = 0.0
    grounds: tuple[tuple[URIRef, ...], ...] = ()  # what each landmark may be ("next to the cup")
    sizes: Mapping[URIRef, str] = field(default_factory=dict)  # graded size of each object: big | medium | small
    fired: tuple[tuple[str, URIRef], ...] = ()  # taught rules that applied (rules/taught.lp fired/2): rule id, object


@dataclass(frozen=True)
class Verdict:
    """A yes/no relation or comparison (rules/relations.lp): yes, or no and why
    (a direction such as behind, between, same, opposite); for "which": the winner."""

    yes: bool
    reason: str | None = None
    which: URIRef | None = None
    same: bool = False
    dimension: str | None = None  # what was compared: size, height, width


class Reasoner:
    """Grounds and solves rules + facts with clingo; the program is deterministic (one model)."""

    def __init__(self, rules: RuleBook, constants: Mapping[str, int] | None = None):
        self.rules = rules
        self.constants = rule_constants() if constants is None else constants
        self.relevance = Relevance()

    def solve(self, facts: str) -> Solution:
        """The rules that can fire on these facts, ground and solved with them."""
        return solve(self.relevance.live(self.rules.texts, facts), facts, self.constants)

    def decide(self, facts: FactBase) -> Decision:
        started = time.perf_counter()
        grounds = self._grounds(facts.scene, facts.grounds)
        solution = self.solve("\n".join(facts.atoms + _ground_atoms(grounds)))
        decision = _read(solution.shown, facts.objects, time.perf_counter() - started)
        return replace(decision, grounds=tuple(tuple(facts.objects[o] for o in g) for g in grounds))

    def verdict(self, facts: FactBase, extra: Sequence[str]) -> Verdict:
        """Check a relation or comparison over the landmarks' objects (`extra`: subject/asked/compare)."""
        grounds = self._grounds(facts.scene, facts.grounds)
        solution = self.solve("\n".join(facts.scene + tuple(extra) + _ground_atoms(grounds)))
        shown = solution.shown
        which = next((facts.objects[s.arguments[0].name] for s in shown if s.name == "which_one"), None)
        same = any(s.name == "which_same" for s in shown)
        dimension = next((str(s.arguments[0]) for s in shown if s.name == "compared"), None)
        if any(s.name == "verdict" and len(s.arguments) == 1 for s in shown):
            return Verdict(True, which=which, same=same, dimension=dimension)
        reasons = sorted(str(s.arguments[1]) for s in shown if s.name == "verdict" and len(s.arguments) == 2)
        return Verdict(False, reasons[0] if reasons else None, which=which, same=same, dimension=dimension)

    def _grounds(self, scene: tuple[str, ...], grounds: Sequence[Ground]) -> tuple[tuple[str, ...], ...]:
        """What each landmark may be: its own pattern resolved over the same scene, its landmarks first."""
        found: list[tuple[str, ...]] = []
        for ground in grounds:
            if ground.meant:  # the person said which object it is ("Which white thing?" - "the box")
                found.append(ground.meant)
                continue
            inner = self._grounds(scene, ground.grounds)
            atoms = scene + ground.wants + ("needs(ground).",) + _ground_atoms(inner)
            solution = self.solve("\n".join(atoms))
            found.append(tuple(sorted(s.arguments[0].name for s in solution.shown if s.name == "candidate")))
        return tuple(found)


def _ground_atoms(grounds: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
    return tuple(f"ground({k},{o})." for k, objects in enumerate(grounds, start=1) for o in objects)


def _read(symbols: Sequence[clingo.Symbol], objects: Mapping[str, URIRef], seconds: float) -> Decision:
    candidates = tuple(sorted((objects[s.arguments[0].name] for s in symbols if s.name == "candidate"), key=str))
    sizes = {objects[s.arguments[0].name]: s.arguments[1].name for s in symbols if s.name == "size_grade"}
    decision = _decision(symbols, objects, candidates, seconds)
    fired = tuple(sorted((s.arguments[0].name, objects[s.arguments[1].name]) for s in symbols
                         if s.name == "fired" and s.arguments[1].name in objects))
    if fired:
        decision = replace(decision, fired=fired)
    return replace(decision, sizes=sizes) if sizes else decision


def _decision(symbols: Sequence[clingo.Symbol], objects: Mapping[str, URIRef], candidates: tuple[URIRef, ...],
              seconds: float) -> Decision:
    for symbol in symbols:
        if symbol.name != "decision":
            continue
        args = symbol.arguments
        kind = DecisionKind(args[0].name)
        if kind in (DecisionKind.ACT, DecisionKind.SUGGEST, DecisionKind.CONFIRM_NAME, DecisionKind.CAUTION):
            return Decision(kind, target=objects[args[1].name], candidates=candidates, solve_seconds=seconds)
        if kind is DecisionKind.REFUSE:
            return Decision(kind, target=objects[args[2].name], reason=args[1].name,
                            candidates=candidates, solve_seconds=seconds)
        if kind is DecisionKind.CONFUSED or kind is DecisionKind.COUNT:
            return Decision(kind, count=args[1].number, candidates=candidates, solve_seconds=seconds)
        if kind is DecisionKind.NO and len(args) > 1:
            if args[1].type is clingo.SymbolType.Number:
                return Decision(kind, count=args[1].number, candidates=candidates, solve_seconds=seconds)
            return Decision(kind, reason=args[1].name, candidates=candidates, solve_seconds=seconds)
        return Decision(kind, candidates=candidates, solve_seconds=seconds)
    # Every request the agent sends has needs(unique) or needs(count); a rules edit that
    # decides nothing is reported as "nothing fits" rather than guessed at.
    return Decision(DecisionKind.NONE, candidates=candidates, solve_seconds=seconds)
