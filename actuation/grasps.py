"""Grasps: where and how the hand takes an object, and the candidates the planner weighs.

The paper's grasp (section 2.5) is level, 1.5 inches above the table, along the approach
angle; it is what a Target without a chosen `grasp` gets, and the routines keep its
geometry exactly. The other candidates come from the object's perceived solid: near top
down on either closing axis with the gripper opened only as wide as needed, and level
along other yaws within the allowed approach range. (Grasps pitched 0.8 rad down along
the arm's ray were tried and left out: where their rehearsal was clear, the simulated
arm still failed 5 of 12 in the figures' scenes, stuck or brushing the table.)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from .body import ArmLimits, Grasp, Target
from .constants import CARRY_HEIGHT, GRASP_HEIGHT, GRIPPER_MAX_OPENING, LIFT_HEIGHT, TRANSIT_RISE, VIA_DISTANCE
from .hand import TRANSFER
from .obstacles import Obstacle
from .pose import angle_difference

TOP_PITCH = math.pi / 2  # pointing straight down
OPEN_SLACK = 0.03  # metres the gripper opens wider than the object it goes around
TOP_GRASP_DEPTH = 0.028  # metres below the object's top where a top-down grasp holds it
# On a capped bottle 2.8 cm down the fingertips pinch the body's rim, and bottles slipped
# out as they were lifted. Knowing the cap (perception), the fingers close on the cap
# alone where it is tall enough for them, else on the body under it where the palm stays
# off the cap's top (measured with the simulated Panda, the grasp point 7 mm above its
# fingertips and 4.7 cm below its palm: 10-19 cm bottles).
CAP_GRASP_DEPTH = 0.013  # metres under the cap's top: the fingertips 2 cm down
CAP_GRIP_MIN = 0.026  # metres: a cap at least this tall is gripped itself
BODY_UNDER_SHOULDER = 0.010  # metres: the grasp point this far under the body's top
PALM_ROOM = 0.036  # metres: the object's top at most this far above the grasp point (the palm clear)
FINGERTIP_CLEARANCE = 0.022  # metres: the grasp point at least this high (fingertips off the table)
TRANSIT_MARGIN = 0.10  # metres a transit passes above the tallest object
CARRY_MARGIN = 0.035  # metres a carried object's bottom passes above the tallest object
MAX_TRANSIT = 0.34  # metres: transits no higher than this (reach)
ZONE_CLEARANCE = 0.14  # metres around the transfer zone within which objects are offered over
CARRY_CORRIDOR = 0.12  # metres either side of the carrying way within which objects are passed over
LEVEL_YAWS = (0.5, -0.5, 1.0, -1.0)  # radians off the approach angle for the other level grasps


def across(shape: Obstacle | None, fallback: float, closing_angle: float) -> float:
    """How wide the object is along a horizontal closing axis (the gripper's span)."""
    if shape is None:
        return fallback
    if shape.shape == "cylinder":
        return shape.width
    off = closing_angle - shape.angle
    return abs(shape.length * math.cos(off)) + abs(shape.width * math.sin(off))


def expected_grip(target: Target) -> float:
    """The width the fingers should close to on the target under its (planned) grasp."""
    if target.grasp is not None:
        return target.grasp.grip_width
    return across(target.shape, target.width, target.approach_angle + math.pi / 2)


def tallest(obstacles: Sequence[Obstacle], ignore: frozenset[str]) -> float:
    return max((o.height for o in obstacles if o.id not in ignore), default=0.0)


def tallest_along(obstacles: Sequence[Obstacle], ignore: frozenset[str], a: tuple[float, float],
                  b: tuple[float, float], corridor: float = CARRY_CORRIDOR) -> float:
    """The tallest obstacle within `corridor` of the straight way from a to b on the table."""
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    length2 = max(dx * dx + dy * dy, 1e-9)
    best = 0.0
    for o in obstacles:
        if o.id in ignore:
            continue
        t = max(0.0, min(1.0, ((o.x - ax) * dx + (o.y - ay) * dy) / length2))
        reach = corridor + max(o.length, o.width) / 2
        if math.hypot(o.x - ax - t * dx, o.y - ay - t * dy) <= reach:
            best = max(best, o.height)
    return best


def grasp_candidates(target: Target, obstacles: Sequence[Obstacle], limits: ArmLimits,
                     ignore: frozenset[str]) -> list[Grasp]:
    """Planned grasps for a target, in order of preference when their clearance ties."""
    shape = target.shape
    height = target.height if target.height is not None else (shape.height if shape else None)
    if height is None:
        return []
    top = tallest(obstacles, ignore)
    carried_over = tallest_along(obstacles, ignore, (target.x, target.y), (TRANSFER.x, TRANSFER.y))
    by_zone = tallest_along(obstacles, ignore, (TRANSFER.x, TRANSFER.y), (TRANSFER.x, TRANSFER.y), ZONE_CLEARANCE)
    transit = min(MAX_TRANSIT, max(top + TRANSIT_MARGIN, GRASP_HEIGHT + TRANSIT_RISE))
    radial = limits.radial_angle(target.x, target.y)
    found: list[Grasp] = []

    def add(kind: str, yaw: float, pitch: float, z: float, span: float | None = None) -> None:
        width = across(shape, target.width, yaw + math.pi / 2) if span is None else span
        if width > limits.max_grasp_width:
            return
        opening = min(GRIPPER_MAX_OPENING, width + OPEN_SLACK)
        carry = max(CARRY_HEIGHT, carried_over + CARRY_MARGIN + z)  # hand-offs carry to the zone and back
        via_z = z + VIA_DISTANCE * math.sin(pitch)
        # offered above whatever stands by the zone (the user's hand takes it at any height)
        offer = max(z + LIFT_HEIGHT, min(carry, by_zone + CARRY_MARGIN + z)) if by_zone > 0 else z + LIFT_HEIGHT
        found.append(Grasp(kind, yaw, pitch, z, opening, width, min(MAX_TRANSIT, max(transit, via_z + TRANSIT_RISE)), carry,
                           offer))

    top_z, span = top_grasp(shape, height)
    if shape is not None and shape.shape == "box":
        closing = sorted((shape.angle, shape.angle + math.pi / 2), key=lambda a: across(shape, target.width, a))
    else:
        closing = [radial + math.pi / 2, radial, radial + math.pi / 4, radial - math.pi / 4]
    for angle in closing:
        yaw = _nearest_turn(angle - math.pi / 2, radial)
        if top_z is not None:
            add("top", yaw, TOP_PITCH, top_z, span)
    for angle in closing:  # the same grasps turned half round: the wrist's offset on the other side
        if top_z is not None:
            add("top", _nearest_turn(angle - math.pi / 2, radial) + math.pi, TOP_PITCH, top_z, span)
    for off in LEVEL_YAWS:
        yaw = target.approach_angle + off
        if abs(angle_difference(yaw, radial)) <= limits.max_approach_off_radial:
            add("level", yaw, 0.0, GRASP_HEIGHT)
    return found


def top_grasp(shape: Obstacle | None, height: float) -> tuple[float | None, float | None]:
    """A top-down grasp's height and, on a cap, the width closed on (None: the body's);
    None for the height when no top-down grasp holds the object (a short cap, a long neck)."""
    if shape is None or shape.top_width is None or shape.shoulder is None:
        return max(FINGERTIP_CLEARANCE, height - TOP_GRASP_DEPTH), None
    if height - shape.shoulder >= CAP_GRIP_MIN:
        return max(FINGERTIP_CLEARANCE, height - CAP_GRASP_DEPTH), shape.top_width
    z = shape.shoulder - BODY_UNDER_SHOULDER
    return (z, None) if height - z <= PALM_ROOM and z >= FINGERTIP_CLEARANCE else (None, None)


def _nearest_turn(yaw: float, radial: float) -> float:
    """A top-down hand grasps the same turned half a turn: first the turn nearest the arm's ray."""
    return min((yaw, yaw + math.pi), key=lambda a: abs(angle_difference(a, radial)))
