"""Safe hands in clutter: grasps and hand-offs planned around what the camera shows,
judged by the physics (the target moves, nothing else does); what cannot be done safely
is refused before moving, naming what is in the way; a bump stops the arm and says so."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest

from actuation.planner import planner_for
from actuation.routines import RoutineOutcome, run_routine
from actuation.scene import load_scene
from actuation.world import World
from eli_kg.calibration import default_homography
from eli_kg.embodiment import SimRobot, target_from_detection
from eli_kg.paths import SCENES_DIR
from seen import look

SCENES = Path(__file__).parent / "data" / "scenes"


def places(world: World) -> dict[str, tuple[float, float, bool]]:
    return {o: (world.pose(o).x, world.pose(o).y, world.upright(o)) for o in world.object_ids}


def unmoved(before: dict, after: dict, but: str) -> list[str]:
    """The objects other than `but` that moved more than 5 mm or fell."""
    return [o for o, (x, y, up) in before.items()
            if o != but and (math.hypot(after[o][0] - x, after[o][1] - y) > 0.005 or (up and not after[o][2]))]


@pytest.fixture
def world(request: pytest.FixtureRequest) -> Iterator[World]:
    w = World(load_scene(SCENES / f"{request.param}.toml", SCENES_DIR))
    yield w
    w.close()


@pytest.mark.parametrize("world, target_id", [("clutter_tall_behind", "red_box"), ("clutter_big_beside", "yellow_can"),
                                              ("clutter_transfer", "violet_box")], indirect=["world"])
def test_the_target_is_grabbed_and_set_back_and_nothing_else_moves(world: World, target_id: str) -> None:
    planner = planner_for(world.arm)
    seen = look(world)
    before = places(world)
    lifted = {"held": False}

    def watch() -> bool:
        lifted["held"] = lifted["held"] or (world.lifted(target_id, 0.05) and world.object_in_gripper() == target_id)
        return False

    result = run_routine("GrabCycle", world.arm.body(), seen.targets[target_id], should_stop=watch,
                         surroundings=seen.around(planner))
    planner.close()
    after = places(world)
    assert result.ok and lifted["held"], result
    assert math.hypot(after[target_id][0] - before[target_id][0], after[target_id][1] - before[target_id][1]) < 0.02
    assert unmoved(before, after, target_id) == []


def test_the_paper_approach_would_hit_the_bottle_behind_so_another_grasp_is_used() -> None:
    with World(load_scene(SCENES / "clutter_tall_behind.toml", SCENES_DIR)) as world:
        planner = planner_for(world.arm)
        seen = look(world)
        result = run_routine("GrabCycle", world.arm.body(), seen.targets["red_box"], surroundings=seen.around(planner))
        planner.close()
        assert result.ok and result.planned is not None and result.planned.grasp is not None
        assert result.clearance is not None and result.clearance >= 0.005


@pytest.mark.parametrize("world", ["clutter_transfer"], indirect=True)
def test_a_hand_off_carries_high_past_the_bottle_and_nothing_else_moves(world: World) -> None:
    planner = planner_for(world.arm)
    seen = look(world)
    before = places(world)
    world.hand.start_fetch()
    body = replace(world.arm.body(), may_release=lambda: True)  # the supervisor said yes
    result = run_routine("HandOff", body, seen.targets["violet_box"], surroundings=seen.around(planner))
    planner.close()
    after = places(world)
    assert result.ok, result
    assert world.hand.handoffs_done == 1
    assert unmoved(before, after, "violet_box") == []


@pytest.mark.parametrize("world", ["clutter_boxed_in"], indirect=True)
def test_a_box_hemmed_in_by_bottles_is_refused_naming_one_and_the_arm_never_moves(world: World) -> None:
    planner = planner_for(world.arm)
    seen = look(world)
    body = world.arm.body()
    start = world.arm.joint_positions()
    before = places(world)
    result = run_routine("GrabCycle", body, seen.targets["red_box"], surroundings=seen.around(planner))
    planner.close()
    assert result.outcome is RoutineOutcome.REFUSED and result.reason == "blocked"
    blocker = next(o for o in seen.obstacles if o.id == result.blocking)
    assert world.object_at(blocker.x, blocker.y) in {"white_bottle", "green_bottle", "blue_bottle", "yellow_bottle"}
    assert max(abs(a - b) for a, b in zip(world.arm.joint_positions(), start)) < 1e-6
    assert places(world) == before


def test_a_refusal_names_the_scene_object_in_the_way() -> None:
    robot = SimRobot(World(load_scene(SCENES / "clutter_boxed_in.toml", SCENES_DIR)), default_homography())
    try:
        percept = robot.look()
        box = next(d for d in percept.objects if robot.world.object_at(*d.table_xy) == "red_box")
        record = robot.run("GrabCycle", target_from_detection(box), ())
        assert (record.status, record.reason) == ("refused", "blocked")
        blocker = next(d for d in percept.objects if f"seen:{d.index}" == record.blocking)
        assert robot.world.object_at(*blocker.table_xy).endswith("_bottle")
        assert record.disturbed == () and record.bumped == ()
    finally:
        robot.close()


def test_an_object_put_in_the_way_after_planning_stops_the_arm_and_is_reported() -> None:
    robot = SimRobot(World(load_scene("fig19", SCENES_DIR)), default_homography())
    world = robot.world
    try:
        percept = robot.look()
        tums = next(d for d in percept.objects if world.object_at(*d.table_xy) == "tums")
        aspirin = next(d for d in percept.objects if world.object_at(*d.table_xy) == "aspirin")
        target = target_from_detection(tums)
        moved = {"done": False}
        tick = robot._body.tick

        def user_moves_the_aspirin_into_the_way() -> None:
            tick()
            hand = robot._arm_body.hand_pose()
            if not moved["done"] and hand.z < 0.12 and math.hypot(hand.x - target.x, hand.y - target.y) < 0.15:
                # the user slides the aspirin box right under the descending hand
                world.move_object("aspirin", hand.x + 0.005, hand.y + 0.005)
                moved["done"] = True

        robot._body = replace(robot._body, tick=user_moves_the_aspirin_into_the_way)
        record = robot.run("GrabCycle", target, ())
        assert moved["done"]
        assert (record.status, record.reason) == ("failed", "bumped")
        assert f"seen:{aspirin.index}" in record.bumped  # seen to have moved (the glance after the stop)
        assert world.object_in_gripper() is None and not world.lifted("aspirin", 0.01)
    finally:
        robot.close()
