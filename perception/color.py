"""Object colour (Fig. 6): 9 semantic classes through HSI, their histogram and a phrase.

Very bright pixels are white, very dark ones black, low-saturation ones gray, the rest
split by hue. One colour is named when its bin is at least twice every other; otherwise
the colours above 30% of the dominant bin are added ("white with a little red").
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import cv2
import numpy as np

from perception.config import MINOR_COLOR_SHARE, PerceptionConfig
from perception.types import COLOR_CLASSES, ColorHistogram

_WHITE = COLOR_CLASSES.index("white")
_BLACK = COLOR_CLASSES.index("black")
_GRAY = COLOR_CLASSES.index("gray")


def classify_pixels(pixels: np.ndarray, config: PerceptionConfig) -> np.ndarray:
    """Colour class index (into COLOR_CLASSES) of each RGB pixel of an (N, 3) uint8 array."""
    r, g, b = np.ascontiguousarray(pixels.T, dtype=np.float32)
    intensity = (r + g + b) * np.float32(1.0 / 3.0)
    lowest = np.minimum(np.minimum(r, g), b)
    # HSI saturation 1 - min/I below the gray limit, written without a division
    unsaturated = lowest > np.float32(1.0 - config.gray_saturation) * intensity
    hue = np.arctan2(np.float32(math.sqrt(3.0)) * (g - b), 2.0 * r - g - b)  # -pi..pi
    hue[hue < 0] += np.float32(2.0 * math.pi)
    ends = np.radians(np.array([band.end for band in config.hue_bands], np.float64)).astype(np.float32)
    band_classes = [COLOR_CLASSES.index(band.name) for band in config.hue_bands]
    names = np.array(band_classes + band_classes[-1:], np.int64)  # a hue rounded up to 360 stays in the last band
    classes: np.ndarray = names[np.searchsorted(ends, hue, side="right")]
    classes[unsaturated] = _GRAY
    classes[intensity >= config.white_intensity] = _WHITE
    classes[intensity < config.black_intensity] = _BLACK
    return classes


def shrink(crop_mask: np.ndarray, size_px: int) -> np.ndarray:
    """Erode an object's mask so border pixels, mixed with the table, are left out."""
    if size_px < 1:
        return crop_mask
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * size_px + 1, 2 * size_px + 1))
    eroded = cv2.erode(crop_mask, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=0)
    return eroded if np.count_nonzero(eroded) else crop_mask


def histogram_of(pixels: np.ndarray, config: PerceptionConfig) -> ColorHistogram:
    """Class fractions and description of the RGB pixels of one object."""
    if len(pixels) == 0:
        raise ValueError("an object needs at least one pixel to have a colour")
    counts = np.bincount(classify_pixels(pixels, config), minlength=len(COLOR_CLASSES))
    fractions = tuple(float(c) for c in counts / counts.sum())
    return ColorHistogram(fractions=fractions, description=describe(fractions, config))


def object_colors(rgb_crop: np.ndarray, crop_mask: np.ndarray, config: PerceptionConfig) -> ColorHistogram:
    """Colour histogram of one object from its image crop and (unshrunk) mask."""
    return objects_colors([rgb_crop], [crop_mask], config)[0]


def objects_colors(rgb_crops: Sequence[np.ndarray], crop_masks: Sequence[np.ndarray],
                   config: PerceptionConfig) -> list[ColorHistogram]:
    """Colour histograms of many objects at once (one classification pass for speed)."""
    if not rgb_crops:
        return []
    chunks = [crop[shrink(mask, config.shrink_px) > 0] for crop, mask in zip(rgb_crops, crop_masks)]
    if any(len(chunk) == 0 for chunk in chunks):
        raise ValueError("an object needs at least one pixel to have a colour")
    owner = np.repeat(np.arange(len(chunks)), [len(chunk) for chunk in chunks])
    classes = classify_pixels(np.concatenate(chunks), config)
    n = len(COLOR_CLASSES)
    counts = np.bincount(owner * n + classes, minlength=n * len(chunks)).reshape(len(chunks), n)
    result = []
    for row in counts:
        fractions = tuple(float(c) for c in row / row.sum())
        result.append(ColorHistogram(fractions=fractions, description=describe(fractions, config)))
    return result


def describe(fractions: tuple[float, ...], config: PerceptionConfig = PerceptionConfig()) -> str:
    """The paper's rule: one colour if twice any other, else add those above 30% of it."""
    order = sorted(range(len(COLOR_CLASSES)), key=lambda i: -fractions[i])
    top = fractions[order[0]]
    if all(top >= config.single_color_ratio * fractions[i] for i in order[1:]):
        return COLOR_CLASSES[order[0]]
    extra = [COLOR_CLASSES[i] for i in order[1:] if fractions[i] > config.extra_color_share * top]
    return f"{COLOR_CLASSES[order[0]]} with a little {' and '.join(extra)}"


def matches_color(colors: ColorHistogram, color: str, minor_share: float = MINOR_COLOR_SHARE) -> bool:
    """Whether `color` describes the object: its dominant colour, or a minor one (a red top)."""
    if color not in COLOR_CLASSES:
        raise ValueError(f"unknown colour {color!r}; expected one of {', '.join(COLOR_CLASSES)}")
    return colors.dominant == color or colors.share(color) >= minor_share
