"""Two objects 2 cm apart that touch in the camera image (a tall bottle's side covers the
gap) are told apart by depth: each stands on its own footprint. Judged against the
physics: two objects seen, each where it stands and as wide as it is, and the tall one
is grasped and set back without the other moving."""

from __future__ import annotations

import math

import pytest

from actuation.planner import planner_for
from actuation.routines import run_routine
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from actuation.world import World
from seen import look

GAP = 0.02
TALL_W, SHORT_W = 0.045, 0.04


def two_apart(x: float, y: float) -> Scene:
    """A tall capped bottle at (x, y) and a short box 2 cm beyond it, away from the table's centre."""
    d = math.hypot(x, y)
    step = TALL_W / 2 + SHORT_W / 2 + GAP
    return Scene("two_apart", (
        SceneObjectSpec("tall", "cylinder", (TALL_W, TALL_W, 0.18), COLOR_WORDS["white"], (x, y), cap=COLOR_WORDS["red"]),
        SceneObjectSpec("short", "box", (SHORT_W, SHORT_W, 0.08), COLOR_WORDS["blue"], (x + x / d * step, y + y / d * step))))


@pytest.mark.parametrize("at", [(0.15, 0.0), (-0.15, 0.0), (0.0, -0.15), (0.2, -0.2)])
def test_two_objects_two_centimetres_apart_are_seen_as_two(at: tuple[float, float]) -> None:
    with World(two_apart(*at)) as world:
        seen = look(world)
        assert sorted(seen.targets) == ["short", "tall"] and len(seen.obstacles) == 2
        for object_id, width in (("tall", TALL_W), ("short", SHORT_W)):
            shape = seen.targets[object_id].shape
            assert shape is not None
            pose = world.pose(object_id)
            assert math.hypot(shape.x - pose.x, shape.y - pose.y) < 0.01, object_id
            assert abs(shape.width - width) < 0.008, (object_id, shape.width)


@pytest.mark.parametrize("at", [(0.15, 0.0), (0.0, -0.15)])
def test_the_tall_one_is_grabbed_and_set_back_and_the_one_beside_it_does_not_move(at: tuple[float, float]) -> None:
    with World(two_apart(*at)) as world:
        planner = planner_for(world.arm)
        seen = look(world)
        tall, short = world.pose("tall"), world.pose("short")
        result = run_routine("GrabCycle", world.arm.body(), seen.targets["tall"], surroundings=seen.around(planner))
        planner.close()
        assert result.ok, result
        end = world.pose("tall")
        assert math.hypot(end.x - tall.x, end.y - tall.y) < 0.02 and world.upright("tall")
        now = world.pose("short")
        assert math.hypot(now.x - short.x, now.y - short.y) < 0.005 and world.upright("short")
