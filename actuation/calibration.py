"""Hand-eye calibration (Fig. 12): a sheet of US letter paper at a known place on the
table; its four corners found in the camera image give the image-to-table homography.

The homography maps image pixels to table coordinates on the table surface only; it is
saved as JSON and loaded back, and `default_homography()` caches it under the user's
cache folder.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import platformdirs

from .camera import CameraFrame, CameraSpec
from .scene import Scene, SceneObjectSpec, load_scene

CALIBRATION_SCENE = "calibration"
SHEET_ID = "letter_paper"
WHITE_MIN_VALUE = 200  # 0..255: the sheet is brighter than this in every channel
WHITE_MAX_SPREAD = 30  # and its channels differ by less than this (not coloured)
CACHE_NAME = "homography.json"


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
        x, y, w = self.array @ np.array([column, row, 1.0])
        return (float(x / w), float(y / w))

    def table_to_image(self, x: float, y: float) -> tuple[float, float]:
        """A table point (metres) to where it appears in the image (pixels)."""
        c, r, w = np.linalg.inv(self.array) @ np.array([x, y, 1.0])
        return (float(c / w), float(r / w))

    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"image_to_table": [list(row) for row in self.matrix]}, indent=2), encoding="utf-8")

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
        return Homography(tuple(tuple(float(v) for v in row) for row in matrix))


def sheet_corners_image(frame: CameraFrame) -> np.ndarray:
    """The sheet's four corners in the image (pixels, sub-pixel), as a 4x2 array."""
    rgb = frame.rgb.astype(np.int16)
    white = (rgb.min(axis=2) >= WHITE_MIN_VALUE) & ((rgb.max(axis=2) - rgb.min(axis=2)) <= WHITE_MAX_SPREAD)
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
    return refined_array + 0.5


def sheet_corners_table(sheet: SceneObjectSpec) -> np.ndarray:
    """The sheet's corners on the table (metres), as a 4x2 array."""
    half_x, half_y = sheet.size[0] / 2, sheet.size[1] / 2
    c, s = math.cos(sheet.yaw), math.sin(sheet.yaw)
    local = [(-half_x, -half_y), (half_x, -half_y), (half_x, half_y), (-half_x, half_y)]
    return np.array([(sheet.at[0] + c * u - s * v, sheet.at[1] + s * u + c * v) for u, v in local])


def _match(image_corners: np.ndarray, table_corners: np.ndarray, camera: CameraSpec, sheet_top: float) -> np.ndarray:
    """Order the image corners like the table corners, using the camera's rough layout
    (image columns grow with x, rows with -y): nearest predicted corner wins."""
    predicted = np.array([camera.project((x, y, sheet_top)) for x, y in table_corners])
    order = [int(np.argmin(np.linalg.norm(image_corners - p, axis=1))) for p in predicted]
    if len(set(order)) != 4:
        raise CalibrationError("could not tell the sheet's corners apart")
    return image_corners[order]


def calibrate(frame: CameraFrame, scene: Scene, camera: CameraSpec) -> Homography:
    """The image-to-table homography from one frame of the calibration scene."""
    try:
        sheet = scene.get(SHEET_ID)
    except KeyError:
        raise CalibrationError(f"scene {scene.name!r} has no {SHEET_ID!r} object") from None
    table = sheet_corners_table(sheet)
    image = _match(sheet_corners_image(frame), table, camera, sheet.height)
    matrix, _ = cv2.findHomography(image.astype(np.float64), table.astype(np.float64), 0)
    if matrix is None:
        raise CalibrationError("OpenCV could not compute a homography from the sheet's corners")
    return Homography(tuple(tuple(float(v) for v in row) for row in matrix))


def calibrate_in_simulation(camera: CameraSpec | None = None) -> Homography:
    """Render the calibration scene and calibrate from it."""
    from .world import World

    scene = load_scene(CALIBRATION_SCENE)
    with World(scene, camera=camera) as world:
        world.arm.reset_home()
        return calibrate(world.render(), scene, world.camera)


def default_homography(cache_dir: Path | None = None) -> Homography:
    """The homography for the default camera, computed once and cached as JSON."""
    path = Path(cache_dir or platformdirs.user_cache_dir("eli-kg")) / CACHE_NAME
    if path.is_file():
        try:
            return Homography.load(path)
        except CalibrationError:
            pass
    homography = calibrate_in_simulation()
    homography.save(path)
    return homography


def mean_error(homography: Homography, camera: CameraSpec, extent: float = 0.25, steps: int = 11) -> float:
    """Mean distance (metres) between table grid points and their image round trip."""
    errors = []
    for x in np.linspace(-extent, extent, steps):
        for y in np.linspace(-extent, extent, steps):
            column, row = camera.project((float(x), float(y), 0.0))
            u, v = homography.image_to_table(column, row)
            errors.append(math.hypot(u - x, v - y))
    return float(np.mean(errors))
