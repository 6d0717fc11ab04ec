"""The thresholds of the spatial, size and shape rules, read from data/spatial.toml.

One file sets them; they reach rules/relations.lp and rules/measures.lp as #const values
(facts.rule_constants), and describe.py names shapes with the same numbers. A bad file
is reported with its path and the key that is wrong.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from eli_kg.paths import DATA_DIR

SPATIAL_FILE = DATA_DIR / "spatial.toml"
_KEYS = {
    "relations": ("near_gap_mm", "side_cone_pct", "between_off_mm"),
    "grades": ("clearly_pct", "same_pct"),
    "shapes": ("round_tall_pct", "ball_low_pct"),
}


class SpatialConfigError(ValueError):
    """data/spatial.toml cannot be used: which file and what is wrong."""


@dataclass(frozen=True)
class SpatialConfig:
    """Every threshold, by the name the rules know it by (millimetres, percent)."""

    values: tuple[tuple[str, int], ...]

    def constants(self) -> dict[str, int]:
        return dict(self.values)

    def __getitem__(self, name: str) -> int:
        return dict(self.values)[name]


def read_spatial(path: Path) -> SpatialConfig:
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise SpatialConfigError(f"{path}: {err}") from None
    values: list[tuple[str, int]] = []
    for section, keys in _KEYS.items():
        for key in keys:
            value = table.get(section, {}).get(key)
            if not isinstance(value, int) or isinstance(value, bool) or value <= 0:
                raise SpatialConfigError(f"{path}: [{section}] {key} must be a positive whole number, not {value!r}")
            values.append((key, value))
    return SpatialConfig(tuple(values))


@cache
def load_spatial() -> SpatialConfig:
    """The shipped thresholds (read once: the file is data, like the templates)."""
    return read_spatial(SPATIAL_FILE)
