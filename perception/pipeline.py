"""One camera frame to object records: table model, blobs, geometry, colour, features.

This is the single entry point the agent calls every perception cycle (`perceive`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from perception.color import objects_colors
from perception.config import PerceptionConfig
from perception.homography import area_scale, to_table
from perception.models import features_of
from perception.objects import Blob, BlobGeometry, Blobs, blobs_geometry, find_blobs
from perception.solids import solids_of
from perception.split import split_blob
from perception.table_color import fit_table_color, opponent_images, table_mask_from_color
from perception.table_depth import fit_table_plane, table_mask_from_depth
from perception.types import ColorHistogram, ColorTableModel, DepthTableModel, DetectedObject, Percept, Solid

_CM2_PER_M2 = 1.0e4


@dataclass(frozen=True)
class Detection:
    """A percept together with each object's outline (image contour), for drawing only."""

    percept: Percept
    outlines: tuple[np.ndarray, ...]


def perceive(rgb: np.ndarray, homography: np.ndarray | None = None, depth: np.ndarray | None = None,
             config: PerceptionConfig = PerceptionConfig(), table_plane: DepthTableModel | None = None) -> Percept:
    """Find the table and the objects on it in one RGB frame (and optional depth, metres).
    `table_plane`: the table's depth plane as known from an earlier frame, used instead of
    fitting one (a frame the arm reaches into can pull the fit off by centimetres)."""
    return detect(rgb, homography, depth, config, table_plane).percept


def detect(rgb: np.ndarray, homography: np.ndarray | None = None, depth: np.ndarray | None = None,
           config: PerceptionConfig = PerceptionConfig(), table_plane: DepthTableModel | None = None) -> Detection:
    """`perceive`, also keeping the outline of each object (in the same order) for drawing."""
    _check_frame(rgb, depth)
    if homography is not None:
        homography = np.asarray(homography, dtype=np.float64)
        if homography.shape != (3, 3) or not np.all(np.isfinite(homography)):
            raise ValueError(f"the homography must be a finite 3x3 matrix, got shape {homography.shape}")
    table: ColorTableModel | DepthTableModel
    if config.table_source == "depth":
        if depth is None:
            raise ValueError("table_source 'depth' needs a depth image")
        table = table_plane or fit_table_plane(depth, config)
        mask = table_mask_from_depth(depth, table)
    elif config.table_source == "color":
        opponent = opponent_images(rgb, config.max_boost)
        table = fit_table_color(opponent, config)
        mask = table_mask_from_color(opponent, table)
    else:
        raise ValueError(f"table_source must be 'color' or 'depth', not {config.table_source!r}")
    blobs = find_blobs(mask, config)
    plane: DepthTableModel | None = None
    if depth is not None and homography is not None and config.focal_px is not None:
        # heights come from the depth plane even when the table was found by colour
        plane = table if isinstance(table, DepthTableModel) else table_plane or fit_table_plane(depth, config)
        # a blob standing on two separate footprints is two objects touching in the image
        parts = tuple(p for b in blobs.blobs for p in split_blob(b, depth, plane, config.focal_px, homography))
        blobs = replace(blobs, blobs=parts)
    ordered = _reading_order(blobs)
    crops = [rgb[b.bbox.y0:b.bbox.y1, b.bbox.x0:b.bbox.x1] for b in ordered]
    colors = objects_colors(crops, [b.mask for b in ordered], config)
    nadir = config.nadir_px or (rgb.shape[1] / 2.0, rgb.shape[0] / 2.0)
    shapes = blobs_geometry(ordered, nadir, config)
    solids: list[Solid | None] = [None] * len(ordered)
    if plane is not None and depth is not None and homography is not None and config.focal_px is not None:
        solids = solids_of(depth, [b.mask for b in ordered], [b.bbox for b in ordered], plane, config.focal_px, homography)
    objects = tuple(_describe(i, blob, c, g, homography, s)
                    for i, (blob, c, g, s) in enumerate(zip(ordered, colors, shapes, solids)))
    h, w = rgb.shape[:2]
    percept = Percept(objects=objects, table=table, width=w, height=h, table_pixels=blobs.table_pixels)
    return Detection(percept=percept, outlines=tuple(b.contour for b in ordered))


def _check_frame(rgb: np.ndarray, depth: np.ndarray | None) -> None:
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"expected an HxWx3 uint8 RGB image, got shape {rgb.shape} dtype {rgb.dtype}")
    if depth is not None and depth.shape != rgb.shape[:2]:
        raise ValueError(f"depth image {depth.shape} does not match the colour image {rgb.shape[:2]}")


def _reading_order(blobs: Blobs) -> list[Blob]:
    return sorted(blobs.blobs, key=lambda b: (b.bbox.x0 + b.bbox.x1, b.bbox.y0 + b.bbox.y1))


def _describe(index: int, blob: Blob, colors: ColorHistogram, geometry: BlobGeometry,
              homography: np.ndarray | None, solid: Solid | None = None) -> DetectedObject:
    b = blob.bbox
    table_xy = approach = width_m = face = None
    size = math.sqrt(blob.pixels)
    if homography is not None:
        table_xy = to_table(homography, *geometry.base)
        approach = _approach_angle(homography, geometry)
        face = _table_angle(homography, geometry.base, geometry.rect_axis)
        width_m = _width_m(homography, geometry)
        size = math.sqrt(blob.pixels * area_scale(homography, *geometry.base) * _CM2_PER_M2)
    return DetectedObject(
        index=index, pixels=blob.pixels, bbox=b, centroid_px=geometry.centroid,
        axis_angle=geometry.axis_angle, base_px=geometry.base, table_xy=table_xy,
        approach_angle=approach, width_m=width_m, colors=colors,
        features=features_of(size, geometry.elongation, geometry.fill, colors), face_angle=face,
        height_m=solid.height if solid is not None else None, solid=solid,
    )


def _approach_angle(homography: np.ndarray, g: BlobGeometry) -> float:
    """Table-frame angle of the object's axis, pointing from its base towards the robot (+y)."""
    x0, y0 = to_table(homography, *g.base)
    x1, y1 = to_table(homography, g.base[0] + 10.0 * g.axis[0], g.base[1] + 10.0 * g.axis[1])
    dx, dy = x1 - x0, y1 - y0
    if dy < 0 or (dy == 0 and dx < 0):
        dx, dy = -dx, -dy
    return math.atan2(dy, dx)


def _table_angle(homography: np.ndarray, at: tuple[float, float], direction: tuple[float, float]) -> float:
    """Table-frame angle of an image direction at an image point."""
    x0, y0 = to_table(homography, *at)
    x1, y1 = to_table(homography, at[0] + 10.0 * direction[0], at[1] + 10.0 * direction[1])
    return math.atan2(y1 - y0, x1 - x0)


def _width_m(homography: np.ndarray, g: BlobGeometry) -> float:
    """The characteristic width in metres, at the table scale around the base point."""
    return g.width_px * math.sqrt(area_scale(homography, *g.base))
