"""Pointing gestures (Figs. 7, 8): background subtraction, the tracked corner, clicks."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from perception.config import PerceptionConfig
from perception.gesture import GestureTracker, nearest_object
from perception.pipeline import perceive
from perception.types import BBox, Click

TAN = (190, 140, 90)
SKIN = (235, 185, 150)
H, W = 120, 160


def scene() -> np.ndarray:
    image = np.zeros((H, W, 3), np.uint8)
    image[:] = TAN
    image[20:40, 100:120] = (30, 60, 220)  # an object far right
    image[30:50, 20:40] = (30, 200, 60)  # an object far left
    return image


def with_hand(background: np.ndarray, tip: tuple[int, int]) -> np.ndarray:
    """The hand comes in from the lower left: a bar from the corner region to its tip."""
    x, y = tip
    frame = background.copy()
    frame[y:H, 0:x + 1] = SKIN
    return frame


def run(tracker: GestureTracker, frames: list[np.ndarray]) -> list[Click]:
    return [c for c in (tracker.update(f) for f in frames) if c is not None]


def test_a_hand_that_reaches_and_stops_clicks_where_its_far_corner_stopped():
    background = scene()
    tracker = GestureTracker(PerceptionConfig(still_frames=2))
    tracker.snapshot(background)
    tips = [(20, 100), (50, 80), (80, 60), (95, 45), (95, 45), (95, 45), (95, 45)]
    clicks = run(tracker, [with_hand(background, t) for t in tips])
    assert clicks == [Click(x=95.0, y=45.0, in_transfer_zone=False)]


def test_a_hand_that_pulls_back_clicks_at_the_farthest_point_it_reached():
    background = scene()
    tracker = GestureTracker(PerceptionConfig(still_frames=5, retreat_px=10.0))
    tracker.snapshot(background)
    tips = [(20, 100), (50, 80), (80, 60), (60, 75), (40, 90)]
    assert run(tracker, [with_hand(background, t) for t in tips]) == [Click(80.0, 60.0, False)]


def test_no_motion_means_no_click_and_small_changes_are_not_motion():
    background = scene()
    tracker = GestureTracker()
    tracker.snapshot(background)
    flicker = background.copy()
    flicker[60:64, 60:64] = SKIN  # 16 pixels: below the motion minimum
    assert run(tracker, [background, flicker, flicker, background]) == []
    assert tracker.motion(flicker) is None


def test_one_gesture_gives_one_click_and_the_next_gesture_another():
    background = scene()
    tracker = GestureTracker(PerceptionConfig(still_frames=1))
    tracker.snapshot(background)
    gesture = [with_hand(background, t) for t in [(50, 80), (90, 50), (90, 50), (90, 50), (90, 50)]]
    clicks = run(tracker, gesture + [background] + gesture)
    assert len(clicks) == 2


def test_a_click_inside_the_transfer_zone_is_marked_for_hand_off():
    background = scene()
    tracker = GestureTracker(PerceptionConfig(still_frames=1, transfer_zone=BBox(20, 70, 50, 100)))
    tracker.snapshot(background)
    (click,) = run(tracker, [with_hand(background, (35, 85))] * 3)
    assert click.in_transfer_zone


def test_the_object_nearest_the_click_is_the_one_whose_box_is_nearest():
    objects = perceive(scene()).objects
    right = [o for o in objects if o.bbox.x0 == 100][0]
    left = [o for o in objects if o.bbox.x0 == 20][0]
    assert nearest_object(Click(95.0, 45.0, False), objects) == right
    assert nearest_object(Click(45.0, 60.0, False), objects) == left
    assert nearest_object(Click(110.0, 30.0, False), objects) == right  # inside its box
    assert nearest_object(Click(10.0, 110.0, False), objects, max_px=20.0) is None
    assert nearest_object(Click(10.0, 110.0, False), ()) is None


def test_tracking_without_a_background_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="snapshot"):
        GestureTracker().update(scene())
    tracker = GestureTracker()
    tracker.snapshot(scene())
    with pytest.raises(ValueError, match="does not match"):
        tracker.update(np.zeros((10, 10, 3), np.uint8))


@settings(max_examples=40, deadline=None)
@given(st.lists(st.one_of(st.none(), st.tuples(st.integers(5, W - 5), st.integers(5, H - 5))), max_size=25))
def test_there_is_at_most_one_click_between_moments_with_no_motion(tips):
    background = scene()
    tracker = GestureTracker(PerceptionConfig(still_frames=1))
    tracker.snapshot(background)
    clicks_since_still = 0
    for tip in tips:
        click = tracker.update(background if tip is None else with_hand(background, tip))
        if tip is None:
            clicks_since_still = 0
            assert click is None
        elif click is not None:
            clicks_since_still += 1
            assert 0 <= click.x < W and 0 <= click.y < H
        assert clicks_since_still <= 1
