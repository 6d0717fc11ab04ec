"""The clingo programs in rules/: loaded, checked, and kept when an edit breaks them.

The rules are the user's to edit. A file that does not parse is reported with its path
and line, and the last good text of every file stays in use.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo

from eli_kg.paths import RULES_DIR

DIALOG_RULES = ("reference.lp", "decide.lp")
_LOCATION = re.compile(r"^(?P<path>.*?):(?P<line>\d+):(?P<col>\d+)(?:-\d+(?::\d+)?)?: (?P<kind>\w+): (?P<msg>.*)$", re.S)


class RulesError(ValueError):
    """A rules file that clingo cannot parse: which file, which line, and why."""

    def __init__(self, path: Path, line: int | None, reason: str):
        self.path, self.line, self.reason = path, line, reason
        where = f"{path}:{line}" if line is not None else str(path)
        super().__init__(f"{where}: {reason}")


@dataclass(frozen=True)
class RuleText:
    path: Path
    text: str


def check_rules(path: Path, text: str) -> None:
    """Parse one program with clingo; raise RulesError naming the file and line."""
    messages: list[str] = []

    def logger(_code: clingo.MessageCode, message: str) -> None:
        messages.append(message)

    control = clingo.Control(["--warn=none"], logger=logger)
    try:
        control.add("base", [], text)
    except RuntimeError:
        for message in messages:
            match = _LOCATION.match(message.strip())
            if match and match.group("kind") == "error":
                raise RulesError(path, int(match.group("line")), match.group("msg").strip().splitlines()[0]) from None
        raise RulesError(path, None, messages[0].strip() if messages else "clingo could not parse it") from None


class RuleBook:
    """The current good text of each rules file; `reload()` swaps in only files that parse."""

    def __init__(self, folder: Path = RULES_DIR, names: Sequence[str] = DIALOG_RULES):
        self.folder = folder
        self.names = tuple(names)
        self._texts: dict[str, RuleText] = {}
        errors = self.reload()
        if errors:
            raise errors[0]

    def reload(self) -> list[RulesError]:
        """Re-read every file; keep the previous text of any file that fails, and say why."""
        errors: list[RulesError] = []
        for name in self.names:
            path = self.folder / name
            try:
                text = path.read_text(encoding="utf-8")
                check_rules(path, text)
            except OSError as err:
                errors.append(RulesError(path, None, f"cannot read: {err.strerror}"))
                continue
            except RulesError as err:
                errors.append(err)
                continue
            self._texts[name] = RuleText(path, text)
        return errors

    @property
    def program(self) -> str:
        return "\n".join(self._texts[name].text for name in self.names if name in self._texts)
