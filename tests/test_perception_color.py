"""Object colour (Fig. 6): the 9 HSI classes, the histogram, the description rule."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from perception.color import classify_pixels, describe, histogram_of, matches_color, object_colors
from perception.config import PerceptionConfig
from perception.pipeline import perceive
from perception.types import COLOR_CLASSES, ColorHistogram

CONFIG = PerceptionConfig()

CANONICAL = {
    "red": (200, 20, 20),
    "orange": (230, 120, 10),
    "yellow": (220, 210, 20),
    "green": (30, 170, 40),
    "blue": (25, 60, 220),
    "violet": (140, 40, 200),
    "black": (15, 15, 20),
    "gray": (120, 120, 125),
    "white": (240, 240, 240),
}


def fractions(**shares: float) -> tuple[float, ...]:
    return tuple(shares.get(name, 0.0) for name in COLOR_CLASSES)


@pytest.mark.parametrize("name", COLOR_CLASSES)
def test_each_canonical_colour_falls_in_its_own_class(name):
    pixel = np.array([CANONICAL[name]], np.uint8)
    assert COLOR_CLASSES[int(classify_pixels(pixel, CONFIG)[0])] == name


def test_very_bright_is_white_very_dark_is_black_and_unsaturated_is_gray_whatever_the_hue():
    pixels = np.array([[250, 235, 235], [30, 10, 10], [130, 120, 118]], np.uint8)
    assert [COLOR_CLASSES[int(c)] for c in classify_pixels(pixels, CONFIG)] == ["white", "black", "gray"]


def test_the_histogram_gives_the_fraction_of_pixels_in_each_class():
    pixels = np.array([CANONICAL["red"]] * 8 + [CANONICAL["black"]] * 2, np.uint8)
    colors = histogram_of(pixels, CONFIG)
    assert colors.share("red") == pytest.approx(0.8)
    assert colors.share("black") == pytest.approx(0.2)
    assert sum(colors.fractions) == pytest.approx(1.0)
    assert colors.dominant == "red"


def test_one_colour_is_named_when_its_bin_is_twice_any_other():
    assert describe(fractions(red=0.8, black=0.2)) == "red"
    assert describe(fractions(blue=0.5, yellow=0.25, red=0.25)) == "blue"


def test_otherwise_colours_above_30_percent_of_the_dominant_are_added():
    assert describe(fractions(white=0.55, red=0.35, gray=0.1)) == "white with a little red"
    assert describe(fractions(blue=0.4, yellow=0.35, red=0.25)) == "blue with a little yellow and red"
    assert describe(fractions(white=0.5, red=0.26, gray=0.14, black=0.1)) == "white with a little red"


def test_the_red_one_can_select_a_white_bottle_with_a_red_top():
    bottle = ColorHistogram(fractions=fractions(white=0.7, red=0.25, gray=0.05), description="")
    assert matches_color(bottle, "red")
    assert matches_color(bottle, "white")
    assert not matches_color(bottle, "gray")
    assert not matches_color(bottle, "blue")


def test_an_unknown_colour_word_is_refused_with_the_list_of_known_ones():
    colors = ColorHistogram(fractions=fractions(white=1.0), description="white")
    with pytest.raises(ValueError, match="red, orange, yellow"):
        matches_color(colors, "mauve")
    with pytest.raises(ValueError, match="unknown colour"):
        colors.share("mauve")


def test_the_border_of_the_mask_is_shrunk_away_before_counting():
    crop = np.zeros((20, 20, 3), np.uint8)
    crop[:] = CANONICAL["white"]
    crop[0, :] = crop[-1, :] = crop[:, 0] = crop[:, -1] = CANONICAL["black"]  # a dark rim
    mask = np.full((20, 20), 255, np.uint8)
    assert object_colors(crop, mask, PerceptionConfig(shrink_px=1)).description == "white"
    assert object_colors(crop, mask, PerceptionConfig(shrink_px=0)).share("black") > 0.15


def test_a_white_bottle_with_a_red_top_is_white_with_a_little_red():
    image = np.zeros((200, 200, 3), np.uint8)
    image[:] = (190, 140, 90)
    cv2.circle(image, (100, 100), 30, CANONICAL["white"], -1)
    cv2.circle(image, (100, 100), 18, CANONICAL["red"], -1)
    (obj,) = perceive(image).objects
    assert obj.colors.description == "white with a little red"
    assert obj.colors.dominant == "white"


@given(st.lists(st.integers(min_value=0, max_value=50), min_size=9, max_size=9).filter(lambda c: sum(c) > 0))
def test_the_description_always_starts_with_the_dominant_colour_and_names_only_big_bins(counts):
    total = sum(counts)
    shares = tuple(c / total for c in counts)
    text = describe(shares)
    top = max(shares)
    named = text.replace(" with a little ", " and ").split(" and ")
    assert shares[COLOR_CLASSES.index(named[0])] == top
    assert len(set(named)) == len(named)
    for name in named[1:]:
        assert shares[COLOR_CLASSES.index(name)] > 0.3 * top
    if len(named) == 1:
        assert all(top >= 2 * s for i, s in enumerate(shares) if i != COLOR_CLASSES.index(named[0]))


@given(st.lists(st.tuples(st.integers(0, 255), st.integers(0, 255), st.integers(0, 255)), min_size=1, max_size=50))
def test_every_pixel_gets_exactly_one_of_the_nine_classes(pixels):
    classes = classify_pixels(np.array(pixels, np.uint8), CONFIG)
    assert classes.shape == (len(pixels),)
    assert ((classes >= 0) & (classes < len(COLOR_CLASSES))).all()
