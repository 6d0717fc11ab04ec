"""What routines may use of the robot: its abilities as plain functions (the ravens way).

Routines never touch pybullet; they get a `Body` (the simulated arm's, or the scripted
fake in `fakes.py`) and the arm's limits, known up front.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum

from .constants import (
    GRASPABLE_MAX_HEIGHT,
    GRASPABLE_MAX_WIDTH,
    GRIPPER_MAX_OPENING,
    MAX_APPROACH_OFF_RADIAL,
    REACH_RADIUS,
    ROBOT_BASE,
    ROBOT_MAX_REACH,
    ROBOT_MIN_REACH,
)
from .obstacles import Obstacle
from .pose import HandPose


class MoveStatus(Enum):
    """Where the current arm motion stands."""

    MOVING = "moving"
    """The hand is on its way."""
    ARRIVED = "arrived"
    """The hand reached the commanded pose (or the arm is holding still)."""
    FAILED = "failed"
    """The hand did not get there in time: blocked or unreachable."""


@dataclass(frozen=True)
class ArmLimits:
    """What the arm can do, known before moving: reach and grasp width."""

    base: tuple[float, float] = (ROBOT_BASE[0], ROBOT_BASE[1])
    min_reach: float = ROBOT_MIN_REACH
    max_reach: float = ROBOT_MAX_REACH
    table_radius: float = REACH_RADIUS
    max_opening: float = GRIPPER_MAX_OPENING
    max_grasp_width: float = GRASPABLE_MAX_WIDTH
    max_grasp_height: float = GRASPABLE_MAX_HEIGHT
    max_approach_off_radial: float = MAX_APPROACH_OFF_RADIAL

    def distance_from_base(self, x: float, y: float) -> float:
        return math.hypot(x - self.base[0], y - self.base[1])

    def radial_angle(self, x: float, y: float) -> float:
        """The approach angle straight out from the robot's base through (x, y)."""
        return math.atan2(y - self.base[1], x - self.base[0])


@dataclass(frozen=True)
class Grasp:
    """A planned grasp: the hand's pointing (yaw, pitch) and grasp point height z, how wide
    it opens before (`opening`) and what it should feel once closed (`grip_width`); the
    heights of its transit, of carrying over the table and of offering at the zone."""

    kind: str  # "level" | "top"
    yaw: float
    pitch: float
    z: float
    opening: float
    grip_width: float
    transit_z: float
    carry_z: float
    offer_z: float = 0.0  # the grasp point's height when offering at the transfer zone (0: lift height)

    def pose(self, x: float, y: float, z: float | None = None) -> HandPose:
        return HandPose(x, y, self.z if z is None else z, self.yaw, self.pitch)


@dataclass(frozen=True)
class Target:
    """What perception tells the arm about one object (never ground truth).

    x, y: the object's base point on the table (metres); approach_angle: the direction
    the hand travels towards it (radians from table +x); width across the approach;
    height: its top above the table (from depth); shape: its perceived solid, whose id
    names it among the obstacles (the planner keeps clear of every other one).
    """

    x: float
    y: float
    approach_angle: float
    width: float
    height: float | None = None
    shape: Obstacle | None = None
    grasp: Grasp | None = None  # chosen by the planner; None: the paper's level grasp
    place: tuple[float, float] | None = None  # TableMove: where on the table to set it down (metres)


@dataclass(frozen=True)
class Contact:
    """One point where the arm (or what it holds) touches something: the simulated
    contact sensor (in pybullet, the contact points of the arm's links)."""

    position: tuple[float, float, float]  # table frame, metres
    link: int  # the arm link touching (-2: the object held between the fingers)


@dataclass(frozen=True)
class Body:
    """The arm's abilities. Moves and gripper commands start motions; `tick` advances one control step."""

    hand_pose: Callable[[], HandPose]
    move_hand_to: Callable[[HandPose, float], None]  # straight line at a bounded speed (m/s)
    move_home: Callable[[], None]  # joint-space move to the rest pose
    swing_hand_to: Callable[[HandPose], None]  # joint-space move, for transit above the table
    move_status: Callable[[], MoveStatus]
    hold_still: Callable[[], None]
    set_gripper: Callable[[float, float, float], None]  # width (m), speed (m/s), force limit (N)
    gripper_width: Callable[[], float]
    finger_force: Callable[[], float]
    tick: Callable[[], None]
    sim_time: Callable[[], float]
    wait_user_click_in_zone: Callable[[], bool]
    limits: ArmLimits = ArmLimits()
    # Asked right before the hand lets go of an object to the person (HandOff): only the
    # supervisor's approval, with the dose recorded, may answer True. Fail safe: keep hold.
    may_release: Callable[[], bool] = lambda: False
    contacts: Callable[[], tuple[Contact, ...]] = lambda: ()  # what touches the arm now
