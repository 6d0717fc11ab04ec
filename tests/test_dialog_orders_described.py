"""Pointing orders about a described object and with several steps (issue 22 item 3):
"whenever I point at a white bottle, tell me its color" answers only a gesture at a white round
thing (a gesture at anything else waits for its words, as with no order); "whenever I point at the Tylenol, tell
me" says what it is; "wait until I point at the blue block, then grab it and give it to me"
does both steps to the blue block, judged by the physics, after a restart."""

from __future__ import annotations

from datetime import datetime, timezone

import pytest

from eli_kg.clock import FixedClock

from scripted import run_in_folder, said


def _moved(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


@pytest.fixture(scope="module")
def described(tmp_path_factory):
    """fig14 (a blue block, a white bottle, a white box in the middle, a lettuce)."""
    folder = tmp_path_factory.mktemp("described")
    clock = FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))
    first = run_in_folder(folder, clock, "fig14", "\n".join([
        "Eli, whenever I point at a white bottle, tell me its color.",                         # 0
        "Eli, wait until I point at the blue block, then grab it and give it to me.",   # 1
        "@point lettuce",        # round, but green: no order fits, nothing said
        "@point white_box",      # a box is no bottle, nor the blue block
        "@point white_bottle",   # 2: its color
        "Eli, the object in the middle is called Tylenol.",                              # 3
        "Eli, whenever I point at the Tylenol, tell me.",                                # 4
        "@point white_box",      # 5: what it is
        "Eli, whenever I point at the left one, tell me its color.",                     # 6: refused
    ]) + "\n", motivation=False)
    again = run_in_folder(folder, clock, "fig14", "@point blue_block\nEli, what are you waiting for?\n",
                          motivation=False)
    return first, again


def test_only_a_gesture_at_what_was_described_is_answered(described):
    first, _ = described
    assert said(first[:3]) == [
        ("Eli, whenever I point at a white bottle, tell me its color.",
         "Okay, whenever you point at a white bottle, I'll tell you its color."),
        ("Eli, wait until I point at the blue block, then grab it and give it to me.",
         "Okay, when you point at the blue block, I'll grab it and give it to you."),
        (None, "It's white."),  # the bottle; the (green) lettuce and the box got nothing
    ]
    assert all(_moved(r) == [] for r in first[:3])  # the blue block's order did not fire at them


def test_a_named_object_pointed_at_is_told(described):
    first, _ = described
    assert said(first[4:7]) == [
        ("Eli, whenever I point at the Tylenol, tell me.", "Okay, whenever you point at the Tylenol, I'll tell you."),
        (None, "It's Tylenol."),
        ("Eli, whenever I point at the left one, tell me its color.",
         "When you point, I can tell things apart only by their colour, their shape or their name."),
    ]
    assert first[6].decision == "order:refused"
    assert len(first) == 7


def test_several_steps_after_then_are_done_to_the_object_after_a_restart(described):
    _, again = described
    done = again[0]
    assert done.utterance is None and done.decision == "act"
    assert _moved(done) == [("GrabCycle", "blue_block"), ("HandOff", "blue_block")]  # grabbed, then handed over
    assert again[1].say == ("I'm waiting to tell you its color whenever you point at a white bottle and to tell you "
                            "whenever you point at the Tylenol.")  # the one-shot order was done
    assert len(again) == 2
