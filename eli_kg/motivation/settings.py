"""data/motivation.toml: the interest I(E) of each kind of event and when a habit becomes an offer.

A mistake in the file is a MotivationSettingsError naming the file, the line and the key.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

from eli_kg.paths import DATA_DIR

SETTINGS_PATH = DATA_DIR / "motivation.toml"
EVENT_KINDS = ("request", "handover_accepted", "thanks", "new_object", "missing_object", "veto")
_HABIT_KEYS = ("record_at", "desire_at", "min_days", "similar_minutes", "lead_minutes", "attend_minutes",
               "half_life_days")
_APPROVAL_KEYS = ("accepted", "helpful", "refused")
_LINE = re.compile(r"at line (\d+)")


class MotivationSettingsError(ValueError):
    def __init__(self, path: Path, line: int | None, problem: str):
        self.path, self.line, self.problem = path, line, problem
        super().__init__(f"{path}:{line}: {problem}" if line else f"{path}: {problem}")


@dataclass(frozen=True)
class EventInterest:
    """One kind of event: its interest when first seen, how repetition wears it, whether it is wanted."""

    interest: float
    repeat: float
    wanted: bool


@dataclass(frozen=True)
class Habit:
    record_at: float
    desire_at: float
    min_days: int
    similar_minutes: int
    lead_minutes: int
    attend_minutes: int
    half_life_days: float


@dataclass(frozen=True)
class Approval:
    accepted: float
    helpful: float
    refused: float


@dataclass(frozen=True)
class MotivationSettings:
    events: Mapping[str, EventInterest]
    habit: Habit
    approval: Approval

    @classmethod
    def load(cls, path: Path = SETTINGS_PATH) -> "MotivationSettings":
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as err:
            raise MotivationSettingsError(path, None, f"cannot read: {err}") from None
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            found = _LINE.search(str(err))
            raise MotivationSettingsError(path, int(found.group(1)) if found else None, str(err)) from None
        lines = text.splitlines()

        def line_of(key: str) -> int | None:
            return next((n for n, line in enumerate(lines, 1) if line.strip().startswith(key)), None)

        def number(table: Mapping[str, object], key: str, where: str, whole: bool = False) -> float:
            value = table.get(key)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
                raise MotivationSettingsError(path, line_of(key) or line_of(f"[{where}"),
                                              f"[{where}] {key} must be a number of at least 0")
            if whole and not isinstance(value, int):
                raise MotivationSettingsError(path, line_of(key), f"[{where}] {key} must be a whole number")
            return float(value)

        events: dict[str, EventInterest] = {}
        raw_events = data.get("event", {})
        for kind in EVENT_KINDS:
            table = raw_events.get(kind)
            if not isinstance(table, dict):
                raise MotivationSettingsError(path, None, f"[event.{kind}] is missing")
            wanted = table.get("wanted", False)
            if not isinstance(wanted, bool):
                raise MotivationSettingsError(path, line_of("wanted"), f"[event.{kind}] wanted must be true or false")
            events[kind] = EventInterest(number(table, "interest", f"event.{kind}"),
                                         number(table, "repeat", f"event.{kind}"), wanted)
        for kind in raw_events:
            if kind not in EVENT_KINDS:
                raise MotivationSettingsError(path, line_of(f"[event.{kind}]"),
                                              f"unknown event kind {kind!r} (known: {', '.join(EVENT_KINDS)})")
        habit_table, approval_table = data.get("habit", {}), data.get("approval", {})
        whole = {"min_days", "similar_minutes", "lead_minutes", "attend_minutes"}
        habit_values = {k: number(habit_table, k, "habit", k in whole) for k in _HABIT_KEYS}
        habit = Habit(record_at=habit_values["record_at"], desire_at=habit_values["desire_at"],
                      min_days=int(habit_values["min_days"]), similar_minutes=int(habit_values["similar_minutes"]),
                      lead_minutes=int(habit_values["lead_minutes"]),
                      attend_minutes=int(habit_values["attend_minutes"]),
                      half_life_days=max(habit_values["half_life_days"], 0.01))
        approval = Approval(*(number(approval_table, k, "approval") for k in _APPROVAL_KEYS))
        return cls(events, habit, approval)
