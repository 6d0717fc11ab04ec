"""Script files (transcripts to replay): utterances, `@` user actions, `#` comments.

DESIGN.md contract, plus `@scene NAME` (the user sets up another table) and
`@say FILE.wav` (a recording instead of typed text).
"""

from __future__ import annotations

import enum
import shlex
from dataclasses import dataclass
from pathlib import Path

from eli_kg.clock import parse_step, parse_time_of_day


class ActionKind(enum.Enum):
    POINT = "point"  # @point ID
    MOVE = "move"  # @move ID X Y [YAW]
    REMOVE = "remove"  # @remove ID
    CLOCK = "clock"  # @clock +4h, or @clock HH:MM: the next such time of day
    SCENE = "scene"  # @scene NAME|PATH
    SAY = "say"  # @say FILE.wav


@dataclass(frozen=True)
class UserAction:
    kind: ActionKind
    object_id: str | None = None
    x: float | None = None
    y: float | None = None
    yaw: float | None = None
    seconds: float | None = None
    path: str | None = None
    time_of_day: tuple[int, int] | None = None  # @clock HH:MM (local time)


@dataclass(frozen=True)
class Utterance:
    text: str


@dataclass(frozen=True)
class ScriptLine:
    number: int
    item: UserAction | Utterance


class ScriptError(ValueError):
    def __init__(self, path: str, line: int, reason: str):
        self.path, self.line, self.reason = path, line, reason
        super().__init__(f"{path}:{line}: {reason}")


def parse_action(text: str) -> UserAction:
    """'@point blue_block' -> UserAction; ValueError says what is wrong."""
    words = shlex.split(text[1:])
    if not words:
        raise ValueError("an empty @ action")
    verb, args = words[0].lower(), words[1:]
    try:
        kind = ActionKind(verb)
    except ValueError:
        raise ValueError(f"unknown action @{verb} (use @point, @move, @remove, @clock, @scene, @say)") from None
    arity = {ActionKind.POINT: (1, 1), ActionKind.REMOVE: (1, 1), ActionKind.MOVE: (3, 4),
             ActionKind.CLOCK: (1, 1), ActionKind.SCENE: (1, 1), ActionKind.SAY: (1, 1)}[kind]
    if not arity[0] <= len(args) <= arity[1]:
        raise ValueError(f"@{verb} takes {arity[0]}" + (f" to {arity[1]}" if arity[1] != arity[0] else "")
                         + f" argument(s), got {len(args)}")
    if kind is ActionKind.MOVE:
        try:
            numbers = [float(a) for a in args[1:]]
        except ValueError:
            raise ValueError(f"@move needs numbers for X Y [YAW], got {' '.join(args[1:])!r}") from None
        return UserAction(kind, object_id=args[0], x=numbers[0], y=numbers[1],
                          yaw=numbers[2] if len(numbers) > 2 else None)
    if kind is ActionKind.CLOCK:
        at = parse_time_of_day(args[0])
        if at is not None:
            return UserAction(kind, time_of_day=at)
        return UserAction(kind, seconds=parse_step(args[0]).total_seconds())
    if kind in (ActionKind.SCENE, ActionKind.SAY):
        return UserAction(kind, path=args[0])
    return UserAction(kind, object_id=args[0])


def parse_script(text: str, path: str = "<script>") -> list[ScriptLine]:
    lines: list[ScriptLine] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("@"):
            try:
                lines.append(ScriptLine(number, parse_action(line)))
            except ValueError as err:
                raise ScriptError(path, number, str(err)) from None
        else:
            lines.append(ScriptLine(number, Utterance(line)))
    return lines


def decode_text(data: bytes, where: str, first_line: int = 1) -> str:
    """UTF-8 bytes to text; ScriptError names the line (and column) of the first bad byte."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = first_line + data.count(b"\n", 0, err.start)
        column = err.start - (data.rfind(b"\n", 0, err.start) + 1) + 1
        raise ScriptError(where, line, f"not UTF-8 text (byte 0x{data[err.start]:02x} at column {column})") from None


def load_script(path: Path) -> list[ScriptLine]:
    """Read and parse a script file; OSError if it cannot be read, ScriptError for a bad line."""
    return parse_script(decode_text(path.read_bytes(), str(path)), str(path))
