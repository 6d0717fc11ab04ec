"""Every shipped scene, rendered by the simulated camera: each object found once, in place,
with the right colour words; and the simulated user's pointing selects the intended object."""

from __future__ import annotations

import math

import pytest

from actuation.scene import COLOR_WORDS, available_scenes, load_scene
from actuation.world import World
from eli_kg.bench.perception import grid_scene
from eli_kg.look_cli import camera_homography, match_ids
from eli_kg.paths import SCENES_DIR
from perception.config import PerceptionConfig
from perception.gesture import GestureTracker, nearest_object
from perception.pipeline import perceive

WORD_OF = {rgb: word for word, rgb in COLOR_WORDS.items()}
POSITION_TOLERANCE = 0.015  # metres
FLAT = 0.002  # metres: thinner than this does not protrude from the depth plane


def expected_description(spec) -> str:
    body = WORD_OF[spec.color]
    return body if spec.cap is None else f"{body} with a little {WORD_OF[spec.cap]}"


@pytest.fixture(scope="module")
def rendered():
    """scene name -> (scene, frame, homography, true positions)."""
    frames = {}
    for name in available_scenes(SCENES_DIR):
        scene = load_scene(name, SCENES_DIR)
        with World(scene) as world:
            frames[name] = (scene, world.render(), camera_homography(world.camera), world.positions())
    return frames


def test_there_are_shipped_scenes_to_check(rendered):
    assert {"fig14", "fig16", "fig19", "fig20"} <= set(rendered)


@pytest.mark.parametrize("name", available_scenes(SCENES_DIR))
def test_every_object_is_found_exactly_once_in_place_with_the_right_colour_words(rendered, name):
    scene, frame, homography, truth = rendered[name]
    percept = perceive(frame.rgb, homography)
    ids = match_ids(percept.objects, truth, radius=POSITION_TOLERANCE)
    assert sorted(i for i in ids if i) == sorted(spec.id for spec in scene.objects)
    assert None not in ids  # nothing spurious, nothing out of place
    for obj, scene_id in zip(percept.objects, ids):
        spec = scene.get(scene_id)
        assert obj.colors.dominant == WORD_OF[spec.color], scene_id
        assert obj.colors.description == expected_description(spec), scene_id


@pytest.mark.parametrize("name", available_scenes(SCENES_DIR))
def test_the_depth_plane_finds_every_object_that_stands_up_from_the_table(rendered, name):
    scene, frame, homography, truth = rendered[name]
    percept = perceive(frame.rgb, homography, frame.depth, PerceptionConfig(table_source="depth"))
    ids = match_ids(percept.objects, truth, radius=POSITION_TOLERANCE)
    assert sorted(i for i in ids if i) == sorted(s.id for s in scene.objects if s.size[2] > FLAT)
    assert None not in ids


def test_twenty_objects_on_the_table_are_twenty_detections():
    scene = grid_scene(20)
    with World(scene) as world:
        frame = world.render()
        homography = camera_homography(world.camera)
        truth = world.positions()
    ids = match_ids(perceive(frame.rgb, homography).objects, truth, radius=POSITION_TOLERANCE)
    assert sorted(ids) == sorted(s.id for s in scene.objects)


def test_the_white_bottle_with_a_red_top_is_selected_by_red(rendered):
    scene, frame, homography, truth = rendered["fig16"]
    percept = perceive(frame.rgb, homography)
    ids = match_ids(percept.objects, truth)
    from perception.color import matches_color

    red = [i for obj, i in zip(percept.objects, ids) if matches_color(obj.colors, "red")]
    assert red == ["tylenol"]


FRAME_STEPS = 60  # physics steps (1/240 s) between camera frames: 4 frames a second


@pytest.mark.parametrize("name, targets", [
    ("fig16", ("aspirin", "advil_1", "advil_2", "tylenol")),
    ("fig14", ("white_bottle", "white_box")),
])
def test_the_simulated_user_pointing_at_an_object_selects_that_object(name, targets):
    with World(load_scene(name, SCENES_DIR)) as world:
        background = world.render().rgb
        percept = perceive(background, camera_homography(world.camera))
        ids = match_ids(percept.objects, world.positions())
        chosen = {}
        for target in targets:
            tracker = GestureTracker()
            tracker.snapshot(background)
            world.hand.start_point(target)
            click = None
            while world.hand.busy and click is None:
                world.step(FRAME_STEPS)
                click = tracker.update(world.render().rgb)
            while world.hand.busy:
                world.step(4 * FRAME_STEPS)
            obj = nearest_object(click, percept.objects) if click else None
            chosen[target] = ids[percept.objects.index(obj)] if obj else None
    assert chosen == {t: t for t in chosen}


def test_the_robot_arm_reaching_into_view_from_its_side_is_not_an_object():
    from actuation.pose import HandPose

    with World(load_scene("fig16", SCENES_DIR)) as world:
        world.arm.swing_hand_to(HandPose(0.05, 0.15, 0.20, -math.pi / 2, math.pi / 2))
        for _ in range(200):
            world.step(4)
            world.arm.tick()
        frame = world.render()
        percept = perceive(frame.rgb, camera_homography(world.camera))
        ids = match_ids(percept.objects, world.positions(), radius=POSITION_TOLERANCE)
        assert world.arm.hand_pose().y == pytest.approx(0.15, abs=0.02)  # the arm really is in view
    assert sorted(ids) == ["advil_1", "advil_2", "aspirin", "tylenol"]
