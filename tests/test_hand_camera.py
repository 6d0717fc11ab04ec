"""Hand-offs sensed by the camera (paper section 2.3, Fig. 8): the robot waits for a click
of the user's hand in the transfer zone, seen by background subtraction, never by the
simulator's own knowledge of its simulated hand (that stays the judge here)."""

from __future__ import annotations

import math

import pytest

from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor

SCENE = Scene("hand_camera", (
    SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.08), COLOR_WORDS["red"], (0.06, 0.02)),
    SceneObjectSpec("green_bottle", "cylinder", (0.05, 0.05, 0.10), COLOR_WORDS["green"], (0.12, 0.12),
                    cap=COLOR_WORDS["white"]),
))


@pytest.fixture
def session(tmp_path):
    with Memory.open("memory:") as memory:
        opened = Session.open(SCENE, memory, FixedClock(), open_supervisor(None, tmp_path))
        # The robot must never ask the simulator whether the hand is in the zone.
        opened.robot.world.arm.set_click_source(lambda: pytest.fail("the simulator's own hand sensing was used"))
        try:
            yield opened
        finally:
            opened.close()


def test_the_hand_is_seen_in_the_zone_and_the_object_comes_back(session):
    world = session.robot.world
    start = world.pose("green_bottle")
    record = session.say("Eli, give me the green object.")
    assert record.say == "Here you go Thanks."
    assert [(a.routine, a.truth, a.status) for a in record.actions] == [("HandOff", "green_bottle", "done")]
    assert world.hand.handoffs_done == 1  # the simulated user really had it
    assert session.robot.zone_wait.frames_seen > 0
    end = world.pose("green_bottle")
    assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("green_bottle")


def test_a_hand_that_never_comes_fails_with_no_hand_and_the_object_is_put_back(session):
    world = session.robot.world
    world.hand.takes_offers = False
    start = world.pose("green_bottle")
    record = session.say("Eli, give me the green object.")
    assert record.say == "Sorry, I couldn't do that."
    assert [(a.routine, a.truth, a.status, a.reason) for a in record.actions] == [
        ("HandOff", "green_bottle", "failed", "no_hand")]
    assert world.hand.handoffs_done == 0
    end = world.pose("green_bottle")
    assert world.object_in_gripper() is None and end.bottom < 0.005  # standing on the table, let go
    assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("green_bottle")
