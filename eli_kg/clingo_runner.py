"""Running a clingo program: read it, check it, ground it with facts, solve, read the shown atoms.

Both the dialog rules (eli_kg/reasoning/) and the supervisor (eli_kg/supervisor/rules.py)
run their programs through here, so a broken file is reported the same way everywhere:
its path, the line clingo blames, and a one-line reason (RulesError). Values from people
go into facts only through `clingo_string`, so no word can become rule text.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import clingo
import clingo.ast

_CONSTANT = re.compile(r"^[a-z][a-z0-9_]*$")  # a word clingo reads as a constant
_LOCATION = re.compile(r"^(?P<path>.*?):(?P<line>\d+):(?P<col>\d+)(?:-\d+(?::\d+)?)?: (?P<kind>\w+): (?P<msg>.*)$", re.S)
MESSAGE_LIMIT = 5  # clingo stops logging after this many messages; the first error is the one reported


class RulesError(ValueError):
    """A rules file that clingo cannot use: which file, which line (if one is to blame), and why."""

    def __init__(self, path: Path, line: int | None, reason: str):
        self.path, self.line, self.reason = path, line, reason
        where = f"{path}:{line}" if line is not None else str(path)
        super().__init__(f"{where}: {reason}")


@dataclass(frozen=True)
class RuleText:
    """One program's source and the file it came from (errors name that file)."""

    path: Path
    text: str

    @cached_property
    def parsed(self) -> tuple[tuple[clingo.ast.AST, ...] | None, tuple[str, ...]]:
        """The program's statements, parsed once (a turn grounds the rules again and again, and
        parsing their text was a third of each solve); or None and clingo's messages."""
        statements: list[clingo.ast.AST] = []
        messages: list[str] = []
        try:
            clingo.ast.parse_string(self.text, statements.append,
                                    logger=lambda _code, message: messages.append(message), message_limit=MESSAGE_LIMIT)
        except RuntimeError:
            return None, tuple(messages)
        return tuple(statements), ()


@dataclass(frozen=True)
class RuleSubset:
    """Some of a parsed program's statements: those that can fire on a turn's facts
    (eli_kg/reasoning/relevance.py); grounded as the whole program would be, less the dead rules."""

    source: RuleText
    statements: tuple[clingo.ast.AST, ...]

    @property
    def path(self) -> Path:
        return self.source.path

    @property
    def parsed(self) -> tuple[tuple[clingo.ast.AST, ...] | None, tuple[str, ...]]:
        return self.statements, ()


Program = RuleText | RuleSubset


@dataclass(frozen=True)
class Solution:
    """What solving gave: how many models, and the shown atoms of all of them, in order."""

    models: int
    shown: tuple[clingo.Symbol, ...]


def clingo_string(text: str) -> str:
    """`text` as a quoted clingo string literal (backslash, quote and newline escaped)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def term(value: str) -> str:
    """A clingo constant for grammar words, a quoted string for anything else."""
    lowered = value.lower()
    return lowered if _CONSTANT.match(lowered) else clingo_string(lowered)


def name_term(value: str) -> str:
    """Names are always strings (case-folded), so 'Advil' and 'advil' are one name."""
    return clingo_string(value.lower())


def read_rules(path: Path) -> RuleText:
    """A rules file's text; RulesError naming the file when it cannot be read as UTF-8."""
    try:
        return RuleText(path, path.read_text(encoding="utf-8"))
    except OSError as err:
        raise RulesError(path, None, f"cannot read: {err.strerror or err}") from None
    except UnicodeDecodeError as err:
        raise RulesError(path, None, f"not UTF-8 text (byte {err.start})") from None


def clingo_error(path: Path, messages: Sequence[str], fallback: str) -> RulesError:
    """The first error clingo logged, as file:line and a one-line reason."""
    for message in messages:
        match = _LOCATION.match(message.strip())
        if match and match.group("kind") == "error":
            lines = [" ".join(part.split()) for part in match.group("msg").strip().splitlines()]
            notes = [_LOCATION.sub(lambda m: m.group("msg"), part) for part in lines[1:]]
            reason = " ".join([lines[0], *notes]).strip()
            return RulesError(path, int(match.group("line")), reason if len(reason) <= 200 else reason[:197] + "...")
    return RulesError(path, None, messages[0].strip() if messages else fallback)


def _control(messages: list[str], constants: Mapping[str, int]) -> clingo.Control:
    arguments = ["--warn=none", *(f"--const={name}={value}" for name, value in sorted(constants.items()))]
    return clingo.Control(arguments, logger=lambda _code, message: messages.append(message),
                          message_limit=MESSAGE_LIMIT)


def _ground(programs: Sequence[Program], facts: str, constants: Mapping[str, int]) -> clingo.Control:
    """Add every program then the facts, and ground; a file that fails is named with its line."""
    messages: list[str] = []
    control = _control(messages, constants)
    with clingo.ast.ProgramBuilder(control) as builder:
        for program in programs:
            statements, errors = program.parsed
            if statements is None:
                raise clingo_error(program.path, errors, "clingo could not parse it")
            try:
                for statement in statements:
                    builder.add(statement)
            except RuntimeError:
                raise clingo_error(program.path, messages, "clingo could not parse it") from None
    try:
        control.add("base", [], facts)
        control.ground([("base", [])])
    except RuntimeError:
        if len(programs) > 1:  # clingo's line is within one program: find which, alone with the facts
            for program in programs:
                check(program, facts, constants)
        blamed = programs[-1].path if programs else Path("<facts>")
        raise clingo_error(blamed, messages, "clingo could not ground it") from None
    return control


def check(program: Program, facts: str, constants: Mapping[str, int] | None = None) -> None:
    """Parse one program and ground it with the facts (so an unsafe variable shows now);
    RulesError naming the file and line."""
    _ground([program], facts, constants or {})


def ground(programs: Sequence[RuleText], facts: str, constants: Mapping[str, int] | None = None) -> clingo.Control:
    """The programs grounded with the facts, to be solved again and again with changed
    externals (multi-shot); RulesError naming the file and line as `solve`."""
    return _ground(programs, facts, constants or {})


def solve(programs: Sequence[Program], facts: str, constants: Mapping[str, int] | None = None) -> Solution:
    """Ground the programs with the facts (and #const values), solve, and return the shown atoms."""
    control = _ground(programs, facts, constants or {})
    shown: list[clingo.Symbol] = []
    models = 0

    def on_model(model: clingo.Model) -> None:
        nonlocal models
        models += 1
        shown.extend(model.symbols(shown=True))

    control.solve(on_model=on_model)
    return Solution(models, tuple(shown))
