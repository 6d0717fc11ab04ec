"""Supervisor decisions as a clingo program (rules/supervisor.lp): facts in, one verdict out.

The program is read and checked once at start-up (errors name the file and line);
each proposal grounds it afresh with that proposal's facts, so calls share no state. It runs through eli_kg/clingo_runner.py, as the dialog's rules
do, but needs none of them: the supervisor is its own process.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, cast

import clingo

from eli_kg.clingo_runner import RulesError, RuleText, clingo_string, read_rules, solve
from eli_kg.paths import RULES_DIR

RULES_PATH = RULES_DIR / "supervisor.lp"
CHECK_PROPOSAL = RULES_DIR / "check" / "supervisor_proposal.lp"
RulesVerdictKind = Literal["accept", "veto", "counter"]  # what the rules may decide
CLINGO_INT_MAX = 2**31 - 1  # clingo integers are 32-bit: longer ages are clamped


@dataclass(frozen=True)
class Candidate:
    """A medication the robot can see on the table, with its classes."""

    name: str
    classes: frozenset[str]


@dataclass(frozen=True)
class ClassSeconds:
    """A number of seconds about a drug class: a minimum interval, or the last dose's age."""

    drug_class: str
    seconds: int


@dataclass(frozen=True)
class ProposalFacts:
    """Everything the rules may look at for one proposal (durations in whole seconds)."""

    action: str
    dispensing: frozenset[str]
    medication: bool
    item_classes: frozenset[str]
    group: str | None
    has_model: bool
    on_table: bool
    known_patient: bool
    intolerances: frozenset[str]
    intervals: tuple[ClassSeconds, ...]
    dose_ages: tuple[ClassSeconds, ...]
    candidates: tuple[Candidate, ...]
    unidentified: bool = False  # named, but nobody said what it is
    unclassified: bool = False  # a medicine of no known class


@dataclass(frozen=True)
class Verdict:
    """The rules' verdict: kind, reason code, the class it concerns, an alternative."""

    kind: RulesVerdictKind
    reason: str | None
    drug_class: str | None
    alternative: str | None


def facts_text(facts: ProposalFacts) -> str:
    """The facts as clingo source; every value is a quoted string or an integer."""
    out = [f"action({clingo_string(facts.action)})."]
    out += [f"dispensing({clingo_string(a)})." for a in sorted(facts.dispensing)]
    out += ["medication."] if facts.medication else []
    out += [f"item_class({clingo_string(c)})." for c in sorted(facts.item_classes)]
    out += [f"group({clingo_string(facts.group)})."] if facts.group else []
    out += ["has_model."] if facts.has_model else []
    out += ["on_table."] if facts.on_table else []
    out += ["known_patient."] if facts.known_patient else []
    out += ["unidentified."] if facts.unidentified else []
    out += ["unclassified."] if facts.unclassified else []
    out += [f"intolerant({clingo_string(c)})." for c in sorted(facts.intolerances)]
    out += [f"interval({clingo_string(i.drug_class)}, {min(i.seconds, CLINGO_INT_MAX)})." for i in facts.intervals]
    out += [f"dose_age({clingo_string(d.drug_class)}, {min(d.seconds, CLINGO_INT_MAX)})." for d in facts.dose_ages]
    for cand in facts.candidates:
        out.append(f"candidate({clingo_string(cand.name)}).")
        out += [f"candidate_class({clingo_string(cand.name)}, {clingo_string(c)})." for c in sorted(cand.classes)]
    return "\n".join(out) + "\n"


def _text(symbol: clingo.Symbol) -> str | None:
    if symbol.type == clingo.SymbolType.String:
        return symbol.string
    return None if symbol.name == "none" else symbol.name


class SupervisorRules:
    """The loaded rules file; `decide` maps one proposal's facts to one Verdict."""

    def __init__(self, path: Path = RULES_PATH, check_proposal: Path = CHECK_PROPOSAL) -> None:
        self.path = Path(path)
        self.rules: RuleText = read_rules(self.path)
        # Syntax, safety and "no verdict" errors surface now, naming the file (and line),
        # by solving a fixed test proposal, rather than refusing every proposal later.
        try:
            self._verdict(solve([self.rules], check_proposal.read_text(encoding="utf-8")).shown)
        except RulesError as err:
            raise RulesError(err.path, err.line, f"{err.reason} (on the test proposal {check_proposal})") from None

    def decide(self, facts: ProposalFacts) -> Verdict:
        """Ground the rules with the facts; RulesError unless exactly one verdict results."""
        return self._verdict(solve([self.rules], facts_text(facts)).shown)

    def _verdict(self, symbols: Sequence[clingo.Symbol]) -> Verdict:
        verdicts = [s for s in symbols if s.name == "verdict" and len(s.arguments) == 3]
        alternatives = [s for s in symbols if s.name == "alternative" and len(s.arguments) == 1]
        if len(verdicts) != 1:
            raise RulesError(self.path, None, f"expected one verdict, the rules gave {len(verdicts)}: {verdicts}")
        kind, reason, klass = (_text(a) for a in verdicts[0].arguments)
        alternative = _text(alternatives[0].arguments[0]) if alternatives else None
        if kind not in ("accept", "veto", "counter") or (kind == "counter" and alternative is None):
            raise RulesError(self.path, None, f"unusable verdict {verdicts[0]}")
        return Verdict(kind=cast(RulesVerdictKind, kind),  # one of the three: checked just above
                       reason=reason, drug_class=klass, alternative=alternative if kind == "counter" else None)
