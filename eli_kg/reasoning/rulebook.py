"""The clingo programs in rules/: loaded, checked, and kept when an edit breaks them.

The rules are the user's to edit. A file is checked when it is loaded: it must parse,
ground (no unsafe variables) and, with the others, decide something on a fixed test
scene (rules/check/dialog_scene.lp). A file that fails is reported with its path and line
and the last good text stays in use; at start that is the copy kept from the last run
that loaded it (LastGoodCopies), and with no copy the error stops ELI, naming the file.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from eli_kg.clingo_runner import RulesError, RuleText, check, read_rules, solve
from eli_kg.last_good import LastGoodCopies
from eli_kg.paths import RULES_DIR

DIALOG_RULES = ("reference.lp", "measures.lp", "relations.lp", "questions.lp", "taught.lp", "knowledge.lp", "decide.lp")
CHECK_SCENE = RULES_DIR / "check" / "dialog_scene.lp"


def decides_something(programs: Sequence[RuleText], scene: str) -> str | None:
    """None if the programs together give a decision on the test scene, else what went wrong."""
    solution = solve(programs, scene)
    if not solution.models:
        return "the rules have no answer at all on the test scene (a constraint that always fails?)"
    if not any(symbol.name == "decision" for symbol in solution.shown):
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
            check(RuleText(self.folder / name, text), self.scene)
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
            try:
                rule = read_rules(self.folder / name)
                check(rule, self.scene)
            except RulesError as err:
                errors.append(err)
                continue
            fresh[name] = rule.text
        chosen = {**previous, **fresh}
        changed = [name for name in fresh if previous.get(name) != fresh[name]]
        if changed and all(name in chosen for name in self.names):
            problem = decides_something([RuleText(self.folder / name, chosen[name]) for name in self.names],
                                         self.scene)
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
    def texts(self) -> tuple[RuleText, ...]:
        """The good text of each file, in load order (reference.lp first, decide.lp last)."""
        return tuple(self._texts[name] for name in self.names if name in self._texts)

    @property
    def program(self) -> str:
        return "\n".join(self._texts[name].text for name in self.names if name in self._texts)
