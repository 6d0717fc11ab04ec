"""Visual models (section 3.2): coarse size and shape plus the colour histogram.

A name is given to a view by its nearest stored model within a maximum difference; a
known name gets one more model only when the new view is far enough from its old ones.
The thresholds are MAX_NAME_DIFFERENCE and MIN_NEW_VIEW_DIFFERENCE in perception.config.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from perception.color import matches_color
from perception.config import COLOR_WEIGHT, ELONGATION_WEIGHT, FILL_WEIGHT, SIZE_WEIGHT
from perception.types import COLOR_CLASSES, ColorHistogram, NameMatch, VisualFeatures

__all__ = ["VisualFeatures", "NameMatch", "features_of", "model_distance", "nearest_model",
           "is_new_view", "matches_color"]

def features_of(size: float, elongation: float, fill: float, colors: ColorHistogram) -> VisualFeatures:
    """The model vector of one view; size and shape do not change when it is moved or turned."""
    if size <= 0 or elongation < 1.0 or not 0.0 < fill <= 1.0:
        raise ValueError(f"impossible shape: size {size}, elongation {elongation}, fill {fill}")
    return VisualFeatures(float(size), float(elongation), float(fill), tuple(colors.fractions))


def model_distance(a: VisualFeatures, b: VisualFeatures) -> float:
    """How different two views look: weighted size ratio, shape and colour histogram gaps."""
    if len(a.colors) != len(b.colors) or len(a.colors) != len(COLOR_CLASSES):
        raise ValueError("visual features of different kinds cannot be compared")
    size = abs(math.log(a.size / b.size))
    elongation = abs(math.log(a.elongation / b.elongation))
    fill = abs(a.fill - b.fill)
    color = 0.5 * sum(abs(x - y) for x, y in zip(a.colors, b.colors))
    return SIZE_WEIGHT * size + ELONGATION_WEIGHT * elongation + FILL_WEIGHT * fill + COLOR_WEIGHT * color


def nearest_model(f: VisualFeatures, models: Mapping[str, Sequence[VisualFeatures]],
                  max_difference: float) -> NameMatch | None:
    """The name whose closest model is nearest to `f`, if within `max_difference`."""
    best: NameMatch | None = None
    for name in sorted(models):
        for model in models[name]:
            d = model_distance(f, model)
            if d <= max_difference and (best is None or d < best.distance):
                best = NameMatch(name=name, distance=d)
    return best


def is_new_view(f: VisualFeatures, existing: Sequence[VisualFeatures], min_difference: float) -> bool:
    """Whether `f` is far enough from every stored model of a name to be kept as another."""
    return all(model_distance(f, old) >= min_difference for old in existing)
