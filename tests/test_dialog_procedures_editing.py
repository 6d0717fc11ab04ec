"""Editing what was just done or learned (issue 22): "no, point at it instead" puts back what
the last action moved and does the corrected one; a learned verb changed in words keeps its
previous version (PROV-O), survives a restart, and "undo that change" restores it."""

from __future__ import annotations

import math

import pytest
from rdflib.namespace import PROV

from conftest import chat_session, moved, places, say_all, session_on
from eli_kg.learning.versions import PROCTERMS
from eli_kg.memory import GraphName


@pytest.fixture(scope="module")
def edits(tmp_path_factory):
    folder = tmp_path_factory.mktemp("editing")
    with chat_session("fig20", str(folder / "memory"), folder) as first:
        said = say_all(first, ["Eli, when you poke something, extend your hand twice.",
                               "Eli, poke is: point at it and then extend your hand.",
                               "Eli, add: say done at the end."])
    with chat_session("fig20", str(folder / "memory"), folder) as again:  # a restart: edits and versions stay
        graph = again.memory.graph(GraphName.PROCEDURES)
        versions = sorted(int(graph.value(v, PROCTERMS.revision)) for v in graph.objects(None, PROV.wasRevisionOf))
        later = say_all(again, ["Eli, what does poke mean?", "Eli, poke the red object.", "Eli, undo that change.",
                                "Eli, poke the blue object.", "Eli, undo that change.", "Eli, what does poke mean?",
                                "Eli, undo that change.", "Eli, undo that change."])
    return said, versions, later


def test_each_edit_is_said_back_in_words(edits):
    said, _, _ = edits
    assert said[0].say == "Okay. Now I know how to poke something."
    assert said[1].say == "Okay. To poke something, I point at it, then extend my hand."
    assert said[2].say == "Okay. To poke something, I point at it, then extend my hand, then say \"done\"."


def test_every_edit_keeps_the_previous_version_in_provenance(edits):
    _, versions, _ = edits
    assert versions == [1, 2]


def test_the_edited_verb_survives_a_restart_and_runs_its_new_steps(edits):
    _, _, later = edits
    assert later[0].say == "To poke something, I point at it, then extend my hand, then say \"done\"."
    poked = later[1]
    assert [(a.routine, a.numbers) for a in poked.actions] == [("TablePoint", (1.0,)), ("ExtendHand", (1.0,))]
    assert poked.actions[0].truth == "red_block"
    assert poked.say == "Done."


def test_undo_that_change_restores_the_previous_version_one_edit_at_a_time(edits):
    _, _, later = edits
    assert later[2].say == "Okay, I undid that change. To poke something, I point at it, then extend my hand."
    assert "Done." not in later[3].say
    assert [a.truth for a in later[3].actions][:1] == ["blue_block"]
    assert later[4].say == "Okay, I undid that change. To poke something, I extend my hand, then extend my hand."
    assert later[5].say == "To poke something, I extend my hand, then extend my hand."
    assert later[6].say == "There is no change to undo."


@pytest.fixture
def table():
    yield from session_on("placing_table")


def test_no_point_at_it_instead_puts_the_object_back_then_points(table):
    before = places(table)
    done = table.say("Eli, put the red block next to the blue one.")
    assert [(a.routine, a.status, a.truth) for a in done.actions] == [("TableMove", "done", "red_block")]
    instead = table.say("Eli, no, point at it instead.")
    assert [(a.routine, a.truth) for a in instead.actions] == [("TableMove", "red_block"), ("TablePoint", "red_block")]
    assert instead.say == "I put it back."
    after = places(table)
    assert math.hypot(after["red_block"][0] - before["red_block"][0],
                      after["red_block"][1] - before["red_block"][1]) <= 0.02
    assert moved(before, after) == []


def test_no_instead_before_anything_was_done(table):
    record = table.say("Eli, no, point at it instead.")
    assert record.say == "I haven't done anything yet."
    assert record.actions == ()


def test_a_demonstrated_verb_is_edited_in_words_and_a_reteach_can_be_undone(tmp_path):
    lesson = ["Eli, poke the thing in the middle.", "Eli, point at it.", "Eli, extend your hand.",
              "Eli, retract your hand.", "Eli, that is how you poke something."]
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as session:
        say_all(session, lesson)
        added = session.say("Eli, add: say done at the end.")  # the verb just taught
        assert added.say == ("Okay. To poke something, I point at it, then extend my hand, then retract my hand, "
                             "then say \"done\".")
        say_all(session, ["Eli, let me show you how to poke something.", "Eli, point at the red object.",
                          "Eli, that is how you poke something."])
        assert session.say("Eli, what does poke mean?").say == "To poke something, I point at it."
        undone = session.say("Eli, undo that change.")
        assert undone.say == ("Okay, I undid that change. To poke something, I point at it, then extend my hand, "
                              "then retract my hand, then say \"done\".")
