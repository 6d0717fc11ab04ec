"""Talking about the robot's own offers: why it asks, what it expects, switching its offers off
and on, thanks; and the REPL's chance to act while it waits for input."""

from __future__ import annotations

import threading
from datetime import datetime, timedelta, timezone

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.chat_cli import _Lines
from eli_kg.dialog.script import parse_script
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.dialog.own_accord import learned_on_table
from eli_kg.motivation.graph import Action, Event
from eli_kg.supervisor.local import open_supervisor

from scripted import run_in_folder


@pytest.fixture
def habit_session(tmp_path):
    """fig19 with the Tylenol named, and three mornings of asking for it at nine in memory."""
    clock = FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))
    with Memory.open("memory:") as memory:
        session = Session.open("fig19", memory, clock, open_supervisor(None, tmp_path / "lifelog"))
        try:
            session.say("Eli, the object in the middle is called Tylenol.")
            assert session.motivation is not None
            nine = clock.now().astimezone().replace(hour=9, minute=0)
            for day in (3, 2, 1):
                session.motivation.record_events([(Event("request", "Tylenol"), Action("HandOff", "Tylenol", "hand_give"))],
                                                 None, learned_on_table(session.agent.scene), nine - timedelta(days=day))
            yield session
        finally:
            session.close()


def _play(session, script: str) -> list:
    return list(session.run_script(parse_script(script)))


def _triple(session):
    [triple] = [t for t in session.motivation.graph.triples.values() if t.event.kind == "request"]
    return triple


def test_why_and_what_it_expects_while_the_offer_waits(habit_session):
    offer, why, expect, no = _play(habit_session, "@clock 08:52\nwhy are you asking?\nEli, what do you expect me "
                                                  "to want?\nNo, thanks.\n")
    assert offer.say == "It's nearly nine. Would you like your Tylenol?"
    assert why.say == "You asked for it at about nine on each of the last three days."
    assert expect.say == "I expect you to want your Tylenol at about nine."
    assert no.say == "Okay, never mind." and no.actions == ()
    refused = habit_session.motivation.settings.approval.refused  # data/motivation.toml: one "no, thanks"
    assert _triple(habit_session).refused == 1 and _triple(habit_session).interest == pytest.approx(0.6 * refused)
    assert _triple(habit_session).interest < 0.6


def test_offers_switched_off_by_talk_stay_off_until_switched_on(habit_session):
    off = habit_session.say("Eli, stop making offers.")
    assert off.say == "Okay, I won't offer anything of my own accord."
    assert [r for r in _play(habit_session, "@clock 08:52\n@clock 09:05\n") if r.utterance is None] == []
    on = habit_session.say("Eli, you can offer things again.")
    assert on.say == "Okay, I'll offer things when I think you want them."
    assert [r.decision for r in _play(habit_session, "@clock 08:52\n")] == ["offer"]


def test_a_lapsed_offer_is_not_handed_over_by_a_late_yes(habit_session):
    _play(habit_session, "@clock 08:52\n@clock 11:00\n")
    late = habit_session.say("Yes.")
    assert late.actions == () and late.decision == "ignored"  # no question waits: a bare "yes" is not for Eli


def test_thanks_that_was_helpful_raises_the_interest(habit_session):
    before = _triple(habit_session).interest
    thanked = habit_session.say("Eli, thanks, that was helpful.")
    assert thanked.say == "I'm glad it helped." and _triple(habit_session).interest > before


def test_the_repl_gets_its_chance_while_no_line_comes():
    release = threading.Event()

    def slow_line() -> str:
        release.wait(5)
        return "Eli, help."

    lines = _Lines(slow_line)
    assert lines.next(0.05) is None  # nothing typed yet: the robot may act now
    release.set()
    assert lines.next(5) == "Eli, help."


def test_after_midnight_a_late_habit_is_tonights_and_expected_first(tmp_path):
    """Three nights of the Tylenol at ten to twelve and three mornings of the Tums at nine: at
    five past midnight the night's offer is asked about as the fourth night, and it is what
    the robot expects first (the Tums come round later, at nine)."""
    clock = FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))
    days = "@clock 09:00\nEli, give me some Tums.\n@clock 23:50\nEli, give me some Tylenol.\n" * 3
    script = ("Eli, the object in the middle is called Tylenol.\nEli, the object on the right is called Tums.\n" + days
              + "@clock 12:00\n@clock 00:05\nEli, why are you asking?\nEli, what do you expect me to want?\n")
    *_, offer, why, expect = run_in_folder(tmp_path, clock, "fig19", script)
    assert (offer.utterance, offer.say) == (None, "It's just after twelve. Would you like your Tylenol?")
    assert why.say == "You asked for it at about twelve on each of the last three days."
    assert expect.say == "I expect you to want your Tylenol at about twelve and your Tums at about nine."
