"""The overhead camera: where it is, how it projects, and one rendered frame.

Nearly straight down with the user at the bottom of the image, so image columns
grow with table x and image rows grow towards the user (smaller y).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from .constants import (
    CAMERA_EYE,
    CAMERA_FAR,
    CAMERA_FOV_DEG,
    CAMERA_NEAR,
    CAMERA_TARGET,
    CAMERA_UP,
    IMAGE_HEIGHT,
    IMAGE_WIDTH,
)


@dataclass(frozen=True)
class CameraFrame:
    """One picture: RGB (HxWx3 uint8), depth in metres from the camera (HxW float32)."""

    rgb: np.ndarray
    depth: np.ndarray
    sim_time: float


@dataclass(frozen=True)
class CameraSpec:
    """Intrinsics and extrinsics of a pinhole camera, in the table frame."""

    width: int = IMAGE_WIDTH
    height: int = IMAGE_HEIGHT
    eye: tuple[float, float, float] = CAMERA_EYE
    target: tuple[float, float, float] = CAMERA_TARGET
    up: tuple[float, float, float] = CAMERA_UP
    fov_deg: float = CAMERA_FOV_DEG
    near: float = CAMERA_NEAR
    far: float = CAMERA_FAR

    @property
    def view_matrix(self) -> tuple[float, ...]:
        return tuple(p.computeViewMatrix(self.eye, self.target, self.up))

    @property
    def projection_matrix(self) -> tuple[float, ...]:
        return tuple(p.computeProjectionMatrixFOV(self.fov_deg, self.width / self.height, self.near, self.far))

    @property
    def focal_px(self) -> float:
        """Focal length in pixels (square pixels)."""
        return (self.height / 2.0) / math.tan(math.radians(self.fov_deg) / 2.0)

    def project(self, point: tuple[float, float, float]) -> tuple[float, float]:
        """Table-frame point to image (column, row) in pixels, origin at the top-left corner."""
        view = np.array(self.view_matrix, dtype=float).reshape(4, 4).T
        proj = np.array(self.projection_matrix, dtype=float).reshape(4, 4).T
        clip = proj @ view @ np.array([point[0], point[1], point[2], 1.0])
        ndc = clip[:3] / clip[3]
        column = (ndc[0] + 1.0) * 0.5 * self.width
        row = (1.0 - ndc[1]) * 0.5 * self.height
        return (float(column), float(row))

    def depth_to_metres(self, buffer: np.ndarray) -> np.ndarray:
        """pybullet's normalised depth buffer to distances along the optical axis."""
        near, far = self.near, self.far
        metres: np.ndarray = (far * near / (far - (far - near) * buffer)).astype(np.float32)
        return metres

    def render(self, client_id: int, sim_time: float) -> CameraFrame:
        """Render one frame with the tiny (CPU) renderer, which works headless."""
        _w, _h, rgba, depth, _seg = p.getCameraImage(
            self.width,
            self.height,
            viewMatrix=self.view_matrix,
            projectionMatrix=self.projection_matrix,
            renderer=p.ER_TINY_RENDERER,
            flags=p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=client_id,
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3].copy()
        depth_buffer = np.asarray(depth, dtype=np.float32).reshape(self.height, self.width)
        return CameraFrame(rgb=rgb, depth=self.depth_to_metres(depth_buffer), sim_time=sim_time)
