"""The simulated Franka Panda: inverse kinematics, straight-line hand moves at a bounded
speed, a rate-limited gripper with finger-force sensing, and its `Body` of abilities.

Nothing moves until `tick()`: each tick updates the motor targets and then advances the
physics a fixed number of steps, so routines run as finite state machines.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import pybullet as p

from .body import ArmLimits, Body, Contact, MoveStatus
from .constants import (
    ARRIVAL_TIMEOUT,
    ARRIVAL_LOOSE_TOLERANCE,
    ARRIVAL_TOLERANCE,
    FINGER_FORCE_LIMIT,
    GRIPPER_MAX_OPENING,
    HOME_JOINTS,
    ROTATION_SPEED,
    STEPS_PER_TICK,
    TICK_DT,
)
from .kinematics import ARM_JOINTS, FINGER_JOINTS, TIP_LINK, PandaModel
from .pose import HandPose, angle_difference, interpolate, pose_from_link

JOINT_SPEED = 1.2  # rad/s for joint-space moves home
ANGLE_TOLERANCE = 0.06  # radians of pointing error accepted on arrival
IK_MAX_ERROR = 0.008  # metres: a waypoint solved worse than this is not commanded
MAX_JOINT_STEP = 0.15  # radians a line move may change any joint's command in one tick


@dataclass(frozen=True)
class _LineMove:
    start: HandPose
    end: HandPose
    start_time: float
    duration: float


@dataclass(frozen=True)
class _JointMove:
    start: tuple[float, ...]
    end: tuple[float, ...]
    start_time: float
    duration: float


def line_duration(start: HandPose, end: HandPose, speed: float) -> float:
    """Seconds a straight move takes at `speed` m/s (and the bounded turning rate)."""
    turn = max(abs(angle_difference(end.yaw, start.yaw)), abs(end.pitch - start.pitch))
    return max(start.distance_to(end) / max(speed, 1e-6), turn / ROTATION_SPEED, TICK_DT)


class Arm:
    """The Panda in one pybullet client; `body()` hands its abilities to routines."""

    def __init__(
        self,
        client_id: int,
        robot_id: int,
        shadow: tuple[int, int],
        step: Callable[[int], None],
        sim_time: Callable[[], float],
        limits: ArmLimits | None = None,
    ) -> None:
        self.client_id = client_id
        self.robot_id = robot_id
        # A copy of the arm in a second, never-stepped client, for solving IK.
        self.ik_client, self.shadow_id = shadow
        self.shadow = PandaModel(self.ik_client, self.shadow_id)
        self._step = step
        self._sim_time = sim_time
        self.limits = limits or ArmLimits()
        # Bodies whose touch is expected, not a bump: the person's hand taking or giving back
        # what the robot offers (the world adds the simulated user's hand).
        self.expected_touches: set[int] = set()
        info = [p.getJointInfo(robot_id, j, physicsClientId=client_id) for j in ARM_JOINTS]
        self._max_force = [i[10] for i in info]
        self._move: _LineMove | _JointMove | None = None
        self._last_command: tuple[float, ...] = HOME_JOINTS
        self._status = MoveStatus.ARRIVED
        self._width_cmd = GRIPPER_MAX_OPENING
        self._width_target = GRIPPER_MAX_OPENING
        self._width_speed = 0.1
        self._finger_force_limit = FINGER_FORCE_LIMIT
        self.reset_home()
        self._click_source: Callable[[], bool] = lambda: False

    # --- state ------------------------------------------------------------------------
    def joint_positions(self) -> tuple[float, ...]:
        states = p.getJointStates(self.robot_id, ARM_JOINTS, physicsClientId=self.client_id)
        return tuple(s[0] for s in states)

    def hand_pose(self) -> HandPose:
        """Where the grasp point between the fingers is, and where the fingers point."""
        state = p.getLinkState(self.robot_id, TIP_LINK, computeForwardKinematics=True, physicsClientId=self.client_id)
        return pose_from_link(state[4], state[5])

    def gripper_width(self) -> float:
        states = p.getJointStates(self.robot_id, FINGER_JOINTS, physicsClientId=self.client_id)
        return float(states[0][0] + states[1][0])

    def finger_force(self) -> float:
        """The squeeze, newtons: the smaller of the two finger motors' forces (one finger
        pushing an off-centre object alone is not yet a grasp)."""
        states = p.getJointStates(self.robot_id, FINGER_JOINTS, physicsClientId=self.client_id)
        return float(min(abs(s[3]) for s in states))

    def move_status(self) -> MoveStatus:
        return self._status

    def contacts(self) -> tuple[Contact, ...]:
        """The contact sensor: where any link touches anything, and where the object held
        between both fingers touches anything else (a wrist force sensor's view)."""
        c, robot = self.client_id, self.robot_id
        points = p.getContactPoints(bodyA=robot, physicsClientId=c)
        ignored = self.expected_touches | {robot}
        found = [Contact(tuple(pt[5]), pt[3]) for pt in points if pt[2] not in ignored]
        left = {pt[2] for pt in points if pt[3] == FINGER_JOINTS[0]}
        right = {pt[2] for pt in points if pt[3] == FINGER_JOINTS[1]}
        for held in left & right:
            found += [Contact(tuple(pt[5]), -2) for pt in p.getContactPoints(bodyA=held, physicsClientId=c)
                      if pt[2] not in ignored]
        return tuple(found)

    # --- kinematics -------------------------------------------------------------------
    def inverse_kinematics(self, pose: HandPose, seed: tuple[float, ...] | None = None, rounds: int = 1) -> tuple[float, ...]:
        """Joint angles putting the grasp point at `pose`, refined on the shadow arm from `seed`
        (default: the current joints, so consecutive solutions stay on one branch)."""
        return self.shadow.inverse_kinematics(pose, tuple(self.joint_positions() if seed is None else seed), rounds)

    def ik_error(self, pose: HandPose) -> float:
        """How far (metres) the shadow arm's last solution left the grasp point from `pose`."""
        return self.shadow.ik_error(pose)

    def reset_home(self) -> None:
        """Put the arm at rest instantly (world construction only)."""
        for joint, angle in zip(ARM_JOINTS, HOME_JOINTS):
            p.resetJointState(self.robot_id, joint, angle, physicsClientId=self.client_id)
        for joint in FINGER_JOINTS:
            p.resetJointState(self.robot_id, joint, GRIPPER_MAX_OPENING / 2, physicsClientId=self.client_id)
        self._command_joints(HOME_JOINTS)
        self._move = None
        self._status = MoveStatus.ARRIVED

    # --- commands ---------------------------------------------------------------------
    def move_hand_to(self, pose: HandPose, speed: float) -> None:
        """Start a straight-line move of the grasp point to `pose` at `speed` m/s."""
        start = self.hand_pose()
        self._move = _LineMove(start, pose, self._sim_time(), line_duration(start, pose, speed))
        self._status = MoveStatus.MOVING

    def move_home(self) -> None:
        """Start a joint-space move to the rest pose, out of the camera's view."""
        self._move_joints(HOME_JOINTS)

    def swing_hand_to(self, pose: HandPose) -> None:
        """Start a joint-space (not straight) move to `pose`: for transit, high above the table."""
        self._move_joints(self.solve_offline(pose))

    def _move_joints(self, goal: tuple[float, ...]) -> None:
        start = self.joint_positions()
        travel = max(abs(a - b) for a, b in zip(start, goal))
        self._move = _JointMove(start, goal, self._sim_time(), max(travel / JOINT_SPEED, TICK_DT))
        self._status = MoveStatus.MOVING

    def solve_offline(self, pose: HandPose) -> tuple[float, ...]:
        """Joint angles for `pose` found from the rest pose (for transit moves)."""
        return self.shadow.solve_offline(pose, self.joint_positions())[0]

    def hold_still(self) -> None:
        """Stop any motion now and hold the joints where they are (a held object stays held)."""
        self._move = None
        self._status = MoveStatus.ARRIVED
        self._command_joints(self.joint_positions())

    def set_gripper(self, width: float, speed: float, force: float) -> None:
        """Drive the gripper width towards `width` at `speed` m/s with at most `force` N per finger."""
        self._width_target = max(0.0, min(GRIPPER_MAX_OPENING, width))
        self._width_speed = speed
        self._finger_force_limit = force

    def set_click_source(self, source: Callable[[], bool]) -> None:
        """Where `wait_user_click_in_zone` asks (perception's gesture tracker, or ground truth)."""
        self._click_source = source

    # --- control ----------------------------------------------------------------------
    def _command_joints(self, angles: tuple[float, ...]) -> None:
        self._last_command = tuple(angles)
        p.setJointMotorControlArray(
            self.robot_id,
            ARM_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=list(angles),
            forces=self._max_force,
            positionGains=[0.3] * len(ARM_JOINTS),
            physicsClientId=self.client_id,
        )

    def _update_motion(self) -> None:
        move = self._move
        if move is None:
            return
        elapsed = self._sim_time() - move.start_time
        fraction = min(1.0, (elapsed + TICK_DT) / move.duration)
        if isinstance(move, _JointMove):
            angles = tuple(a + fraction * (b - a) for a, b in zip(move.start, move.end))
            self._command_joints(angles)
            error = max(abs(a - b) for a, b in zip(self.joint_positions(), move.end))
            if fraction >= 1.0 and error < 0.02:
                self._status = MoveStatus.ARRIVED
                self._move = None
            elif elapsed > move.duration + ARRIVAL_TIMEOUT:
                self._status = MoveStatus.FAILED
                self._move = None
            return
        waypoint = interpolate(move.start, move.end, fraction)
        solution = self.inverse_kinematics(waypoint, seed=self._last_command, rounds=2)
        jump = max(abs(a - b) for a, b in zip(solution, self._last_command))
        # Never switch IK branches mid-line: a jump would swing the arm through the scene.
        if self.ik_error(waypoint) <= IK_MAX_ERROR and jump <= MAX_JOINT_STEP:
            self._command_joints(solution)
        if fraction >= 1.0:
            here = self.hand_pose()
            close = here.distance_to(move.end) < ARRIVAL_TOLERANCE
            aligned = abs(angle_difference(here.yaw, move.end.yaw)) < ANGLE_TOLERANCE or move.end.pitch > 1.4
            if close and aligned and abs(here.pitch - move.end.pitch) < ANGLE_TOLERANCE:
                self._status = MoveStatus.ARRIVED
                self._move = None
            elif elapsed > move.duration + ARRIVAL_TIMEOUT:
                # Near enough (the IK's limit-clamped best) counts; far off means blocked.
                near = here.distance_to(move.end) < ARRIVAL_LOOSE_TOLERANCE
                self._status = MoveStatus.ARRIVED if near else MoveStatus.FAILED
                self._move = None

    def _update_gripper(self) -> None:
        delta = self._width_target - self._width_cmd
        step = self._width_speed * TICK_DT
        self._width_cmd += max(-step, min(step, delta))
        half = self._width_cmd / 2
        p.setJointMotorControlArray(
            self.robot_id,
            FINGER_JOINTS,
            p.POSITION_CONTROL,
            targetPositions=[half, half],
            forces=[self._finger_force_limit] * 2,
            positionGains=[0.05, 0.05],
            physicsClientId=self.client_id,
        )

    def tick(self) -> None:
        """One control step: update motor targets, then advance the physics."""
        self._update_motion()
        self._update_gripper()
        self._step(STEPS_PER_TICK)

    def body(self) -> Body:
        """The arm's abilities as functions, for routines."""
        return Body(
            hand_pose=self.hand_pose,
            move_hand_to=self.move_hand_to,
            move_home=self.move_home,
            swing_hand_to=self.swing_hand_to,
            move_status=self.move_status,
            hold_still=self.hold_still,
            set_gripper=self.set_gripper,
            gripper_width=self.gripper_width,
            finger_force=self.finger_force,
            tick=self.tick,
            sim_time=self._sim_time,
            wait_user_click_in_zone=lambda: self._click_source(),
            limits=self.limits,
            contacts=self.contacts,
        )
