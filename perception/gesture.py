"""Pointing and hand-off gestures (Figs. 7, 8) by background subtraction.

A background frame is snapped when nothing moves; afterwards the changed pixels are
the user's hand. The corner of their bounding box farthest from the image's lower-left
corner (where the hand comes in) is tracked; when it stops, or shrinks back towards
that corner, a click is declared at its farthest position.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from perception.config import PerceptionConfig
from perception.types import BBox, Click, DetectedObject

_OPEN = np.ones((3, 3), np.uint8)


@dataclass(frozen=True)
class Motion:
    """The changed region of one frame: its bounding box and the tracked corner."""

    bbox: BBox
    pixels: int
    corner: tuple[float, float]
    reach: float


def motion_mask(rgb: np.ndarray, background: np.ndarray, threshold: int) -> np.ndarray:
    """255 where any channel differs from the background by more than `threshold`."""
    diff = cv2.absdiff(rgb, background)
    largest = cv2.max(cv2.max(diff[:, :, 0], diff[:, :, 1]), diff[:, :, 2])
    _, mask = cv2.threshold(largest, threshold, 255, cv2.THRESH_BINARY)
    return cv2.morphologyEx(mask, cv2.MORPH_OPEN, _OPEN)


def find_motion(mask: np.ndarray, min_pixels: int, largest_blob: bool = False) -> Motion | None:
    """Bounding box of the motion and its corner farthest from the lower-left of the image.

    With `largest_blob` only the largest connected changed region counts: a small change
    elsewhere (an object settling in the robot's fingers) cannot pin the box's corner.
    """
    if largest_blob:
        count, _labels, stats, _centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
        if count <= 1:
            return None
        best = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        x, y, w, h, pixels = (int(v) for v in stats[best])
        if pixels < min_pixels:
            return None
    else:
        pixels = int(cv2.countNonZero(mask))
        if pixels < min_pixels:
            return None
        x, y, w, h = cv2.boundingRect(mask)
    height = mask.shape[0]
    corner = (float(x + w - 1), float(y))
    return Motion(bbox=BBox(x, y, x + w, y + h), pixels=pixels, corner=corner,
                  reach=math.hypot(corner[0], height - 1 - corner[1]))


class GestureTracker:
    """Turns a stream of frames into clicks; one tracker per camera, state kept inside."""

    def __init__(self, config: PerceptionConfig = PerceptionConfig(), largest_blob: bool = False) -> None:
        self.config = config
        self.largest_blob = largest_blob  # track only the largest changed region (see find_motion)
        self._background: np.ndarray | None = None
        self._reset()

    def _reset(self) -> None:
        self._peak: Motion | None = None
        self._last: Motion | None = None
        self._still = 0
        self._armed = True

    @property
    def has_background(self) -> bool:
        """Whether a background frame has been snapped."""
        return self._background is not None

    def snapshot(self, rgb: np.ndarray) -> None:
        """Take `rgb` as the motionless background and forget any gesture in progress."""
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise ValueError(f"expected an HxWx3 uint8 RGB image, got shape {rgb.shape} dtype {rgb.dtype}")
        self._background = rgb.copy()
        self._reset()

    def motion(self, rgb: np.ndarray) -> Motion | None:
        """The motion region of `rgb` against the background (None if nothing moved)."""
        if self._background is None:
            raise ValueError("no background yet: call snapshot() when nothing moves")
        if rgb.shape != self._background.shape:
            raise ValueError(f"frame {rgb.shape} does not match the background {self._background.shape}")
        return find_motion(motion_mask(rgb, self._background, self.config.motion_threshold),
                           self.config.motion_min_pixels, self.largest_blob)

    def update(self, rgb: np.ndarray) -> Click | None:
        """Feed one frame; returns a Click when the tracked corner stops or pulls back."""
        seen = self.motion(rgb)
        if seen is None:
            self._reset()  # the hand has left: the next gesture may click again
            return None
        if not self._armed:
            return None
        cfg = self.config
        if self._peak is None or seen.reach >= self._peak.reach:
            self._peak = seen
        moved = math.inf if self._last is None else math.dist(seen.corner, self._last.corner)
        self._still = self._still + 1 if moved <= cfg.still_px else 0
        self._last = seen
        if self._still >= cfg.still_frames:
            return self._click(seen.corner)
        if seen.reach < self._peak.reach - cfg.retreat_px:
            return self._click(self._peak.corner)
        return None

    def _click(self, corner: tuple[float, float]) -> Click:
        self._armed = False
        zone = self.config.transfer_zone
        return Click(x=corner[0], y=corner[1], in_transfer_zone=bool(zone and zone.contains(*corner)))


def nearest_object(click: Click, objects: Sequence[DetectedObject],
                   max_px: float | None = None) -> DetectedObject | None:
    """The object whose bounding box is nearest the click (within `max_px` if given)."""
    best = min(objects, key=lambda o: o.bbox.distance_to(click.x, click.y), default=None)
    if best is None or (max_px is not None and best.bbox.distance_to(click.x, click.y) > max_px):
        return None
    return best
