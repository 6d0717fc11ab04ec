"""Objects from a table mask (Fig. 5): smoothing, the largest table area, its holes.

Each hole is a blob; its geometry is the pixel count, bounding box, centroid, axis of
least inertia, and the base point: half the characteristic width (the widest slice in
the lower part of the blob, measured across the axis) up from the lowest axial pixel.
"""

from __future__ import annotations

import math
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
    kept = tuple(b for b in holes if b.pixels >= config.min_object_pixels)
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
    """Pixels enclosed by a hole contour, less the table pixels the contour runs along."""
    x, y, w, h = cv2.boundingRect(contour)
    filled = np.zeros((h, w), np.uint8)
    cv2.drawContours(filled, [contour], 0, 255, thickness=cv2.FILLED, offset=(-x, -y))
    cv2.drawContours(filled, [contour], 0, 0, thickness=1, offset=(-x, -y))
    ys, xs = np.nonzero(filled)
    if xs.size == 0:
        return Blob(pixels=0, bbox=BBox(x, y, x + w, y + h), mask=filled, contour=contour)
    x0, x1, y0, y1 = int(xs.min()), int(xs.max()) + 1, int(ys.min()), int(ys.max()) + 1
    crop = filled[y0:y1, x0:x1]
    return Blob(pixels=int(xs.size), bbox=BBox(x + x0, y + y0, x + x1, y + y1), mask=crop, contour=contour)


def blob_geometry(blob: Blob, nadir: tuple[float, float], config: PerceptionConfig) -> BlobGeometry:
    """Centroid, axis of least inertia, base point and shape of one blob.

    `nadir` is the image point straight below the camera: tall objects lean away from it,
    so their base is at the end of the blob nearest to it (the paper's camera looked
    obliquely from the user's side, so that end was the lowest in the image).
    """
    bbox = blob.bbox
    m = cv2.moments(blob.mask, binaryImage=True)
    cx, cy = bbox.x0 + m["m10"] / m["m00"], bbox.y0 + m["m01"] / m["m00"]
    theta = 0.5 * math.atan2(2.0 * m["mu11"], m["mu20"] - m["mu02"])
    ys, xs = np.nonzero(blob.mask)
    dx = xs.astype(np.float32) + np.float32(bbox.x0 - cx)
    dy = ys.astype(np.float32) + np.float32(bbox.y0 - cy)
    ux, uy = math.cos(theta), math.sin(theta)
    if uy < 0 or (uy == 0 and ux < 0):
        ux, uy = -ux, -uy  # point the axis down the image, towards the user
    base, width = _base_point(dx, dy, (cx, cy), bbox, nadir, config)
    (_, _), (side_a, side_b), _ = cv2.minAreaRect(blob.contour)
    # the hole contour runs along the table pixels just outside the blob: one pixel wider
    long_side, short_side = max(max(side_a, side_b) - 1.0, 1.0), max(min(side_a, side_b) - 1.0, 1.0)
    return BlobGeometry(
        centroid=(cx, cy),
        axis_angle=math.atan2(uy, ux),
        axis=(ux, uy),
        base=base,
        width_px=width,
        elongation=long_side / short_side,
        fill=min(1.0, blob.pixels / (long_side * short_side)),
    )


def _base_point(dx: np.ndarray, dy: np.ndarray, centroid: tuple[float, float], bbox: BBox,
                nadir: tuple[float, float], config: PerceptionConfig) -> tuple[tuple[float, float], float]:
    """Half the characteristic width back from the blob's end nearest the nadir (Fig. 5).

    The width is the widest slice across that direction in the near part of the blob,
    but never more than the blob's whole extent along it (a flat sheet lying crosswise).
    A blob around the nadir shows no lean: its base is its centroid.
    """
    cx, cy = centroid
    if bbox.contains(*nadir):
        return centroid, float(min(bbox.width, bbox.height))
    rx, ry = nadir[0] - cx, nadir[1] - cy
    norm = math.hypot(rx, ry)
    ux, uy = rx / norm, ry / norm
    s = dx * ux + dy * uy
    t = dx * -uy + dy * ux
    s_max, s_min = float(s.max()), float(s.min())
    near = s >= s_max - config.base_lower_fraction * (s_max - s_min)
    slices = np.floor(s[near] - s_min).astype(np.int64)
    profile = np.bincount(slices).astype(np.float64)
    if profile.size >= 3:
        profile = np.convolve(profile, np.ones(3) / 3.0, mode="same")
    width = min(float(profile.max()), s_max - s_min + 1.0)
    along = s_max + 0.5 - width / 2.0
    across = float(t[near].mean())
    return (cx + along * ux - across * uy, cy + along * uy + across * ux), width
