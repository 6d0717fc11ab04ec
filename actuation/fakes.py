"""Test doubles: a scripted fake arm whose `Body` lets routine FSMs run without pybullet.

The fake hand moves towards its goal at the commanded speed each tick; the fake gripper
closes at its commanded speed and feels a force once it reaches `object_width` (if an
object is between the fingers); user "clicks" come from a scripted list of tick numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .body import ArmLimits, Body, MoveStatus
from .constants import GRIPPER_MAX_OPENING, TICK_DT
from .pose import HandPose, interpolate

FAKE_STIFFNESS = 2000.0  # newtons per metre of squeeze, for the fake finger force


@dataclass
class FakeArm:
    """A kinematic arm for tests; inspect `moves`, `gripper_commands` and `ticks` after a run."""

    hand: HandPose = field(default_factory=lambda: HandPose(0.0, 0.40, 0.40, -math.pi / 2, 1.2))
    home: HandPose = field(default_factory=lambda: HandPose(0.0, 0.40, 0.40, -math.pi / 2, 1.2))
    width: float = GRIPPER_MAX_OPENING
    object_width: float | None = None  # what lies between the fingers, if anything
    click_ticks: tuple[int, ...] = ()  # ticks at which the user "clicks" in the transfer zone
    blocked: bool = False  # every move fails (an obstacle)
    limits: ArmLimits = field(default_factory=ArmLimits)
    ticks: int = 0
    moves: list[HandPose] = field(default_factory=list)
    gripper_commands: list[float] = field(default_factory=list)
    _goal: HandPose | None = None
    _start: HandPose | None = None
    _speed: float = 0.25
    _status: MoveStatus = MoveStatus.ARRIVED
    _travelled: float = 0.0
    _width_target: float = GRIPPER_MAX_OPENING
    _width_speed: float = 0.1
    _force_limit: float = 40.0
    _clicks_seen: int = 0

    def move_hand_to(self, pose: HandPose, speed: float) -> None:
        self.moves.append(pose)
        self._start, self._goal, self._speed, self._travelled = self.hand, pose, speed, 0.0
        self._status = MoveStatus.MOVING

    def swing_hand_to(self, pose: HandPose) -> None:
        self.move_hand_to(pose, 0.5)

    def move_home(self) -> None:
        self.move_hand_to(self.home, 0.5)

    def hold_still(self) -> None:
        self._goal = None
        self._status = MoveStatus.ARRIVED
        self._width_target = self.width

    def set_gripper(self, width: float, speed: float, force: float) -> None:
        self.gripper_commands.append(width)
        self._width_target, self._width_speed, self._force_limit = width, speed, force

    def finger_force(self) -> float:
        if self.object_width is None or self.width > self.object_width + 1e-9:
            return 0.0
        squeeze = max(0.0, self.object_width - self._width_target)
        return min(self._force_limit, FAKE_STIFFNESS * squeeze)

    def click(self) -> bool:
        due = sum(1 for t in self.click_ticks if t <= self.ticks)
        if due > self._clicks_seen:
            self._clicks_seen += 1
            return True
        return False

    def tick(self) -> None:
        self.ticks += 1
        if self._goal is not None and self._start is not None:
            if self.blocked:
                self._status = MoveStatus.FAILED
                self._goal = None
            else:
                total = max(self._start.distance_to(self._goal), 1e-9)
                self._travelled += self._speed * TICK_DT
                self.hand = interpolate(self._start, self._goal, self._travelled / total)
                if self._travelled >= total:
                    self.hand, self._goal, self._status = self._goal, None, MoveStatus.ARRIVED
        step = self._width_speed * TICK_DT
        floor = self.object_width if self.object_width is not None else 0.0
        target = max(self._width_target, floor)
        self.width += max(-step, min(step, target - self.width))

    def body(self) -> Body:
        """This fake's abilities, as routines expect them."""
        return Body(
            hand_pose=lambda: self.hand,
            move_hand_to=self.move_hand_to,
            move_home=self.move_home,
            swing_hand_to=self.swing_hand_to,
            move_status=lambda: self._status,
            hold_still=self.hold_still,
            set_gripper=self.set_gripper,
            gripper_width=lambda: self.width,
            finger_force=self.finger_force,
            tick=self.tick,
            sim_time=lambda: self.ticks * TICK_DT,
            wait_user_click_in_zone=self.click,
            limits=self.limits,
        )
