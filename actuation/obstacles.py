"""The obstacle model: what the robot perceives on the table, as solids to keep clear of.

Built only from perception (footprint and height from depth), never from the physics.
Each obstacle keeps the id of the perceived object it stands for, so a refusal can say
which object is in the way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

TABLE_ID = "table"  # the obstacle id of the table top itself


@dataclass(frozen=True)
class Obstacle:
    """One perceived object as an upright box or cylinder standing on the table.

    x, y: footprint centre (table metres); length >= width its sides (a cylinder: both
    its diameter); angle: table radians of the long side; height: its top, metres.
    """

    id: str
    shape: str  # "box" | "cylinder"
    x: float
    y: float
    length: float
    width: float
    angle: float
    height: float
    top_width: float | None = None  # a narrower top (a bottle's cap), as perceived: its width
    shoulder: float | None = None  # ... and the height where the wide body under it ends

    def contains(self, x: float, y: float, z: float, margin: float = 0.0) -> bool:
        """Whether a table-frame point lies inside this solid grown by `margin`."""
        if z < -margin or z > self.height + margin:
            return False
        dx, dy = x - self.x, y - self.y
        if self.shape == "cylinder":
            return math.hypot(dx, dy) <= self.length / 2 + margin
        c, s = math.cos(self.angle), math.sin(self.angle)
        along, across = c * dx + s * dy, -s * dx + c * dy
        return abs(along) <= self.length / 2 + margin and abs(across) <= self.width / 2 + margin

    def distance_xy(self, x: float, y: float) -> float:
        """Horizontal distance (metres) from a table point to this footprint (0 inside)."""
        dx, dy = x - self.x, y - self.y
        if self.shape == "cylinder":
            return max(0.0, math.hypot(dx, dy) - self.length / 2)
        c, s = math.cos(self.angle), math.sin(self.angle)
        along, across = abs(c * dx + s * dy) - self.length / 2, abs(-s * dx + c * dy) - self.width / 2
        return math.hypot(max(along, 0.0), max(across, 0.0))


def nearest_obstacle(obstacles: tuple[Obstacle, ...] | list[Obstacle], x: float, y: float, z: float) -> Obstacle | None:
    """The obstacle a table-frame point (a contact, say) belongs to: the one containing
    it with the least growth, within 3 cm; None for a point that is on no perceived object."""
    best: tuple[float, Obstacle] | None = None
    for obstacle in obstacles:
        gap = max(obstacle.distance_xy(x, y), z - obstacle.height, -z)
        if gap <= 0.03 and (best is None or gap < best[0]):
            best = (gap, obstacle)
    return best[1] if best else None
