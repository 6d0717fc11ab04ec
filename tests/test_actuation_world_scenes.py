"""Scene files and the simulated world's ground truth, as the rest of ELI sees them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actuation.camera import CameraSpec
from actuation.constants import IMAGE_HEIGHT, IMAGE_WIDTH, REACH_RADIUS
from actuation.scene import COLOR_WORDS, SceneError, SceneObjectSpec, available_scenes, load_scene, parse_object
from actuation.world import World, WorldError
from eli_kg.paths import SCENES_DIR

SHIPPED = ["calibration", "fig14", "fig14_one", "fig16", "fig19", "fig20"]


def test_the_scenes_the_figures_need_are_shipped() -> None:
    assert set(SHIPPED) <= set(available_scenes(SCENES_DIR))


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_scene_loads_with_objects_in_reach_and_apart(name: str) -> None:
    scene = load_scene(name, SCENES_DIR)
    assert scene.objects
    for spec in scene.objects:
        assert (spec.at[0] ** 2 + spec.at[1] ** 2) ** 0.5 <= REACH_RADIUS
    for a in scene.objects:
        for b in scene.objects:
            if a.id < b.id:
                gap = ((a.at[0] - b.at[0]) ** 2 + (a.at[1] - b.at[1]) ** 2) ** 0.5 - (max(a.size[:2]) + max(b.size[:2])) / 2
                assert gap >= 0.04, (a.id, b.id)


def test_fig14_has_two_white_objects_a_blue_one_leftmost_and_a_lettuce_too_wide_to_grasp() -> None:
    scene = load_scene("fig14", SCENES_DIR)
    assert len(scene.objects) == 4 and len(load_scene("fig14_one", SCENES_DIR).objects) == 1
    white = [s for s in scene.objects if s.color == COLOR_WORDS["white"]]
    assert len(white) == 2
    leftmost = min(scene.objects, key=lambda s: s.at[0])
    assert leftmost.color == COLOR_WORDS["blue"]
    lettuce = scene.get("lettuce")
    assert lettuce.color == COLOR_WORDS["green"] and lettuce.width > 0.08


def test_tylenol_is_a_white_bottle_with_a_red_top_and_the_tums_are_on_the_right() -> None:
    for name in ("fig16", "fig19", "fig20"):
        tylenol = load_scene(name, SCENES_DIR).get("tylenol")
        assert tylenol.shape == "cylinder" and tylenol.color == COLOR_WORDS["white"] and tylenol.cap == COLOR_WORDS["red"]
    fig19 = load_scene("fig19", SCENES_DIR)
    assert max(fig19.objects, key=lambda s: s.at[0]).id == "tums"
    fig16 = load_scene("fig16", SCENES_DIR)
    assert min(fig16.objects, key=lambda s: s.at[0]).id == "aspirin"
    advils = [s for s in fig16.objects if s.id.startswith("advil")]
    assert len(advils) == 2 and advils[0].color == advils[1].color and advils[0].size == advils[1].size


@pytest.mark.parametrize(
    "body, words",
    [
        ('name = "x"\n[[object]]\nid = "a"\nshape = "cube"\nsize = [0.1, 0.1, 0.1]\ncolor = "red"\nat = [0, 0]\n', "shape"),
        ('name = "x"\n[[object]]\nid = "a"\nshape = "box"\nsize = [0.1, 0.1]\ncolor = "red"\nat = [0, 0]\n', "size"),
        ('name = "x"\n[[object]]\nid = "a"\nshape = "box"\nsize = [0.1, 0.1, 0.1]\ncolor = "mauve"\nat = [0, 0]\n', "colour"),
        ('name = "x"\n[[object]]\nid = "a"\nshape = "box"\nsize = [0.1, 0.1, 0.1]\ncolor = [2, 0, 0]\nat = [0, 0]\n', "colour"),
        ('name = "x"\n[[object]]\nshape = "box"\nsize = [0.1, 0.1, 0.1]\ncolor = "red"\nat = [0, 0]\n', "id"),
        ('name = "x"\n[[object]]\nid = "a"\nshape = "box"\nsize = [0.1, 0.1, 0.1]\ncolor = "red"\nat = [0, 0]\nweight = 3\n', "unknown"),
        ('name = "x"\n' + '[[object]]\nid = "a"\nshape = "box"\nsize = [0.1, 0.1, 0.1]\ncolor = "red"\nat = [0, 0]\n' * 2, "duplicate"),
        ("name = [\n", "x.toml"),
    ],
)
def test_a_bad_scene_file_gets_a_message_naming_the_file_and_the_fault(tmp_path: Path, body: str, words: str) -> None:
    path = tmp_path / "x.toml"
    path.write_text(body)
    with pytest.raises(SceneError) as err:
        load_scene(path, SCENES_DIR)
    assert words in str(err.value) and "x.toml" in str(err.value)


def test_an_unknown_scene_name_lists_the_shipped_ones() -> None:
    with pytest.raises(SceneError, match="fig14"):
        load_scene("no_such_scene", SCENES_DIR)


@pytest.fixture(scope="module")
def world() -> World:
    w = World(load_scene("fig14", SCENES_DIR))
    yield w
    w.close()


def test_the_camera_gives_a_640x480_colour_image_and_depth_in_metres(world: World) -> None:
    frame = world.render()
    assert frame.rgb.shape == (IMAGE_HEIGHT, IMAGE_WIDTH, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.shape == (IMAGE_HEIGHT, IMAGE_WIDTH) and frame.depth.dtype == np.float32
    centre = frame.depth[IMAGE_HEIGHT // 2, IMAGE_WIDTH // 2]
    assert 0.9 < centre < 1.2  # the table top is about a metre below the camera


def test_the_table_is_tan_and_the_left_object_is_on_the_left_of_the_image(world: World) -> None:
    frame = world.render()
    camera: CameraSpec = world.camera
    column, row = camera.project((0.0, -0.25, 0.0))  # bare table, towards the user
    r, g, b = (int(v) for v in frame.rgb[int(row), int(column)])
    assert r > g > b and r - b > 60  # tan: not white, not gray, not green
    blue = world.pose("blue_block")
    column, row = camera.project((blue.x, blue.y, 0.07))
    r, g, b = (int(v) for v in frame.rgb[int(row), int(column)])
    assert b > r + 60 and column < IMAGE_WIDTH / 2
    near_column, near_row = camera.project((0.0, -0.2, 0.0))
    far_column, far_row = camera.project((0.0, 0.2, 0.0))
    assert near_row > far_row  # the user is at the bottom of the image


def test_ground_truth_knows_what_is_where_and_nothing_is_lifted(world: World) -> None:
    positions = world.positions()
    assert set(positions) == {"blue_block", "white_bottle", "white_box", "lettuce"}
    for object_id, (x, y, _z) in positions.items():
        assert world.object_at(x, y) == object_id
        assert not world.lifted(object_id)
    assert world.object_at(0.0, -0.3) is None
    assert world.object_in_gripper() is None and world.object_touched_by_hand() is None


def test_objects_can_be_added_moved_and_removed_by_id() -> None:
    with World(load_scene("fig14_one", SCENES_DIR)) as world:
        world.add_object(SceneObjectSpec("cup", "cylinder", (0.05, 0.05, 0.08), COLOR_WORDS["yellow"], (0.1, -0.1)))
        world.step(60)
        assert world.object_at(0.1, -0.1) == "cup"
        world.move_object("cup", -0.15, -0.1)
        world.step(60)
        assert world.object_at(-0.15, -0.1) == "cup" and world.object_at(0.1, -0.1) is None
        world.remove_object("cup")
        assert "cup" not in world.positions()
        with pytest.raises(WorldError, match="no object 'cup'"):
            world.move_object("cup", 0, 0)
        with pytest.raises(WorldError, match="not on the table"):
            world.move_object("white_bottle", 3.0, 0.0)
        with pytest.raises(WorldError, match="already"):
            world.add_object(world.spec("white_bottle"))


def test_each_world_has_its_own_physics_client() -> None:
    with World(load_scene("fig14_one", SCENES_DIR)) as a, World(load_scene("fig14_one", SCENES_DIR)) as b:
        assert a.client_id != b.client_id
        a.move_object("white_bottle", 0.1, 0.1)
        assert b.pose("white_bottle").x == pytest.approx(-0.06, abs=0.01)


_values = st.one_of(
    st.integers(-3, 3), st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=6), st.booleans(),
    st.lists(st.one_of(st.floats(-1, 1), st.integers(-1, 1), st.text(max_size=2)), max_size=4),
)


@settings(max_examples=150, deadline=None)
@given(st.dictionaries(st.sampled_from(["id", "shape", "size", "color", "at", "cap", "yaw", "mass", "extra"]), _values))
def test_any_object_table_either_parses_or_gets_a_scene_error(table: dict[str, object]) -> None:
    try:
        spec = parse_object(table, "test.toml object 1")
    except SceneError as err:
        assert "test.toml" in str(err)
    else:
        assert spec.shape in ("box", "cylinder", "sphere") and min(spec.size) > 0
