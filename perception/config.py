"""Every tunable number of perception, with its unit, in one place.

PerceptionConfig is passed explicitly to each stage; the visual-model thresholds
(maximum naming difference, new-view difference) are the named constants below.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from perception.types import BBox

# Visual models (section 3.2): distances are in model_distance units (see models.py).
MAX_NAME_DIFFERENCE = 0.35
"""A view is given a stored name only when its nearest model is at most this far."""
MIN_NEW_VIEW_DIFFERENCE = 0.08
"""A known name gets another model only when the new view is at least this far from all."""
MINOR_COLOR_SHARE = 0.10
"""'The red one' may select an object with at least this fraction of red pixels
(also the dialog rules' minor_share, handed to rules/reference.lp by eli_kg/reasoning/facts.py)."""

# Weights of the visual-model distance: size (log ratio), elongation, fill, colour (L1/2).
SIZE_WEIGHT = 1.0
ELONGATION_WEIGHT = 0.25
FILL_WEIGHT = 2.0
COLOR_WEIGHT = 1.0


@dataclass(frozen=True)
class HueBand:
    """A colour class covering hues from `start` (inclusive) to `end` (exclusive), degrees."""

    name: str
    start: float
    end: float


DEFAULT_HUE_BANDS: tuple[HueBand, ...] = (
    HueBand("red", 0.0, 14.0),
    HueBand("orange", 14.0, 42.0),
    HueBand("yellow", 42.0, 72.0),
    HueBand("green", 72.0, 165.0),
    HueBand("blue", 165.0, 255.0),
    HueBand("violet", 255.0, 320.0),
    HueBand("red", 320.0, 360.0),
)


@dataclass(frozen=True)
class PerceptionConfig:
    """Thresholds of every stage; the defaults suit the 640x480 overhead camera."""

    # Table from colour (Figs. 2, 3).
    max_boost: float = 5.0
    peak_fraction: float = 0.05
    histogram_smoothing: int = 5
    bound_margin: float = 6.0
    # Table from depth (Fig. 4).
    table_source: str = "color"  # "color" | "depth": which table model perceive() uses
    depth_strips: int = 16
    depth_tolerance_m: float = 0.006
    depth_line_tolerance: float = 0.02  # relative spread of compatible strip slopes
    focal_px: float | None = None  # the camera's focal length in pixels: heights from depth need it
    # Objects (Fig. 5).
    smoothing_px: int = 5
    min_object_pixels: int = 40
    base_lower_fraction: float = 0.3
    nadir_px: tuple[float, float] | None = None  # image point below the camera; None: the centre
    # Colour (Fig. 6), HSI with intensity in 0..255.
    shrink_px: int = 1
    white_intensity: float = 175.0
    black_intensity: float = 45.0
    gray_saturation: float = 0.18
    hue_bands: tuple[HueBand, ...] = DEFAULT_HUE_BANDS
    single_color_ratio: float = 2.0
    extra_color_share: float = 0.30
    # Gesture (Figs. 7, 8).
    motion_threshold: int = 40
    motion_min_pixels: int = 150
    still_px: float = 3.0
    still_frames: int = 2
    retreat_px: float = 12.0
    transfer_zone: BBox | None = field(default=None)

    def __post_init__(self) -> None:
        edges = [0.0] + [band.end for band in self.hue_bands]
        starts = [band.start for band in self.hue_bands]
        if starts != edges[:-1] or edges[-1] != 360.0:
            raise ValueError("hue_bands must be contiguous, in order, from 0 to 360 degrees")
        if self.table_source not in ("color", "depth"):
            raise ValueError(f"table_source must be 'color' or 'depth', not {self.table_source!r}")
