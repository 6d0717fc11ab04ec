"""Hand poses: a fingertip point and a pointing direction, and their quaternions.

The gripper's closing axis is kept horizontal, so a pose is a position plus the
direction the fingers point: yaw in the table plane and pitch below horizontal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class HandPose:
    """Grasp-target position (metres, table frame) and pointing direction (radians).

    pitch 0 points horizontally along yaw; pitch pi/2 points straight down.
    """

    x: float
    y: float
    z: float
    yaw: float
    pitch: float = 0.0

    @property
    def position(self) -> tuple[float, float, float]:
        return (self.x, self.y, self.z)

    @property
    def direction(self) -> tuple[float, float, float]:
        """Unit vector the fingers point along."""
        return (
            math.cos(self.yaw) * math.cos(self.pitch),
            math.sin(self.yaw) * math.cos(self.pitch),
            -math.sin(self.pitch),
        )

    def moved(self, distance: float) -> HandPose:
        """The same pose, `distance` metres further along the pointing direction."""
        dx, dy, dz = self.direction
        return HandPose(self.x + distance * dx, self.y + distance * dy, self.z + distance * dz, self.yaw, self.pitch)

    def distance_to(self, other: HandPose) -> float:
        return math.dist(self.position, other.position)


def rotation_matrix(yaw: float, pitch: float) -> np.ndarray:
    """Columns: gripper x, y (closing, horizontal), z (pointing) in the table frame."""
    z = np.array([math.cos(yaw) * math.cos(pitch), math.sin(yaw) * math.cos(pitch), -math.sin(pitch)])
    y = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    x = np.cross(y, z)
    return np.column_stack([x, y, z])


def matrix_to_quaternion(m: np.ndarray) -> tuple[float, float, float, float]:
    """3x3 rotation matrix to a pybullet quaternion (x, y, z, w)."""
    trace = float(m[0, 0] + m[1, 1] + m[2, 2])
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    return (float(x), float(y), float(z), float(w))


def pose_quaternion(pose: HandPose) -> tuple[float, float, float, float]:
    return matrix_to_quaternion(rotation_matrix(pose.yaw, pose.pitch))


def pose_from_link(position: tuple[float, float, float], quaternion: tuple[float, float, float, float]) -> HandPose:
    """A link's world pose to a HandPose (the closing axis's roll is dropped)."""
    qx, qy, qz, qw = quaternion
    # Third column of the rotation matrix: the gripper's pointing axis.
    zx = 2 * (qx * qz + qw * qy)
    zy = 2 * (qy * qz - qw * qx)
    zz = 1 - 2 * (qx * qx + qy * qy)
    pitch = math.asin(max(-1.0, min(1.0, -zz)))
    if math.hypot(zx, zy) > 0.3:
        yaw = math.atan2(zy, zx)
    else:
        # Pointing (nearly) down, the yaw is the closing axis's: y = (-sin yaw, cos yaw, 0).
        yx = 2 * (qx * qy - qw * qz)
        yy = 1 - 2 * (qx * qx + qz * qz)
        yaw = math.atan2(-yx, yy)
    return HandPose(position[0], position[1], position[2], yaw, pitch)


def interpolate(start: HandPose, end: HandPose, fraction: float) -> HandPose:
    """A pose part-way along the straight line (and shortest turn) from start to end."""
    f = max(0.0, min(1.0, fraction))
    dyaw = angle_difference(end.yaw, start.yaw)
    return HandPose(
        start.x + f * (end.x - start.x),
        start.y + f * (end.y - start.y),
        start.z + f * (end.z - start.z),
        start.yaw + f * dyaw,
        start.pitch + f * (end.pitch - start.pitch),
    )


def wrap_angle(angle: float) -> float:
    """The same direction as an angle in (-pi, pi], radians."""
    return math.atan2(math.sin(angle), math.cos(angle))


def angle_difference(a: float, b: float) -> float:
    """Smallest signed difference a - b, in radians."""
    return wrap_angle(a - b)
