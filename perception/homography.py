"""Image-to-table mapping through a 3x3 homography (section 2.5), for points and lengths."""

from __future__ import annotations

import numpy as np


def to_table(homography: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """Table position (metres) of image pixel (x, y)."""
    h = homography
    w = float(h[2, 0]) * x + float(h[2, 1]) * y + float(h[2, 2])
    u = float(h[0, 0]) * x + float(h[0, 1]) * y + float(h[0, 2])
    v = float(h[1, 0]) * x + float(h[1, 1]) * y + float(h[1, 2])
    return (u / w, v / w)


def to_table_many(homography: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Table positions (metres, an n x 2 array) of the image pixels (x[i], y[i])."""
    h = homography
    w = h[2, 0] * x + h[2, 1] * y + h[2, 2]
    return np.stack([(h[0, 0] * x + h[0, 1] * y + h[0, 2]) / w, (h[1, 0] * x + h[1, 1] * y + h[1, 2]) / w], axis=1)


def area_scale(homography: np.ndarray, x: float, y: float) -> float:
    """Square metres of table covered by one pixel near (x, y) (the Jacobian determinant)."""
    ox, oy = to_table(homography, x, y)
    ax, ay = to_table(homography, x + 1.0, y)
    bx, by = to_table(homography, x, y + 1.0)
    return abs((ax - ox) * (by - oy) - (ay - oy) * (bx - ox))
