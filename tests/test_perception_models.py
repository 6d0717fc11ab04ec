"""Visual models (section 3.2): distances, nearest-neighbour naming, new views; on renders."""

from __future__ import annotations

import math

import pytest

from actuation.scene import load_scene
from actuation.world import World
from eli_kg.look_cli import camera_homography, match_ids
from eli_kg.paths import SCENES_DIR
from perception.config import MAX_NAME_DIFFERENCE, MIN_NEW_VIEW_DIFFERENCE
from perception.models import features_of, is_new_view, model_distance, nearest_model
from perception.pipeline import perceive
from perception.types import COLOR_CLASSES, ColorHistogram, VisualFeatures


def colors(**shares: float) -> ColorHistogram:
    return ColorHistogram(fractions=tuple(shares.get(n, 0.0) for n in COLOR_CLASSES), description="")


WHITE_RED = features_of(5.5, 1.1, 0.8, colors(white=0.6, red=0.4))
ORANGE = features_of(4.2, 1.05, 0.8, colors(orange=0.7, white=0.3))


def test_a_view_is_at_distance_zero_from_itself_and_distance_is_symmetric():
    assert model_distance(WHITE_RED, WHITE_RED) == 0.0
    assert model_distance(WHITE_RED, ORANGE) == pytest.approx(model_distance(ORANGE, WHITE_RED))
    assert model_distance(WHITE_RED, ORANGE) > MAX_NAME_DIFFERENCE


def test_colour_size_and_shape_each_count_in_the_distance():
    base = features_of(5.0, 1.0, 0.8, colors(white=1.0))
    assert model_distance(base, features_of(5.0, 1.0, 0.8, colors(blue=1.0))) == pytest.approx(1.0)
    assert model_distance(base, features_of(10.0, 1.0, 0.8, colors(white=1.0))) == pytest.approx(math.log(2.0))
    assert model_distance(base, features_of(5.0, 1.0, 1.0, colors(white=1.0))) > 0.3  # a box, not a cylinder


def test_the_nearest_model_names_a_view_only_within_the_maximum_difference():
    models = {"tylenol": [WHITE_RED], "advil": [ORANGE]}
    near = features_of(5.3, 1.1, 0.8, colors(white=0.62, red=0.38))
    match = nearest_model(near, models, MAX_NAME_DIFFERENCE)
    assert match is not None and match.name == "tylenol"
    unknown = features_of(5.0, 1.0, 0.8, colors(green=1.0))
    assert nearest_model(unknown, models, MAX_NAME_DIFFERENCE) is None
    assert nearest_model(near, {}, MAX_NAME_DIFFERENCE) is None


def test_a_known_name_gets_another_model_only_for_a_view_far_from_its_old_ones():
    assert not is_new_view(WHITE_RED, [WHITE_RED], MIN_NEW_VIEW_DIFFERENCE)
    turned = features_of(5.5, 1.4, 0.8, colors(white=0.5, red=0.5))
    assert is_new_view(turned, [WHITE_RED], MIN_NEW_VIEW_DIFFERENCE)
    assert is_new_view(turned, [], MIN_NEW_VIEW_DIFFERENCE)


def test_impossible_features_are_refused():
    with pytest.raises(ValueError, match="impossible shape"):
        features_of(0.0, 1.0, 0.5, colors(white=1.0))
    with pytest.raises(ValueError, match="different kinds"):
        model_distance(WHITE_RED, VisualFeatures(1.0, 1.0, 0.5, colors=(1.0,)))


def views(world: World) -> dict[str, VisualFeatures]:
    """Scene id -> visual features of what the camera sees now."""
    percept = perceive(world.render().rgb, camera_homography(world.camera))
    ids = match_ids(percept.objects, world.positions())
    assert None not in ids and len(set(ids)) == len(ids)
    return {scene_id: obj.features for scene_id, obj in zip(ids, percept.objects)}


def move_and_turn(world: World) -> None:
    """Put every object somewhere else on the table, turned."""
    places = [(0.12, -0.10), (-0.12, -0.12), (0.02, 0.14), (-0.16, 0.10)]
    for (x, y), (k, object_id) in zip(places, enumerate(world.object_ids)):
        world.move_object(object_id, x, y, 0.7 + 1.1 * k)
    world.step(48)


@pytest.fixture(scope="module")
def taught() -> dict[str, list[VisualFeatures]]:
    """Models taught as in Figs. 16 and 19: aspirin, Advil (one of two), Tylenol, Tums."""
    with World(load_scene("fig16", SCENES_DIR)) as world:
        seen = views(world)
    with World(load_scene("fig19", SCENES_DIR)) as world:
        tums = views(world)["tums"]
    return {"aspirin": [seen["aspirin"]], "advil": [seen["advil_1"]], "tylenol": [seen["tylenol"]], "tums": [tums]}


def name_of(features: VisualFeatures, models: dict[str, list[VisualFeatures]]) -> str | None:
    match = nearest_model(features, models, MAX_NAME_DIFFERENCE)
    return match.name if match else None


EXPECTED = {"aspirin": "aspirin", "advil_1": "advil", "advil_2": "advil", "tylenol": "tylenol", "tums": "tums"}


@pytest.mark.parametrize("scene_name", ["fig16", "fig19"])
def test_taught_models_name_every_object_again_after_it_is_moved_and_turned(taught, scene_name):
    with World(load_scene(scene_name, SCENES_DIR)) as world:
        before = {i: name_of(f, taught) for i, f in views(world).items()}
        move_and_turn(world)
        after = {i: name_of(f, taught) for i, f in views(world).items()}
    assert before == {i: EXPECTED[i] for i in before}
    assert after == before


def test_the_two_advil_bottles_match_one_model_and_the_four_medicines_are_told_apart(taught):
    with World(load_scene("fig16", SCENES_DIR)) as world:
        seen = views(world)
    assert model_distance(seen["advil_1"], seen["advil_2"]) < MAX_NAME_DIFFERENCE
    names = list(taught)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            assert model_distance(taught[a][0], taught[b][0]) > 2 * MAX_NAME_DIFFERENCE, (a, b)


def test_an_object_with_no_model_is_not_given_a_name(taught):
    with World(load_scene("fig20", SCENES_DIR)) as world:
        seen = views(world)
    assert name_of(seen["blue_block"], taught) is None
    assert name_of(seen["red_block"], taught) is None
