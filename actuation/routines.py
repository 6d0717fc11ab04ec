"""The arm's routines (Fig. 13) as small finite state machines on one base class
(`routine.py`).

Each routine gets the arm's abilities (`Body`), an optional `Target` and numbers, and
`update()` advances it one control tick. `ROUTINES` maps names to their classes and
argument signatures, so learned procedures can call them by name; `check` refuses
(with a reason code) what cannot be done, before anything moves.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum

from .body import ArmLimits, Body, MoveStatus, Target
from .constants import (
    APPROACH_PITCH,
    APPROACH_SPEED,
    AT_REST_RADIUS,
    CARRY_HEIGHT,
    CLOSE_SPEED,
    CONTACT_FORCE,
    DEPOSIT_CLEARANCE,
    EXTEND_STEP,
    FINGER_FORCE_LIMIT,
    GRAB_HOLD_TIME,
    GRASP_CHECK_WIDTH,
    GRASP_HEIGHT,
    GRIPPER_MAX_OPENING,
    GRIPPER_TIMEOUT,
    HOLD_FORCE,
    HOLD_SQUEEZE,
    LIFT_HEIGHT,
    READY_POSE,
    OPEN_SPEED,
    POINT_CLEARANCE,
    RELAX_FORCE,
    ROUTINE_TIMEOUT,
    POINT_PITCH,
    TRANSIT_RISE,
    VIA_DISTANCE,
    WIDEN_SPEED,
)
from .hand import TRANSFER
from .pose import HandPose
from .routine import MoveHand, Relative, ReleaseGate, Routine, Status, Steps, SwingHand, Wait, WaitForUser

__all__ = ["ROUTINES", "Outcome", "Refusal", "Routine", "RoutineResult", "RoutineSpec", "Status", "check", "run_routine"]

DEFAULT_OBJECT_HEIGHT = 0.12  # metres, when perception gives no height
OFFER_WAIT = 8.0  # seconds an offered object is held out for a hand; the simulated grip creeps
# and an object held still that long starts to slip (dropped after 10-20 s in tests)
HOME_CLEARANCE = 0.30  # metres: a hand lower than this goes home before a new approach
DEPOSIT_IN_PLACE = 0.02  # metres: a hand this close above the place sets down without carrying


def via_pose(target: Target, k: float = 1.0, z: float = GRASP_HEIGHT) -> HandPose:
    """The via point: k x 3.5 inches in front of the base point, pointing along the approach."""
    a = target.approach_angle
    return HandPose(target.x - k * VIA_DISTANCE * math.cos(a), target.y - k * VIA_DISTANCE * math.sin(a), z, a, APPROACH_PITCH)


def grasp_pose(target: Target, z: float = GRASP_HEIGHT) -> HandPose:
    return HandPose(target.x, target.y, z, target.approach_angle, APPROACH_PITCH)


# --- the paper's routines ----------------------------------------------------------------
class OpenHand(Routine):
    """Open the gripper fully."""

    def update(self) -> Status:
        now = self.body.sim_time()
        if not hasattr(self, "_until"):
            self._until = now + GRIPPER_TIMEOUT
            self.body.set_gripper(GRIPPER_MAX_OPENING, OPEN_SPEED, FINGER_FORCE_LIMIT)
        if self.body.gripper_width() >= GRIPPER_MAX_OPENING - 0.003:
            return Status.SUCCESS
        return self.fail("gripper_blocked") if now >= self._until else Status.RUNNING


class CloseHand(Routine):
    """Close slowly until the finger force passes a threshold, then widen until it drops."""

    def update(self) -> Status:
        now = self.body.sim_time()
        phase = getattr(self, "_phase", None)
        if phase is None:
            self._phase = "closing"
            self._until = now + GRIPPER_TIMEOUT
            self.body.set_gripper(0.0, CLOSE_SPEED, FINGER_FORCE_LIMIT)
            return Status.RUNNING
        force = self.body.finger_force()
        width = self.body.gripper_width()
        if phase == "closing":
            if force >= CONTACT_FORCE:
                self._phase = "widening"
                self._until = now + GRIPPER_TIMEOUT
                self.body.set_gripper(width + 0.01, WIDEN_SPEED, FINGER_FORCE_LIMIT)
            elif width <= 0.001:
                self.body.set_gripper(0.0, CLOSE_SPEED, HOLD_FORCE)
                return Status.SUCCESS  # closed on nothing: the caller judges by the width
            elif now >= self._until:
                return self.fail("gripper_stuck")
            return Status.RUNNING
        if force < RELAX_FORCE or now >= self._until:
            self.body.set_gripper(max(0.0, width - HOLD_SQUEEZE), WIDEN_SPEED, HOLD_FORCE)
            return Status.SUCCESS
        return Status.RUNNING


class ShutHand(Routine):
    """Close the fingers fully (nothing to grasp: a pointing hand, fingertips together)."""

    def update(self) -> Status:
        now = self.body.sim_time()
        if not hasattr(self, "_until"):
            self._until = now + GRIPPER_TIMEOUT
            self.body.set_gripper(0.0, OPEN_SPEED, FINGER_FORCE_LIMIT)
        if self.body.gripper_width() <= GRASP_CHECK_WIDTH or now >= self._until:
            return Status.SUCCESS
        return Status.RUNNING


class CheckHolding(Routine):
    """Succeed only if the closed gripper has something between its fingers."""

    def update(self) -> Status:
        return Status.SUCCESS if self.body.gripper_width() > GRASP_CHECK_WIDTH else self.fail("missed")


class GoHome(Routine):
    """Back to the rest pose above the robot's base, out of the camera's view of the table."""

    def update(self) -> Status:
        if not getattr(self, "_started", False):
            self._started = True
            self.body.move_home()
            return Status.RUNNING
        status = self.body.move_status()
        if status is MoveStatus.FAILED:
            return self.fail("blocked")
        return Status.SUCCESS if status is MoveStatus.ARRIVED else Status.RUNNING


class ExtendHand(Steps):
    """Move the hand k x 3 inches along its own pointing direction (negative k retracts).

    From the folded rest pose the hand first reaches out over the table towards the user;
    retracting at rest does nothing."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        k = self.number(0, 1.0)
        extend: list[Callable[[], Routine]] = [
            lambda: Relative(self.body, lambda here: here.moved(k * EXTEND_STEP), APPROACH_SPEED)]
        here = self.body.hand_pose()
        base = self.body.limits.base
        if math.hypot(here.x - base[0], here.y - base[1]) < AT_REST_RADIUS and here.z > READY_POSE[2]:
            if k < 0:
                return []  # folded at rest the hand is as far back as it goes
            # Folded at rest, the hand points at the robot's own base: reach out first.
            ready = HandPose(*READY_POSE, yaw=-math.pi / 2, pitch=0.0)
            return [lambda: SwingHand(self.body, ready), *extend]
        return extend


class GotoVia(Steps):
    """To the via point k x 3.5 inches in front of the target, over the top at a safe height."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        via = via_pose(self.target, self.number(0, 1.0))
        above = HandPose(via.x, via.y, via.z + TRANSIT_RISE, via.yaw, via.pitch)
        steps: list[Callable[[], Routine]] = []
        if self.body.hand_pose().z < HOME_CLEARANCE:
            # Up from wherever the last routine left the hand, then by way of the rest pose,
            # so every approach starts from the same arm configuration and nothing is swept.
            steps += [
                lambda: Relative(self.body, lambda here: HandPose(here.x, here.y, here.z + TRANSIT_RISE, here.yaw, here.pitch)),
                lambda: GoHome(self.body),
            ]
        return [*steps, lambda: SwingHand(self.body, above), lambda: MoveHand(self.body, via)]


class TablePoint(Steps):
    """Point the hand at the target from the via point k x 3.5 inches in front of it, at grasp height."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        return [lambda: ShutHand(self.body), lambda: GotoVia(self.body, self.target, (self.number(0, 1.0),))]


class TableLift(Steps):
    """Grasp the target at 1.5 inches above the table and lift it."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        grasp = grasp_pose(self.target)
        lifted = grasp_pose(self.target, GRASP_HEIGHT + LIFT_HEIGHT)
        return [
            lambda: GotoVia(self.body, self.target, (1.0,)),
            lambda: OpenHand(self.body),
            lambda: MoveHand(self.body, grasp, APPROACH_SPEED),
            lambda: CloseHand(self.body),
            lambda: CheckHolding(self.body),
            lambda: MoveHand(self.body, lifted, APPROACH_SPEED),
        ]


class TableDeposit(Steps):
    """Set the held object down at the target point, let go and back off to the via point."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        # Back over the place on a falling line from carry height: near the arm's base the
        # Panda cannot hold a level hand at carry height, but it can at lift height.
        above = grasp_pose(self.target, GRASP_HEIGHT + LIFT_HEIGHT)
        down = grasp_pose(self.target, GRASP_HEIGHT + DEPOSIT_CLEARANCE)
        here = self.body.hand_pose()
        if math.hypot(here.x - self.target.x, here.y - self.target.y) < DEPOSIT_IN_PLACE:
            carrying: list[Callable[[], Routine]] = []  # already above the place (GrabCycle)
        else:
            carrying = [
                lambda: Relative(self.body, lambda h: HandPose(h.x, h.y, max(h.z, CARRY_HEIGHT), h.yaw, h.pitch)),
                lambda: MoveHand(self.body, above),
            ]
        return [
            *carrying,
            lambda: MoveHand(self.body, down, APPROACH_SPEED),
            lambda: OpenHand(self.body),
            lambda: MoveHand(self.body, via_pose(self.target), APPROACH_SPEED),
        ]


class GrabCycle(Steps):
    """Grab the target, lift it, and set it back where it was."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        return [
            lambda: TableLift(self.body, self.target),
            lambda: Wait(self.body, GRAB_HOLD_TIME),
            lambda: TableDeposit(self.body, self.target),
        ]


class Point(Steps):
    """Hover clearly above the target pointing straight down ("Do you mean this one?")."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        height = self.target.height if self.target.height is not None else DEFAULT_OBJECT_HEIGHT
        yaw = self.target.approach_angle
        pose = HandPose(self.target.x, self.target.y, height + POINT_CLEARANCE, yaw, POINT_PITCH)
        return [
            lambda: Relative(self.body, lambda here: HandPose(here.x, here.y, max(here.z, GRASP_HEIGHT + TRANSIT_RISE), here.yaw, here.pitch)),
            lambda: SwingHand(self.body, pose),
            lambda: MoveHand(self.body, pose),
        ]


HANDOFF_HOLDING = (1, 4)  # HandOff's steps from the carry to the release gate: the object is held


class HandOff(Steps):
    """Bring the object to the transfer zone, release it to the user's hand, regrab it
    when the hand brings it back, and return it to where it was.

    The release itself is gated (`Body.may_release`, asked once the user's hand is
    there). If the gate says no, or anything fails while the object is still held, the
    object is put back where it was and the routine fails with the first reason.
    """

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        zone = Target(TRANSFER.x, TRANSFER.y, self.body.limits.radial_angle(TRANSFER.x, TRANSFER.y), self.target.width)
        offer = grasp_pose(zone, GRASP_HEIGHT + LIFT_HEIGHT)
        self._failure: str | None = None
        return [
            lambda: TableLift(self.body, self.target),
            # a rising line from lift height to carry height over the zone (see TableDeposit)
            lambda: MoveHand(self.body, grasp_pose(zone, CARRY_HEIGHT)),
            lambda: MoveHand(self.body, offer, APPROACH_SPEED),
            lambda: WaitForUser(self.body, OFFER_WAIT),
            lambda: ReleaseGate(self.body),
            lambda: OpenHand(self.body),
            lambda: ExtendHand(self.body, None, (-1.0,)),
            lambda: WaitForUser(self.body),
            lambda: ExtendHand(self.body, None, (1.0,)),
            lambda: CloseHand(self.body),
            lambda: CheckHolding(self.body),
            lambda: Wait(self.body, 0.5),
            lambda: TableDeposit(self.body, self.target),
        ]

    def update(self) -> Status:
        status = super().update()
        if status is not Status.FAILURE or self._failure is not None:
            if status is Status.SUCCESS and self._failure is not None:
                return self.fail(self._failure)  # put back after a failure: still a failure
            return status
        if not HANDOFF_HOLDING[0] <= self.started - 1 <= HANDOFF_HOLDING[1]:
            return status  # nothing lifted yet, or already let go: nothing to put back
        self._failure = self.reason or "failed"
        self.reason = None
        self._factories = [lambda: TableDeposit(self.body, self.target)]
        self._current = None
        return Status.RUNNING


# --- the registry, refusals and the runner --------------------------------------------
@dataclass(frozen=True)
class RoutineSpec:
    """A routine by name: its class and signature (an object argument? which numbers?)."""

    routine: type[Routine]
    needs_target: bool
    numbers: tuple[str, ...]
    grasps: bool
    summary: str
    releases_to_person: bool = False  # lets go of the object into the person's hand


ROUTINES: dict[str, RoutineSpec] = {
    "GotoVia": RoutineSpec(GotoVia, True, ("k",), False, "hand to the via point k x 3.5 in before the object"),
    "TablePoint": RoutineSpec(TablePoint, True, ("k",), False, "point the hand at the object from k x 3.5 in away"),
    "TableLift": RoutineSpec(TableLift, True, (), True, "grasp the object at 1.5 in and lift it"),
    "TableDeposit": RoutineSpec(TableDeposit, True, (), False, "set the held object down at the object's place"),
    "GrabCycle": RoutineSpec(GrabCycle, True, (), True, "grab, lift, and set the object back"),
    "ExtendHand": RoutineSpec(ExtendHand, False, ("k",), False, "move the hand k x 3 in along its direction"),
    "OpenHand": RoutineSpec(OpenHand, False, (), False, "open the gripper"),
    "CloseHand": RoutineSpec(CloseHand, False, (), False, "close the gripper until it feels a force"),
    "GoHome": RoutineSpec(GoHome, False, (), False, "back to the rest pose"),
    "Point": RoutineSpec(Point, True, (), False, "hover above the object, pointing down"),
    "HandOff": RoutineSpec(HandOff, True, (), True, "give the object to the user and take it back",
                           releases_to_person=True),
}

MAX_NUMBER = 3.0  # largest |k| a routine accepts


@dataclass(frozen=True)
class Refusal:
    """Why a routine will not start; `reason` is a stable code, `message` is for people."""

    reason: str
    message: str


class Outcome(Enum):
    """How a call of `run_routine` ended."""

    DONE = "done"
    """The routine finished."""
    FAILED = "failed"
    """It started but could not finish (blocked, missed, no user, timeout)."""
    REFUSED = "refused"
    """It was not started: `check` found it impossible."""
    STOPPED = "stopped"
    """`should_stop` asked it to stop; the arm holds still."""


@dataclass(frozen=True)
class RoutineResult:
    """The end of one routine call: outcome, reason code, simulated seconds taken."""

    name: str
    outcome: Outcome
    reason: str | None
    sim_seconds: float
    ticks: int

    @property
    def ok(self) -> bool:
        return self.outcome is Outcome.DONE


def check(name: str, target: Target | None, numbers: Sequence[float], limits: ArmLimits) -> Refusal | None:
    """Refuse, before moving, what cannot be done; None when the routine may run."""
    spec = ROUTINES.get(name)
    if spec is None:
        return Refusal("unknown_routine", f"there is no routine called {name!r} (known: {', '.join(ROUTINES)})")
    if len(numbers) > len(spec.numbers):
        return Refusal("bad_arguments", f"{name} takes {len(spec.numbers)} number(s), not {len(numbers)}")
    for value in numbers:
        if not isinstance(value, (int, float)) or not math.isfinite(value) or abs(value) > MAX_NUMBER:
            return Refusal("bad_arguments", f"{name} needs numbers between -{MAX_NUMBER} and {MAX_NUMBER}, not {value!r}")
    if not spec.needs_target:
        return None
    if target is None:
        return Refusal("no_target", f"{name} needs an object to act on")
    if not all(math.isfinite(v) for v in (target.x, target.y, target.approach_angle, target.width)):
        return Refusal("bad_arguments", f"{name} got a target with a non-finite value")
    k = numbers[0] if numbers and spec.numbers else 1.0
    for x, y in ((target.x, target.y), (via_pose(target, k).x, via_pose(target, k).y)):
        distance = limits.distance_from_base(x, y)
        if math.hypot(target.x, target.y) > limits.table_radius + 0.05 or not limits.min_reach <= distance <= limits.max_reach:
            return Refusal("out_of_reach", "that is out of my reach")
    off = abs(math.atan2(math.sin(target.approach_angle - limits.radial_angle(target.x, target.y)), math.cos(target.approach_angle - limits.radial_angle(target.x, target.y))))
    if off > limits.max_approach_off_radial:
        return Refusal("out_of_reach", "I cannot approach it from that side")
    if spec.grasps:
        if target.width > limits.max_grasp_width:
            return Refusal("too_big", "that's too big for me")
        if target.height is not None and target.height > limits.max_grasp_height:
            return Refusal("too_big", "that's too tall for me")
    return None


def run_routine(
    name: str,
    body: Body,
    target: Target | None = None,
    numbers: Sequence[float] = (),
    should_stop: Callable[[], bool] = lambda: False,
    timeout: float = ROUTINE_TIMEOUT,
) -> RoutineResult:
    """Check, then tick the named routine to its end; stopping holds the arm still."""
    start = body.sim_time()
    refusal = check(name, target, numbers, body.limits)
    if refusal is not None:
        return RoutineResult(name, Outcome.REFUSED, refusal.reason, 0.0, 0)
    routine = ROUTINES[name].routine(body, target, tuple(float(n) for n in numbers))
    ticks = 0
    while True:
        if should_stop():
            body.hold_still()
            return RoutineResult(name, Outcome.STOPPED, "stopped", body.sim_time() - start, ticks)
        status = routine.update()
        if status is Status.SUCCESS:
            return RoutineResult(name, Outcome.DONE, None, body.sim_time() - start, ticks)
        if status is Status.FAILURE:
            body.hold_still()
            return RoutineResult(name, Outcome.FAILED, routine.reason, body.sim_time() - start, ticks)
        if body.sim_time() - start > timeout:
            body.hold_still()
            return RoutineResult(name, Outcome.FAILED, "timeout", body.sim_time() - start, ticks)
        body.tick()
        ticks += 1
