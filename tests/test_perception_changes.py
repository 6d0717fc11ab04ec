"""What changed between two looks: moved, fallen, gone, or not judged where hidden."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from conftest import detected, percept
from perception.changes import scene_changes
from perception.types import Solid


def solid_object(index: int, x: float, colour: str, height: float = 0.1, shape: str = "cylinder"):
    d = detected(index, 100 + 200 * index, (x, 0.0), {colour: 1.0})
    return replace(d, solid=Solid(shape, (x, 0.0), 0.05, 0.05, 0.0, height), height_m=height)


def test_nothing_changed_is_no_change() -> None:
    before = percept(solid_object(0, -0.1, "red"), solid_object(1, 0.1, "blue"))
    assert scene_changes(before, before) == ()


def test_a_moved_a_fallen_and_a_vanished_object_are_told_apart() -> None:
    before = percept(solid_object(0, -0.1, "red"), solid_object(1, 0.0, "green"), solid_object(2, 0.1, "blue"))
    after = percept(solid_object(0, -0.08, "red"), solid_object(1, 0.004, "green", height=0.05, shape="box"))
    kinds = {c.index: c.kind for c in scene_changes(before, after)}
    assert kinds == {0: "moved", 1: "toppled", 2: "gone"}


def test_objects_the_arm_hides_are_not_judged_and_the_target_is_left_out() -> None:
    before = percept(solid_object(0, -0.1, "red"), solid_object(1, 0.1, "blue"))
    after = percept()
    hidden = np.zeros((480, 640), bool)
    hidden[110:120, 95:105] = True  # over object 0's box
    assert [c.index for c in scene_changes(before, after, hidden)] == [1]
    assert scene_changes(before, after, hidden, ignore={1}) == ()
