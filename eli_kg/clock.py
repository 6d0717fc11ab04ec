"""The one clock every part of ELI asks for the time.

Scripts advance it (`@clock +4h`), so a dose interval can be tested without waiting;
nothing else calls `time.time()` for meaning.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from datetime import datetime, timedelta, timezone

_STEP = re.compile(r"^\+?(\d+(?:\.\d+)?)\s*([smhd])$")
_UNIT_SECONDS = {"s": 1.0, "m": 60.0, "h": 3600.0, "d": 86400.0}
_TIME_OF_DAY = re.compile(r"^([01]?\d|2[0-3]):([0-5]\d)$")


def parse_time_of_day(text: str) -> tuple[int, int] | None:
    """'09:00' -> (9, 0); None when the text is not HH:MM (then it may be a step)."""
    match = _TIME_OF_DAY.match(text.strip())
    return (int(match.group(1)), int(match.group(2))) if match else None


def parse_step(text: str) -> timedelta:
    """'+4h', '30m', '+90s', '1d' -> timedelta; ValueError names the bad text."""
    match = _STEP.match(text.strip())
    if not match:
        raise ValueError(f"not a clock step: {text!r} (use e.g. +4h, +30m, +90s, +1d, or a time of day 09:00)")
    return timedelta(seconds=float(match.group(1)) * _UNIT_SECONDS[match.group(2)])


@dataclass
class Clock:
    """Wall time plus an offset that scripts can push forward."""

    offset: timedelta = field(default_factory=timedelta)

    def now(self) -> datetime:
        return datetime.now(timezone.utc) + self.offset

    def advance(self, step: timedelta) -> None:
        if step < timedelta(0):
            raise ValueError("the clock only moves forward")
        self.offset += step

    def advance_to_time_of_day(self, hour: int, minute: int) -> None:
        """Forward to the next HH:MM of local time (tomorrow's when it is that time or later now)."""
        now = self.now().astimezone()
        target = now.replace(hour=hour, minute=minute, second=0, microsecond=0)
        if target <= now:
            target += timedelta(days=1)
        self.advance(target - now)


@dataclass
class FixedClock(Clock):
    """A clock that stands still until advanced: reproducible times for tests."""

    start: datetime = field(default_factory=lambda: datetime(2026, 1, 1, 9, 0, tzinfo=timezone.utc))

    def now(self) -> datetime:
        return self.start + self.offset
