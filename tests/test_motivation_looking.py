"""The robot acts of its own volition on a sub-problem: when the Tylenol the person asks for
each morning is missing near its time, it looks again (a fresh perception) and, only if it is
still missing, tells the person, once."""

from __future__ import annotations

from datetime import datetime, timezone

from actuation.scene import load_scene
from eli_kg.clock import FixedClock
from eli_kg.dialog.script import parse_script
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.paths import SCENES_DIR
from eli_kg.supervisor.local import open_supervisor

from scripted import THREE_MORNINGS


def test_a_missing_tylenol_is_looked_for_again_and_told_once(tmp_path):
    clock = FixedClock(start=datetime(2026, 1, 5, 6, 0).astimezone().astimezone(timezone.utc))
    with Memory.open(str(tmp_path / "memory")) as memory:
        session = Session.open("fig19", memory, clock, open_supervisor(None, tmp_path / "lifelog"))
        try:
            list(session.run_script(parse_script(THREE_MORNINGS)))
            looks: list[str] = []
            own_look = session.look_again

            def look_again():
                looks.append(clock.now().astimezone().strftime("%d %H:%M"))
                if len(looks) == 1:  # day four: the person sets the things out again as the robot looks
                    session.set_scene(load_scene("fig19", SCENES_DIR))
                return own_look()

            session.look_again = look_again
            day4 = list(session.run_script(parse_script("@clock 08:30\n@remove tylenol\n@clock 08:35\n")))
            assert [r.say for r in day4 if r.utterance is None] == []  # there after all: nothing said
            day5 = list(session.run_script(parse_script("@clock 08:32\n@remove tylenol\n@clock 08:40\n@clock 08:45\n")))
        finally:
            session.close()
    assert looks[0].endswith("08:30") and len(looks) == 2  # one second look each day, none once told
    notices = [(r.decision, r.say) for r in day5 if r.utterance is None]
    assert notices == [("notice", "I don't see your Tylenol on the table; it's nearly nine.")]


def test_a_missing_dose_it_may_not_give_yet_is_not_looked_for(tmp_path):
    """Day four the person takes the Tylenol at seven: at twenty to nine it is missing, but the
    dose interval would hold the hand-over back, so the robot says nothing about it."""
    clock = FixedClock(start=datetime(2026, 1, 5, 6, 0).astimezone().astimezone(timezone.utc))
    with Memory.open(str(tmp_path / "memory")) as memory:
        session = Session.open("fig19", memory, clock, open_supervisor(None, tmp_path / "lifelog"))
        try:
            list(session.run_script(parse_script(THREE_MORNINGS)))
            day4 = list(session.run_script(parse_script(
                "@clock 07:00\nEli, give me some Tylenol.\n@clock 08:32\n@remove tylenol\n@clock 08:40\n@clock 08:45\n")))
        finally:
            session.close()
    assert day4[0].say == "Here you go Thanks."
    assert [r.say for r in day4 if r.utterance is None] == []
