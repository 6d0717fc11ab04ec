"""Objects from a table mask (Fig. 5): smoothing, the largest table area, its holes.

Each hole is a blob; its geometry is the pixel count, bounding box, centroid, axis of
least inertia, and the base point: half the characteristic width (the widest slice in
the lower part of the blob, measured across the axis) up from the lowest axial pixel.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from perception.config import PerceptionConfig
from perception.types import BBox


@dataclass(frozen=True)
class Blob:
    """One hole in the table area: its pixel count, bounding box and cropped mask (255 inside)."""

    pixels: int
    bbox: BBox
    mask: np.ndarray
    contour: np.ndarray


@dataclass(frozen=True)
class Blobs:
    """The objects found in one table mask and the size of the table area around them."""

    blobs: tuple[Blob, ...]
    table_pixels: int


@dataclass(frozen=True)
class BlobGeometry:
    """Shape measures of one blob, in pixels and image radians."""

    centroid: tuple[float, float]
    axis_angle: float
    axis: tuple[float, float]
    base: tuple[float, float]
    width_px: float
    elongation: float
    fill: float
    rect_axis: tuple[float, float] = (1.0, 0.0)  # one side of the smallest enclosing rectangle


def smooth(mask: np.ndarray, size_px: int) -> np.ndarray:
    """Remove jagged edges and specks: an opening then a closing with a disc."""
    if size_px < 2:
        return mask
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (size_px, size_px))
    opened = cv2.morphologyEx(mask, cv2.MORPH_OPEN, disc)
    return cv2.morphologyEx(opened, cv2.MORPH_CLOSE, disc)


def find_blobs(table_mask: np.ndarray, config: PerceptionConfig) -> Blobs:
    """The holes of the largest table component are the objects (Fig. 5, right).

    Connectivity comes from the contour hierarchy: outer contours are table components,
    their children the holes; anything touching the image border is not a hole.
    """
    mask = smooth(table_mask, config.smoothing_px)
    contours, hierarchy = cv2.findContours(mask, cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    if not contours:
        return Blobs(blobs=(), table_pixels=0)
    links = hierarchy[0]
    outers = [i for i in range(len(contours)) if links[i][3] < 0]
    table = max(outers, key=lambda i: cv2.contourArea(contours[i]))
    holes = [_hole_blob(contours[j]) for j in _children(links, table)]
    table_pixels = _outer_pixels(contours[table]) - sum(b.pixels for b in holes)
    kept = tuple(b for b in holes if b.pixels >= max(1, config.min_object_pixels))
    return Blobs(blobs=kept, table_pixels=int(table_pixels))


def _children(links: np.ndarray, parent: int) -> list[int]:
    found, child = [], int(links[parent][2])
    while child >= 0:
        found.append(child)
        child = int(links[child][0])
    return found


def _outer_pixels(contour: np.ndarray) -> int:
    x, y, w, h = cv2.boundingRect(contour)
    filled = np.zeros((h, w), np.uint8)
    cv2.drawContours(filled, [contour], 0, 255, thickness=cv2.FILLED, offset=(-x, -y))
    return int(np.count_nonzero(filled))


def _hole_blob(contour: np.ndarray) -> Blob:
    """Pixels enclosed by a hole contour, less the table pixels the contour runs along.

    Those table pixels ring the hole, so the hole's box is the contour's box inset by one.
    """
    x, y, w, h = cv2.boundingRect(contour)
    if w < 3 or h < 3:
        return Blob(pixels=0, bbox=BBox(x, y, x + w, y + h), mask=np.zeros((h, w), np.uint8), contour=contour)
    filled = np.zeros((h, w), np.uint8)
    cv2.drawContours(filled, [contour], 0, 255, thickness=cv2.FILLED, offset=(-x, -y))
    cv2.drawContours(filled, [contour], 0, 0, thickness=1, offset=(-x, -y))
    crop = filled[1:h - 1, 1:w - 1]
    return Blob(pixels=int(cv2.countNonZero(crop)), bbox=BBox(x + 1, y + 1, x + w - 1, y + h - 1),
                mask=crop, contour=contour)


def blob_geometry(blob: Blob, nadir: tuple[float, float], config: PerceptionConfig) -> BlobGeometry:
    """Centroid, axis of least inertia, base point and shape of one blob (see blobs_geometry)."""
    return blobs_geometry([blob], nadir, config)[0]


def blobs_geometry(blobs: Sequence[Blob], nadir: tuple[float, float], config: PerceptionConfig) -> list[BlobGeometry]:
    """Centroid, axis of least inertia, base point and shape of each blob, all in one pass.

    `nadir` is the image point straight below the camera: tall objects lean away from it,
    so their base is at the end of the blob nearest to it (the paper's camera looked
    obliquely from the user's side, so that end was the lowest in the image). The base is
    half the characteristic width back from that end: the widest slice across that
    direction in the near part of the blob, never more than the blob's whole extent along
    it (a flat sheet lying crosswise). A blob around the nadir shows no lean: its base is
    its centroid.
    """
    if not blobs:
        return []
    n = len(blobs)
    moments = [cv2.moments(b.mask, binaryImage=True) for b in blobs]
    cx = np.array([b.bbox.x0 + m["m10"] / m["m00"] for b, m in zip(blobs, moments)])
    cy = np.array([b.bbox.y0 + m["m01"] / m["m00"] for b, m in zip(blobs, moments)])
    theta = np.array([0.5 * math.atan2(2.0 * m["mu11"], m["mu20"] - m["mu02"]) for m in moments])
    ux, uy = np.cos(theta), np.sin(theta)
    flip = (uy < 0) | ((uy == 0) & (ux < 0))  # point the axis down the image, towards the user
    ux, uy = np.where(flip, -ux, ux), np.where(flip, -uy, uy)
    # The base point, from the end nearest the nadir, measured on each blob's contour: it
    # runs along the table pixels just outside the blob, half a pixel beyond its edge.
    ring = [b.contour.reshape(-1, 2) for b in blobs]
    counts = np.array([len(r) for r in ring], np.int64)
    owner = np.repeat(np.arange(n), counts)
    points = np.concatenate(ring).astype(np.float64)
    rx, ry = nadir[0] - cx, nadir[1] - cy
    norm = np.maximum(np.hypot(rx, ry), 1e-9)
    vx, vy = rx / norm, ry / norm
    dx, dy = points[:, 0] - cx[owner], points[:, 1] - cy[owner]
    s = dx * vx[owner] + dy * vy[owner]
    t = dy * vx[owner] - dx * vy[owner]
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    s_max, s_min = np.maximum.reduceat(s, starts), np.minimum.reduceat(s, starts)
    near = s >= (s_max - config.base_lower_fraction * (s_max - s_min))[owner]
    t_high = np.maximum.reduceat(np.where(near, t, -np.inf), starts)
    t_low = np.minimum.reduceat(np.where(near, t, np.inf), starts)
    width = np.maximum(np.minimum(t_high - t_low, s_max - s_min) - 1.0, 1.0)
    along = s_max - 0.5 - width / 2.0
    across = (t_high + t_low) / 2.0
    base_x = cx + along * vx - across * vy
    base_y = cy + along * vy + across * vx
    result = []
    for i, blob in enumerate(blobs):
        base, w = (float(base_x[i]), float(base_y[i])), float(width[i])
        if blob.bbox.contains(*nadir):
            base, w = (float(cx[i]), float(cy[i])), float(min(blob.bbox.width, blob.bbox.height))
        (_, _), (side_a, side_b), rect_degrees = cv2.minAreaRect(blob.contour)
        # the hole contour runs along the table pixels just outside the blob: one pixel wider
        long_side, short_side = max(max(side_a, side_b) - 1.0, 1.0), max(min(side_a, side_b) - 1.0, 1.0)
        result.append(BlobGeometry(
            centroid=(float(cx[i]), float(cy[i])),
            axis_angle=math.atan2(float(uy[i]), float(ux[i])),
            axis=(float(ux[i]), float(uy[i])),
            base=base,
            width_px=w,
            elongation=long_side / short_side,
            fill=min(1.0, blob.pixels / (long_side * short_side)),
            rect_axis=(math.cos(math.radians(rect_degrees)), math.sin(math.radians(rect_degrees))),
        ))
    return result
