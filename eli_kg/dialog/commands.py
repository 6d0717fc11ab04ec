"""Which routine each command category runs, and what it needs (data/commands.toml)."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from eli_kg.paths import DATA_DIR


@dataclass(frozen=True)
class CommandSpec:
    """One grammar command (CMD slot value) as a routine call."""

    name: str
    routine: str
    numbers: tuple[float, ...]
    needs: tuple[str, ...]

    @property
    def needs_object(self) -> bool:
        return "unique" in self.needs


@dataclass(frozen=True)
class CommandTable:
    commands: Mapping[str, CommandSpec]
    query_needs: Mapping[str, tuple[str, ...]]

    @classmethod
    def load(cls, path: Path = DATA_DIR / "commands.toml") -> "CommandTable":
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        commands = {
            name: CommandSpec(name, spec["routine"], tuple(float(n) for n in spec.get("numbers", ())),
                              tuple(spec.get("needs", ())))
            for name, spec in data.get("command", {}).items()
        }
        queries = {name: tuple(spec.get("needs", ())) for name, spec in data.get("query", {}).items()}
        return cls(MappingProxyType(commands), MappingProxyType(queries))
