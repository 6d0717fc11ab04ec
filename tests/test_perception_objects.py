"""Objects from the table mask (Fig. 5): holes, pixel counts, boxes, axis, base point."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from perception.config import PerceptionConfig
from perception.pipeline import perceive
from perception.types import BBox

TAN = (190, 140, 90)
EXACT = PerceptionConfig(smoothing_px=1, shrink_px=0)  # no morphology: exact pixel answers


def table(height: int = 240, width: int = 320) -> np.ndarray:
    image = np.zeros((height, width, 3), np.uint8)
    image[:] = TAN
    return image


def test_a_square_on_the_table_is_one_object_with_its_exact_pixels_box_and_centroid():
    image = table()
    image[100:140, 60:90] = (30, 60, 220)
    percept = perceive(image, config=EXACT)
    assert len(percept.objects) == 1
    obj = percept.objects[0]
    assert obj.pixels == 40 * 30
    assert obj.bbox == BBox(60, 100, 90, 140)
    assert obj.centroid_px == pytest.approx((74.5, 119.5))
    assert percept.table_pixels == 240 * 320 - 1200


def test_objects_touching_the_image_border_or_smaller_than_the_minimum_are_not_objects():
    image = table()
    image[0:30, 100:130] = (30, 60, 220)  # cut by the image edge: not a hole in the table
    image[200:204, 200:204] = (30, 60, 220)  # 16 pixels: a speck
    image[100:120, 200:220] = (30, 200, 60)
    percept = perceive(image, config=PerceptionConfig(smoothing_px=1, min_object_pixels=40))
    assert [o.bbox for o in percept.objects] == [BBox(200, 100, 220, 120)]


def test_a_table_coloured_patch_inside_an_object_belongs_to_the_object():
    image = table()
    image[80:120, 80:120] = (240, 240, 240)
    image[95:105, 95:105] = TAN  # a label the colour of the table
    (obj,) = perceive(image, config=EXACT).objects
    assert obj.pixels == 1600


def test_the_largest_table_area_is_used_and_what_lies_off_it_is_ignored():
    image = np.zeros((240, 320, 3), np.uint8)  # dark floor all round
    image[40:200, 40:280] = TAN
    image[100:130, 100:130] = (30, 60, 220)  # on the table
    image[5:25, 5:25] = (30, 200, 60)  # on the floor, off the table
    percept = perceive(image, config=EXACT)
    assert [o.bbox for o in percept.objects] == [BBox(100, 100, 130, 130)]


def test_smoothing_removes_jagged_edges_and_isolated_noise_pixels():
    image = table()
    cv2.circle(image, (160, 120), 25, (30, 60, 220), -1)
    rng = np.random.default_rng(1)
    for y, x in rng.integers(0, 240, (60, 2)):
        image[y, x % 320] = (30, 60, 220)  # single-pixel noise all over
    percept = perceive(image)
    assert len(percept.objects) == 1
    assert percept.objects[0].pixels == pytest.approx(math.pi * 25 ** 2, rel=0.05)


def test_objects_are_numbered_from_left_to_right():
    image = table()
    image[50:70, 250:270] = (30, 60, 220)
    image[150:170, 30:50] = (30, 200, 60)
    image[100:120, 140:160] = (220, 30, 30)
    xs = [o.bbox.x0 for o in perceive(image, config=EXACT).objects]
    assert xs == [30, 140, 250]
    assert [o.index for o in perceive(image, config=EXACT).objects] == [0, 1, 2]


@pytest.mark.parametrize("degrees", [0.0, 30.0, 75.0, 120.0])
def test_the_axis_of_least_inertia_follows_the_elongation(degrees):
    image = table()
    box = cv2.boxPoints(((160.0, 120.0), (90.0, 20.0), degrees)).astype(np.int32)
    cv2.fillPoly(image, [box], (30, 60, 220))
    (obj,) = perceive(image, config=EXACT).objects
    difference = (obj.axis_angle - math.radians(degrees)) % math.pi
    assert min(difference, math.pi - difference) < math.radians(2.0)
    assert obj.features.elongation == pytest.approx(4.5, rel=0.1)


def test_a_round_object_has_its_base_within_a_tenth_of_its_diameter_of_its_centre():
    # the width is taken over the near 30% of the blob, so a disc's base sits slightly
    # towards the nadir (the image centre by default), as a sphere's contact point does
    image = table()
    cv2.circle(image, (100, 80), 15, (30, 60, 220), -1)
    (obj,) = perceive(image, config=EXACT).objects
    assert math.dist(obj.base_px, (100.0, 80.0)) <= 3.0
    assert obj.base_px[0] > 100.0 and obj.base_px[1] > 80.0  # towards the centre (160, 120)


def test_a_tall_bottle_leaning_away_from_the_camera_has_its_base_at_the_near_end():
    # the footprint (radius 12 at row 200) and the top, magnified and displaced away from
    # the nadir (below the image, as with the paper's camera), joined by the sides
    image = table()
    colour = (30, 60, 220)
    cv2.circle(image, (160, 200), 12, colour, -1)
    cv2.circle(image, (160, 160), 14, colour, -1)
    cv2.fillPoly(image, [np.array([[148, 200], [172, 200], [174, 160], [146, 160]], np.int32)], colour)
    config = PerceptionConfig(smoothing_px=1, nadir_px=(160.0, 2000.0))
    (obj,) = perceive(image, config=config).objects
    assert obj.base_px == pytest.approx((160.0, 200.0), abs=1.5)
    assert obj.centroid_px[1] < 185  # the centroid is well up the bottle


def test_a_flat_sheet_lying_crosswise_has_its_base_at_its_centre():
    image = table()
    image[60:120, 60:240] = (245, 245, 245)
    config = PerceptionConfig(smoothing_px=1, nadir_px=(150.0, 230.0))
    (obj,) = perceive(image, config=config).objects
    assert obj.base_px == pytest.approx((149.5, 89.5), abs=1.0)


def test_the_table_position_is_the_base_point_through_the_homography():
    image = table()
    image[100:140, 60:100] = (30, 60, 220)
    homography = np.array([[0.002, 0.0, -0.32], [0.0, -0.002, 0.24], [0.0, 0.0, 1.0]])
    (obj,) = perceive(image, homography, config=EXACT).objects
    bx, by = obj.base_px
    assert obj.table_xy == pytest.approx((0.002 * bx - 0.32, 0.24 - 0.002 * by))
    assert obj.width_m == pytest.approx(0.08, abs=0.004)
    assert obj.features.size == pytest.approx(8.0, abs=0.1)  # sqrt of 64 cm^2


def test_the_approach_angle_points_along_the_axis_towards_the_robot():
    image = table()
    box = cv2.boxPoints(((160.0, 120.0), (90.0, 20.0), 45.0)).astype(np.int32)  # down-right
    cv2.fillPoly(image, [box], (30, 60, 220))
    homography = np.array([[0.002, 0.0, -0.32], [0.0, -0.002, 0.24], [0.0, 0.0, 1.0]])
    (obj,) = perceive(image, homography, config=EXACT).objects
    # image down-right is table right and towards the user: the robot-side end is up-left
    assert obj.approach_angle == pytest.approx(math.radians(135.0), abs=math.radians(2.0))


def test_a_frame_of_the_wrong_shape_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="HxWx3 uint8"):
        perceive(np.zeros((10, 10), np.uint8))
    with pytest.raises(ValueError, match="does not match"):
        perceive(table(), depth=np.zeros((5, 5), np.float32))
    with pytest.raises(ValueError, match="finite 3x3"):
        perceive(table(), homography=np.eye(2))
    with pytest.raises(ValueError, match="table_source"):
        PerceptionConfig(table_source="sonar")


def test_an_empty_table_and_a_black_frame_have_no_objects():
    assert perceive(table()).objects == ()
    assert perceive(np.zeros((60, 80, 3), np.uint8)).objects == ()


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2 ** 32 - 1), st.integers(1, 12))
def test_any_frame_gives_objects_inside_the_frame_with_a_colour_for_each(seed, blobs):
    rng = np.random.default_rng(seed)
    image = table(96, 128)
    for _ in range(blobs):
        x, y = (int(v) for v in rng.integers(0, 120, 2))
        w, h = (int(v) for v in rng.integers(1, 30, 2))
        image[y % 96:y % 96 + h, x:x + w] = rng.integers(0, 256, 3)
    image = np.clip(image.astype(np.int16) + rng.integers(-20, 21, image.shape), 0, 255).astype(np.uint8)
    percept = perceive(image, np.diag([0.002, 0.002, 1.0]))
    for obj in percept.objects:
        assert obj.pixels >= PerceptionConfig().min_object_pixels
        assert 0 <= obj.bbox.x0 < obj.bbox.x1 <= 128 and 0 <= obj.bbox.y0 < obj.bbox.y1 <= 96
        assert obj.bbox.width * obj.bbox.height >= obj.pixels
        assert sum(obj.colors.fractions) == pytest.approx(1.0)
        assert obj.table_xy is not None and all(math.isfinite(v) for v in obj.table_xy)
