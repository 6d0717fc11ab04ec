"""Waiting for the user's hand at the transfer zone, by the camera (paper section 2.3, Fig. 8).

While a hand-off waits, the robot looks at camera frames. Once the view has held still
(the arm at rest at its offer pose, nothing else moving) it snaps that frame as the
background, so only the hand's motion differs from it; then each frame goes to
perception's gesture tracker, and a click inside the transfer zone ends the wait.
The simulator's own knowledge of its simulated hand is not used here.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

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


@dataclass
class ZoneWait:
    """One camera's watch for a click in the transfer zone; call it once per control tick.

    `render` gives one HxWx3 uint8 RGB frame, `sim_time` the simulated clock. Each call
    answers whether the hand has clicked in the zone since the wait began; after a click
    (or `reset`) the next wait snaps a new background.
    """

    render: Callable[[], np.ndarray]
    sim_time: Callable[[], float]
    config: PerceptionConfig
    frame_period: float = FRAME_PERIOD
    settle_frames: int = SETTLE_FRAMES
    frames_seen: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        self._tracker_config = replace(self.config, still_frames=ZONE_STILL_FRAMES, retreat_px=math.inf)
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

    def __call__(self) -> bool:
        now = self.sim_time()
        if now < self._next_frame:
            return False
        self._next_frame = now + self.frame_period
        frame = self.render()
        self.frames_seen += 1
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

    def _near_zone_box(self, x: float, y: float) -> bool:
        zone, tolerance = self.config.transfer_zone, ZONE_CLICK_TOLERANCE_PX
        return zone is not None and zone.x0 - tolerance <= x < zone.x1 + tolerance \
            and zone.y0 - tolerance <= y < zone.y1 + tolerance

    def _near_zone(self, frame: np.ndarray) -> np.ndarray:
        """The frame around the zone; elsewhere the background, so nothing there moves."""
        zone, background = self.config.transfer_zone, self._background
        if zone is None or background is None:
            return frame
        height, width = frame.shape[:2]
        x0, y0 = max(0, zone.x0 - WINDOW_MARGIN_PX), max(0, zone.y0 - WINDOW_MARGIN_PX)
        x1, y1 = min(width, zone.x1 + WINDOW_MARGIN_PX), min(height, zone.y1 + WINDOW_MARGIN_PX)
        near = background.copy()
        near[y0:y1, x0:x1] = frame[y0:y1, x0:x1]
        return near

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
