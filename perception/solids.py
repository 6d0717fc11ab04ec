"""Heights and solid shapes of the objects from the depth image (section 2.1, depth plane).

The table plane fitted in inverse depth (`table_depth.py`) also says how far the camera
is from the table: a plane 1/d = a*x + b*y + c seen by a pinhole camera of focal length
f (pixels) and principal point (cx, cy) has the unnormalised normal m = (a f, b f,
c + a cx + b cy) over its distance k, so k = 1 / |m|. A pixel whose depth is d where the
table would be at d_table then lies h = k * (1 - d / d_table) above the table. Each
object pixel is dropped along the plane normal to its foot on the table, and the feet,
mapped to the table through the homography, are the object's footprint: a box (its
smallest enclosing rectangle) or a cylinder (its smallest enclosing circle).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import cv2
import numpy as np

from perception.homography import to_table_many
from perception.types import BBox, DepthTableModel, Solid

SURFACE_MIN_HEIGHT = 0.004  # metres: pixels lower than this are table, not object
TOP_PERCENTILE = 98.0  # the object's top: this percentile of its pixels' heights
CIRCLE_FILL = 0.82  # footprints filling more of their enclosing circle are cylinders (a square: 2/pi)
EDGE_ERODE_PX = 1  # blob pixels this close to the edge are left out (mixed depths)
TOP_BAND = 0.008  # metres below the top within which pixels are the top surface
NARROW_TOP = 0.8  # a top surface narrower than this share of the footprint is a cap (or neck)
MIN_TOP_PIXELS = 8  # fewer top pixels than this say nothing about the top's width
CAP_GAP = 0.003  # metres out from a cap's edge where the body's top surface is looked for


def camera_height(model: DepthTableModel, focal_px: float, centre: tuple[float, float]) -> tuple[float, np.ndarray]:
    """The camera's distance from the table plane (metres) and the plane's unit normal
    in camera coordinates (x right, y down the image, z along the optical axis)."""
    m = np.array([model.a * focal_px, model.b * focal_px, model.c + model.a * centre[0] + model.b * centre[1]])
    k = 1.0 / float(np.linalg.norm(m))
    return k, m * k


@dataclass(frozen=True)
class Feet:
    """A blob's pixels above the table: where each is in the blob's crop (rows, cols), how
    high it is (metres), and its foot on the table (Nx2, table metres)."""

    rows: np.ndarray
    cols: np.ndarray
    heights: np.ndarray
    table: np.ndarray


def solid_of(depth: np.ndarray, mask: np.ndarray, bbox: BBox, model: DepthTableModel, focal_px: float,
             homography: np.ndarray) -> Solid | None:
    """The object under one blob (mask cropped to `bbox`) as a solid on the table, or None
    when its pixels have no usable depth."""
    feet = feet_of(depth, mask, bbox, model, focal_px, homography)
    if feet is None:
        return None
    return _solid(feet.table, feet.heights)


def feet_of(depth: np.ndarray, mask: np.ndarray, bbox: BBox, model: DepthTableModel, focal_px: float,
            homography: np.ndarray) -> Feet | None:
    """Each pixel of a blob above the table, dropped along the plane normal to its foot on
    the table; None when fewer than three have usable depth."""
    h_img, w_img = depth.shape
    centre = (w_img / 2.0, h_img / 2.0)
    k, normal = camera_height(model, focal_px, centre)
    inner = cv2.erode(mask, np.ones((2 * EDGE_ERODE_PX + 1,) * 2, np.uint8)) if min(mask.shape) > 4 else mask
    rows, cols = np.nonzero(inner)
    if len(rows) == 0:
        return None
    v = rows.astype(np.float64) + bbox.y0
    u = cols.astype(np.float64) + bbox.x0
    d = depth[rows + bbox.y0, cols + bbox.x0].astype(np.float64)
    plane_inverse = model.a * u + model.b * v + model.c
    valid = np.isfinite(d) & (d > 0) & (plane_inverse > 0)
    if not valid.any():
        return None
    rows, cols = rows[valid], cols[valid]
    u, v, d, plane_inverse = u[valid], v[valid], d[valid], plane_inverse[valid]
    heights = k * (1.0 - d * plane_inverse)
    surface = heights >= SURFACE_MIN_HEIGHT
    if surface.sum() < 3:
        return None
    rows, cols = rows[surface], cols[surface]
    u, v, d, heights = u[surface], v[surface], d[surface], heights[surface]
    # camera-frame points, dropped along the normal (towards the table) by their height
    points = np.stack([d * (u - centre[0]) / focal_px, d * (v - centre[1]) / focal_px, d], axis=1)
    feet = points + heights[:, None] * normal[None, :]
    foot_u = focal_px * feet[:, 0] / feet[:, 2] + centre[0]
    foot_v = focal_px * feet[:, 1] / feet[:, 2] + centre[1]
    return Feet(rows, cols, heights, to_table_many(homography, foot_u, foot_v))


def _solid(table: np.ndarray, heights: np.ndarray) -> Solid:
    """The solid over the feet of its pixels, with a cap if its top is narrower."""
    top = float(np.percentile(heights, TOP_PERCENTILE))
    solid = footprint_solid(table, top)
    # A bottle's cap: the top surface, seen from above, covers less than the footprint. A
    # top-down grasp 2.8 cm under the top of a capped bottle pinches the body's rim and the
    # bottle slips out as it is lifted; knowing the cap, the grasp takes the cap itself.
    near_top = table[heights >= top - TOP_BAND]
    if len(near_top) >= MIN_TOP_PIXELS:
        (cx, cy), radius = cv2.minEnclosingCircle((near_top * 1000.0).astype(np.float32))
        top_width = 2.0 * float(radius) / 1000
        # the body's own top: the highest pixels standing clear of the cap
        beside = np.hypot(table[:, 0] - cx / 1000, table[:, 1] - cy / 1000) > top_width / 2 + CAP_GAP
        if top_width < NARROW_TOP * solid.width and beside.sum() >= MIN_TOP_PIXELS:
            shoulder = float(np.percentile(heights[beside], TOP_PERCENTILE))
            solid = replace(solid, top_width=top_width, shoulder=min(shoulder, top))
    return solid


def footprint_solid(table_points: np.ndarray, height: float) -> Solid:
    """A box or a cylinder around footprint points (Nx2, metres) of the given height."""
    pts = (table_points * 1000.0).astype(np.float32)  # millimetres: cv2's geometry wants floats of some size
    hull = cv2.convexHull(pts)
    (rx, ry), (side_a, side_b), degrees = cv2.minAreaRect(pts)
    (cx, cy), radius = cv2.minEnclosingCircle(pts)
    if cv2.contourArea(hull) / max(math.pi * radius * radius, 1e-6) < CIRCLE_FILL:
        long_side, short_side = max(side_a, side_b), min(side_a, side_b)
        angle = math.radians(degrees) + (0.0 if side_a >= side_b else math.pi / 2)
        return Solid("box", (float(rx) / 1000, float(ry) / 1000), float(long_side) / 1000,
                     float(short_side) / 1000, _wrap_half(angle), height)
    diameter = 2.0 * float(radius) / 1000
    return Solid("cylinder", (float(cx) / 1000, float(cy) / 1000), diameter, diameter, 0.0, height)


def solids_of(depth: np.ndarray, masks: Sequence[np.ndarray], boxes: Sequence[BBox], model: DepthTableModel,
              focal_px: float, homography: np.ndarray) -> list[Solid | None]:
    """`solid_of` for every blob, in order."""
    return [solid_of(depth, m, b, model, focal_px, homography) for m, b in zip(masks, boxes)]


def _wrap_half(angle: float) -> float:
    """An undirected line's angle in [-pi/2, pi/2)."""
    return (angle + math.pi / 2) % math.pi - math.pi / 2

