"""Scene files (TOML, `data/scenes/*.toml`) to typed scene descriptions.

A scene names the objects on the table: shape, size, colour, place, optional cap,
yaw and mass. Mistakes in a file give a `SceneError` naming the file and the object.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from .constants import DEFAULT_MASS

SHAPES = ("box", "cylinder", "sphere")

# The 9 colour words of the paper's semantic colour classes, as rendered RGB.
COLOR_WORDS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.08, 0.08),
    "orange": (0.95, 0.50, 0.05),
    "yellow": (0.95, 0.90, 0.10),
    "green": (0.15, 0.70, 0.15),
    "blue": (0.10, 0.25, 0.90),
    "violet": (0.55, 0.15, 0.80),
    "black": (0.05, 0.05, 0.05),
    "gray": (0.50, 0.50, 0.50),
    "white": (0.97, 0.97, 0.97),
}


class SceneError(ValueError):
    """A scene file that cannot be used; the message names the file and the fault."""


@dataclass(frozen=True)
class SceneObjectSpec:
    """One object of a scene: size in metres (cylinder: diameter, diameter, height)."""

    id: str
    shape: str
    size: tuple[float, float, float]
    color: tuple[float, float, float]
    at: tuple[float, float]
    cap: tuple[float, float, float] | None = None
    yaw: float = 0.0
    mass: float = DEFAULT_MASS

    @property
    def width(self) -> float:
        """The narrowest horizontal extent: what the gripper has to span."""
        return min(self.size[0], self.size[1])

    @property
    def height(self) -> float:
        return self.size[2]


@dataclass(frozen=True)
class Scene:
    """A named set of objects on the table."""

    name: str
    objects: tuple[SceneObjectSpec, ...]

    def get(self, object_id: str) -> SceneObjectSpec:
        for spec in self.objects:
            if spec.id == object_id:
                return spec
        raise KeyError(object_id)


def parse_color(value: object, where: str) -> tuple[float, float, float]:
    """A colour word or [r, g, b] in 0..1 to an RGB triple."""
    if isinstance(value, str):
        if value not in COLOR_WORDS:
            raise SceneError(f"{where}: unknown colour {value!r} (use one of {', '.join(COLOR_WORDS)} or [r, g, b])")
        return COLOR_WORDS[value]
    if isinstance(value, list) and len(value) == 3 and all(isinstance(c, (int, float)) for c in value):
        rgb = tuple(float(c) for c in value)
        if all(0.0 <= c <= 1.0 for c in rgb):
            return (rgb[0], rgb[1], rgb[2])
    raise SceneError(f"{where}: colour must be a colour word or [r, g, b] in 0..1, not {value!r}")


def _numbers(value: object, count: int, where: str, field: str) -> tuple[float, ...]:
    if not (isinstance(value, list) and len(value) == count and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        raise SceneError(f"{where}: {field} must be a list of {count} numbers, not {value!r}")
    numbers = tuple(float(v) for v in value)
    if not all(math.isfinite(v) for v in numbers):
        raise SceneError(f"{where}: {field} must be finite")
    return numbers


def parse_object(table: dict[str, object], where: str) -> SceneObjectSpec:
    """One `[[object]]` table to a spec, checking every field."""
    known = {"id", "shape", "size", "color", "at", "cap", "yaw", "mass"}
    unknown = sorted(set(table) - known)
    if unknown:
        raise SceneError(f"{where}: unknown field(s) {', '.join(unknown)}")
    object_id = table.get("id")
    if not isinstance(object_id, str) or not object_id:
        raise SceneError(f"{where}: every object needs a non-empty string id")
    where = f"{where} ({object_id})"
    shape = table.get("shape")
    if shape not in SHAPES:
        raise SceneError(f"{where}: shape must be one of {', '.join(SHAPES)}, not {shape!r}")
    size = _numbers(table.get("size"), 3, where, "size")
    if min(size) <= 0:
        raise SceneError(f"{where}: size must be positive")
    if shape == "cylinder" and size[0] != size[1]:
        raise SceneError(f"{where}: a cylinder's size is [diameter, diameter, height]")
    if shape == "sphere" and not (size[0] == size[1] == size[2]):
        raise SceneError(f"{where}: a sphere's size is [diameter, diameter, diameter]")
    if "color" not in table:
        raise SceneError(f"{where}: color is required")
    color = parse_color(table["color"], where)
    at = _numbers(table.get("at"), 2, where, "at")
    cap = parse_color(table["cap"], where) if "cap" in table else None
    yaw = table.get("yaw", 0.0)
    mass = table.get("mass", DEFAULT_MASS)
    if not isinstance(yaw, (int, float)) or isinstance(yaw, bool) or not math.isfinite(yaw):
        raise SceneError(f"{where}: yaw must be a number of radians")
    if not isinstance(mass, (int, float)) or isinstance(mass, bool) or not (mass >= 0 and math.isfinite(mass)):
        raise SceneError(f"{where}: mass must be a number of kilograms, 0 for a fixed object")
    return SceneObjectSpec(
        id=object_id,
        shape=str(shape),
        size=(size[0], size[1], size[2]),
        color=color,
        at=(at[0], at[1]),
        cap=cap,
        yaw=float(yaw),
        mass=float(mass),
    )


def scene_path(name_or_path: str | Path, scenes_dir: Path) -> Path:
    """A scene name (`fig14`, a file in `scenes_dir`) or a path to the file it means."""
    candidate = Path(name_or_path)
    if candidate.suffix == ".toml" or candidate.exists():
        return candidate
    return scenes_dir / f"{name_or_path}.toml"


def available_scenes(scenes_dir: Path) -> list[str]:
    """Names of the scenes in `scenes_dir` (the shipped ones are in `data/scenes/`)."""
    return sorted(path.stem for path in scenes_dir.glob("*.toml"))


def load_scene(name_or_path: str | Path, scenes_dir: Path) -> Scene:
    """Read a scene by name (from `scenes_dir`, which the caller knows: actuation knows no
    project folders) or by path; `SceneError` (with file and object) on any fault."""
    path = scene_path(name_or_path, scenes_dir)
    if not path.is_file():
        raise SceneError(f"no scene {str(name_or_path)!r} (looked for {path}; shipped: {', '.join(available_scenes(scenes_dir))})")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as err:
        raise SceneError(f"{path}: {err}") from None
    name = data.get("name", path.stem)
    if not isinstance(name, str):
        raise SceneError(f"{path}: name must be a string")
    raw_objects = data.get("object", [])
    if not isinstance(raw_objects, list):
        raise SceneError(f"{path}: objects are written as [[object]] tables")
    objects = tuple(parse_object(raw, f"{path} object {index + 1}") for index, raw in enumerate(raw_objects))
    ids = [spec.id for spec in objects]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise SceneError(f"{path}: duplicate object id(s) {', '.join(duplicates)}")
    return Scene(name=name, objects=objects)
