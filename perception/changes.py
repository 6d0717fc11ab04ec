"""What changed on the table between two looks: which objects moved, fell or vanished.

Objects are matched by dominant colour and footprint (from depth); an object is judged
only where the second look could see it: a mask of pixels known to be hidden (the
robot's own arm, drawn from its model) leaves those objects unjudged rather than gone.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass

import numpy as np

from perception.types import BBox, DetectedObject, Percept

MOVED_DISTANCE = 0.01  # metres a footprint may shift before the object counts as moved
TOPPLED_DROP = 0.015  # metres (and share, below) an object's top may sink before it has fallen over
TOPPLED_SHARE = 0.15
MATCH_RADIUS = 0.12  # metres: farther than this, a same-coloured object is another object
HIDDEN_MARGIN_PX = 6  # pixels around an object that must be in view for it to be judged


@dataclass(frozen=True)
class Change:
    """One object of the first look that is not as it was: `index` in that look's percept."""

    index: int
    kind: str  # "moved" | "toppled" | "gone"
    distance: float  # metres its footprint moved (0 when gone)
    seen_as: int | None = None  # found_again: its index in the second look (None when gone)


def scene_changes(before: Percept, after: Percept, hidden: np.ndarray | None = None,
                  ignore: Collection[int] = ()) -> tuple[Change, ...]:
    """Objects of `before` (except `ignore`) that moved, toppled or vanished in `after`;
    `hidden` (HxW bool) marks pixels the second look could not see."""
    visible_after = [d for d in after.objects if d.solid is not None and not _hidden(d.bbox, hidden)]
    changes = []
    for d in before.objects:
        if d.index in ignore or d.solid is None or _hidden(d.bbox, hidden):
            continue
        same = [a for a in visible_after if a.colors.dominant == d.colors.dominant]
        if not same:
            changes.append(Change(d.index, "gone", 0.0))
            continue
        match = min(same, key=lambda a: _gap(a, d))
        distance = _gap(match, d)
        if distance > MATCH_RADIUS:
            changes.append(Change(d.index, "gone", 0.0))
        elif match.solid is not None and d.solid.height - match.solid.height > max(TOPPLED_DROP, TOPPLED_SHARE * d.solid.height):
            changes.append(Change(d.index, "toppled", distance))
        elif distance > MOVED_DISTANCE:
            changes.append(Change(d.index, "moved", distance))
    return tuple(changes)


def _gap(a: DetectedObject, b: DetectedObject) -> float:
    assert a.solid is not None and b.solid is not None
    return math.dist(a.solid.centre, b.solid.centre)


def _hidden(box: BBox, hidden: np.ndarray | None) -> bool:
    if hidden is None:
        return False
    h, w = hidden.shape
    m = HIDDEN_MARGIN_PX
    region = hidden[max(0, box.y0 - m):min(h, box.y1 + m), max(0, box.x0 - m):min(w, box.x1 + m)]
    return bool(region.any())


def found_again(index: int, before: Percept, after: Percept) -> Change | None:
    """Where object `index` of `before` is in `after`, however far it went (a dropped object):
    the nearest same-coloured object of `after` that is not one of the others of `before`
    still in their places. None: it is where it was; "gone": nowhere in view."""
    lost = next((d for d in before.objects if d.index == index and d.solid is not None), None)
    if lost is None:
        return None
    others = [d for d in before.objects if d.index != index and d.solid is not None]
    free = [a for a in after.objects if a.solid is not None and a.colors.dominant == lost.colors.dominant
            and not any(o.colors.dominant == a.colors.dominant and _gap(a, o) <= MOVED_DISTANCE for o in others)]
    if not free:
        return Change(index, "gone", 0.0)
    match = min(free, key=lambda a: _gap(a, lost))
    distance = _gap(match, lost)
    assert lost.solid is not None and match.solid is not None
    if lost.solid.height - match.solid.height > max(TOPPLED_DROP, TOPPLED_SHARE * lost.solid.height):
        return Change(index, "toppled", distance, match.index)
    return Change(index, "moved", distance, match.index) if distance > MOVED_DISTANCE else None
