"""The collision checker: the robot's own copy of the arm among the solids it perceives."""

from __future__ import annotations

import pytest

from actuation.collision import SENSE_RANGE, CollisionChecker
from actuation.constants import HOME_JOINTS
from actuation.kinematics import IK_REST_JOINTS
from actuation.obstacles import TABLE_ID, Obstacle, nearest_obstacle
from actuation.pose import HandPose


@pytest.fixture
def checker():
    c = CollisionChecker()
    yield c
    c.close()


def grasp_joints(checker: CollisionChecker, x: float, y: float, z: float) -> tuple[float, ...]:
    joints, error = checker.panda.solve_offline(HandPose(x, y, z, -1.5708, 1.5708), IK_REST_JOINTS)
    assert error < 0.003
    return joints


def test_a_bottle_where_the_hand_goes_is_a_collision_and_is_named(checker: CollisionChecker) -> None:
    checker.set_obstacles([Obstacle("seen:3", "cylinder", 0.0, 0.0, 0.05, 0.05, 0.0, 0.15)])
    found = checker.clearance(grasp_joints(checker, 0.0, 0.0, 0.10), 0.08)
    assert found.distance < 0 and found.obstacle == "seen:3"


def test_an_ignored_obstacle_and_far_ones_leave_the_arm_clear(checker: CollisionChecker) -> None:
    checker.set_obstacles([Obstacle("seen:3", "cylinder", 0.0, 0.0, 0.05, 0.05, 0.0, 0.15),
                           Obstacle("seen:4", "box", 0.22, -0.2, 0.05, 0.04, 0.3, 0.08)])
    joints = grasp_joints(checker, 0.0, 0.0, 0.10)
    found = checker.clearance(joints, 0.08, ignore=frozenset({"seen:3"}))
    assert found.distance == SENSE_RANGE and found.obstacle is None
    assert checker.clearance(HOME_JOINTS, 0.08).distance == SENSE_RANGE


def test_fingers_at_the_table_top_are_blocked_by_the_table(checker: CollisionChecker) -> None:
    checker.set_obstacles([])
    found = checker.clearance(grasp_joints(checker, 0.05, 0.0, 0.002), 0.08)
    assert found.obstacle == TABLE_ID and found.distance < 0.005


def test_a_held_object_is_checked_too(checker: CollisionChecker) -> None:
    neighbour = Obstacle("seen:2", "box", 0.0, -0.07, 0.05, 0.05, 0.0, 0.10)
    held = Obstacle("seen:1", "cylinder", 0.0, 0.0, 0.05, 0.05, 0.0, 0.10)
    checker.set_obstacles([neighbour, held])
    joints = grasp_joints(checker, 0.0, 0.0, 0.08)
    alone = checker.clearance(joints, 0.05, ignore=frozenset({"seen:1"}))
    checker.hold(held, joints)
    holding = checker.clearance(joints, 0.05, ignore=frozenset({"seen:1"}))
    assert holding.distance < alone.distance and holding.obstacle == "seen:2"


def test_a_point_is_assigned_to_the_solid_it_lies_on() -> None:
    solids = (Obstacle("a", "box", 0.0, 0.0, 0.06, 0.04, 0.5, 0.1), Obstacle("b", "cylinder", 0.2, 0.0, 0.05, 0.05, 0.0, 0.2))
    assert nearest_obstacle(solids, 0.0, 0.0, 0.05).id == "a"
    assert nearest_obstacle(solids, 0.2, 0.02, 0.15).id == "b"
    assert nearest_obstacle(solids, -0.2, 0.2, 0.05) is None
