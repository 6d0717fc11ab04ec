"""Passing above a neighbour: a straight move of the hand along its own pointing (an
ExtendHand) that would brush an object beside its path rises first, then moves (issue 22).

Why it is needed: after a pointing step the hand is level at grasp height, its 20 cm wide
body across the path; extending it carries that body past the pointed object's place,
so a neighbour 12-14 cm to the side (fig14, fig20) comes within millimetres of the
margin and, with perception's noise, the plan was refused about half the time. Above the
neighbours' tops the same move is clear. An object standing in the path itself (within
a finger's reach of the hand's line) is never passed above: that extend stays refused.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from .body import Body, Target
from .obstacles import TABLE_ID, Obstacle
from .pose import HandPose
from .routine import Relative, Routine, Steps

PATH_HALF_WIDTH = 0.03  # metres either side of the hand's line that the fingers sweep (the path itself)
RISE_CLEARANCES = (0.03, 0.06)  # metres the grasp point goes above the neighbour's top, tried in turn
ATTENDED_CLEARANCE = 0.03  # metres more above the pointed object: 3 cm over its cap, the real arm's dip brushed it over
MAX_RISE = 0.15  # metres: the most the hand rises to pass above a neighbour


def in_path(obstacle: Obstacle, here: HandPose, reach: float) -> bool:
    """Whether the obstacle's footprint meets the fingers' sweep from `here` over `reach`
    metres along the hand's pointing (negative: backwards)."""
    dx, dy, _ = here.direction
    samples = max(2, math.ceil(abs(reach) / 0.01) + 1)  # every centimetre of the way
    return any(obstacle.distance_xy(here.x + reach * dx * i / (samples - 1), here.y + reach * dy * i / (samples - 1))
               <= PATH_HALF_WIDTH for i in range(samples))


def rise_heights(blocker: str | None, obstacles: Sequence[Obstacle], here: HandPose, reach: float,
                 attending: str | None) -> list[float]:
    """Heights for the grasp point to rise to before the move, lowest first; none when the
    blocker is the table, unknown, in the path itself, or too tall to pass above. The
    object the hand is at, when in the path, is passed above too: hit high up, it topples."""
    found = next((o for o in obstacles if o.id == blocker), None)
    if blocker == TABLE_ID or found is None or in_path(found, here, reach):
        return []
    # the object the hand is at is not an obstacle to the rehearsal (it may be touched):
    # passing above it keeps ATTENDED_CLEARANCE more, as no clearance to it is measured
    attended = [o.height + ATTENDED_CLEARANCE for o in obstacles if o.id == attending and in_path(o, here, reach)]
    heights = [max([found.height + c] + [a + c for a in attended]) for c in RISE_CLEARANCES]
    return [z for z in heights if here.z < z <= here.z + MAX_RISE]


class RiseFirst(Steps):
    """Straight up to height `z`, keeping the hand's pointing, then the routine `then`."""

    def __init__(self, body: Body, z: float, then: Callable[[], Routine]) -> None:
        self._z, self._then = z, then
        super().__init__(body)

    def steps(self) -> Sequence[Callable[[], Routine]]:
        z = self._z
        return [lambda: Relative(self.body, lambda here: HandPose(here.x, here.y, max(z, here.z), here.yaw, here.pitch)),
                self._then]


def rising(make: Callable[[Body, Target | None], Routine], z: float) -> Callable[[Body, Target | None], Routine]:
    """The routine factory `make`, rising to `z` first."""
    return lambda body, target: RiseFirst(body, z, lambda: make(body, target))
