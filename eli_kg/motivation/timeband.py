"""The time part of S: a minute of the day on a circle (23:30 and 00:15 are one band), the
day an occurrence of a band belongs to, and the weekdays a habit was seen on.

A band's day is the day of its centre: a request at 00:15 in the band of 23:50 belongs to
the evening before, so a habit of late nights counts one day a night and is asked once.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from datetime import date, datetime, timedelta

DAY_MINUTES = 24 * 60
WEEKDAYS = ("Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday")


def minute_of(at: datetime) -> int:
    return at.hour * 60 + at.minute


def offset(minute: int, band: int) -> int:
    """How far `minute` is after `band` the short way round the clock (-720 .. 719)."""
    return (minute - band + DAY_MINUTES // 2) % DAY_MINUTES - DAY_MINUTES // 2


def distance(minute: int, band: int) -> int:
    return abs(offset(minute, band))


def mean_minute(band: int, count: int, minute: int) -> int:
    """The running mean of `count` times at about `band` and one more at `minute`, on the circle."""
    return (band + round(offset(minute, band) / (count + 1))) % DAY_MINUTES


def band_day(at: datetime, band: int | None) -> date:
    """The day the occurrence of `band` nearest to `at` belongs to (at 00:15, a 23:50 band's is yesterday)."""
    if band is None:
        return at.date()
    return (at - timedelta(minutes=offset(minute_of(at), band))).date()


@dataclass(frozen=True)
class WeekdayPart:
    """The day-of-week part of S for one day: how often the habit was seen on that weekday, and
    how often that weekday came round between its first and last day without it."""

    seen: int
    passed: int


def weekday_part(days: Iterable[date], day: date) -> WeekdayPart:
    seen_days = sorted(set(days))
    if not seen_days:
        return WeekdayPart(0, 0)
    same = [d for d in seen_days if d.weekday() == day.weekday()]
    first, last = seen_days[0], seen_days[-1]
    start = first + timedelta(days=(day.weekday() - first.weekday()) % 7)
    came = (last - start).days // 7 + 1 if start <= last else 0
    return WeekdayPart(len(same), came - len(same))


def weekdays(days: Iterable[date]) -> tuple[str, ...]:
    """The weekday names the days fall on, Monday first."""
    found = {d.weekday() for d in days}
    return tuple(WEEKDAYS[n] for n in sorted(found))
