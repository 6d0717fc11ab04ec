"""A rehearsal: a routine run instantly on the robot's kinematic copy of the arm, every
motion checked against the obstacle model before the real arm makes it.

`Rehearsal.body()` is a `Body` like the real arm's: straight moves are sampled every
centimetre and solved with the same IK (seeded sample to sample, as the arm does);
joint-space moves are interpolated in joint space, as the arm does; the gripper
closes on the target's expected width. Each sample's clearance goes into the record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dataclasses import replace

from .body import ArmLimits, Body, MoveStatus
from .collision import SENSE_RANGE, Clearance, CollisionChecker
from .constants import GRASP_CHECK_WIDTH, HOME_JOINTS, TICK_DT
from .kinematics import PandaModel
from .obstacles import Obstacle
from .pose import HandPose, angle_difference, interpolate

TRANSIT_EXTRA = 0.005  # metres more room a joint-space transit keeps than a straight move
NO_MOVE = 0.006  # metres: a straight move this short is already done (the arm's arrival tolerance)
LINE_STEP = 0.015  # metres between checked samples of a straight move
TURN_STEP = 0.08  # radians of hand turn between checked samples
JOINT_STEP = 0.04  # radians of the largest joint's travel between samples of a joint move
IK_MAX_ERROR = 0.008  # metres: a straight-move sample solved worse than this cannot be followed
MAX_SAMPLE_JUMP = 0.35  # radians any joint may change between samples: more is an IK branch flip the arm won't follow
ARRIVAL_ERROR = 0.015  # metres: a transit's end pose solved worse than this is out of reach
FAKE_STIFFNESS = 2000.0  # newtons per metre of squeeze, for the rehearsed finger force


@dataclass
class RehearsalRecord:
    """What a rehearsal found: the least clearance and whose, and whether it could finish."""

    clearance: Clearance = field(default_factory=lambda: Clearance(SENSE_RANGE, None))
    unreachable: bool = False
    samples: int = 0

    def note(self, found: Clearance) -> None:
        self.samples += 1
        if found.distance < self.clearance.distance:
            self.clearance = found


class Rehearsal:
    """One routine's rehearsal from a start state, against the checker's obstacles."""

    def __init__(self, checker: CollisionChecker, joints: tuple[float, ...], width: float, limits: ArmLimits,
                 ignore: frozenset[str], held: Obstacle | None, grip_width: float | None, grasp_z: float,
                 margin: float, transit_ignore: frozenset[str] | None = None) -> None:
        self.checker = checker
        self.panda: PandaModel = checker.panda
        self.joints = tuple(joints)
        self.width = width
        self.limits = limits
        self.ignore = ignore
        self.transit_ignore = ignore if transit_ignore is None else transit_ignore
        self.margin = margin
        self.record = RehearsalRecord()
        self._held = held  # what the hand holds (it is not an obstacle then)
        self._object_width = grip_width if grip_width is not None else (held.width if held else None)
        self._width_target = width
        self._width_speed = 0.1
        self._force_limit = 40.0
        self._status = MoveStatus.ARRIVED
        self._ticks = 0
        self._grasp_z = grasp_z  # the grasp point's height above the held object's bottom
        self._grasped: Obstacle | None = None
        self._first_grasp = held is None
        if held is not None:
            self._hold_here(held)
        else:
            checker.hold(None)

    def _hold_here(self, solid: Obstacle) -> None:
        """Model `solid` hanging from the hand where it is now (lifted, or in the user's hand)."""
        tip = self.hand_pose()
        moved = replace(solid, x=tip.x, y=tip.y)
        self.checker.hold(moved, self.joints, bottom=tip.z - self._grasp_z)

    # --- checking ------------------------------------------------------------------------
    def _check(self, joints: tuple[float, ...], ignore: frozenset[str] | None = None, transit: bool = False) -> bool:
        found = self.checker.clearance(joints, self.width, self.ignore if ignore is None else ignore)
        # a joint-space transit is followed less closely than a straight move: it keeps more room
        needed = self.margin + (TRANSIT_EXTRA if transit else 0.0)
        self.record.note(Clearance(found.distance - (TRANSIT_EXTRA if transit else 0.0), found.obstacle, found.link))
        return found.distance >= needed

    def _fail(self) -> None:
        self._status = MoveStatus.FAILED

    # --- the Body's abilities -------------------------------------------------------------
    def hand_pose(self) -> HandPose:
        return self.panda.hand_pose(self.joints)

    def move_hand_to(self, pose: HandPose, speed: float) -> None:
        start = self.hand_pose()
        turn = max(abs(angle_difference(pose.yaw, start.yaw)), abs(pose.pitch - start.pitch))
        if start.distance_to(pose) < NO_MOVE and (turn < 0.05 or pose.pitch > 1.4):
            self._status = MoveStatus.ARRIVED  # already there (the arm arrives at once, too)
            return
        count = max(1, math.ceil(start.distance_to(pose) / LINE_STEP), math.ceil(turn / TURN_STEP))
        joints = self.joints
        for i in range(1, count + 1):
            waypoint = interpolate(start, pose, i / count)
            solved = self.panda.inverse_kinematics(waypoint, joints, rounds=1)
            if self.panda.ik_error(waypoint) > IK_MAX_ERROR:
                solved = self.panda.inverse_kinematics(waypoint, joints, rounds=3)  # as hard as the arm tries
            jump = max(abs(a - b) for a, b in zip(solved, joints))
            joints = solved
            if self.panda.ik_error(waypoint) > IK_MAX_ERROR or jump > MAX_SAMPLE_JUMP:
                self.record.unreachable = True
                return self._fail()
            if not self._check(joints):
                return self._fail()
        self.joints = joints
        self._status = MoveStatus.ARRIVED

    def _move_joints(self, goal: tuple[float, ...]) -> None:
        start = self.joints
        travel = max(abs(a - b) for a, b in zip(start, goal))
        count = max(1, math.ceil(travel / JOINT_STEP))
        for i in range(1, count + 1):
            f = i / count
            joints = tuple(a + f * (b - a) for a, b in zip(start, goal))
            # a joint-space transit must keep clear of the target too (only straight moves close in on it)
            if not self._check(joints, self.transit_ignore, transit=True):
                return self._fail()
        self.joints = tuple(goal)
        self._status = MoveStatus.ARRIVED

    def swing_hand_to(self, pose: HandPose) -> None:
        goal, error = self.panda.solve_offline(pose, self.joints)
        if error > ARRIVAL_ERROR:
            self.record.unreachable = True
            return self._fail()
        self._move_joints(goal)

    def move_home(self) -> None:
        self._move_joints(HOME_JOINTS)

    def set_gripper(self, width: float, speed: float, force: float) -> None:
        self._width_target, self._width_speed, self._force_limit = width, speed, force

    def finger_force(self) -> float:
        if self._object_width is None or self.width > self._object_width + 1e-9:
            return 0.0
        return min(self._force_limit, FAKE_STIFFNESS * max(0.0, self._object_width - self._width_target))

    def tick(self) -> None:
        self._ticks += 1
        step = self._width_speed * TICK_DT
        floor = self._object_width if self._object_width is not None else 0.0
        before = self.width
        self.width += max(-step, min(step, max(self._width_target, floor) - self.width))
        if abs(self.width - before) > 1e-9 and abs(self.width - max(self._width_target, floor)) < 1e-9:
            self._check(self.joints)  # the gripper has reached its new width
        holding = self._object_width is not None and self.width <= self._object_width + 1e-6 and self.width > GRASP_CHECK_WIDTH
        if holding and self._held is None and self._grasped is not None:
            self._held = self._grasped
            if self._first_grasp:
                self.checker.hold(self._held, self.joints)  # taken up where it stands on the table
            else:
                self._hold_here(self._held)  # taken back from the user's hand
            self._first_grasp = False
        elif (not holding and self._held is not None and self._object_width is not None
              and self.width > self._object_width + 0.004):
            self._held = None
            self.checker.hold(None)

    def body(self, grasped: Obstacle | None) -> Body:
        """The rehearsal's abilities; `grasped` is the solid that closing the hand takes up."""
        self._grasped = grasped
        return Body(
            hand_pose=self.hand_pose,
            move_hand_to=self.move_hand_to,
            move_home=self.move_home,
            swing_hand_to=self.swing_hand_to,
            move_status=lambda: self._status,
            hold_still=lambda: None,
            set_gripper=self.set_gripper,
            gripper_width=lambda: self.width,
            finger_force=self.finger_force,
            tick=self.tick,
            sim_time=lambda: self._ticks * TICK_DT,
            wait_user_click_in_zone=lambda: True,
            limits=self.limits,
            may_release=lambda: True,  # rehearsed as meant: the supervisor's answer comes when it runs
        )
