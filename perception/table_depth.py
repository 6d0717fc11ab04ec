"""The table model from depth (Fig. 4): strip lines combined into one plane.

The image is cut into vertical strips; in each a robust line is fitted to inverse depth
against row (a plane is exactly linear in inverse depth over the image). Strips whose
slopes agree are combined into one plane; table pixels lie within a tolerance of it and
objects are what protrudes towards the camera.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import cv2
import numpy as np

from perception.config import PerceptionConfig
from perception.types import DepthTableModel

_ROW_STEP = 4


@dataclass(frozen=True)
class StripLine:
    """Inverse depth = slope * row + intercept within one strip centred on column `x`."""

    x: float
    slope: float
    intercept: float


def strip_lines(depth: np.ndarray, strips: int) -> tuple[StripLine, ...]:
    """One robust line per vertical strip, fitted to the strip's row medians of 1/depth."""
    h, w = depth.shape
    valid = np.isfinite(depth) & (depth > 0)
    inverse = np.where(valid, 1.0 / np.where(valid, depth, 1.0), np.nan)[::_ROW_STEP]
    rows = np.arange(0, h, _ROW_STEP, dtype=np.float64)
    lines = []
    edges = np.linspace(0, w, strips + 1).astype(int)
    for left, right in zip(edges[:-1], edges[1:]):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # rows with no valid depth at all
            profile = np.nanmedian(inverse[:, left:right], axis=1)
        keep = np.isfinite(profile)
        line = _robust_line(rows[keep], profile[keep])
        if line is not None:
            lines.append(StripLine(x=(left + right - 1) / 2.0, slope=line[0], intercept=line[1]))
    return tuple(lines)


def _robust_line(x: np.ndarray, y: np.ndarray) -> tuple[float, float] | None:
    keep = np.ones(len(x), bool)
    for _ in range(3):
        if keep.sum() < 4:
            return None
        slope, intercept = np.polyfit(x[keep], y[keep], 1)
        residual = np.abs(y - (slope * x + intercept))
        spread = np.median(residual[keep]) * 3.0 + 1e-9
        keep = residual <= spread
    return float(slope), float(intercept)


def fit_table_plane(depth: np.ndarray, config: PerceptionConfig) -> DepthTableModel:
    """Combine the compatible strip lines into one plane 1/d = a*x + b*y + c."""
    lines = strip_lines(depth, config.depth_strips)
    if len(lines) < 2:
        raise ValueError("the depth image has too few valid pixels to find the table")
    slopes = np.array([line.slope for line in lines])
    scale = np.median(np.abs([line.intercept for line in lines])) / depth.shape[0]
    typical = np.median(slopes)
    compatible = np.abs(slopes - typical) <= config.depth_line_tolerance * scale + 1e-12
    chosen = [line for line, ok in zip(lines, compatible) if ok]
    if len(chosen) < 2:
        chosen = list(lines)
    xs = np.array([line.x for line in chosen])
    a, c = np.polyfit(xs, np.array([line.intercept for line in chosen]), 1)
    b = float(np.median([line.slope for line in chosen]))
    return DepthTableModel(a=float(a), b=b, c=float(c), strips_used=len(chosen), tolerance_m=config.depth_tolerance_m)


def table_mask_from_depth(depth: np.ndarray, model: DepthTableModel) -> np.ndarray:
    """255 where the depth is within tolerance of the table plane (Fig. 4, right)."""
    h, w = depth.shape
    xs = np.arange(w, dtype=np.float32)[None, :]
    ys = np.arange(h, dtype=np.float32)[:, None]
    plane = np.float32(1.0) / (np.float32(model.a) * xs + np.float32(model.b) * ys + np.float32(model.c))
    gap = cv2.absdiff(np.nan_to_num(depth.astype(np.float32), nan=0.0, posinf=0.0), plane)
    return np.where(gap <= model.tolerance_m, 255, 0).astype(np.uint8)
