"""Plain frozen dataclasses that perception hands to the rest of ELI.

Pixel coordinates are (x, y) = (column, row) with the origin at the top-left of the
image; table coordinates are metres in the table frame (x to the user's right, y away).
No masks or images leave perception: only these records.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

COLOR_CLASSES: tuple[str, ...] = (
    "red", "orange", "yellow", "green", "blue", "violet", "black", "gray", "white",
)


@dataclass(frozen=True)
class BBox:
    """Axis-parallel box in pixels: x0 <= x < x1, y0 <= y < y1 (inclusive-exclusive)."""

    x0: int
    y0: int
    x1: int
    y1: int

    @property
    def width(self) -> int:
        """Number of columns covered."""
        return self.x1 - self.x0

    @property
    def height(self) -> int:
        """Number of rows covered."""
        return self.y1 - self.y0

    def contains(self, x: float, y: float) -> bool:
        """Whether pixel position (x, y) lies inside the box."""
        return self.x0 <= x < self.x1 and self.y0 <= y < self.y1

    def distance_to(self, x: float, y: float) -> float:
        """Euclidean distance in pixels from (x, y) to the box (0 inside)."""
        dx = max(self.x0 - x, 0.0, x - (self.x1 - 1))
        dy = max(self.y0 - y, 0.0, y - (self.y1 - 1))
        return float((dx * dx + dy * dy) ** 0.5)


@dataclass(frozen=True)
class ColorHistogram:
    """Fractions of an object's pixels in each of the 9 colour classes (Fig. 6)."""

    fractions: tuple[float, ...]
    description: str

    def share(self, name: str) -> float:
        """Fraction of pixels of colour `name` (one of COLOR_CLASSES)."""
        if name not in COLOR_CLASSES:
            raise ValueError(f"unknown colour {name!r}; expected one of {', '.join(COLOR_CLASSES)}")
        return self.fractions[COLOR_CLASSES.index(name)]

    @property
    def dominant(self) -> str:
        """The colour with the largest bin."""
        best = max(range(len(COLOR_CLASSES)), key=lambda i: self.fractions[i])
        return COLOR_CLASSES[best]


@dataclass(frozen=True)
class VisualFeatures:
    """A visual model (section 3.2): coarse size and shape, then the colour histogram.

    size: the square root of the object's area, in centimetres when a homography is known,
    else in pixels; elongation: length over width (1 for a disc or a square); fill: the
    share of its enclosing rectangle it covers (a box from above nearly 1, a disc pi/4);
    colors: the fractions of its pixels in each of COLOR_CLASSES, in that order.
    """

    size: float
    elongation: float
    fill: float
    colors: tuple[float, ...]

    @property
    def vector(self) -> tuple[float, ...]:
        """The numbers as memory stores them (eli:featureVector): size, elongation, fill,
        then the colour fractions."""
        return (self.size, self.elongation, self.fill, *self.colors)

    @staticmethod
    def from_vector(values: Sequence[float]) -> VisualFeatures:
        """Features read back from their stored `vector`."""
        if len(values) < 3:
            raise ValueError(f"a visual-features vector starts with size, elongation and fill, got {tuple(values)}")
        return VisualFeatures(float(values[0]), float(values[1]), float(values[2]), tuple(float(v) for v in values[3:]))


@dataclass(frozen=True)
class NameMatch:
    """The best stored model for a view: its name and how far it was."""

    name: str
    distance: float


@dataclass(frozen=True)
class Solid:
    """An object as the depth image shows it: a box or an upright cylinder on the table.

    centre: the footprint's centre (table metres); length >= width its sides (a cylinder:
    both its diameter); angle: table radians of the long side; height: its top above the
    table, metres.
    """

    shape: str  # "box" | "cylinder"
    centre: tuple[float, float]
    length: float
    width: float
    angle: float
    height: float
    top_width: float | None = None  # a narrower top (a bottle's cap) seen from above: its width, metres
    shoulder: float | None = None  # ... and where the wide body under it ends, metres above the table


@dataclass(frozen=True)
class DetectedObject:
    """One object blob on the table and its properties (Fig. 5).

    index: position in left-to-right order; pixels: blob size (the paper's "biggest");
    axis_angle: axis of least inertia in the image, radians in [0, pi], pointing down the
    image; base_px: the base point; table_xy: the base point on the table (metres) when a
    homography was given; approach_angle: the axis in the table frame, pointing from the
    base towards the robot (+y side), radians; width_m: the characteristic width.
    """

    index: int
    pixels: int
    bbox: BBox
    centroid_px: tuple[float, float]
    axis_angle: float
    base_px: tuple[float, float]
    table_xy: tuple[float, float] | None
    approach_angle: float | None
    width_m: float | None
    colors: ColorHistogram
    features: VisualFeatures
    face_angle: float | None = None  # table radians of a side of the blob's enclosing rectangle (a box's face)
    height_m: float | None = None  # its top above the table, metres (from depth)
    solid: Solid | None = None  # its footprint and height (from depth and the homography)


@dataclass(frozen=True)
class ColorTableModel:
    """Table colour as ranges of the boosted opponent values R-G and Y-B (Fig. 3)."""

    rg_peak: float
    rg_low: float
    rg_high: float
    yb_peak: float
    yb_low: float
    yb_high: float


@dataclass(frozen=True)
class DepthTableModel:
    """Table plane from depth (Fig. 4): inverse depth 1/d = a*x + b*y + c over pixels."""

    a: float
    b: float
    c: float
    strips_used: int
    tolerance_m: float


@dataclass(frozen=True)
class Percept:
    """Everything one camera frame showed: the table model and the objects on it."""

    objects: tuple[DetectedObject, ...]
    table: ColorTableModel | DepthTableModel
    width: int
    height: int
    table_pixels: int


@dataclass(frozen=True)
class Click:
    """A pointing gesture turned into a mouse click (Figs. 7, 8)."""

    x: float
    y: float
    in_transfer_zone: bool
