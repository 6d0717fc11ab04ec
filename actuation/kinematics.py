"""The Panda's kinematics on a copy of the arm in a never-stepped pybullet client.

The same solver serves the real arm's moves (`arm.py`) and the planner's rehearsals
(`rehearsal.py`), so what the planner checks is what the arm will command.
"""

from __future__ import annotations

import math

import pybullet as p
import pybullet_data

from .constants import HOME_JOINTS, ROBOT_BASE
from .pose import HandPose, pose_from_link, pose_quaternion

ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
FINGER_JOINTS = (9, 10)
TIP_LINK = 11  # panda_grasptarget: between the finger pads
IK_GOOD_ERROR = 0.003  # metres: a transit solution this good is kept
# The IK's rest pose (null-space pull, transit seed): elbow up, the hand out in front, level.
IK_REST_JOINTS = (0.0, 0.3, 0.0, -2.0, 0.0, 2.6, 0.785)
PANDA_URDF = "franka_panda/panda.urdf"
PANDA_YAW = -math.pi / 2  # the arm faces the user (table -y)


def load_panda(client_id: int, self_collision: bool = False) -> int:
    """The Panda at its place at the table's far edge, in one client."""
    p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client_id)
    flags = p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT if self_collision else 0
    return int(p.loadURDF(PANDA_URDF, ROBOT_BASE, p.getQuaternionFromEuler((0.0, 0.0, PANDA_YAW)),
                          useFixedBase=True, flags=flags, physicsClientId=client_id))


class PandaModel:
    """A kinematic Panda in one client: set joints, forward and inverse kinematics."""

    def __init__(self, client_id: int, body_id: int) -> None:
        self.client_id = client_id
        self.body_id = body_id
        info = [p.getJointInfo(body_id, j, physicsClientId=client_id) for j in ARM_JOINTS]
        self.lower = [i[8] for i in info] + [0.0, 0.0]
        self.upper = [i[9] for i in info] + [0.04, 0.04]
        self.ranges = [hi - lo for lo, hi in zip(self.lower, self.upper)]
        self.max_force = [i[10] for i in info]
        self._joints: tuple[float, ...] | None = None  # as last set (None: as loaded)
        self._width: float | None = None

    def set_joints(self, joints: tuple[float, ...], width: float | None = None) -> None:
        # A rehearsal sets the same joints many times over (pose, clearance, IK seed): only
        # a change is passed to pybullet (this copy is moved by nothing else).
        joints = tuple(joints)
        if joints != self._joints:
            for joint, angle in zip(ARM_JOINTS, joints):
                p.resetJointState(self.body_id, joint, angle, physicsClientId=self.client_id)
            self._joints = joints
        if width is not None and width != self._width:
            for joint in FINGER_JOINTS:
                p.resetJointState(self.body_id, joint, width / 2, physicsClientId=self.client_id)
            self._width = width

    def tip(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        """The grasp point's position and orientation for the joints set last."""
        state = p.getLinkState(self.body_id, TIP_LINK, computeForwardKinematics=True, physicsClientId=self.client_id)
        return state[4], state[5]

    def hand_pose(self, joints: tuple[float, ...] | None = None) -> HandPose:
        if joints is not None:
            self.set_joints(joints)
        return pose_from_link(*self.tip())

    def inverse_kinematics(self, pose: HandPose, seed: tuple[float, ...], rounds: int = 1) -> tuple[float, ...]:
        """Joint angles putting the grasp point at `pose`, refined from `seed` (so that
        consecutive solutions stay on one branch)."""
        solution = tuple(seed)
        self.set_joints(solution)
        quaternion = pose_quaternion(pose)
        for _ in range(rounds):
            raw = p.calculateInverseKinematics(
                self.body_id, TIP_LINK, pose.position, quaternion,
                lowerLimits=self.lower, upperLimits=self.upper, jointRanges=self.ranges,
                restPoses=[*IK_REST_JOINTS, 0.04, 0.04], maxNumIterations=40 if rounds < 3 else 200, residualThreshold=1e-5,
                physicsClientId=self.client_id,
            )
            solution = tuple(raw[: len(ARM_JOINTS)])
            self.set_joints(solution)
        return solution

    def ik_error(self, pose: HandPose) -> float:
        """How far (metres) the last solution left the grasp point from `pose`."""
        return math.dist(self.tip()[0], pose.position)

    def solve_offline(self, pose: HandPose, current: tuple[float, ...]) -> tuple[tuple[float, ...], float]:
        """Joint angles for `pose` found from the rest pose first, then from `current`
        (for transit moves), and how far that solution misses the pose."""
        best: tuple[float, ...] = HOME_JOINTS
        best_error = math.inf
        for seed in (IK_REST_JOINTS, current):
            solution = self.inverse_kinematics(pose, seed=seed, rounds=5)
            error = self.ik_error(pose)
            if error <= IK_GOOD_ERROR:
                return solution, error  # the rest pose's branch first: every transit lands on the same branch
            if error < best_error:
                best, best_error = solution, error
        return best, best_error
