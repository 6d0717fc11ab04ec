"""An object that slips out of the fingers on the way is noticed by the grip (the
fingers stop squeezing), and the routine fails as "dropped" instead of going on to
offer an empty hand or to set nothing down; the physics is the judge."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from actuation.hand import TRANSFER
from actuation.routines import RoutineOutcome, run_routine
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from actuation.truth import target_for
from actuation.world import World

SCENE = Scene("drop", (SceneObjectSpec("red_box", "box", (0.04, 0.05, 0.08), COLOR_WORDS["red"], (0.05, 0.05)),))
FELL_TO = (0.15, -0.05)  # where the slipped object lands on the table


@pytest.mark.parametrize("routine", ["GrabCycle", "HandOff"])
def test_an_object_that_slips_out_while_carried_fails_as_dropped(routine: str) -> None:
    with World(SCENE) as world:
        body = world.arm.body()
        if routine == "HandOff":
            world.hand.start_fetch()
        slipped = {"done": False}

        def slip() -> bool:  # once lifted high, the object falls out of the hand onto the table
            if not slipped["done"] and world.object_in_gripper() == "red_box" and world.lifted("red_box", 0.06):
                world.move_object("red_box", *FELL_TO)
                slipped["done"] = True
            return False

        result = run_routine(routine, body, target_for(world, "red_box"), should_stop=slip)
        assert slipped["done"]
        assert (result.outcome, result.reason) == (RoutineOutcome.FAILED, "dropped")
        assert world.hand.handoffs_done == 0 and world.object_in_gripper() is None
        pose = world.pose("red_box")
        assert abs(pose.x - FELL_TO[0]) < 0.01 and abs(pose.y - FELL_TO[1]) < 0.01  # not pushed about afterwards


def test_an_object_held_all_the_way_is_not_taken_for_dropped() -> None:
    with World(SCENE) as world:
        result = run_routine("GrabCycle", world.arm.body(), target_for(world, "red_box"))
        assert result.ok and world.upright("red_box")


def test_an_object_that_slips_out_on_the_way_back_from_the_person_is_not_reported_set_back() -> None:
    """The person took the object and gave it back; it slips out of the regrab on the way
    back to its place: the hand-off fails as "dropped" (it once ended "done", an empty hand
    going through the motions of setting it down)."""
    with World(SCENE) as world:
        body = replace(world.arm.body(), may_release=lambda: True)  # the release is approved
        world.hand.start_fetch()
        slipped = {"done": False}

        def slip() -> bool:  # given back, and carried 5 cm or more from the zone: it falls out
            here = body.hand_pose()
            if not slipped["done"] and world.hand.handoffs_done == 1 and world.object_in_gripper() == "red_box" \
                    and math.hypot(here.x - TRANSFER.x, here.y - TRANSFER.y) > 0.05:
                world.move_object("red_box", *FELL_TO)
                slipped["done"] = True
            return False

        result = run_routine("HandOff", body, target_for(world, "red_box"), should_stop=slip)
        assert world.hand.handoffs_done == 1 and slipped["done"]  # the person had it, then it fell
        assert (result.outcome, result.reason) == (RoutineOutcome.FAILED, "dropped")
        assert world.object_in_gripper() is None
        pose = world.pose("red_box")
        assert abs(pose.x - FELL_TO[0]) < 0.01 and abs(pose.y - FELL_TO[1]) < 0.01  # not pushed about afterwards


def test_a_person_who_keeps_the_object_is_not_told_it_was_put_back() -> None:
    """The person took it and never brought it back: the hand-off fails as "not_given_back"
    (it was once "no_hand", said as "You didn't take it, so I put it back.")."""
    with World(SCENE) as world:
        body = replace(world.arm.body(), may_release=lambda: True)
        world.hand.start_fetch()
        world.hand.gives_back = False
        result = run_routine("HandOff", body, target_for(world, "red_box"))
        assert (result.outcome, result.reason) == (RoutineOutcome.FAILED, "not_given_back")
        assert world.hand.handoffs_done == 0 and world.object_in_gripper() is None
        pose = world.pose("red_box")  # still in the person's hand, off the table, nowhere near its place
        assert pose.bottom > 0.02 and math.hypot(pose.x - SCENE.objects[0].at[0], pose.y - SCENE.objects[0].at[1]) > 0.1
