"""The clingo programs in rules/: loaded, checked, and kept when an edit breaks them.

The rules are the user's to edit. A file is checked when it is loaded: it must parse,
ground (no unsafe variables) and, with the others, decide something on a fixed test
scene (rules/check/dialog_scene.lp). A file that fails is reported with its path and line
and the last good text stays in use; at start that is the copy kept from the last run
that loaded it (LastGoodCopies), and with no copy the error stops ELI, naming the file.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo

from eli_kg.last_good import LastGoodCopies
from eli_kg.paths import RULES_DIR

DIALOG_RULES = ("reference.lp", "decide.lp")
CHECK_SCENE = RULES_DIR / "check" / "dialog_scene.lp"
_LOCATION = re.compile(r"^(?P<path>.*?):(?P<line>\d+):(?P<col>\d+)(?:-\d+(?::\d+)?)?: (?P<kind>\w+): (?P<msg>.*)$", re.S)


class RulesError(ValueError):
    """A rules file that clingo cannot use: which file, which line (if one is to blame), and why."""

    def __init__(self, path: Path, line: int | None, reason: str):
        self.path, self.line, self.reason = path, line, reason
        where = f"{path}:{line}" if line is not None else str(path)
        super().__init__(f"{where}: {reason}")


@dataclass(frozen=True)
class RuleText:
    path: Path
    text: str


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


def _control(messages: list[str]) -> clingo.Control:
    return clingo.Control(["--warn=none"], logger=lambda _code, message: messages.append(message))


def check_rules(path: Path, text: str, scene: str = "") -> None:
    """Parse one program with clingo, then ground it with the test scene's facts (so an
    unsafe variable shows now); raise RulesError naming the file and line."""
    messages: list[str] = []
    control = _control(messages)
    try:
        control.add("base", [], text)
    except RuntimeError:
        raise clingo_error(path, messages, "clingo could not parse it") from None
    if not scene:
        return
    try:
        control.add("base", [], scene)
        control.ground([("base", [])])
    except RuntimeError:
        raise clingo_error(path, messages, "clingo could not ground it") from None


def decides_something(texts: Sequence[str], scene: str) -> str | None:
    """None if the programs together give a decision on the test scene, else what went wrong."""
    control = _control([])
    for text in (*texts, scene):
        control.add("base", [], text)
    control.ground([("base", [])])
    decisions: list[clingo.Symbol] = []
    models = 0

    def on_model(model: clingo.Model) -> None:
        nonlocal models
        models += 1
        decisions.extend(s for s in model.symbols(shown=True) if s.name == "decision")

    control.solve(on_model=on_model)
    if not models:
        return "the rules have no answer at all on the test scene (a constraint that always fails?)"
    if not decisions:
        return "the rules decide nothing on the test scene (no decision/1, /2 or /3 comes out)"
    return None


class RuleBook:
    """The current good text of each rules file; `reload()` swaps in only files that pass."""

    def __init__(self, folder: Path = RULES_DIR, names: Sequence[str] = DIALOG_RULES,
                 copies: LastGoodCopies | None = None, check_scene: Path = CHECK_SCENE):
        self.folder = folder
        self.names = tuple(names)
        self.copies = copies
        self.check_scene = check_scene
        self.scene = check_scene.read_text(encoding="utf-8")
        self._texts: dict[str, RuleText] = {}
        kept = {name: text for name in self.names
                if copies and (text := copies.read(name)) is not None and self._passes(name, text)}
        errors = self._load(kept)
        missing = [err for err in errors if err.path.name not in self._texts]
        if missing:
            err = missing[0]
            where = f" in {copies.folder}" if copies else ""
            raise RulesError(err.path, err.line, f"{err.reason}; no last good copy{where} to use instead")
        self.start_warnings = tuple(f"{err}; using the last good copy {copies.path_of(err.path.name)}"
                                    for err in errors if copies)

    def _passes(self, name: str, text: str) -> bool:
        try:
            check_rules(self.folder / name, text, self.scene)
        except RulesError:
            return False
        return True

    def reload(self) -> list[RulesError]:
        """Re-read every file; keep the previous text of any file that fails, and say why."""
        return self._load({name: rule.text for name, rule in self._texts.items()})

    def _load(self, previous: Mapping[str, str]) -> list[RulesError]:
        errors: list[RulesError] = []
        fresh: dict[str, str] = {}
        for name in self.names:
            path = self.folder / name
            try:
                text = path.read_text(encoding="utf-8")
                check_rules(path, text, self.scene)
            except OSError as err:
                errors.append(RulesError(path, None, f"cannot read: {err.strerror}"))
                continue
            except UnicodeDecodeError as err:
                errors.append(RulesError(path, None, f"not UTF-8 text (byte {err.start})"))
                continue
            except RulesError as err:
                errors.append(err)
                continue
            fresh[name] = text
        chosen = {**previous, **fresh}
        changed = [name for name in fresh if previous.get(name) != fresh[name]]
        if changed and all(name in chosen for name in self.names):
            problem = decides_something([chosen[name] for name in self.names], self.scene)
            if problem is not None:  # the edited files together decide nothing: keep the old ones
                blamed, *others = reversed(changed)  # decide.lp, the last, is where decisions are made
                others = [str(self.folder / name) for name in others]
                errors.append(RulesError(self.folder / blamed, None,
                                         problem + (f" (with {', '.join(others)})" if others else "")))
                for name in changed:
                    del fresh[name]
                chosen = {**previous, **fresh}
        for name in self.names:
            if name in chosen:
                self._texts[name] = RuleText(self.folder / name, chosen[name])
        if self.copies is not None:
            for name, text in fresh.items():
                self.copies.keep(name, text)
        return errors

    @property
    def program(self) -> str:
        return "\n".join(self._texts[name].text for name in self.names if name in self._texts)
