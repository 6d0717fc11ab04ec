"""Targets read from the simulator's ground truth, for tests, benchmarks and demos.

The agent gets its targets from perception; this is what a perfect perception would
say: the object's centre, an approach square to a box face nearest the robot's ray,
and the width the gripper must span across that approach.
"""

from __future__ import annotations

import math

from .body import ArmLimits, Target
from .pose import angle_difference
from .world import World


def target_for(world: World, object_id: str, limits: ArmLimits | None = None) -> Target:
    """The Target a perfect perception would report for one object."""
    limits = limits or world.arm.limits
    pose = world.pose(object_id)
    spec = world.spec(object_id)
    radial = limits.radial_angle(pose.x, pose.y)
    if spec.shape != "box":
        return Target(pose.x, pose.y, radial, spec.size[0], spec.height)
    # Box faces point along yaw + k * pi/2; approach along the one nearest the robot's ray.
    best_k = min(range(4), key=lambda k: abs(angle_difference(pose.yaw + k * math.pi / 2, radial)))
    approach = pose.yaw + best_k * math.pi / 2
    across = spec.size[1] if best_k % 2 == 0 else spec.size[0]
    return Target(pose.x, pose.y, approach, across, spec.height)
