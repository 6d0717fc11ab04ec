"""Honest failure reports: when the hand does not get the object, the reply says what went
wrong in plain words (from the action's failure reason), judged by the physics."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor

SCENE = Scene("failure_words", (
    SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.07), COLOR_WORDS["red"], (0.04, -0.02)),
    SceneObjectSpec("blue_box", "box", (0.04, 0.04, 0.06), COLOR_WORDS["blue"], (-0.12, 0.10)),
))
AWAY = (0.22, -0.25)  # where the user takes the red box to, out of the arm's way


@pytest.fixture
def session(tmp_path):
    with Memory.open("memory:") as memory:
        opened = Session.open(SCENE, memory, FixedClock(), open_supervisor(None, tmp_path))
        try:
            yield opened
        finally:
            opened.close()


def test_a_grip_on_nothing_is_said_as_no_grip_on_the_object(session):
    """The user takes the box away while the open hand comes down on it: the fingers close
    on nothing, and the robot says it could not get a grip on the red box."""
    robot, world = session.robot, session.robot.world
    start = world.pose("red_box")
    snatched = {"done": False}
    tick = robot._body.tick

    def user_takes_the_box_away() -> None:
        tick()
        hand = robot._arm_body.hand_pose()
        if not snatched["done"] and hand.z < start.z + 0.06 and math.hypot(hand.x - start.x, hand.y - start.y) < 0.03:
            world.move_object("red_box", *AWAY)
            snatched["done"] = True

    robot._body = replace(robot._body, tick=user_takes_the_box_away)
    record = session.say("Eli, grab the red object.")
    assert snatched["done"]
    assert [(a.routine, a.status, a.reason) for a in record.actions] == [("GrabCycle", "failed", "missed")]
    assert world.object_in_gripper() is None and not world.lifted("red_box", 0.01)
    assert record.say == "Sorry, I couldn't get a grip on the red box."
