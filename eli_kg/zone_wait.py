"""Waiting for the user's hand at the transfer zone, by the camera (paper section 2.3, Fig. 8).

While a hand-off waits, the robot looks at camera frames and hands them to perception's
gesture tracker; a click (the hand's corner at rest) inside the transfer zone ends the wait.
The tracker's background is the robot's reference view of the empty zone (remembered from
a look with the arm parked and nothing in the zone), with the pixels the robot covers
itself (its arm, what it holds, the place the object was taken from: `own_pixels`) put
back from that reference: so a hand that came into the zone before the robot began to
watch differs from the background, and counts. Waiting for the object to come back, the
hand that just took it must first be seen to leave. Without a reference view it falls
back to snapping a still frame as the background, which sees only a hand that arrives
after the snap. The simulator's own knowledge of its simulated hand is not used here.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import cv2
import numpy as np

from perception.config import PerceptionConfig
from perception.gesture import GestureTracker, find_motion, motion_mask

FRAME_PERIOD = 0.1  # simulated seconds between the frames looked at while waiting
SETTLE_FRAMES = 2  # this many unchanged frames in a row make the view still enough for a background
# A hand reaching for an offered object slides under the arm, out of the camera's sight, and
# its visible corner can stall for a few frames before it arrives: a click in the zone needs
# the corner to rest this many frames (half a second), and a corner pulling back is no click
# here (the robot must not let go of an object to a hand that has not come).
ZONE_STILL_FRAMES = 5
# Only motion near the zone counts: the user's hand resting elsewhere in view when the
# background was snapped (holding what it took, before bringing it back) must not be tracked.
WINDOW_MARGIN_PX = 60
# The hand resting at the offered object is partly hidden under the arm and the object, so
# its visible corner can stop just short of the zone's box (measured: 1 px below it, the
# hand never moving again): a resting corner this close to the box is in the zone.
ZONE_CLICK_TOLERANCE_PX = 20
# The robot's model of its own arm and of what it holds is drawn a little larger than it
# is seen, so their edges (and a held object hanging a little off) do not read as a hand.
_OWN_GROWTH = np.ones((9, 9), np.uint8)
# Against the reference view a hand is a large region (from above, some 8,000 pixels at the
# zone); what is left of the robot's own outline, or of the object slipping in its fingers,
# is far smaller and must never pass for a hand that would be let go to.
HAND_MIN_PIXELS = 1000
RIM_POINTS = 16  # points on each rim of a solid drawn into the image


@dataclass
class ZoneWait:
    """One camera's watch for a click in the transfer zone; call it once per control tick.

    `render` gives one HxWx3 uint8 RGB frame, `sim_time` the simulated clock. Each call
    answers whether the hand has clicked in the zone since the wait began; after a click
    (or `reset`) the next wait starts afresh (a new reference or background).
    """

    render: Callable[[], np.ndarray]
    sim_time: Callable[[], float]
    config: PerceptionConfig
    frame_period: float = FRAME_PERIOD
    settle_frames: int = SETTLE_FRAMES
    # the empty zone's view (HxWx3 uint8), or None when the robot has none
    reference: Callable[[], np.ndarray | None] = lambda: None
    # HxW bool: where the robot itself (arm, held object, the place it took it from) covers the view
    own_pixels: Callable[[], np.ndarray | None] = lambda: None
    # whether the robot holds the object out (else it waits for the object to be brought back)
    offering: Callable[[], bool] = lambda: True
    frames_seen: int = field(default=0, init=False)
    present_clicks: int = field(default=0, init=False)  # clicks of a hand that was already there when watching began

    def __post_init__(self) -> None:
        self._tracker_config = replace(self.config, still_frames=ZONE_STILL_FRAMES, retreat_px=math.inf)
        self._reference_config = replace(self._tracker_config,
                                         motion_min_pixels=max(self.config.motion_min_pixels, HAND_MIN_PIXELS))
        self.reset()

    def reset(self) -> None:
        """Forget the background and any gesture: the next call starts a new wait."""
        # Only the largest changed region: the offered object creeping in the fingers is a
        # small change in the zone that would otherwise pin the corner there.
        self._tracker = GestureTracker(self._tracker_config, largest_blob=True)
        self._background: np.ndarray | None = None
        self._previous: np.ndarray | None = None
        self._still = 0
        self._next_frame = -math.inf
        self._against: np.ndarray | None = None  # the reference view this wait compares with
        self._must_leave = False  # a hand in the zone is the one that just took the object
        self._first_seen: bool | None = None  # has a hand been at the zone ever since the first frame?

    def __call__(self) -> bool:
        now = self.sim_time()
        if now < self._next_frame:
            return False
        self._next_frame = now + self.frame_period
        frame = self.render()
        self.frames_seen += 1
        if self._against is None and self._background is None:
            reference = self.reference()
            if reference is not None and reference.shape == frame.shape:
                self._against = reference
                self._tracker = GestureTracker(self._reference_config, largest_blob=True)
                self._tracker.snapshot(reference)
                self._must_leave = not self.offering()
        if self._against is not None:
            return self._watch_against_reference(frame, self._against)
        if self._background is None:
            self._settle(frame)
            return False
        click = self._tracker.update(self._near_zone(frame))
        if click is None:
            return False
        if click.in_transfer_zone or self._near_zone_box(click.x, click.y):
            self.reset()
            return True
        # Something came to rest outside the zone (the arm settling on its joints, a hand
        # pausing on its way): that is part of the still scene now; watch for the next gesture.
        self._background = frame
        self._tracker.snapshot(frame)
        return False

    def _watch_against_reference(self, frame: np.ndarray, reference: np.ndarray) -> bool:
        """One frame against the empty zone's view, the robot's own pixels taken from it."""
        near = self._window(frame, reference)
        own = self.own_pixels()
        if own is not None and own.shape == frame.shape[:2]:
            grown = cv2.dilate(own.astype(np.uint8), _OWN_GROWTH) > 0
            near[grown] = reference[grown]
        seen = self._tracker.motion(near)
        at_zone = seen is not None and self._near_zone_box(*seen.corner)
        if self._first_seen is None or not at_zone:
            self._first_seen = at_zone  # there from the first frame on, never gone in between
        if self._must_leave:
            self._must_leave = at_zone  # armed once the hand that took the object is gone from the zone
            return False
        click = self._tracker.update(near)
        if click is None:
            return False
        if click.in_transfer_zone or self._near_zone_box(click.x, click.y):
            self.present_clicks += bool(self._first_seen)
            self.reset()
            return True
        self._tracker.snapshot(reference)  # at rest outside the zone: watch it come on (re-armed)
        return False

    def _window(self, frame: np.ndarray, outside: np.ndarray) -> np.ndarray:
        """The frame around the zone; elsewhere `outside`, so nothing there moves."""
        zone = self.config.transfer_zone
        if zone is None:
            return frame.copy()
        height, width = frame.shape[:2]
        x0, y0 = max(0, zone.x0 - WINDOW_MARGIN_PX), max(0, zone.y0 - WINDOW_MARGIN_PX)
        x1, y1 = min(width, zone.x1 + WINDOW_MARGIN_PX), min(height, zone.y1 + WINDOW_MARGIN_PX)
        near = outside.copy()
        near[y0:y1, x0:x1] = frame[y0:y1, x0:x1]
        return near

    def _near_zone_box(self, x: float, y: float) -> bool:
        zone, tolerance = self.config.transfer_zone, ZONE_CLICK_TOLERANCE_PX
        return zone is not None and zone.x0 - tolerance <= x < zone.x1 + tolerance \
            and zone.y0 - tolerance <= y < zone.y1 + tolerance

    def _near_zone(self, frame: np.ndarray) -> np.ndarray:
        """The frame around the zone; elsewhere the background, so nothing there moves."""
        if self._background is None:
            return frame
        return self._window(frame, self._background)

    def _settle(self, frame: np.ndarray) -> None:
        """Count frames unchanged from the one before; enough of them make the background."""
        cfg = self.config
        unchanged = self._previous is not None and find_motion(
            motion_mask(frame, self._previous, cfg.motion_threshold), cfg.motion_min_pixels) is None
        self._still = self._still + 1 if unchanged else 0
        self._previous = frame
        if self._still >= self.settle_frames:
            self._background = frame
            self._tracker.snapshot(frame)


def solid_pixels(project: Callable[[tuple[float, float, float]], tuple[float, float]], shape: tuple[int, int],
                 centre: tuple[float, float], radius: float, bottom: float, top: float) -> np.ndarray:
    """HxW bool: where an upright cylinder (table metres) covers the image, drawn with the
    camera's projection `project`: the hull of its bottom and top rims."""
    rims = [project((centre[0] + radius * math.cos(a), centre[1] + radius * math.sin(a), z))
            for z in (bottom, top) for a in np.linspace(0.0, 2 * math.pi, RIM_POINTS, endpoint=False)]
    mask = np.zeros(shape, np.uint8)
    hull = cv2.convexHull(np.array(rims, np.float32)).astype(np.int32)
    cv2.fillConvexPoly(mask, hull, 1)
    return mask > 0
