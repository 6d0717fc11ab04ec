"""The table model from colour (Figs. 2, 3): boost, opponent images, histogram peaks.

Each pixel is multiplied by one factor (at most `max_boost`) so its largest channel
reaches 255; this keeps hue and removes shading. The opponent images R-G and Y-B
(Y-B = R+G-2B) are histogrammed over the central horizontal third; the table colour is
the peak of each and its bounds where the histogram falls to a fraction of the peak.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from perception.config import PerceptionConfig
from perception.types import ColorTableModel


@dataclass(frozen=True)
class OpponentImages:
    """Boosted opponent colour images, float32, same size as the frame."""

    rg: np.ndarray
    yb: np.ndarray


def boost(rgb: np.ndarray, max_boost: float = 5.0) -> np.ndarray:
    """Colourfulness boost of Fig. 2: scale each pixel so its largest channel is 255."""
    r, g, b = cv2.split(rgb)
    factor = _boost_factor(r, g, b, max_boost)
    out: np.ndarray = rgb.astype(np.float32) * factor[:, :, None]
    boosted: np.ndarray = np.clip(out + 0.5, 0, 255).astype(np.uint8)
    return boosted


def opponent_images(rgb: np.ndarray, max_boost: float = 5.0) -> OpponentImages:
    """R-G and Y-B = R+G-2B of the boosted image (computed without building it)."""
    r, g, b = cv2.split(rgb)
    factor = _boost_factor(r, g, b, max_boost)
    # integer differences first, one float image each: fewer large fresh buffers per frame
    rg = cv2.multiply(cv2.subtract(r, g, dtype=cv2.CV_16S), factor, dtype=cv2.CV_32F)
    yellow_minus_blue = cv2.subtract(cv2.add(r, g, dtype=cv2.CV_16S), cv2.add(b, b, dtype=cv2.CV_16S))
    yb = cv2.multiply(yellow_minus_blue, factor, dtype=cv2.CV_32F)
    return OpponentImages(rg=rg, yb=yb)


def _boost_factor(r: np.ndarray, g: np.ndarray, b: np.ndarray, max_boost: float) -> np.ndarray:
    """Per-pixel factor min(255 / largest channel, max_boost), float32, via a 256-entry table."""
    largest = cv2.max(cv2.max(r, g), b)
    table = np.minimum(255.0 / np.maximum(np.arange(256), 1e-3), max_boost).astype(np.float32)
    return cv2.LUT(largest, table.reshape(1, 256))


@dataclass(frozen=True)
class PeakBounds:
    """A histogram peak and where it falls to the set fraction on either side."""

    peak: float
    low: float
    high: float


def peak_bounds(values: np.ndarray, lowest: int, highest: int, fraction: float, smoothing: int) -> PeakBounds:
    """Peak of the unit-bin histogram of float32 `values` over [lowest, highest] and its bounds."""
    bins = highest - lowest + 1
    hist = cv2.calcHist([np.ascontiguousarray(values, np.float32)], [0], None, [bins],
                        [lowest - 0.5, highest + 0.5]).ravel().astype(np.float64)
    if smoothing > 1:
        hist = np.convolve(hist, np.ones(smoothing) / smoothing, mode="same")
    top = int(np.argmax(hist))
    floor = hist[top] * fraction
    below = np.nonzero(hist[:top] < floor)[0]
    above = np.nonzero(hist[top + 1:] < floor)[0]
    low = int(below[-1]) + 1 if below.size else 0
    high = top + int(above[0]) if above.size else len(hist) - 1
    return PeakBounds(peak=float(top + lowest), low=float(low + lowest), high=float(high + lowest))


def central_band(height: int) -> slice:
    """Rows of the central horizontal third, where the bulk of the table is."""
    return slice(height // 3, height - height // 3)


def fit_table_color(opponent: OpponentImages, config: PerceptionConfig) -> ColorTableModel:
    """Table colour model from the histograms of the central third (Fig. 3, left)."""
    band = central_band(opponent.rg.shape[0])
    # every other row and column of the band: the same histogram shape at a quarter the work
    rg = peak_bounds(opponent.rg[band][::2, ::2], -255, 255, config.peak_fraction, config.histogram_smoothing)
    yb = peak_bounds(opponent.yb[band][::2, ::2], -510, 510, config.peak_fraction, config.histogram_smoothing)
    m = config.bound_margin
    return ColorTableModel(
        rg_peak=rg.peak, rg_low=rg.low - m, rg_high=rg.high + m,
        yb_peak=yb.peak, yb_low=yb.low - m, yb_high=yb.high + m,
    )


def table_mask_from_color(opponent: OpponentImages, model: ColorTableModel) -> np.ndarray:
    """Binary image, 255 where a pixel is inside both the R-G and Y-B bounds (Fig. 3, right)."""
    rg_in = cv2.inRange(opponent.rg, model.rg_low, model.rg_high)
    yb_in = cv2.inRange(opponent.yb, model.yb_low, model.yb_high)
    return cv2.bitwise_and(rg_in, yb_in)
