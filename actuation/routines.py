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
from functools import partial
from dataclasses import dataclass
from enum import Enum

from dataclasses import replace

from .body import ArmLimits, Body, Target
from .contact import FINGER_LINKS, TABLE_SURFACE, back_off_pose, target_places, unexpected
from .grasps import expected_grip
from .obstacles import Obstacle, nearest_obstacle
from .planner import Planner
from .rise_past import RiseFirst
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
from .pose import HandPose, angle_difference
from .routine import Move, MoveHand, Relative, ReleaseGate, Routine, Status, Steps, SwingHand, Wait, WaitForUser

__all__ = ["ROUTINES", "RoutineOutcome", "Refusal", "Routine", "RoutineResult", "RoutineSpec", "Status", "Surroundings", "check",
           "run_routine"]

DEFAULT_OBJECT_HEIGHT = 0.12  # metres, when perception gives no height
OFFER_WAIT = 8.0  # seconds an offered object is held out for a hand; the simulated grip creeps
# and an object held still that long starts to slip (dropped after 10-20 s in tests)
HOME_CLEARANCE = 0.30  # metres: a hand lower than this goes home before a new approach
DEPOSIT_IN_PLACE = 0.02  # metres: a hand this close above the place sets down without carrying
WRONG_WIDTH = 0.012  # metres: a grip this far from the intended object's width holds something else
WRONG_WIDTH_SHARE = 0.25  # ... or this share of that width, for large objects
GRIP_LOST_FORCE = 2.0  # newtons: fingers squeezing less than this hold nothing any more (held: about 12 N)
FIRM_GRIP_FORCE = 8.0  # newtons: a hold squeezing this hard is taken as firm (lifts without sliding)
HOLD_SETTLE_TIME = 0.8  # seconds CloseHand may spend squeezing to a firm hold
FIRM_GRIP_TICKS = 3  # control ticks in a row
RELEASE_SPEED = 0.04  # m/s of gripper width letting go of a set-down object: fingers parting fast flick it
HELD_LINK = -2  # Contact.link of the object held between the fingers
SQUEEZE_SPEED = 0.01  # m/s of gripper width while squeezing: gently (a box squeezed fast turned in the fingers)


def via_pose(target: Target, k: float = 1.0) -> HandPose:
    """The via point: k x 3.5 inches back from the grasp point along the hand's pointing
    (the paper's: in front of the base point at grasp height, level along the approach)."""
    if target.grasp is not None:
        return grasp_pose(target).moved(-k * VIA_DISTANCE)
    a = target.approach_angle
    return HandPose(target.x - k * VIA_DISTANCE * math.cos(a), target.y - k * VIA_DISTANCE * math.sin(a), GRASP_HEIGHT,
                    a, APPROACH_PITCH)


def grasp_pose(target: Target, lift: float = 0.0) -> HandPose:
    """The hand closing on the target (`lift` metres higher): the planned grasp's, or the
    paper's level one at 1.5 inches."""
    if target.grasp is not None:
        return target.grasp.pose(target.x, target.y, target.grasp.z + lift)
    return HandPose(target.x, target.y, GRASP_HEIGHT + lift, target.approach_angle, APPROACH_PITCH)


def rise_to(body: Body, z: float) -> Routine:
    """Straight up to height z (or by TRANSIT_RISE if already that high), keeping the hand's
    pointing: every transit starts this way, before any joint-space move."""
    return Relative(body, lambda here: HandPose(here.x, here.y, max(z, here.z), here.yaw, here.pitch))


def zone_target(target: Target, limits: ArmLimits) -> Target:
    """The transfer zone as a place to bring the target to, with its grasp turned as the
    arm's base turns (the paper's: level along the arm's ray there)."""
    radial = limits.radial_angle(TRANSFER.x, TRANSFER.y)
    if target.grasp is None:
        return Target(TRANSFER.x, TRANSFER.y, radial, target.width)
    turn = radial - limits.radial_angle(target.x, target.y)
    return replace(target, x=TRANSFER.x, y=TRANSFER.y, approach_angle=radial,
                   grasp=replace(target.grasp, yaw=target.grasp.yaw + turn))


# --- the paper's routines ----------------------------------------------------------------
class OpenHand(Routine):
    """Open the gripper fully (or, given a width, only as wide as that)."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = (),
                 width: float = GRIPPER_MAX_OPENING, speed: float = OPEN_SPEED) -> None:
        super().__init__(body, target, numbers)
        self.width = min(width, GRIPPER_MAX_OPENING)
        self.speed = speed
        self._until: float | None = None  # when the gripper is given up on; set on the first tick

    def update(self) -> Status:
        now = self.body.sim_time()
        if self._until is None:
            self._until = now + GRIPPER_TIMEOUT
            self.body.set_gripper(self.width, self.speed, FINGER_FORCE_LIMIT)
        if self.body.gripper_width() >= self.width - 0.003:
            return Status.SUCCESS
        return self.fail("gripper_blocked") if now >= self._until else Status.RUNNING


class CloseHand(Routine):
    """Close slowly until the finger force passes a threshold, widen until it drops, then
    squeeze and wait until the fingers hold firmly (or the gripper's time is up).

    Why the squeeze is felt: the widening stops a little outside the object, and a hold
    commanded 2 mm inside that width pressed some objects with under 2 N (a 3.8 cm box:
    1.7 N, then 4 N once lifted), so they slid in the fingers on the lift and the grip
    check took them for dropped. Commanded 5 mm inside, the finger motors press
    harder; the lift waits until a firm force is felt."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = ()) -> None:
        super().__init__(body, target, numbers)
        self._phase: str | None = None  # None before the first tick, then "closing", "widening", "holding"
        self._until = 0.0  # when the current phase is given up on
        self._firm = 0  # control ticks in a row the hold has felt firm

    def update(self) -> Status:
        now = self.body.sim_time()
        phase = self._phase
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
        if phase == "widening":
            if force < RELAX_FORCE or now >= self._until:
                self._phase, self._until = "holding", now + HOLD_SETTLE_TIME
                self.body.set_gripper(max(0.0, width - HOLD_SQUEEZE), SQUEEZE_SPEED, HOLD_FORCE)
            return Status.RUNNING
        self._firm = self._firm + 1 if force >= FIRM_GRIP_FORCE else 0  # a jolt of the motors is no hold
        if self._firm >= FIRM_GRIP_TICKS or width <= GRASP_CHECK_WIDTH or now >= self._until:
            return Status.SUCCESS  # held firmly, or nothing to hold: the caller judges
        return Status.RUNNING


class ShutHand(Routine):
    """Close the fingers fully (nothing to grasp: a pointing hand, fingertips together)."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = ()) -> None:
        super().__init__(body, target, numbers)
        self._until: float | None = None  # when the fingers are taken as shut; set on the first tick

    def update(self) -> Status:
        now = self.body.sim_time()
        if self._until is None:
            self._until = now + GRIPPER_TIMEOUT
            self.body.set_gripper(0.0, OPEN_SPEED, FINGER_FORCE_LIMIT)
        if self.body.gripper_width() <= GRASP_CHECK_WIDTH or now >= self._until:
            return Status.SUCCESS
        return Status.RUNNING


class CheckHolding(Routine):
    """Succeed only if the closed gripper has something between its fingers (and, given
    the width the intended object should have there, something that wide)."""

    def __init__(self, body: Body, expected: float | None = None) -> None:
        super().__init__(body)
        self.expected = expected

    def update(self) -> Status:
        width = self.body.gripper_width()
        if width <= GRASP_CHECK_WIDTH:
            return self.fail("missed")
        if self.expected is not None and abs(width - self.expected) > max(WRONG_WIDTH, WRONG_WIDTH_SHARE * self.expected):
            return self.fail("wrong_object")
        return Status.SUCCESS


class CheckGrip(Routine):
    """Succeed only if the fingers still squeeze something: an object that slipped out
    while carried leaves them at rest ("dropped"; the width alone barely changes)."""

    def update(self) -> Status:
        if self.body.gripper_width() <= GRASP_CHECK_WIDTH or self.body.finger_force() < GRIP_LOST_FORCE:
            return self.fail("dropped")
        return Status.SUCCESS


class GoHome(Move):
    """Back to the rest pose above the robot's base, out of the camera's view of the table."""

    def start(self) -> None:
        self.body.move_home()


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
        grasp = self.target.grasp
        transit = via.z + TRANSIT_RISE if grasp is None else max(grasp.transit_z, via.z)
        above = HandPose(via.x, via.y, transit, via.yaw, via.pitch)
        steps: list[Callable[[], Routine]] = []
        here = self.body.hand_pose()
        if here.z < HOME_CLEARANCE:
            # Straight up from wherever the last routine left the hand, then by way of the
            # rest pose, so every approach starts from the same arm configuration.
            rise = here.z + TRANSIT_RISE if grasp is None else max(here.z + TRANSIT_RISE, grasp.transit_z)
            steps += [lambda: rise_to(self.body, rise), lambda: GoHome(self.body)]
        return [*steps, lambda: SwingHand(self.body, above), lambda: MoveHand(self.body, via)]


class TablePoint(Steps):
    """Point the hand at the target from the via point k x 3.5 inches in front of it, at grasp height."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        return [lambda: ShutHand(self.body), lambda: GotoVia(self.body, self.target, (self.number(0, 1.0),))]


class TableLift(Steps):
    """Grasp the target at 1.5 inches above the table and lift it."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        target = self.target  # the narrowed type, for the steps built later
        grasp = grasp_pose(self.target)
        lifted = grasp_pose(self.target, LIFT_HEIGHT)
        opening = self.target.grasp.opening if self.target.grasp is not None else GRIPPER_MAX_OPENING
        return [
            lambda: GotoVia(self.body, self.target, (1.0,)),
            lambda: OpenHand(self.body, width=opening),
            lambda: MoveHand(self.body, grasp, APPROACH_SPEED),
            lambda: CloseHand(self.body),
            lambda: CheckHolding(self.body, expected_grip(target)),
            lambda: MoveHand(self.body, lifted, APPROACH_SPEED),
            lambda: CheckGrip(self.body),
        ]


class SetDown(MoveHand):
    """Lower the held object straight down to the set-down pose, stopping as soon as it
    (or a fingertip) is felt on the table top.

    Why: the pose assumes the object hangs in the hand as it was taken; one that sits
    lower (regrabbed from the person's hand, or crept in the fingers while held out) meets
    the table first, and the arm pressing on down tipped bottles over as they were let go."""

    def update(self) -> Status:
        status = super().update()
        if status is Status.RUNNING and self._started and any(
                c.position[2] < TABLE_SURFACE and c.link in (HELD_LINK, *FINGER_LINKS) for c in self.body.contacts()):
            self.body.hold_still()
            return Status.SUCCESS
        return status


class TableDeposit(Steps):
    """Set the held object down at the target point, let go and back off to the via point."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        target = self.target  # the narrowed type, for the steps built later
        # Back over the place on a falling line from carry height: near the arm's base the
        # Panda cannot hold a level hand at carry height, but it can at lift height.
        above = grasp_pose(self.target, LIFT_HEIGHT)
        down = grasp_pose(self.target, DEPOSIT_CLEARANCE)
        grasp = self.target.grasp
        here = self.body.hand_pose()
        carrying: list[Callable[[], Routine]] = []  # already above the place (GrabCycle)
        if math.hypot(here.x - self.target.x, here.y - self.target.y) >= DEPOSIT_IN_PLACE and grasp is None:
            carrying = [lambda: rise_to(self.body, CARRY_HEIGHT), lambda: MoveHand(self.body, above)]
        elif math.hypot(here.x - self.target.x, here.y - self.target.y) >= DEPOSIT_IN_PLACE and grasp is not None:
            # up, across at carrying height, and straight down: never low over the others
            high = grasp_pose(self.target, grasp.carry_z - grasp.z)
            carrying = [lambda: rise_to(self.body, grasp.carry_z), lambda: MoveHand(self.body, high),
                        lambda: MoveHand(self.body, above)]
        opening = grasp.opening if grasp is not None else GRIPPER_MAX_OPENING
        # Holding something at the start, the grip is felt again over the place, before the
        # hand goes down: an object that slipped out on the way is "dropped", never "set down"
        # (after a hand-off the regrabbed object slipped on the way back, and the robot said
        # nothing of it).
        held = CheckGrip(self.body).update() is Status.SUCCESS
        felt: list[Callable[[], Routine]] = [lambda: CheckGrip(self.body)] if held and carrying else []
        return [
            *carrying,
            *felt,
            lambda: SetDown(self.body, down, APPROACH_SPEED),
            lambda: OpenHand(self.body, width=opening, speed=RELEASE_SPEED),
            lambda: MoveHand(self.body, via_pose(target), APPROACH_SPEED),
        ]


class GrabCycle(Steps):
    """Grab the target, lift it, and set it back where it was."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        return [
            lambda: TableLift(self.body, self.target),
            lambda: Wait(self.body, GRAB_HOLD_TIME),
            lambda: CheckGrip(self.body),
            lambda: TableDeposit(self.body, self.target),
        ]


def place_target(target: Target, limits: ArmLimits) -> Target:
    """The target as it is to be set down at its `place`: the hand turned as the arm's base
    turns between the two places (as `zone_target` does), so it is set down as it was held."""
    assert target.place is not None
    x, y = target.place
    turn = limits.radial_angle(x, y) - limits.radial_angle(target.x, target.y)
    grasp = replace(target.grasp, yaw=target.grasp.yaw + turn) if target.grasp is not None else None
    shape = replace(target.shape, x=x, y=y, angle=target.shape.angle + turn) if target.shape is not None else None
    return replace(target, x=x, y=y, approach_angle=target.approach_angle + turn, grasp=grasp, shape=shape,
                   place=None)


class TableMove(Steps):
    """Grab the target, carry it and set it down at its `place` (placing: "put the red
    block next to the blue one"): GrabCycle, with TableDeposit elsewhere."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None and self.target.place is not None
        there = place_target(self.target, self.body.limits)
        return [
            lambda: TableLift(self.body, self.target),
            lambda: TableDeposit(self.body, there),
        ]


class Point(Steps):
    """Hover clearly above the target pointing straight down ("Do you mean this one?")."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        height = self.target.height if self.target.height is not None else DEFAULT_OBJECT_HEIGHT
        yaw = self.target.approach_angle
        pose = HandPose(self.target.x, self.target.y, height + POINT_CLEARANCE, yaw, POINT_PITCH)
        if self.target.grasp is not None and self.target.grasp.kind == "hover":
            pose = self.target.grasp.pose(self.target.x, self.target.y)  # the planner's higher hover
        return [
            lambda: rise_to(self.body, GRASP_HEIGHT + TRANSIT_RISE),
            lambda: SwingHand(self.body, pose),
            lambda: MoveHand(self.body, pose),
        ]


HANDOFF_HOLDING = (1, 6)  # HandOff's steps from the carry to the release gate: the object is held
HANDOFF_WAITING_BACK = 9  # HandOff's step waiting for the person to bring the object back


class Carry(Steps):
    """Carry the held object over the table to above a place: for the paper's grasp a
    rising line to carry height there; for a planned grasp straight up to its carrying
    height, then across, so nothing standing on the way is swept."""

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        target = self.target  # the narrowed type, for the steps built later
        grasp = self.target.grasp
        if grasp is None:
            return [lambda: MoveHand(self.body, grasp_pose(target, CARRY_HEIGHT - GRASP_HEIGHT))]
        return [lambda: rise_to(self.body, grasp.carry_z),
                lambda: MoveHand(self.body, grasp_pose(target, grasp.carry_z - grasp.z))]


class HandOff(Steps):
    """Bring the object to the transfer zone, release it to the user's hand, regrab it
    when the hand brings it back, and return it to where it was.

    The release itself is gated (`Body.may_release`, asked once the user's hand is
    there). If the gate says no, or anything fails while the object is still held, the
    object is put back where it was and the routine fails with the first reason. The
    grip is felt after the carry and at the offer: an object that slipped out on the
    way fails the routine as "dropped" (there is nothing to put back).
    """

    def steps(self) -> Sequence[Callable[[], Routine]]:
        assert self.target is not None
        zone = zone_target(self.target, self.body.limits)
        grasp = self.target.grasp
        offer = grasp_pose(zone, LIFT_HEIGHT if grasp is None or not grasp.offer_z else grasp.offer_z - grasp.z)
        self._failure: str | None = None
        return [
            lambda: TableLift(self.body, self.target),
            lambda: Carry(self.body, zone),
            lambda: CheckGrip(self.body),
            lambda: MoveHand(self.body, offer, APPROACH_SPEED),
            lambda: CheckGrip(self.body),
            lambda: WaitForUser(self.body, OFFER_WAIT),
            lambda: ReleaseGate(self.body),
            lambda: OpenHand(self.body),
            lambda: ExtendHand(self.body, None, (-1.0,)),
            lambda: WaitForUser(self.body),
            # back to the very pose of the offer, where the hand returns the object: out and
            # in again by 3 inches each lands the hand up to a centimetre off, and a bottle
            # regrabbed by its cap that far off centre hangs tilted and is set down 2 cm away
            lambda: MoveHand(self.body, offer, APPROACH_SPEED),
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
        if self.started - 1 == HANDOFF_WAITING_BACK and self.reason == "no_hand":
            # let go to the person, who has not brought it back: it is theirs now, not put back
            return self.fail("not_given_back")
        if not HANDOFF_HOLDING[0] <= self.started - 1 <= HANDOFF_HOLDING[1]:
            return status  # nothing lifted yet, or already let go: nothing to put back
        if self.reason == "dropped" or CheckGrip(self.body).update() is Status.FAILURE:
            return self.fail("dropped")  # it slipped out (while waiting, too): nothing to put back
        self._failure = self.reason or "failed"
        self.reason = None
        self._factories = [lambda: TableDeposit(self.body, self.target)]
        self._current = None
        return Status.RUNNING


# --- the registry, refusals and the runner --------------------------------------------
@dataclass(frozen=True, kw_only=True)
class RoutineSpec:
    """A routine by name: its class, its signature, and what it does with the object.

    Built by keyword only, so each entry of ROUTINES says what it is; code asks these
    fields ("the routines that point") instead of knowing routines by name.
    """

    routine: type[Routine]
    summary: str
    needs_target: bool  # takes the object (its place on the table) as argument
    numbers: tuple[str, ...] = ()  # names of the numbers it takes (k)
    grasps: bool = False  # closes the gripper on the object
    points: bool = False  # ends with the hand aimed at the object, touching nothing: what it shows is what it points at
    from_above: bool = False  # points straight down from above the object, so any approach yaw will do
    level_approach: bool = False  # brings the hand level to the object without grasping it (a way round may be planned)
    releases_to_person: bool = False  # lets go of the object into the person's hand
    extends: bool = False  # moves the hand k x EXTEND_STEP along its pointing (may rise first past a neighbour)


ROUTINES: dict[str, RoutineSpec] = {
    "GotoVia": RoutineSpec(routine=GotoVia, needs_target=True, numbers=("k",), points=True, level_approach=True,
                           summary="hand to the via point k x 3.5 in before the object"),
    "TablePoint": RoutineSpec(routine=TablePoint, needs_target=True, numbers=("k",), points=True, level_approach=True,
                              summary="point the hand at the object from k x 3.5 in away"),
    "TableLift": RoutineSpec(routine=TableLift, needs_target=True, grasps=True,
                             summary="grasp the object at 1.5 in and lift it"),
    "TableDeposit": RoutineSpec(routine=TableDeposit, needs_target=True, level_approach=True,
                                summary="set the held object down at the object's place"),
    "GrabCycle": RoutineSpec(routine=GrabCycle, needs_target=True, grasps=True,
                             summary="grab, lift, and set the object back"),
    "TableMove": RoutineSpec(routine=TableMove, needs_target=True, grasps=True,
                             summary="grab the object and set it down at its place"),
    "ExtendHand": RoutineSpec(routine=ExtendHand, needs_target=False, numbers=("k",), extends=True,
                              summary="move the hand k x 3 in along its direction"),
    "OpenHand": RoutineSpec(routine=OpenHand, needs_target=False, summary="open the gripper"),
    "CloseHand": RoutineSpec(routine=CloseHand, needs_target=False, summary="close the gripper until it feels a force"),
    "GoHome": RoutineSpec(routine=GoHome, needs_target=False, summary="back to the rest pose"),
    "Point": RoutineSpec(routine=Point, needs_target=True, points=True, from_above=True,
                         summary="hover above the object, pointing down"),
    "HandOff": RoutineSpec(routine=HandOff, needs_target=True, grasps=True, releases_to_person=True,
                           summary="give the object to the user and take it back"),
}

MAX_NUMBER = 3.0  # largest |k| a routine accepts


@dataclass(frozen=True)
class Refusal:
    """Why a routine will not start; `reason` is a stable code, `message` is for people."""

    reason: str
    message: str


class RoutineOutcome(Enum):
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
    outcome: RoutineOutcome
    reason: str | None
    sim_seconds: float
    ticks: int
    blocking: str | None = None  # refused "blocked": the obstacle in the way (its id)
    bumped: tuple[str, ...] = ()  # stopped at a bump: the obstacle(s) touched (ids; "unseen" if none)
    planned: Target | None = None  # the target as run, with the grasp the planner chose
    clearance: float | None = None  # metres the planned motion keeps from every obstacle
    plan_seconds: float = 0.0  # wall-clock planning time (benchmarks only)

    @property
    def ok(self) -> bool:
        return self.outcome is RoutineOutcome.DONE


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
    ends = [target] if target.place is None else [target, place_target(target, limits)]
    for x, y in [p for end in ends for p in ((end.x, end.y), (via_pose(end, k).x, via_pose(end, k).y))]:
        distance = limits.distance_from_base(x, y)
        if math.hypot(target.x, target.y) > limits.table_radius + 0.05 or not limits.min_reach <= distance <= limits.max_reach:
            return Refusal("out_of_reach", "that is out of my reach")
    off = abs(angle_difference(target.approach_angle, limits.radial_angle(target.x, target.y)))
    if off > limits.max_approach_off_radial:
        return Refusal("out_of_reach", "I cannot approach it from that side")
    if spec.grasps:
        if target.width > limits.max_grasp_width:
            return Refusal("too_big", "that's too big for me")
        if target.height is not None and target.height > limits.max_grasp_height:
            return Refusal("too_big", "that's too tall for me")
    return None


@dataclass(frozen=True)
class Surroundings:
    """What the planner needs besides the routine: the obstacles perceived, what the hand
    holds, and the object the hand is already at (a poke touches it on purpose)."""

    planner: Planner
    obstacles: tuple[Obstacle, ...] = ()
    held: Obstacle | None = None
    attending: str | None = None
    held_grasp_z: float = GRASP_HEIGHT  # the held object's grasp point above its bottom


def run_routine(
    name: str,
    body: Body,
    target: Target | None = None,
    numbers: Sequence[float] = (),
    should_stop: Callable[[], bool] = lambda: False,
    timeout: float = ROUTINE_TIMEOUT,
    surroundings: Surroundings | None = None,
) -> RoutineResult:
    """Check, plan (given the surroundings), then tick the named routine to its end;
    stopping holds the arm still; an unexpected touch stops it and backs it off."""
    start = body.sim_time()
    refusal = check(name, target, numbers, body.limits)
    if refusal is not None:
        return RoutineResult(name, RoutineOutcome.REFUSED, refusal.reason, 0.0, 0)
    values = tuple(float(n) for n in numbers)
    spec = ROUTINES[name]
    clearance: float | None = None
    plan_seconds = 0.0
    obstacles: tuple[Obstacle, ...] = ()
    if surroundings is not None:
        obstacles = surroundings.obstacles
        plan = surroundings.planner.plan(name, lambda b, t: spec.routine(b, t, values), target, body.limits,
                                         obstacles, spec.grasps, surroundings.held, surroundings.attending,
                                         surroundings.held_grasp_z, from_above=spec.from_above,
                                         level_approach=spec.level_approach, points=spec.points,
                                         reach=values[0] * EXTEND_STEP if spec.extends and values else
                                         EXTEND_STEP if spec.extends else None)
        if not plan.safe:
            return RoutineResult(name, RoutineOutcome.REFUSED, plan.reason, 0.0, 0, blocking=plan.blocking,
                                 clearance=plan.clearance, plan_seconds=plan.seconds)
        target, clearance, plan_seconds = plan.target, plan.clearance, plan.seconds
    routine = spec.routine(body, target, values)
    if surroundings is not None and plan.rise is not None:  # past a neighbour: straight up first, as rehearsed
        routine = RiseFirst(body, plan.rise, lambda: spec.routine(body, target, values))
    # touching the target is expected where it stands and where it is taken to (a hand-off's zone, a move's place)
    places = target_places(target, (TRANSFER.x, TRANSFER.y) if name == "HandOff" else
                           target.place if target is not None and name == "TableMove" else None)
    if target is None and surroundings is not None:
        # a step without an object (ExtendHand) may touch what the hand was sent to, or holds
        places = tuple(o for o in obstacles if o.id in (surroundings.attending, surroundings.held and surroundings.held.id))
    done = partial(RoutineResult, name, planned=target, clearance=clearance, plan_seconds=plan_seconds)
    ticks = 0
    trail = [body.hand_pose()]
    # touching something already at the start (after a bump): judged only once free of it
    in_touch = unexpected(body.contacts(), trail[0], body.gripper_width(), places, obstacles) is not None
    while True:
        if should_stop():
            body.hold_still()
            return done(RoutineOutcome.STOPPED, "stopped", body.sim_time() - start, ticks)
        status = routine.update()
        if status is Status.SUCCESS:
            return done(RoutineOutcome.DONE, None, body.sim_time() - start, ticks)
        if status is Status.FAILURE:
            body.hold_still()
            if routine.reason == "wrong_object":
                _settle(body, [OpenHand(body), Relative(body, lambda here: here.moved(-VIA_DISTANCE), APPROACH_SPEED)])
            return done(RoutineOutcome.FAILED, routine.reason, body.sim_time() - start, ticks)
        if body.sim_time() - start > timeout:
            body.hold_still()
            return done(RoutineOutcome.FAILED, "timeout", body.sim_time() - start, ticks)
        body.tick()
        ticks += 1
        here = body.hand_pose()
        trail = [*trail[-4:], here]
        bump = unexpected(body.contacts(), here, body.gripper_width(), places, obstacles)
        in_touch = in_touch and bump is not None
        if bump is not None and not in_touch:
            body.hold_still()
            _settle(body, [MoveHand(body, back_off_pose(here, trail[0]), APPROACH_SPEED)])
            touched = nearest_obstacle(obstacles, *bump.position)
            return done(RoutineOutcome.FAILED, "bumped", body.sim_time() - start, ticks,
                        bumped=(touched.id if touched is not None else UNSEEN,))


UNSEEN = "unseen"  # what a bump touched when it is on no perceived object
SETTLE_TIMEOUT = 3.0  # seconds a recovery move (backing off, letting go) may take


def _settle(body: Body, steps: list[Routine]) -> None:
    """Run recovery steps (no contact checks: they move away from what was touched)."""
    until = body.sim_time() + SETTLE_TIMEOUT
    for step in steps:
        while step.update() is Status.RUNNING and body.sim_time() < until:
            body.tick()
    body.hold_still()
