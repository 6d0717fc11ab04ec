"""Capped bottles taken from above: perception sees the cap from depth (a top narrower
than the footprint, and where the body under it ends), and the top-down grasp closes on
the cap itself, or on the body under it, never on the rim between. Physics judges: the
bottle is lifted and set back upright where it stood, nothing else moves."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from actuation.planner import planner_for
from actuation.routines import run_routine
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec, load_scene
from actuation.world import World
from eli_kg.paths import SCENES_DIR
from seen import look

SCENES = Path(__file__).parent / "data" / "scenes"


def test_perception_sees_a_cap_and_where_the_body_under_it_ends() -> None:
    scene = Scene("caps", (SceneObjectSpec("capped", "cylinder", (0.04, 0.04, 0.17), COLOR_WORDS["yellow"], (0.13, -0.03),
                                           cap=COLOR_WORDS["red"]),
                           SceneObjectSpec("plain", "cylinder", (0.04, 0.04, 0.12), COLOR_WORDS["blue"], (0.0, 0.1)),
                           SceneObjectSpec("box", "box", (0.05, 0.04, 0.08), COLOR_WORDS["green"], (-0.12, -0.1))))
    with World(scene) as world:
        seen = look(world)
        capped, plain, box = (seen.targets[k].shape for k in ("capped", "plain", "box"))
        assert capped is not None and plain is not None and box is not None
        assert capped.top_width is not None and abs(capped.top_width - 0.6 * 0.04) < 0.004  # the cap: 60% wide
        assert capped.shoulder is not None and abs(capped.shoulder - 0.8 * 0.17) < 0.005  # its lower 80% is body
        assert plain.top_width is None and box.top_width is None


@pytest.mark.parametrize("routine", ["GrabCycle", "HandOff"])
def test_a_tall_capped_bottle_hemmed_in_is_taken_from_above_and_set_back(routine: str) -> None:
    with World(load_scene(SCENES / "clutter_capped_tall.toml", SCENES_DIR)) as world:
        planner = planner_for(world.arm)
        seen = look(world)
        before = {o: world.pose(o) for o in world.object_ids}
        lifted = {"held": False}

        def watch() -> bool:
            lifted["held"] = lifted["held"] or (world.object_in_gripper() == "yellow_bottle"
                                                and world.lifted("yellow_bottle", 0.04))
            return False

        body = replace(world.arm.body(), may_release=lambda: True)
        if routine == "HandOff":
            world.hand.start_fetch()
        result = run_routine(routine, body, seen.targets["yellow_bottle"], should_stop=watch,
                             surroundings=seen.around(planner))
        planner.close()
        assert result.ok and lifted["held"], result
        assert result.planned is not None and result.planned.grasp is not None and result.planned.grasp.kind == "top"
        if routine == "HandOff":
            assert world.hand.handoffs_done == 1
        end, start = world.pose("yellow_bottle"), before["yellow_bottle"]
        assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("yellow_bottle")
        box = world.pose("white_box")
        assert math.hypot(box.x - before["white_box"].x, box.y - before["white_box"].y) < 0.005 and world.upright("white_box")
