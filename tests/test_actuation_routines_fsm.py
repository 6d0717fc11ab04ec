"""Routine state machines on the scripted fake arm: no physics, just the logic."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from actuation.body import ArmLimits, Target
from actuation.constants import EXTEND_STEP, GRASP_HEIGHT, GRIPPER_MAX_OPENING, VIA_DISTANCE
from actuation.fakes import FakeArm
from actuation.pose import HandPose
from actuation.routines import ROUTINES, RoutineOutcome, check, run_routine

LIMITS = ArmLimits()


def target_at(x: float, y: float, width: float = 0.045, height: float = 0.09) -> Target:
    return Target(x, y, LIMITS.radial_angle(x, y), width, height)


def test_every_routine_is_registered_with_its_signature() -> None:
    assert {"GotoVia", "TablePoint", "TableLift", "TableDeposit", "GrabCycle", "ExtendHand", "OpenHand",
            "CloseHand", "GoHome", "Point", "HandOff"} <= set(ROUTINES)
    assert ROUTINES["ExtendHand"].numbers == ("k",) and not ROUTINES["ExtendHand"].needs_target
    assert ROUTINES["TablePoint"].needs_target and ROUTINES["GrabCycle"].grasps


def test_verbs_that_are_taught_are_not_built_in() -> None:
    assert not {"Poke", "Nudge", "Wave"} & {name.title() for name in ROUTINES}


def test_table_point_ends_at_the_via_point_pointing_at_the_object() -> None:
    arm = FakeArm()
    target = target_at(0.05, 0.0)
    result = run_routine("TablePoint", arm.body(), target, (1.0,))
    assert result.ok
    hand = arm.hand
    assert math.hypot(hand.x - target.x, hand.y - target.y) == pytest.approx(VIA_DISTANCE, abs=1e-6)
    assert hand.z == pytest.approx(GRASP_HEIGHT)
    assert hand.moved(VIA_DISTANCE).distance_to(HandPose(target.x, target.y, GRASP_HEIGHT, 0.0)) < 1e-6


def test_extend_hand_moves_three_inches_along_the_hand_and_minus_one_comes_back() -> None:
    arm = FakeArm(hand=HandPose(0.0, 0.1, GRASP_HEIGHT, -math.pi / 2, 0.0))
    start = arm.hand
    assert run_routine("ExtendHand", arm.body(), None, (1.0,)).ok
    assert arm.hand.y == pytest.approx(start.y - EXTEND_STEP)
    assert run_routine("ExtendHand", arm.body(), None, (-1.0,)).ok
    assert arm.hand.distance_to(start) < 1e-6


def test_close_hand_stops_on_force_then_widens_until_it_drops() -> None:
    arm = FakeArm(object_width=0.05)
    assert run_routine("CloseHand", arm.body()).ok
    assert arm.width == pytest.approx(0.05, abs=1e-3)
    assert arm.gripper_commands[0] == 0.0  # closes towards zero width
    assert arm.gripper_commands[1] > arm.gripper_commands[-1] > 0.04  # widened, then holds just inside


def test_table_lift_with_nothing_between_the_fingers_fails_as_missed() -> None:
    result = run_routine("TableLift", FakeArm(object_width=None).body(), target_at(0.0, 0.0))
    assert result.outcome is RoutineOutcome.FAILED and result.reason == "missed"


def test_the_too_big_object_is_refused_before_moving() -> None:
    arm = FakeArm()
    result = run_routine("GrabCycle", arm.body(), target_at(0.1, 0.0, width=0.14))
    assert result.outcome is RoutineOutcome.REFUSED and result.reason == "too_big"
    assert arm.moves == [] and arm.ticks == 0


@pytest.mark.parametrize("x, y", [(0.0, -0.45), (0.6, 0.0), (0.0, 0.55)])
def test_targets_out_of_reach_are_refused(x: float, y: float) -> None:
    assert check("TableLift", target_at(x, y), (), LIMITS).reason == "out_of_reach"  # type: ignore[union-attr]


@pytest.mark.parametrize(
    "name, target, numbers, reason",
    [
        ("Fly", None, (), "unknown_routine"),
        ("GrabCycle", None, (), "no_target"),
        ("ExtendHand", None, (1.0, 2.0), "bad_arguments"),
        ("ExtendHand", None, (float("nan"),), "bad_arguments"),
        ("ExtendHand", None, (50.0,), "bad_arguments"),
    ],
)
def test_bad_calls_are_refused_with_a_reason(name: str, target: Target | None, numbers: tuple[float, ...], reason: str) -> None:
    refusal = check(name, target, numbers, LIMITS)
    assert refusal is not None and refusal.reason == reason and refusal.message


def test_every_point_within_the_reach_radius_is_accepted() -> None:
    for angle in range(0, 360, 30):
        x, y = 0.25 * math.cos(math.radians(angle)), 0.25 * math.sin(math.radians(angle))
        assert check("GrabCycle", target_at(x, y), (), LIMITS) is None


def test_stop_halts_a_routine_at_the_next_tick_and_holds_still() -> None:
    arm = FakeArm(hand=HandPose(0.1, 0.0, 0.1, -math.pi / 2, 0.0))
    result = run_routine("GoHome", arm.body(), None, (), should_stop=lambda: arm.ticks >= 3)
    assert result.outcome is RoutineOutcome.STOPPED and arm.ticks == 3
    held = arm.hand
    arm.tick()
    assert arm.hand == held


def test_a_blocked_move_fails_with_its_reason() -> None:
    result = run_routine("TablePoint", FakeArm(blocked=True).body(), target_at(0.0, 0.0))
    assert result.outcome is RoutineOutcome.FAILED and result.reason == "blocked"


def test_hand_off_waits_for_the_user_twice_and_opens_and_closes_between() -> None:
    arm = FakeArm(object_width=0.05, click_ticks=(400, 700))
    result = run_routine("HandOff", replace(arm.body(), may_release=lambda: True), target_at(0.05, 0.0))
    assert result.ok, result
    widths = arm.gripper_commands
    assert GRIPPER_MAX_OPENING in widths[2:]  # released to the user after the first click
    assert arm.ticks > 700  # did not regrab before the second click


def test_hand_off_keeps_hold_and_puts_back_when_the_release_is_not_approved() -> None:
    arm = FakeArm(object_width=0.05, click_ticks=(400, 700))
    result = run_routine("HandOff", arm.body(), target_at(0.05, 0.0))  # the body's gate: keep hold
    assert result.outcome is RoutineOutcome.FAILED and result.reason == "not_released"
    assert arm.ticks < 700  # never waited for the hand to bring it back: it was never let go
    assert GRIPPER_MAX_OPENING in arm.gripper_commands[2:]  # opened only to set it down again
    assert arm.hand.z < 0.1 and math.hypot(arm.hand.x - 0.05, arm.hand.y) < 0.15  # back at its place


def test_hand_off_without_a_user_gives_up_with_no_hand_and_lets_go_of_the_object() -> None:
    arm = FakeArm(object_width=0.05)
    result = run_routine("HandOff", arm.body(), target_at(0.05, 0.0))
    assert result.outcome is RoutineOutcome.FAILED and result.reason == "no_hand"
    assert arm.gripper_commands[-1] == GRIPPER_MAX_OPENING  # set down and released, not held up
