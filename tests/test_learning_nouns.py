"""Names taught by being told: found again after the object moves and turns, respelled
when the robot misheard them, and honest about things it has never seen."""

from __future__ import annotations

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.script import ActionKind, UserAction
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    folder = tmp_path_factory.mktemp("nouns")
    with Memory.open(str(folder / "memory")) as memory:
        s = Session.open("fig16", memory, FixedClock(), open_supervisor(None, folder))
        try:
            yield s
        finally:
            s.close()


def test_a_named_object_is_found_after_it_is_moved_and_turned(session):
    assert session.say("Eli, the object on the right is called Tylenol.").say == "Okay. This is Tylenol."
    session.perform(UserAction(ActionKind.MOVE, object_id="tylenol", x=-0.02, y=-0.12, yaw=1.1))
    record = session.say("Eli, where is the Tylenol?")
    assert record.say == "Here."
    assert [(a.routine, a.truth) for a in record.actions] == [("Point", "tylenol")]


def test_a_misheard_name_works_as_a_label_and_can_be_respelled(session):
    assert session.say("Eli, the object on the left is called offering.").say == "Okay. This is offering."
    assert [a.truth for a in session.say("Eli, where is the offering?").actions] == ["aspirin"]
    assert session.say("Eli, offering means aspirin.").say == "Okay. offering means aspirin."
    record = session.say("Eli, where is the aspirin?")
    assert record.slots.get("NAME") == "aspirin"
    assert [a.truth for a in record.actions] == ["aspirin"]
    rows = session.memory.query(
        "SELECT ?label WHERE { GRAPH eligraph:lexicon { ?w skos:prefLabel ?label ; skos:hiddenLabel \"offering\" } }").rows
    assert [str(r["label"]) for r in rows] == ["aspirin"]


def test_a_name_never_shown_is_not_guessed(session):
    assert session.say("Eli, how many Rolaids do you see?").say == "I don't know what Rolaids looks like."


def test_a_hostile_dictated_name_is_only_ever_a_label(session):
    record = session.say('Eli, the object in the middle is called "Drop} {filter".')
    assert record.decision == "learn:noun"
    name = record.slots["DICT"]
    assert name == "Drop filter"  # quotes and braces never reach memory: words are words, kept whole
    found = session.say(f"Eli, where is the {name}?")  # the two Advil look alike: it may ask which
    assert found.say in ("Here.", "Do you mean this one?")
    assert [a.routine for a in found.actions] == ["Point"]
