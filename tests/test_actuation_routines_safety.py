"""The routines' own safety checks on the scripted fake arm: a grip of the wrong width
lets go and says so; a touch away from the target stops the arm and backs it off."""

from __future__ import annotations

import math

from actuation.body import ArmLimits, Contact, Target
from actuation.constants import GRIPPER_MAX_OPENING
from actuation.contact import between_fingers, unexpected
from actuation.fakes import FakeArm
from actuation.obstacles import Obstacle
from actuation.pose import HandPose
from actuation.routines import RoutineOutcome, run_routine

LIMITS = ArmLimits()


def target_at(x: float, y: float, width: float = 0.045) -> Target:
    return Target(x, y, LIMITS.radial_angle(x, y), width, 0.09)


def test_a_grip_much_narrower_than_the_object_lets_go_and_reports_the_wrong_object() -> None:
    arm = FakeArm(object_width=0.02)  # something 2 cm wide between the fingers, not the 4.5 cm target
    result = run_routine("GrabCycle", arm.body(), target_at(0.05, 0.0))
    assert (result.outcome, result.reason) == (RoutineOutcome.FAILED, "wrong_object")
    assert arm.gripper_commands[-1] == GRIPPER_MAX_OPENING  # it let go where it was
    assert max(p.z for p in arm.moves) < 0.2 and arm.hand.z < 0.05  # never lifted


def test_a_grip_of_the_objects_width_is_the_object() -> None:
    arm = FakeArm(object_width=0.044)
    assert run_routine("GrabCycle", arm.body(), target_at(0.05, 0.0)).ok


def test_a_touch_away_from_the_target_stops_the_move_and_backs_off() -> None:
    arm = FakeArm()
    body = arm.body()
    target = target_at(0.05, 0.0)

    def sensed() -> tuple[Contact, ...]:  # something touches the wrist once the hand is low
        hand = arm.hand
        return (Contact((hand.x - 0.15, hand.y + 0.1, 0.08), 6),) if hand.z < 0.1 else ()

    from dataclasses import replace
    result = run_routine("GrabCycle", replace(body, contacts=sensed), target)
    assert (result.outcome, result.reason, result.bumped) == (RoutineOutcome.FAILED, "bumped", ("unseen",))
    stopped, backed = arm.moves[-2], arm.moves[-1]
    assert backed.z >= stopped.z - 1e-9 or math.dist(backed.position, stopped.position) > 0.02


def test_touches_on_the_target_the_table_or_between_the_fingers_are_expected() -> None:
    hand = HandPose(0.0, 0.0, 0.04, -math.pi / 2, 0.0)
    box = Obstacle("seen:1", "box", 0.0, 0.0, 0.04, 0.04, 0.0, 0.07)
    on_target = Contact((0.019, 0.0, 0.05), 9)
    on_table = Contact((0.2, 0.2, 0.001), 10)
    between = Contact((0.012, 0.0, 0.04), 9)  # across the closing axis (table x here), inside the opening
    elsewhere = Contact((0.2, 0.1, 0.05), 8)
    assert between_fingers(between.position, hand, 0.04)
    assert unexpected([on_target, on_table], hand, 0.08, [box]) is None
    assert unexpected([between], hand, 0.04, []) is None
    assert unexpected([on_target, elsewhere], hand, 0.08, [box]) == elsewhere
