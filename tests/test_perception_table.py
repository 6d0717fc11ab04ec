"""The table model from colour (Figs. 2, 3) and from depth (Fig. 4), on synthetic images."""

from __future__ import annotations

import numpy as np
import pytest

from perception.config import PerceptionConfig
from perception.table_color import (
    boost,
    central_band,
    fit_table_color,
    opponent_images,
    peak_bounds,
    table_mask_from_color,
)
from perception.table_depth import fit_table_plane, table_mask_from_depth

TAN = (190, 140, 90)


def tan_table(height: int = 120, width: int = 160) -> np.ndarray:
    image = np.zeros((height, width, 3), np.uint8)
    image[:] = TAN
    return image


def test_boost_scales_each_pixel_until_its_largest_channel_is_255():
    image = np.array([[[100, 50, 20], [255, 0, 0], [51, 51, 0]]], np.uint8)
    boosted = boost(image)
    assert boosted[0, 0].tolist() == [255, 128, 51]
    assert boosted[0, 1].tolist() == [255, 0, 0]
    assert boosted[0, 2].tolist() == [255, 255, 0]


def test_boost_never_multiplies_by_more_than_the_limit():
    dark = np.array([[[20, 10, 4]]], np.uint8)
    assert boost(dark, max_boost=5.0)[0, 0].tolist() == [100, 50, 20]


def test_opponent_images_are_red_minus_green_and_yellow_minus_blue_of_the_boosted_image():
    image = np.array([[[100, 50, 20]]], np.uint8)
    opponent = opponent_images(image)
    factor = 255.0 / 100.0
    assert opponent.rg[0, 0] == pytest.approx(factor * (100 - 50), abs=1e-3)
    assert opponent.yb[0, 0] == pytest.approx(factor * (100 + 50 - 2 * 20), abs=1e-3)


def test_shading_does_not_change_the_opponent_values():
    bright = opponent_images(np.array([[[200, 140, 80]]], np.uint8))
    shaded = opponent_images(np.array([[[100, 70, 40]]], np.uint8))
    assert bright.rg[0, 0] == pytest.approx(shaded.rg[0, 0], abs=1e-3)
    assert bright.yb[0, 0] == pytest.approx(shaded.yb[0, 0], abs=1e-3)


def test_the_peak_bounds_are_where_the_histogram_falls_below_the_fraction():
    values = np.array([10.0] * 100 + [9.0] * 50 + [11.0] * 20 + [12.0] * 5 + [30.0] * 3, np.float32)
    bounds = peak_bounds(values, -50, 50, fraction=0.1, smoothing=1)
    assert (bounds.peak, bounds.low, bounds.high) == (10.0, 9.0, 11.0)


def test_the_histogram_uses_only_the_central_horizontal_third():
    assert central_band(480) == slice(160, 320)
    image = tan_table()
    image[:40] = (40, 60, 200)  # a blue wall above the table
    image[80:] = (90, 90, 90)  # a gray floor below it
    model = fit_table_color(opponent_images(image), PerceptionConfig())
    assert model.rg_low <= opponent_images(tan_table()).rg[0, 0] <= model.rg_high
    mask = table_mask_from_color(opponent_images(image), model)
    assert mask[40:80].all() and not mask[:40].any() and not mask[80:].any()


def test_table_pixels_must_be_inside_both_the_red_green_and_the_yellow_blue_bounds():
    image = tan_table()
    image[50:60, 20:30] = (40, 60, 200)  # blue: wrong R-G and Y-B
    image[50:60, 60:70] = (200, 150, 200)  # right R-G, wrong Y-B
    image[50:60, 100:110] = (200, 60, 100)  # wrong R-G, Y-B near the table's
    opponent = opponent_images(image)
    mask = table_mask_from_color(opponent, fit_table_color(opponent, PerceptionConfig()))
    assert not mask[50:60, 20:30].any()
    assert not mask[50:60, 60:70].any()
    assert not mask[50:60, 100:110].any()
    assert np.count_nonzero(mask) == image.shape[0] * image.shape[1] - 300


def plane_depth(height: int = 120, width: int = 160) -> np.ndarray:
    """Depth of a tilted plane: inverse depth linear in the pixel coordinates."""
    ys, xs = np.mgrid[0:height, 0:width].astype(np.float64)
    return (1.0 / (0.95 + 0.0004 * ys - 0.0001 * xs)).astype(np.float32)


def test_the_depth_plane_is_found_from_strip_lines():
    model = fit_table_plane(plane_depth(), PerceptionConfig(depth_strips=8))
    assert model.a == pytest.approx(-0.0001, abs=2e-6)
    assert model.b == pytest.approx(0.0004, abs=2e-6)
    assert model.c == pytest.approx(0.95, abs=1e-3)
    assert model.strips_used == 8


def test_what_protrudes_from_the_depth_plane_is_not_table_and_unknown_depth_is_not_either():
    depth = plane_depth()
    depth[40:60, 40:70] -= 0.05  # a box 5 cm tall
    depth[90:95, 120:125] = 0.0  # depth could not be determined
    config = PerceptionConfig(depth_strips=8)
    mask = table_mask_from_depth(depth, fit_table_plane(depth, config))
    assert not mask[40:60, 40:70].any()
    assert not mask[90:95, 120:125].any()
    assert np.count_nonzero(mask) == 120 * 160 - 20 * 30 - 25


def test_a_depth_image_with_nothing_valid_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="too few valid pixels"):
        fit_table_plane(np.zeros((60, 80), np.float32), PerceptionConfig())
