"""Which routine each command category runs, and what it needs (data/commands.toml).

The table also says which commands release an object to the person (the supervisor's
dispensing actions) and which one is the robot's pointing gesture, so no code needs to
know a command or routine by its name.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Protocol

from eli_kg.paths import DATA_DIR

COMMANDS_PATH = DATA_DIR / "commands.toml"
NEEDS = frozenset({"unique", "grasp", "reach", "count", "exist", "plural", "which"})  # needs/1 of rules/decide.lp and questions.lp
_COMMAND_KEYS = {"routine": str, "numbers": list, "needs": list, "releases_to_person": bool, "points": bool}


class CommandsError(ValueError):
    """A malformed commands file: where, and what is wrong."""

    def __init__(self, path: Path, line: int | None, key: str, problem: str) -> None:
        super().__init__(f"{path}:{line}: {key}: {problem}" if line is not None else f"{path}: {key}: {problem}")
        self.path, self.line, self.key = path, line, key


class RoutineFacts(Protocol):
    """What the table is checked against on a routine's spec (actuation.routines.RoutineSpec)."""

    @property
    def releases_to_person(self) -> bool: ...

    @property
    def points(self) -> bool: ...  # read-only, as on a frozen RoutineSpec


@dataclass(frozen=True)
class CommandSpec:
    """One grammar command (CMD slot value) as a routine call."""

    name: str
    routine: str
    numbers: tuple[float, ...]
    needs: tuple[str, ...]
    releases_to_person: bool = False  # lets go of the object into the person's hand
    points: bool = False  # the robot's gesture for showing an object

    @property
    def needs_object(self) -> bool:
        return "unique" in self.needs


@dataclass(frozen=True)
class CommandTable:
    commands: Mapping[str, CommandSpec]
    query_needs: Mapping[str, tuple[str, ...]]

    @classmethod
    def load(cls, path: Path = COMMANDS_PATH, routines: Mapping[str, RoutineFacts] | None = None) -> "CommandTable":
        """Read the table; with `routines` (actuation.routines.ROUTINES), check each command's
        routine exists and agrees on releasing to the person and pointing."""
        text = path.read_text(encoding="utf-8")
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            line = re.search(r"line (\d+)", str(err))
            raise CommandsError(path, int(line.group(1)) if line else None, "toml", str(err)) from None
        commands = {name: _command(path, text, name, spec) for name, spec in data.get("command", {}).items()}
        queries = {name: _needs(path, text, f"query.{name}", spec.get("needs", ()))
                   for name, spec in data.get("query", {}).items()}
        table = cls(MappingProxyType(commands), MappingProxyType(queries))
        if len([c for c in commands.values() if c.points]) != 1:
            raise CommandsError(path, None, "points", "exactly one command is the pointing gesture (points = true)")
        if not table.release_commands:
            raise CommandsError(path, None, "releases_to_person", "no command hands an object to the person")
        if routines is not None:
            for spec in commands.values():
                _agrees(path, text, spec, routines)
        return table

    @property
    def release_commands(self) -> frozenset[str]:
        """The commands that let go of an object into the person's hand (dispensing actions)."""
        return frozenset(name for name, spec in self.commands.items() if spec.releases_to_person)

    @property
    def giving(self) -> CommandSpec:
        """The first command that hands an object over: what a request for a named item with no
        verb of its own ("how many Advil ...?") is put to the supervisor as."""
        return next(spec for spec in self.commands.values() if spec.releases_to_person)

    @property
    def pointing(self) -> CommandSpec:
        """The robot's pointing gesture ("Here.", "Do you mean this one?")."""
        return next(spec for spec in self.commands.values() if spec.points)


def _line(text: str, table: str, key: str | None = None) -> int | None:
    found = re.search(rf"^\[{re.escape(table)}\]", text, re.MULTILINE)
    if found is None:
        return None
    start = found.start()
    if key is not None:
        inner = re.compile(rf"^{re.escape(key)}\s*=", re.MULTILINE).search(text, start)
        start = inner.start() if inner is not None else start
    return text.count("\n", 0, start) + 1


def _command(path: Path, text: str, name: str, spec: object) -> CommandSpec:
    table = f"command.{name}"
    if not isinstance(spec, dict):
        raise CommandsError(path, _line(text, table), table, "a command is a table")
    for key, value in spec.items():
        expected = _COMMAND_KEYS.get(key)
        if expected is None:
            raise CommandsError(path, _line(text, table, key), f"{table}.{key}",
                                f"unknown key (known: {', '.join(_COMMAND_KEYS)})")
        if not isinstance(value, expected):
            raise CommandsError(path, _line(text, table, key), f"{table}.{key}", f"should be a {expected.__name__}")
    if "routine" not in spec:
        raise CommandsError(path, _line(text, table), table, "needs routine = \"<RoutineName>\"")
    numbers = spec.get("numbers", [])
    if not all(isinstance(n, (int, float)) and not isinstance(n, bool) for n in numbers):
        raise CommandsError(path, _line(text, table, "numbers"), f"{table}.numbers", "should be a list of numbers")
    return CommandSpec(name, spec["routine"], tuple(float(n) for n in numbers),
                       _needs(path, text, table, spec.get("needs", [])),
                       releases_to_person=spec.get("releases_to_person", False), points=spec.get("points", False))


def _needs(path: Path, text: str, table: str, needs: object) -> tuple[str, ...]:
    if not isinstance(needs, (list, tuple)) or not all(n in NEEDS for n in needs):
        raise CommandsError(path, _line(text, table, "needs"), f"{table}.needs",
                            f"should list some of {', '.join(sorted(NEEDS))}")
    return tuple(needs)


def _agrees(path: Path, text: str, spec: CommandSpec, routines: Mapping[str, RoutineFacts]) -> None:
    table = f"command.{spec.name}"
    routine = routines.get(spec.routine)
    if routine is None:
        raise CommandsError(path, _line(text, table, "routine"), f"{table}.routine",
                            f"there is no routine {spec.routine!r} (known: {', '.join(routines)})")
    if routine.releases_to_person != spec.releases_to_person:
        raise CommandsError(path, _line(text, table), f"{table}.releases_to_person",
                            f"routine {spec.routine} says releases_to_person = {routine.releases_to_person}")
    if spec.points and not routine.points:
        raise CommandsError(path, _line(text, table, "points"), f"{table}.points",
                            f"routine {spec.routine} does not point")
