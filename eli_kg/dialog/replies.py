"""What the robot says, from data/templates/replies.toml (data, not Python strings)."""

from __future__ import annotations

import string
import tomllib
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from eli_kg.paths import TEMPLATES_DIR


@dataclass(frozen=True)
class Replies:
    """Reply templates by key, plus number words ("I see two.")."""

    templates: Mapping[str, str]
    numbers: Mapping[int, str]

    @classmethod
    def load(cls, path: Path = TEMPLATES_DIR / "replies.toml") -> "Replies":
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        numbers = {int(k): v for k, v in data.get("number", {}).items()}
        return cls(MappingProxyType(dict(data["reply"])), MappingProxyType(numbers))

    def say(self, key: str, **fields: object) -> str:
        """Fill one template; a field the template names but the caller lacks is an error."""
        template = self.templates[key]
        names = {name for _, name, _, _ in string.Formatter().parse(template) if name}
        missing = names - fields.keys()
        if missing:
            raise KeyError(f"reply {key!r} needs {sorted(missing)}")
        return template.format(**fields)

    def number(self, n: int) -> str:
        return self.numbers.get(n, str(n))
