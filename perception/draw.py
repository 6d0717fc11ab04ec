"""Drawing what perception found, as in Fig. 5: outline, the base "T", the colour words."""

from __future__ import annotations

import math

import cv2
import numpy as np

from perception.pipeline import Detection

_OUTLINE = (255, 0, 255)  # purple, RGB
_T_COLOR = (0, 230, 0)  # green
_TEXT = (255, 255, 255)
_SHADOW = (0, 0, 0)
_T_HALF_BAR = 9.0  # pixels
_T_STEM = 14.0


def draw_detection(rgb: np.ndarray, detection: Detection) -> np.ndarray:
    """A copy of `rgb` with each object's outline, base "T" and colour description drawn."""
    out = rgb.copy()
    for obj, outline in zip(detection.percept.objects, detection.outlines):
        cv2.drawContours(out, [outline], 0, _OUTLINE, 1, lineType=cv2.LINE_8)
        bx, by = obj.base_px
        ax, ay = math.cos(obj.axis_angle), math.sin(obj.axis_angle)
        # the T's bar lies along the axis of least inertia; its stem meets it at the base point
        bar0 = (bx - _T_HALF_BAR * ax, by - _T_HALF_BAR * ay)
        bar1 = (bx + _T_HALF_BAR * ax, by + _T_HALF_BAR * ay)
        stem = (bx + _T_STEM * ay, by - _T_STEM * ax)
        cv2.line(out, _px(bar0), _px(bar1), _T_COLOR, 2, lineType=cv2.LINE_AA)
        cv2.line(out, _px((bx, by)), _px(stem), _T_COLOR, 2, lineType=cv2.LINE_AA)
        label = f"{obj.index}: {obj.colors.description}"
        origin = (obj.bbox.x0, max(12, obj.bbox.y0 - 6))
        cv2.putText(out, label, origin, cv2.FONT_HERSHEY_SIMPLEX, 0.4, _SHADOW, 3, cv2.LINE_AA)
        cv2.putText(out, label, origin, cv2.FONT_HERSHEY_SIMPLEX, 0.4, _TEXT, 1, cv2.LINE_AA)
    return out


def _px(point: tuple[float, float]) -> tuple[int, int]:
    return (int(round(point[0])), int(round(point[1])))
