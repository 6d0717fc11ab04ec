"""What the robot says, from data/templates/replies.toml (data, not Python strings)."""

from __future__ import annotations

import string
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from eli_kg.paths import TEMPLATES_DIR


@dataclass(frozen=True)
class Replies:
    """Reply templates by key, plus number words ("I see two.")."""

    templates: Mapping[str, str]
    numbers: Mapping[int, str]
    plurals: Mapping[str, str] = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path = TEMPLATES_DIR / "replies.toml") -> "Replies":
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        numbers = {int(k): v for k, v in data.get("number", {}).items()}
        return cls(MappingProxyType(dict(data["reply"])), MappingProxyType(numbers),
                   MappingProxyType(dict(data.get("plural", {}))))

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

    def plural(self, noun: str) -> str:
        """'bottle' -> 'bottles', 'box' -> 'boxes' ([plural] in the templates)."""
        return self.plurals.get(noun, noun + "s")

    def listing(self, parts: list[str]) -> str:
        """'a, b and c' (list_last joins the last two)."""
        if len(parts) < 2:
            return "".join(parts)
        return self.say("list_last", rest=", ".join(parts[:-1]), last=parts[-1])
