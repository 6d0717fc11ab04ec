"""The routine base class (one abstract step method), its status enum, and the
primitive moves and waits that the paper's routines are built from.

A routine is a small finite state machine over the arm's abilities (`Body`): each
`update()` is one control tick; the runner ticks the body between updates.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from enum import Enum

from .body import Body, MoveStatus, Target
from .constants import HAND_SPEED, USER_WAIT_TIMEOUT
from .pose import HandPose


class Status(Enum):
    """What one tick of a routine reports."""

    RUNNING = "running"
    """Not finished: tick again."""
    SUCCESS = "success"
    """Finished as intended."""
    FAILURE = "failure"
    """Could not finish; `reason` says why."""


class Routine(ABC):
    """A finite state machine over the arm's abilities; override `update` only."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = ()) -> None:
        self.body = body
        self.target = target
        self.numbers = tuple(numbers)
        self.reason: str | None = None

    def number(self, index: int, default: float) -> float:
        return self.numbers[index] if len(self.numbers) > index else default

    def fail(self, reason: str) -> Status:
        self.reason = reason
        return Status.FAILURE

    @abstractmethod
    def update(self) -> Status:
        """Advance one control tick: command the body, look at its senses, report."""


class Steps(Routine):
    """A routine made of child routines run one after another (built lazily, in order)."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = ()) -> None:
        super().__init__(body, target, numbers)
        self._factories = list(self.steps())
        self._current: Routine | None = None
        self.started = 0  # how many children have been started; the current one is started - 1

    def steps(self) -> Sequence[Callable[[], Routine]]:
        """The children, as factories called when each one starts."""
        return ()

    def update(self) -> Status:
        while True:
            if self._current is None:
                if not self._factories:
                    return Status.SUCCESS
                self._current = self._factories.pop(0)()
                self.started += 1
            status = self._current.update()
            if status is Status.RUNNING:
                return status
            if status is Status.FAILURE:
                return self.fail(self._current.reason or "failed")
            self._current = None


# --- primitive moves --------------------------------------------------------------------
class Move(Routine):
    """An arm move the body carries out on its own: commanded on the first tick, then watched
    until it arrives (success) or is blocked (failure "blocked")."""

    def __init__(self, body: Body, target: Target | None = None, numbers: Sequence[float] = ()) -> None:
        super().__init__(body, target, numbers)
        self._started = False

    @abstractmethod
    def start(self) -> None:
        """Command the move (once)."""

    def update(self) -> Status:
        if not self._started:
            self.start()
            self._started = True
            return Status.RUNNING
        status = self.body.move_status()
        if status is MoveStatus.FAILED:
            return self.fail("blocked")
        return Status.SUCCESS if status is MoveStatus.ARRIVED else Status.RUNNING


class MoveHand(Move):
    """A straight-line move of the hand to a fixed pose at a bounded speed."""

    def __init__(self, body: Body, pose: HandPose, speed: float = HAND_SPEED) -> None:
        super().__init__(body)
        self.pose = pose
        self.speed = speed

    def start(self) -> None:
        self.body.move_hand_to(self.pose, self.speed)


class SwingHand(Move):
    """A joint-space move to a pose (transit between places, high above the objects)."""

    def __init__(self, body: Body, pose: HandPose) -> None:
        super().__init__(body)
        self.pose = pose

    def start(self) -> None:
        self.body.swing_hand_to(self.pose)


class Relative(Routine):
    """A move whose goal is computed from the hand's pose when it starts."""

    def __init__(self, body: Body, goal: Callable[[HandPose], HandPose], speed: float = HAND_SPEED) -> None:
        super().__init__(body)
        self._goal = goal
        self._speed = speed
        self._move: MoveHand | None = None

    def update(self) -> Status:
        if self._move is None:
            self._move = MoveHand(self.body, self._goal(self.body.hand_pose()), self._speed)
        status = self._move.update()
        self.reason = self._move.reason
        return status


class Wait(Routine):
    """Hold still for a number of seconds."""

    def __init__(self, body: Body, seconds: float) -> None:
        super().__init__(body)
        self.seconds = seconds
        self._until: float | None = None

    def update(self) -> Status:
        now = self.body.sim_time()
        if self._until is None:
            self._until = now + self.seconds
        return Status.SUCCESS if now >= self._until else Status.RUNNING


class ReleaseGate(Routine):
    """Ask, right before letting go to the person, whether the release may happen."""

    def update(self) -> Status:
        return Status.SUCCESS if self.body.may_release() else self.fail("not_released")


class WaitForUser(Routine):
    """Wait for the user's hand to come to rest in the transfer zone (a "click")."""

    def __init__(self, body: Body, timeout: float = USER_WAIT_TIMEOUT) -> None:
        super().__init__(body)
        self.timeout = timeout
        self._until: float | None = None

    def update(self) -> Status:
        now = self.body.sim_time()
        if self._until is None:
            self._until = now + self.timeout
        if self.body.wait_user_click_in_zone():
            return Status.SUCCESS
        return self.fail("no_hand") if now >= self._until else Status.RUNNING
