"""No silent drop: an object that slips out of the hand is said as dropped, with where the
robot then sees it, and a hand-off is never said as done unless the person had the
object and it came back to its place. Judged by the physics (the simulated user's count
of hand-offs, where the object lies)."""

from __future__ import annotations

import math
from pathlib import Path

import pybullet as p

from actuation.hand import TRANSFER
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from conftest import chat_session

START = (0.05, 0.05)
SCENE = Scene("dropped", (SceneObjectSpec("red_box", "box", (0.04, 0.05, 0.08), COLOR_WORDS["red"], START),))
FELL_TO = (0.15, -0.05)  # where the slipped object lands, standing


def test_an_object_dropped_on_the_way_back_from_the_person_is_put_back_and_said(tmp_path: Path) -> None:
    with chat_session(SCENE, "memory:", tmp_path) as session:
        world = session.robot.world
        body = world.arm.body()
        slipped = {"done": False}

        def slip() -> None:  # given back, then carried 5 cm from the zone: it falls out, standing
            here = body.hand_pose()
            if not slipped["done"] and world.hand.handoffs_done == 1 and world.object_in_gripper() == "red_box" \
                    and math.hypot(here.x - TRANSFER.x, here.y - TRANSFER.y) > 0.05:
                world.move_object("red_box", *FELL_TO)
                slipped["done"] = True

        session.robot.on_tick = slip
        record = session.say("Eli, give me the red object.")
        assert slipped["done"] and world.hand.handoffs_done == 1  # the person had it; then it fell
        assert "Here you go" not in record.say, record.say  # once said, with the box left where it fell
        assert record.say == "Sorry, I dropped the red box. I picked it up and put it back.", record.say
        pose = world.pose("red_box")  # and so it is: back where it stood, upright, let go
        assert world.object_in_gripper() is None and world.upright("red_box")
        assert math.hypot(pose.x - START[0], pose.y - START[1]) < 0.02
        assert record.actions[-1].reason == "dropped" and record.actions[-1].whereabouts is not None


def test_a_dropped_object_that_fell_over_is_said_as_lying_there(tmp_path: Path) -> None:
    with chat_session(SCENE, "memory:", tmp_path) as session:
        world = session.robot.world
        slipped = {"done": False}

        def slip() -> None:  # lifted on the way to the person: it falls out and lands on its side
            if not slipped["done"] and world.object_in_gripper() == "red_box" and world.lifted("red_box", 0.06):
                p.resetBasePositionAndOrientation(world.body_id("red_box"), (*FELL_TO, 0.025),
                                                  p.getQuaternionFromEuler((math.pi / 2, 0.0, 0.0)),
                                                  physicsClientId=world.client_id)
                slipped["done"] = True

        session.robot.on_tick = slip
        record = session.say("Eli, give me the red object.")
        assert slipped["done"] and world.hand.handoffs_done == 0 and not world.upright("red_box")
        assert record.say == "Sorry, I dropped the red box. It fell over on the table.", record.say


def test_a_person_who_keeps_what_they_were_given_is_told_they_have_it(tmp_path: Path) -> None:
    with chat_session(SCENE, "memory:", tmp_path) as session:
        world = session.robot.world
        world.hand.gives_back = False
        record = session.say("Eli, give me the red object.")
        pose = world.pose("red_box")  # in the person's hand, away from the table
        assert world.hand.handoffs_done == 0 and world.object_in_gripper() is None and pose.bottom > 0.02
        assert record.say == "I let go of the red box, and I didn't see it come back: you still have it.", record.say


def test_an_object_set_down_off_its_place_is_taken_back_there(tmp_path: Path) -> None:
    with chat_session(SCENE, "memory:", tmp_path) as session:
        world = session.robot.world
        state = {"lifted": False, "nudged": False}
        off = (START[0] + 0.035, START[1])

        def nudge() -> None:  # set down, let go, hand backing off: it ends up 3.5 cm off its place
            state["lifted"] = state["lifted"] or world.lifted("red_box", 0.03)
            here, box = world.arm.body().hand_pose(), world.pose("red_box")
            if state["lifted"] and not state["nudged"] and world.object_in_gripper() is None \
                    and not world.lifted("red_box", 0.005) and math.dist((here.x, here.y, here.z), (box.x, box.y, 0.04)) > 0.07:
                world.move_object("red_box", *off)
                state["nudged"] = True

        session.robot.on_tick = nudge
        record = session.say("Eli, grab the red object.")
        assert state["nudged"]
        pose = world.pose("red_box")  # seen off its place, and taken back there
        assert math.hypot(pose.x - START[0], pose.y - START[1]) < 0.02 and world.upright("red_box"), (pose, record.say)
        assert world.object_in_gripper() is None
