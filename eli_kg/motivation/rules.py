"""rules/motivation.lp over the motivation graph and the moment: what to record, latch, propose, attend to.

The facts are built here from the session's MotivationGraph (no query per cycle) and solved
through eli_kg/clingo_runner.py, so a broken motivation.lp is named with its line.
"""

from __future__ import annotations

import statistics
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from datetime import datetime

import clingo

from eli_kg.clingo_runner import RuleText, clingo_string, read_rules, solve
from eli_kg.motivation.graph import MotivationGraph, SEATriple
from eli_kg.motivation.settings import MotivationSettings
from eli_kg.motivation.timeband import band_day, minute_of, weekday_part
from eli_kg.paths import RULES_DIR

MOTIVATION_RULES = RULES_DIR / "motivation.lp"


@dataclass(frozen=True)
class Moment:
    """The situation now, as the rules see it."""

    at: datetime  # local time
    on_table: frozenset[str]
    pending: bool  # a question of the robot's is waiting
    happening: tuple[tuple[str, str], ...] = ()  # (event kind, item) noticed this moment


@dataclass(frozen=True)
class Conclusions:
    """What the four rules concluded: triples by IRI string, objects by learned name."""

    record: tuple[tuple[str, str], ...]
    latch: tuple[str, ...]
    propose: tuple[tuple[str, str, str], ...]  # (triple, routine, item)
    interested: tuple[tuple[str, str], ...]
    attend: tuple[tuple[str, str], ...]


def decayed_interest(triple: SEATriple, now: datetime, settings: MotivationSettings) -> float:
    """I(E) now: the triple's interest, halved every half-life it is overdue: the whole days since
    it was last seen, less its usual gap between days (a week for a Sunday habit, a day for a
    daily one). Whole days: it changes once a day, not at every cycle."""
    days = max((now - triple.last_seen).total_seconds(), 0.0) // 86400.0
    seen = triple.situation.days
    gaps = [(b - a).days for a, b in zip(seen, seen[1:])]
    overdue = max(days - (statistics.median_low(gaps) if gaps else 0), 0.0)
    return float(triple.interest * 0.5 ** (overdue / settings.habit.half_life_days))


def facts(graph: MotivationGraph, moment: Moment, settings: MotivationSettings,
          triples: Iterable[SEATriple] | None = None) -> str:
    """The facts of the moment and of each triple."""
    return "\n".join([moment_facts(moment), triple_facts(graph, moment, settings, triples)])


def moment_facts(moment: Moment) -> str:
    """What changes from one perception cycle to the next: the minute, the table, a waiting question."""
    lines = [f"now({minute_of(moment.at)})."]
    lines += [f"on_table({clingo_string(name)})." for name in sorted(moment.on_table)]
    if moment.pending:
        lines.append("pending.")
    for kind, item in moment.happening:
        lines.append(f"happening({clingo_string(kind)},{clingo_string(item)}).")
    return "\n".join(lines)


def triple_facts(graph: MotivationGraph, moment: Moment, settings: MotivationSettings,
                 triples: Iterable[SEATriple] | None = None) -> str:
    """The triples and what came of them today (changed only by a write or a new day); a triple's
    "today" is the day of its band's occurrence nearest to now (at 00:15 a 23:50 habit is still
    the evening before)."""
    lines: list[str] = []
    for kind, event in settings.events.items():
        lines.append(f"base_interest({clingo_string(kind)},{round(event.interest * 1000)}).")
    for triple in (graph.triples.values() if triples is None else triples):
        t = clingo_string(str(triple.iri))
        sit, act = triple.situation, triple.action
        lines += [f"triple({t}).", f"event({t},{clingo_string(triple.event.kind)},{clingo_string(triple.event.item)}).",
                  f"act({t},{clingo_string(act.routine)},{clingo_string(act.item or '')}).",
                  f"interest({t},{round(decayed_interest(triple, moment.at, settings) * 1000)}).",
                  f"days({t},{len(sit.days)})."]
        if sit.minute is not None:
            lines.append(f"band({t},{sit.minute}).")
        lines += [f"needs({t},{clingo_string(name)})." for name in sorted(sit.on_table)]
        if settings.events[triple.event.kind].wanted if triple.event.kind in settings.events else False:
            lines.append(f"wanted({t}).")
        if triple.not_again:
            lines.append(f"not_again({t}).")
        today = band_day(moment.at, sit.minute)
        if today in sit.days:
            lines.append(f"seen_today({t}).")
        week = weekday_part(sit.days, today)
        if week.seen:
            lines.append(f"weekday_seen({t},{week.seen}).")
        if week.passed:
            lines.append(f"weekday_passed({t},{week.passed}).")
        desire = graph.desire_on(triple.iri, today)
        if desire is not None:
            lines.append(f"latched({t}).")
            if desire.offered is not None or desire.held_back is not None:
                lines.append(f"offered({t}).")
            if desire.attended is not None:
                lines.append(f"attended({t}).")
    return "\n".join(lines)


def constants(settings: MotivationSettings) -> Mapping[str, int]:
    habit = settings.habit
    return {"similar": habit.similar_minutes, "lead": habit.lead_minutes, "attend": habit.attend_minutes,
            "desire_at": round(habit.desire_at * 1000), "record_at": round(habit.record_at * 1000),
            "min_days": habit.min_days}


def conclude(program: RuleText, fact_text: str, settings: MotivationSettings) -> Conclusions:
    return conclusions(solve([program], fact_text, constants(settings)).shown)


def conclusions(shown: Iterable[clingo.Symbol]) -> Conclusions:
    found: dict[str, list[tuple[str, ...]]] = {}
    for symbol in shown:
        found.setdefault(symbol.name, []).append(tuple(_text(arg) for arg in symbol.arguments))
    return Conclusions(record=tuple((a, b) for a, b in found.get("record", [])),
                       latch=tuple(a for (a,) in found.get("latch", [])),
                       propose=tuple((a, b, c) for a, b, c in found.get("propose", [])),
                       interested=tuple((a, b) for a, b in found.get("interested", [])),
                       attend=tuple((a, b) for a, b in found.get("attend", [])))


def _text(symbol: clingo.Symbol) -> str:
    """A shown argument as text: a string's contents, any other term as written."""
    return symbol.string if symbol.type == clingo.SymbolType.String else str(symbol)


def load_program() -> RuleText:
    return read_rules(MOTIVATION_RULES)
