"""The hand-eye calibration sheet (Fig. 12) as the simulated world knows it: a sheet of
US letter paper at a known place on the table, its corners on the table, and where the
camera should roughly see them. Finding the sheet in the image and the homography it
gives are perception's (`perception.calibration`).
"""

from __future__ import annotations

import math

import numpy as np

from .camera import CameraSpec
from .scene import SceneObjectSpec

CALIBRATION_SCENE = "calibration"
SHEET_ID = "letter_paper"


def sheet_corners_table(sheet: SceneObjectSpec) -> np.ndarray:
    """The sheet's corners on the table (metres), as a 4x2 array."""
    half_x, half_y = sheet.size[0] / 2, sheet.size[1] / 2
    c, s = math.cos(sheet.yaw), math.sin(sheet.yaw)
    local = [(-half_x, -half_y), (half_x, -half_y), (half_x, half_y), (-half_x, half_y)]
    return np.array([(sheet.at[0] + c * u - s * v, sheet.at[1] + s * u + c * v) for u, v in local])


def sheet_corners_expected(sheet: SceneObjectSpec, camera: CameraSpec) -> np.ndarray:
    """Where the camera's rough layout puts the sheet's corners in the image (pixels, 4x2,
    in the order of `sheet_corners_table`): enough to tell the found corners apart."""
    return np.array([camera.project((x, y, sheet.height)) for x, y in sheet_corners_table(sheet)])
