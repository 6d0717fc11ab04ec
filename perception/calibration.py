"""Hand-eye calibration (Fig. 12): a sheet of US letter paper at a known place on the
table; its four corners found in the camera image give the image-to-table homography.

The homography maps image pixels to table coordinates on the table surface only; it is
saved as JSON and loaded back. Where the sheet lies and where the camera should roughly
see it come from the caller (the world knows its sheet; perception knows only images).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from perception.homography import to_table

WHITE_MIN_VALUE = 200  # 0..255: the sheet is brighter than this in every channel
WHITE_MAX_SPREAD = 30  # and its channels differ by less than this (not coloured)


class CalibrationError(ValueError):
    """The calibration sheet could not be found or the result makes no sense."""


@dataclass(frozen=True)
class Homography:
    """A 3x3 image-to-table homography (pixels to metres on the table surface)."""

    matrix: tuple[tuple[float, float, float], ...]

    @property
    def array(self) -> np.ndarray:
        return np.array(self.matrix, dtype=float)

    def image_to_table(self, column: float, row: float) -> tuple[float, float]:
        """An image point (pixels) to the table point (metres) under it."""
        return to_table(self.array, column, row)

    def table_to_image(self, x: float, y: float) -> tuple[float, float]:
        """A table point (metres) to where it appears in the image (pixels)."""
        return to_table(np.linalg.inv(self.array), x, y)

    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        # written aside and renamed: two processes calibrating at once never read half a file
        scratch = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        scratch.write_text(json.dumps({"image_to_table": [list(row) for row in self.matrix]}, indent=2), encoding="utf-8")
        os.replace(scratch, path)

    @staticmethod
    def load(path: Path) -> Homography:
        """Read a saved homography; CalibrationError names the file if it is not one."""
        try:
            rows = json.loads(Path(path).read_text(encoding="utf-8"))["image_to_table"]
            matrix = np.array(rows, dtype=float)
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise CalibrationError(f"{path}: not a saved homography ({err})") from None
        if matrix.shape != (3, 3) or not np.all(np.isfinite(matrix)) or abs(np.linalg.det(matrix)) < 1e-12:
            raise CalibrationError(f"{path}: not an invertible 3x3 homography")
        return Homography(tuple((float(a), float(b), float(c)) for a, b, c in matrix))


def sheet_corners_image(rgb: np.ndarray) -> np.ndarray:
    """The sheet's four corners in the image (pixels, sub-pixel), as a 4x2 array."""
    pixels = rgb.astype(np.int16)
    white = (pixels.min(axis=2) >= WHITE_MIN_VALUE) & ((pixels.max(axis=2) - pixels.min(axis=2)) <= WHITE_MAX_SPREAD)
    mask = white.astype(np.uint8) * 255
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        raise CalibrationError("no white calibration sheet in the camera image")
    contour = max(contours, key=cv2.contourArea)
    if cv2.contourArea(contour) < 0.02 * mask.size:
        raise CalibrationError("the white area in the image is too small to be the calibration sheet")
    quad = cv2.approxPolyDP(contour, 0.02 * cv2.arcLength(contour, True), True)
    if len(quad) != 4:
        raise CalibrationError(f"the calibration sheet does not look like a rectangle ({len(quad)} corners)")
    # Refine each corner as the intersection of lines fitted to the sheet's four edges.
    points = contour.reshape(-1, 2).astype(float)
    corners = quad.reshape(4, 2).astype(float)
    lines = []
    for i in range(4):
        a, b = corners[i], corners[(i + 1) % 4]
        edge = b - a
        length = np.linalg.norm(edge)
        t = ((points - a) @ edge) / (length * length)
        offset = points - a
        distance = np.abs(edge[0] * offset[:, 1] - edge[1] * offset[:, 0]) / length
        chosen = points[(t > 0.1) & (t < 0.9) & (distance < 3.0)]
        vx, vy, x0, y0 = cv2.fitLine(chosen.astype(np.float32), cv2.DIST_L2, 0, 0.01, 0.01).ravel()
        lines.append((np.array([x0, y0]), np.array([vx, vy])))
    refined = []
    for i in range(4):
        (p1, d1), (p2, d2) = lines[i - 1], lines[i]
        s = np.linalg.solve(np.column_stack([d1, -d2]), p2 - p1)
        refined.append(p1 + s[0] * d1)
    # Pixel centres vs pixel edges: contour points lie on pixel centres inside the sheet.
    refined_array = np.array(refined)
    centre = refined_array.mean(axis=0)
    outward = refined_array - centre
    refined_array += 0.5 * np.sign(outward)
    centred: np.ndarray = refined_array + 0.5
    return centred


def _match(image_corners: np.ndarray, expected_image: np.ndarray) -> np.ndarray:
    """Order the found image corners like the expected ones (the camera's rough layout):
    nearest expected corner wins."""
    order = [int(np.argmin(np.linalg.norm(image_corners - p, axis=1))) for p in expected_image]
    if len(set(order)) != 4:
        raise CalibrationError("could not tell the sheet's corners apart")
    return image_corners[order]


def homography_from_sheet(rgb: np.ndarray, table_corners: np.ndarray, expected_image: np.ndarray) -> Homography:
    """The image-to-table homography from one image of the sheet, given its corners on the
    table (metres, 4x2) and roughly where the camera should see each (pixels, 4x2)."""
    image = _match(sheet_corners_image(rgb), np.asarray(expected_image, dtype=float))
    matrix, _ = cv2.findHomography(image.astype(np.float64), np.asarray(table_corners, dtype=np.float64), 0)
    if matrix is None:
        raise CalibrationError("OpenCV could not compute a homography from the sheet's corners")
    return Homography(tuple((float(a), float(b), float(c)) for a, b, c in matrix))


def mean_error(homography: Homography, project: Callable[[tuple[float, float, float]], tuple[float, float]],
               extent: float = 0.25, steps: int = 11) -> float:
    """Mean distance (metres) between table grid points and their round trip through the
    camera's projection (`project`: a table point to its pixel) and back by the homography."""
    errors = []
    for x in np.linspace(-extent, extent, steps):
        for y in np.linspace(-extent, extent, steps):
            column, row = project((float(x), float(y), 0.0))
            u, v = homography.image_to_table(column, row)
            errors.append(math.hypot(u - x, v - y))
    return float(np.mean(errors))
