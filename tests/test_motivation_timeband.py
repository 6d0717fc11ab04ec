"""The time part of S: a band across midnight is one habit, and a habit of one weekday predicts
that weekday only. The engine on its own (no table, no physics): requests are recorded at given
local times, and the habits source is asked what it would offer."""

from __future__ import annotations

from datetime import datetime

import pytest

from eli_kg.dialog.own_accord import Motivation
from eli_kg.memory import GraphName, Memory
from eli_kg.motivation import initiative
from eli_kg.motivation.graph import Action, Event
from eli_kg.motivation.terms import MOTIVE
from eli_kg.motivation.timeband import band_day, mean_minute, weekday_part

TABLE = frozenset({"Tylenol"})


def _at(day: int, hour: int, minute: int) -> datetime:
    """Local time on day `day` of January 2026 (the 4th is a Sunday)."""
    return datetime(2026, 1, day, hour, minute).astimezone()


def _ask(motivation: Motivation, at: datetime) -> None:
    motivation.record_events([(Event("request", "Tylenol"), Action("HandOff", "Tylenol", "hand_give"))],
                             None, TABLE, at)


def _offers(motivation: Motivation, at: datetime) -> list[str]:
    ctx = initiative.InitiativeContext(at, TABLE, False, motivation.graph.memory, motivation.graph,
                                       motivation.settings, motivation.program)
    return [act.item or "" for act in initiative.habits(ctx) if act.kind == initiative.OFFER]


@pytest.fixture()
def motivation():
    with Memory.open("memory:") as memory:
        yield Motivation(memory)


def test_late_night_requests_either_side_of_midnight_are_one_band(motivation):
    _ask(motivation, _at(5, 23, 30))  # Monday night
    _ask(motivation, _at(7, 0, 15))  # Tuesday night, after midnight
    _ask(motivation, _at(7, 23, 50))  # Wednesday night
    [triple] = motivation.graph.triples.values()
    assert triple.situation.days == tuple(_at(d, 12, 0).date() for d in (5, 6, 7))  # one day a night
    assert 23 * 60 + 30 <= triple.situation.minute <= 23 * 60 + 59
    assert _offers(motivation, _at(8, 23, 45)) == ["Tylenol"]  # Thursday night: offered
    assert _offers(motivation, _at(10, 0, 5)) == ["Tylenol"]  # Friday night, just after midnight


def test_asked_before_midnight_no_offer_after_it(motivation):
    for day in (5, 6, 7):
        _ask(motivation, _at(day, 23, 50))
    _ask(motivation, _at(8, 23, 40))  # Thursday night: asked already
    assert _offers(motivation, _at(9, 0, 10)) == []  # 00:10 belongs to Thursday night


def test_a_sunday_habit_predicts_sundays_only(motivation):
    for day in (4, 11, 18):  # three Sundays at ten
        _ask(motivation, _at(day, 10, 0))
    [triple] = motivation.graph.triples.values()
    assert triple.situation.days[-1].strftime("%A") == "Sunday"
    names = {str(v) for v in motivation.graph.memory.graph(GraphName.MOTIVATION).objects(None, MOTIVE.onWeekday)}
    assert names == {"Sunday"}
    assert _offers(motivation, _at(19, 9, 55)) == []  # Monday
    assert _offers(motivation, _at(24, 9, 55)) == []  # Saturday
    assert _offers(motivation, _at(25, 9, 55)) == ["Tylenol"]  # the next Sunday (a week is its usual gap)


def test_a_daily_habit_skipped_one_day_still_predicts_that_weekday(motivation):
    for day in (5, 6, 7, 8, 9, 11, 12, 13, 14, 15, 16):  # every day but one Saturday
        _ask(motivation, _at(day, 9, 0))
    assert _offers(motivation, _at(17, 8, 55)) == ["Tylenol"]  # the next Saturday


def test_the_circle_of_minutes():
    assert mean_minute(23 * 60 + 30, 1, 15) == 23 * 60 + 52
    assert mean_minute(10, 1, 23 * 60 + 50) == 0
    assert band_day(_at(6, 0, 15), 23 * 60 + 50) == _at(5, 12, 0).date()
    assert band_day(_at(6, 23, 55), 10) == _at(7, 12, 0).date()
    sundays = [_at(d, 10, 0).date() for d in (4, 11, 18)]
    assert weekday_part(sundays, _at(19, 0, 0).date()).passed == 2
    assert weekday_part(sundays, _at(25, 0, 0).date()).seen == 3
    assert weekday_part(sundays[:2], _at(12, 0, 0).date()).passed == 1  # one Monday between two Sundays
