"""Taught rules -> clingo text (rules/taught.lp says how that text applies to a decision).

Each rule becomes one fact, taught(Rule, What, ActionOrQuality, Weight, Order), and one rule
for the objects its condition fits, applies(Rule, O), over the generic has(O, Feature, Value)
atoms of rules/taught.lp; values from people are quoted strings, so no word becomes rule text.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable, Sequence
from pathlib import Path

from eli_kg.clingo_runner import clingo_string
from eli_kg.paths import DATA_DIR
from eli_kg.clingo_runner import name_term, term
from eli_kg.taught.rule import ActionCover, RuleKind, TaughtRule

TAUGHT_DATA = DATA_DIR / "taught_rules.toml"
_WHAT = {RuleKind.FORBID: "forbid", RuleKind.PERMIT: "permit", RuleKind.PROPERTY: "quality"}


def load_cover(path: Path = TAUGHT_DATA) -> ActionCover:
    """Which commands a rule about a command is also about ([covers] of data/taught_rules.toml)."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise ValueError(f"{path}: {err}") from None
    covers = data.get("covers", {})
    if not isinstance(covers, dict) or not all(isinstance(v, list) for v in covers.values()):
        raise ValueError(f"{path}: [covers] must map each command name to a list of command names")
    return ActionCover({str(k): tuple(str(x) for x in v) for k, v in covers.items()})


def rule_id(rule: TaughtRule) -> str:
    """The rule's clingo constant: r_ and its IRI's id."""
    local = str(rule.iri).rstrip("/").rsplit("/", 1)[-1] if rule.iri is not None else f"n{rule.order}"
    return "r_" + "".join(ch for ch in local.lower() if ch.isalnum())


def feature_value(feature: str, value: str) -> str:
    if feature == "name":
        return name_term(value)
    if feature in ("owner", "kind"):
        return clingo_string(value)
    return term(value)


def compile_rule(rule: TaughtRule) -> str:
    """One rule as clingo text, its sentence as a comment above it."""
    rid = rule_id(rule)
    what = rule.action if rule.kind is not RuleKind.PROPERTY else rule.quality
    lines = [f"% {' '.join(rule.sentence.split())}" if rule.sentence else f"% rule {rid}",
             f"taught({rid},{_WHAT[rule.kind]},{term(what or 'nothing')},{rule.weight},{rule.order})."]
    if rule.kind is RuleKind.PROPERTY and not rule.holds:
        lines.append(f"denies({rid}).")
    body = ", ".join(["object(O)"] + [f"has(O,{f},{feature_value(f, v)})" for f, v in rule.condition.pairs])
    lines.append(f"applies({rid},O) :- {body}.")
    return "\n".join(lines)


def cover_facts(cover: ActionCover) -> list[str]:
    return [f"covers({term(a)},{term(b)})." for a, covered in sorted(cover.covered.items()) for b in covered]


def compile_rules(rules: Sequence[TaughtRule], cover: ActionCover) -> str:
    """Every rule (in the order taught) and what each command covers, as one clingo program."""
    return "\n".join([*cover_facts(cover), *(compile_rule(r) for r in rules)])


def doing_atoms(commands: Iterable[str]) -> list[str]:
    return [f"doing({term(c)})." for c in commands]
