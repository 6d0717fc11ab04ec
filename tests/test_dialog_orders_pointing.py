"""Standing orders that wait for a pointing gesture (issue 22 item 3): "whenever I point at
something, tell me its color" answers every gesture until cancelled; "wait until I point, then
grab it" grabs the next gesture's object through the normal grab handler (taught rules and the
supervisor apply). The orders survive a restart and hold in a session without motivation."""

from __future__ import annotations

import json
from datetime import datetime, timezone

import pytest

from eli_kg.clock import FixedClock

from scripted import run_in_folder, said


def _moved(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


@pytest.fixture(scope="module")
def pointing(tmp_path_factory):
    """fig14 (a blue block, a white bottle, a white box, a lettuce): orders set and carried out,
    then a restart without motivation on the same memory."""
    folder = tmp_path_factory.mktemp("pointing")
    clock = FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))
    first = run_in_folder(folder, clock, "fig14", "\n".join([
        "Eli, whenever I point at something, tell me its color.",  # 0
        "@point blue_block",                                        # 1: "It's blue."
        "Eli, wait until I point, then grab it.",                   # 2
        "Eli, what are you waiting for?",                           # 3
        "@point white_bottle",                                      # 4, 5: its color, then the grab
        "@point lettuce",                                           # 6: its color only: the grab was one-shot
        "Eli, when the clock says nine, remind me to take my pills.",  # 7
    ]) + "\n")
    again = run_in_folder(folder, clock, "fig14", "@point blue_block\n@clock 09:00\nEli, forget that order.\n"
                 "Eli, forget that order.\n@point blue_block\nEli, what are you waiting for?\n", motivation=False)
    return first, again


def test_every_gesture_is_answered_with_its_objects_color(pointing):
    first, _ = pointing
    assert first[0].say == "Okay, whenever you point at something, I'll tell you its color."
    assert first[0].decision == "order:set"
    assert said(first[1:2]) == [(None, "It's blue.")]
    assert (first[4].utterance, first[4].say) == (None, "It's white.")
    assert (first[6].utterance, first[6].say) == (None, "It's green.")
    assert all(_moved(r) == [] for r in (first[1], first[4], first[6]))  # telling moves nothing


def test_the_next_gesture_is_grabbed_once_by_the_grab_handler(pointing):
    first, _ = pointing
    assert first[2].say == "Okay, when you point at something, I'll grab it."
    assert first[3].say == ("I'm waiting to tell you its color whenever you point at something and to grab it "
                            "when you point at something.")
    grabbed = first[5]
    assert grabbed.utterance is None and grabbed.decision == "act"
    assert _moved(grabbed) == [("GrabCycle", "white_bottle")]  # the object pointed at, really in the hand
    assert json.loads(grabbed.to_json())["utterance"] is None  # the turn record contract of an own act
    assert len(first) == 8  # nothing was grabbed at the lettuce: the order was done


def test_orders_hold_after_a_restart_without_motivation(pointing):
    _, again = pointing
    assert said(again) == [
        (None, "It's blue."),  # the gesture order, set before the restart
        (None, "It's nine o'clock. Time to take your pills."),  # the clock order, without motivation
        ("Eli, forget that order.",
         "Okay, I won't wait to tell you its color whenever you point at something any more."),
        ("Eli, forget that order.", "I'm not waiting for anything."),  # the grab and the reminder were done
        ("Eli, what are you waiting for?", "I'm not waiting for anything."),  # and the last gesture: nothing
    ]


def test_a_taught_rule_applies_to_what_a_pointing_order_grabs(tmp_path):
    clock = FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))
    records = run_in_folder(tmp_path, clock, "fig20", "Eli, never grab the red things.\n"
                   "Eli, wait until I point at something and then grab it.\n@point red_block\n"
                   "Eli, what are you waiting for?\n@point blue_block\n")
    refused = records[2]
    assert (refused.utterance, refused.say) == (None, "You told me never to touch the red things.")
    assert refused.actions == ()  # the arm did not move for it
    assert records[3].say == "I'm not waiting for anything."  # done once, though refused
    assert len(records) == 4  # the next gesture does nothing


def test_an_order_that_cannot_be_done_to_what_is_pointed_at_is_refused_plainly(tmp_path):
    records = run_in_folder(tmp_path, FixedClock(), "fig20", "Eli, whenever I point at something, stop it.\n"
                   "Eli, what are you waiting for?\n@point red_block\n")
    assert [r.say for r in records] == ["I can't do that to what you point at.", "I'm not waiting for anything."]
    assert records[0].decision == "order:refused"
