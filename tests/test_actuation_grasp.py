"""The simulated Panda grabs, points, pokes and stops; success is read from the physics."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pytest

from actuation.constants import EXTEND_STEP, GRASP_HEIGHT, VIA_DISTANCE
from actuation.routines import RoutineOutcome, run_routine
from actuation.scene import load_scene
from actuation.truth import target_for
from actuation.planner import planner_for
from actuation.world import World
from eli_kg.paths import SCENES_DIR
from seen import look

GRASP_SCENES = ["fig14_one", "fig14", "fig16", "fig19", "fig20"]


@pytest.fixture(scope="module", params=GRASP_SCENES)
def world(request: pytest.FixtureRequest) -> Iterator[World]:
    w = World(load_scene(request.param, SCENES_DIR))
    yield w
    w.close()


def test_every_graspable_object_is_grabbed_lifted_held_and_set_back(world: World) -> None:
    body = world.arm.body()
    planner = planner_for(world.arm)
    for object_id in world.object_ids:
        seen = look(world)
        target = seen.targets[object_id]
        if target.width > body.limits.max_grasp_width:
            continue
        others = {o: world.pose(o) for o in world.object_ids if o != object_id}
        start = world.pose(object_id)
        held = {"lifted": False, "held": False}

        def watch() -> bool:
            if world.lifted(object_id, 0.05):
                held["lifted"] = True
                held["held"] = held["held"] or world.object_in_gripper() == object_id
            return False

        result = run_routine("GrabCycle", body, target, should_stop=watch, surroundings=seen.around(planner))
        end = world.pose(object_id)
        assert result.ok, (object_id, result)
        assert held["lifted"] and held["held"], object_id
        assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright(object_id), object_id
        assert not world.lifted(object_id, 0.01)
        for other, before in others.items():  # nothing else moved
            after = world.pose(other)
            assert math.hypot(after.x - before.x, after.y - before.y) < 0.005 and world.upright(other), (object_id, other)
    planner.close()


def test_the_lettuce_is_refused_as_too_big_and_nothing_moves() -> None:
    with World(load_scene("fig14", SCENES_DIR)) as world:
        body = world.arm.body()
        before = body.hand_pose()
        result = run_routine("GrabCycle", body, target_for(world, "lettuce"))
        assert result.outcome is RoutineOutcome.REFUSED and result.reason == "too_big"
        assert body.hand_pose().distance_to(before) < 1e-6


def test_poke_as_taught_touches_the_object_and_comes_back() -> None:
    with World(load_scene("fig20", SCENES_DIR)) as world:
        body = world.arm.body()
        planner = planner_for(world.arm)
        seen = look(world)
        target = seen.targets["red_block"]
        assert run_routine("TablePoint", body, target, (1.0,), surroundings=seen.around(planner)).ok
        via = body.hand_pose()
        assert math.hypot(via.x - target.x, via.y - target.y) == pytest.approx(VIA_DISTANCE, abs=0.01)
        assert via.z == pytest.approx(GRASP_HEIGHT, abs=0.01)
        touched: set[str] = set()

        def watch() -> bool:
            found = world.object_touched_by_hand()
            if found:
                touched.add(found)
            return False

        # the hand was sent to the red block: touching it is what the poke is for
        at_block = seen.around(planner, attending=target.shape.id)
        assert run_routine("ExtendHand", body, None, (1.0,), should_stop=watch, surroundings=at_block).ok
        assert body.hand_pose().distance_to(via) == pytest.approx(EXTEND_STEP, abs=0.01)
        assert touched == {"red_block"}
        assert run_routine("ExtendHand", body, None, (-1.0,), surroundings=at_block).ok
        assert body.hand_pose().distance_to(via) < 0.01
        planner.close()


def test_point_hovers_clearly_above_the_intended_object() -> None:
    with World(load_scene("fig14", SCENES_DIR)) as world:
        body = world.arm.body()
        for object_id in ("white_bottle", "white_box"):
            assert run_routine("Point", body, target_for(world, object_id)).ok
            hand = body.hand_pose()
            assert world.object_at(hand.x, hand.y) == object_id
            assert hand.z > world.spec(object_id).height + 0.03
            assert world.object_touched_by_hand() is None


def test_stop_halts_a_move_midway_and_the_arm_holds_still() -> None:
    with World(load_scene("fig19", SCENES_DIR)) as world:
        arm = world.arm
        body = arm.body()
        start = body.hand_pose()
        result = run_routine("TablePoint", body, target_for(world, "tums"), (1.0,), should_stop=lambda: world.sim_time() > 1.2)
        assert result.outcome is RoutineOutcome.STOPPED
        stopped = body.hand_pose()
        assert stopped.distance_to(start) > 0.02  # it was on its way
        for _ in range(60):
            body.tick()
        assert body.hand_pose().distance_to(stopped) < 0.01


def test_go_home_leaves_the_objects_in_full_view_of_the_camera() -> None:
    with World(load_scene("fig16", SCENES_DIR)) as world:
        body = world.arm.body()
        assert run_routine("TablePoint", body, target_for(world, "advil_2"), (1.0,)).ok
        assert run_routine("GoHome", body).ok
        hand = body.hand_pose()
        column, row = world.camera.project(hand.position)
        assert row < 0 or column < 0 or column > world.camera.width  # the hand is out of the picture
