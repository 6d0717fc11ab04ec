"""Heights and solids from the depth image (section 2.1): what the robot knows of each
object's size comes from the camera, and the too-tall refusal fires on it."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from actuation.routines import RoutineOutcome, run_routine
from actuation.scene import load_scene
from actuation.world import World
from eli_kg.calibration import default_homography
from eli_kg.embodiment import target_from_detection
from eli_kg.paths import SCENES_DIR
from perception.config import PerceptionConfig
from perception.pipeline import perceive

SCENES = Path(__file__).parent / "data" / "scenes"


def seen(world: World):
    frame = world.render()
    config = PerceptionConfig(focal_px=world.camera.focal_px)
    return perceive(frame.rgb, default_homography().array, frame.depth, config)


@pytest.mark.parametrize("scene", ["fig14", "fig16", "fig19", "fig20", str(SCENES / "tall_bottle.toml")])
def test_each_object_has_its_height_footprint_and_shape_from_depth(scene: str) -> None:
    with World(load_scene(scene, SCENES_DIR)) as world:
        objects = seen(world).objects
        assert len(objects) == len(world.object_ids)
        for d in objects:
            truth = world.object_at(*d.table_xy)
            spec = world.spec(truth)
            assert d.height_m == pytest.approx(spec.height, abs=0.006), truth
            solid = d.solid
            assert math.dist(solid.centre, spec.at) < 0.006, truth
            if spec.shape == "box":
                assert solid.shape == "box", truth
                assert sorted((solid.width, solid.length)) == pytest.approx(sorted(spec.size[:2]), abs=0.006)
            else:  # cylinders, and a sphere as the cylinder around it
                assert solid.shape == "cylinder", truth
                assert solid.length == pytest.approx(spec.size[0], abs=0.008), truth


def test_without_the_camera_focal_length_there_are_no_heights() -> None:
    with World(load_scene("fig19", SCENES_DIR)) as world:
        frame = world.render()
        objects = perceive(frame.rgb, default_homography().array, frame.depth, PerceptionConfig()).objects
        assert objects and all(d.height_m is None and d.solid is None for d in objects)


def test_a_bottle_taller_than_the_gripper_can_lift_is_refused_before_moving() -> None:
    with World(load_scene(SCENES / "tall_bottle.toml", SCENES_DIR)) as world:
        body = world.arm.body()
        before = body.hand_pose()
        for d in seen(world).objects:
            target = target_from_detection(d)
            assert target.height == pytest.approx(d.height_m)
            result = run_routine("GrabCycle", body, target)
            if world.object_at(*d.table_xy) == "tall_bottle":
                assert result.outcome is RoutineOutcome.REFUSED and result.reason == "too_big"
                assert body.hand_pose().distance_to(before) < 1e-6
                assert world.positions()["tall_bottle"][:2] == pytest.approx((-0.08, 0.02), abs=0.002)


def test_the_scene_graph_keeps_each_objects_height_and_solid(memory) -> None:
    from rdflib import Literal

    from eli_kg.scene_bridge import SceneBridge

    with World(load_scene("fig19", SCENES_DIR)) as world:
        percept = seen(world)
    SceneBridge(memory).publish(percept, [], Literal("2026-01-01T00:00:00"))
    rows = memory.query("""PREFIX eli: <https://w3id.org/eli-kg/ns#>
        SELECT ?h ?shape WHERE { GRAPH <https://w3id.org/eli-kg/graph/scene> {
          ?o eli:heightMetres ?h ; eli:solidShape ?shape ; eli:footprintLength ?l } } ORDER BY ?h""").rows
    assert [float(r["h"]) for r in rows] == pytest.approx([0.065, 0.07, 0.11], abs=0.005)  # aspirin, tums, tylenol
    assert sorted(str(r["shape"]) for r in rows) == ["box", "cylinder", "cylinder"]


def test_an_obstacle_id_of_the_planner_names_its_scene_object(memory) -> None:
    from rdflib import Literal

    from eli_kg.dialog.record import TurnRecord
    from eli_kg.embodiment import ActionRecord
    from eli_kg.embodiment import obstacles_of
    from eli_kg.scene_bridge import SceneBridge

    with World(load_scene("fig19", SCENES_DIR)) as world:
        percept = seen(world)
    snapshot = SceneBridge(memory).publish(percept, [], Literal("2026-01-01T00:00:00"))
    for obstacle in obstacles_of(percept):
        iri = snapshot.object_seen_as(obstacle.id)
        assert snapshot.objects[iri].detected.solid.centre == (obstacle.x, obstacle.y)
    assert snapshot.object_seen_as("table") is None
    record = ActionRecord("GrabCycle", None, None, "refused", reason="blocked", blocking="seen:1", disturbed=("tums",))
    line = TurnRecord("u", "u", {}, "", (record,)).to_json()
    assert '"disturbed": ["tums"]' in line and '"blocking": "seen:1"' in line
