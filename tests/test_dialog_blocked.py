"""Safe hands in clutter, as the person hears it (issue 19): what is in the way is named, and
the robot offers to move it first; "yes" moves it to a free spot and then does the task.
Judged by the physics."""

from __future__ import annotations

import re

import pytest

from conftest import moved, places, session_on

BOTTLES = ("white_bottle", "green_bottle", "blue_bottle", "yellow_bottle")


@pytest.fixture
def hemmed_in():
    """A red box hemmed in by four tall bottles, 12 mm away on every side."""
    yield from session_on("clutter_boxed_in")


@pytest.fixture
def bottle_in_front():
    """A red box with a tall white bottle just in front of it, on the arm's side."""
    yield from session_on("clutter_one_in_front")


def test_what_is_in_the_way_is_named_and_the_arm_does_not_move(hemmed_in):
    before = places(hemmed_in)
    asked = hemmed_in.say("Eli, grab the red thing.")
    assert re.fullmatch(r"The (white|green|blue|yellow) bottle is in the way\. Shall I move it\?", asked.say), asked.say
    assert asked.decision == "ask:move_obstacle"
    assert [(a.routine, a.status, a.reason) for a in asked.actions] == [("GrabCycle", "refused", "blocked")]
    assert moved(before, places(hemmed_in)) == []
    assert hemmed_in.say("no").say == "Okay, never mind."
    assert moved(before, places(hemmed_in)) == []


def test_yes_moves_the_obstacle_to_a_free_spot_then_does_the_task(bottle_in_front):
    before = places(bottle_in_front)
    asked = bottle_in_front.say("Eli, grab the red thing.")
    assert asked.say == "The white bottle is in the way. Shall I move it?"
    colour = "white"
    done = bottle_in_front.say("yes")
    assert re.match(rf"I moved the {colour} bottle (to the left|to the right|further back|nearer to you)\.", done.say), \
        done.say
    grabbed = [a for a in done.actions if a.routine == "GrabCycle"]
    assert [(a.truth, a.status) for a in grabbed] == [("red_box", "done")]
    after = places(bottle_in_front)
    assert moved(before, after) == [f"{colour}_bottle"]  # only the bottle it said it would move
    assert after[f"{colour}_bottle"][2]  # set down standing


def test_pointing_at_a_box_hemmed_in_by_tall_bottles_is_done_from_above_them(hemmed_in):
    before = places(hemmed_in)
    pointed = hemmed_in.say("Eli, point at the red thing.")
    assert pointed.decision == "act"
    assert [(a.routine, a.status, a.truth) for a in pointed.actions] == [("TablePoint", "done", "red_box")]
    assert moved(before, places(hemmed_in)) == []


@pytest.fixture
def far_point():
    """Seven objects; the violet bottle near the far edge of reach, the green bottle on the way."""
    yield from session_on("clutter_far_point")


def test_pointing_that_cannot_be_done_safely_is_refused_without_an_offer(far_point):
    before = places(far_point)
    refused = far_point.say("Eli, point at the violet object.")
    assert refused.decision == "refuse:blocked"
    assert [(a.routine, a.status, a.reason) for a in refused.actions] == [("TablePoint", "refused", "blocked")]
    assert refused.say == "The green bottle is in the way."  # named, and no offer to move it for a gesture
    assert moved(before, places(far_point)) == []