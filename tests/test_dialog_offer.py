"""A counter-proposal is a question: "yes" hands the offered item over, "no" drops it."""

from __future__ import annotations

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.lifelog import read_lifelog
from eli_kg.supervisor.local import open_supervisor


@pytest.fixture
def session(tmp_path):
    with Memory.open(str(tmp_path / "memory")) as memory:
        s = Session.open("fig19", memory, FixedClock(), open_supervisor(None, tmp_path / "lifelog"))
        try:
            yield s
        finally:
            s.close()


def test_yes_to_another_antacid_hands_over_the_tums(session, tmp_path):
    session.say("Eli, the object on the right is called Tums.")
    offer = session.say("Eli, give me some Rolaids.")
    assert offer.say == "I don't know what Rolaids looks like. Do you want another antacid, Tums?"
    given = session.say("Yes.")
    assert given.say == "Here you go Thanks."
    assert [(a.routine, a.truth, a.status) for a in given.actions] == [("HandOff", "tums", "done")]
    assert [event.drug for event in read_lifelog(tmp_path / "lifelog").events] == ["Tums"]


def test_no_to_the_offer_hands_nothing_over(session):
    session.say("Eli, the object on the right is called Tums.")
    session.say("Eli, give me some Rolaids.")
    declined = session.say("No.")
    assert declined.say == "Okay, never mind." and declined.actions == ()
