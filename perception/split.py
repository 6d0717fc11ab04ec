"""Two objects seen as one blob, told apart by depth.

Two objects 2 cm apart on the table often touch in the camera image: a tall bottle's
side, seen obliquely, covers the gap between it and its neighbour. On the table they
stand apart: each pixel above the table, dropped along the plane normal to its foot
(`solids.feet_of`), lands in its own object's footprint. A blob whose feet fall into two
or more separate clusters is split into one blob per cluster; its pixels with no foot
(the table showing through, mixed depths at edges) go with the nearest part.
"""

from __future__ import annotations

import cv2
import numpy as np

from perception.objects import Blob
from perception.solids import feet_of
from perception.types import BBox, DepthTableModel

CELL = 0.004  # metres: the grid the feet are drawn on to find their clusters
JOIN_CELLS = 1  # feet this many cells apart (8 mm with the dilation) still belong together
MIN_PART_SHARE = 0.12  # a cluster with less of the blob's feet than this is noise, not an object
MIN_PART_PIXELS = 40  # nor one with fewer pixels than this (the smallest object perception keeps)


def split_blob(blob: Blob, depth: np.ndarray, model: DepthTableModel, focal_px: float,
               homography: np.ndarray) -> list[Blob]:
    """The blob as it is, or one blob per object standing apart under it."""
    feet = feet_of(depth, blob.mask, blob.bbox, model, focal_px, homography)
    if feet is None or len(feet.table) < 2 * MIN_PART_PIXELS:
        return [blob]
    cells = np.floor((feet.table - feet.table.min(axis=0)) / CELL).astype(np.int32)
    drawn = np.zeros((int(cells[:, 1].max()) + 1, int(cells[:, 0].max()) + 1), np.uint8)
    drawn[cells[:, 1], cells[:, 0]] = 255
    grid = cv2.dilate(drawn, np.ones((2 * JOIN_CELLS + 1,) * 2, np.uint8))
    count, labels = cv2.connectedComponents(grid, connectivity=8)
    of_foot = labels[cells[:, 1], cells[:, 0]]
    sizes = np.bincount(of_foot, minlength=count)
    parts = [label for label in range(1, count)
             if sizes[label] >= max(MIN_PART_PIXELS, MIN_PART_SHARE * len(of_foot))]
    if len(parts) < 2:
        return [blob]
    # each part's pixels in the crop; every other blob pixel goes to the nearest part
    distances = []
    for label in parts:
        seeds = np.full(blob.mask.shape, 255, np.uint8)
        chosen = of_foot == label
        seeds[feet.rows[chosen], feet.cols[chosen]] = 0
        distances.append(cv2.distanceTransform(seeds, cv2.DIST_L2, 3))
    nearest = np.argmin(np.stack(distances), axis=0)
    inside = blob.mask > 0
    return [part for part in (_part(blob, inside & (nearest == i)) for i in range(len(parts))) if part is not None]


def _part(blob: Blob, mask: np.ndarray) -> Blob | None:
    """One part of a blob (a boolean mask in its crop) as a blob of its own, in image pixels."""
    ys, xs = np.nonzero(mask)
    if len(ys) < MIN_PART_PIXELS:
        return None
    y0, y1, x0, x1 = int(ys.min()), int(ys.max()) + 1, int(xs.min()), int(xs.max()) + 1
    crop = np.where(mask[y0:y1, x0:x1], 255, 0).astype(np.uint8)
    contours, _ = cv2.findContours(crop, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    contour = max(contours, key=cv2.contourArea) + np.array([blob.bbox.x0 + x0, blob.bbox.y0 + y0], np.int32)
    box = BBox(blob.bbox.x0 + x0, blob.bbox.y0 + y0, blob.bbox.x0 + x1, blob.bbox.y0 + y1)
    return Blob(pixels=int(np.count_nonzero(crop)), bbox=box, mask=crop, contour=contour)
