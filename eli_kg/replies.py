"""What the robot says, from data/templates/replies.toml: every decision code with its replies.

One table for everything ELI says (the dialog's replies and the parser's messages), keyed
by the decision it is said for (eli_kg/decisions.py). The file's shape is documented at its
top; a mistake in it is a `RepliesError` naming the file, the line and the key.
"""

from __future__ import annotations

import re
import string
import tomllib
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping

from eli_kg.decisions import DecisionCode
from eli_kg.paths import TEMPLATES_DIR

REPLIES_PATH = TEMPLATES_DIR / "replies.toml"
PARSER_PREFIX = "parse_"  # reply keys that are the parser's own messages


class RepliesError(ValueError):
    """A malformed replies file: where, and what is wrong."""

    def __init__(self, path: Path, line: int | None, key: str, problem: str) -> None:
        where = f"{path}:{line}" if line is not None else str(path)
        super().__init__(f"{where}: {key}: {problem}")
        self.path, self.line, self.key, self.problem = path, line, key, problem


@dataclass(frozen=True)
class Template:
    """One reply: its key, its text with {fields}, the decision it is said for, and the
    utterances that get it (the parser's messages list them; a test replays them)."""

    key: str
    text: str
    decision: str
    examples: tuple[str, ...] = ()


@dataclass(frozen=True)
class DecisionEntry:
    """One decision code: when it is made, and the keys of its replies."""

    code: str
    means: str
    replies: tuple[str, ...]
    says: str | None = None  # the one reply is another decision's line (several vetoes)


@dataclass(frozen=True)
class Replies:
    """Reply templates by key and decision, phrase pieces, and number words ("I see two.")."""

    decisions: Mapping[str, DecisionEntry]
    entries: Mapping[str, Template]
    phrases: Mapping[str, str]
    numbers: Mapping[int, str]
    plurals: Mapping[str, str]

    @classmethod
    def load(cls, path: Path = REPLIES_PATH) -> "Replies":
        text = path.read_text(encoding="utf-8")
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            line = re.search(r"line (\d+)", str(err))
            raise RepliesError(path, int(line.group(1)) if line else None, "toml", str(err)) from None
        return _read(path, text, data)

    @property
    def templates(self) -> Mapping[str, str]:
        """Every reply's text by key."""
        return MappingProxyType({key: t.text for key, t in self.entries.items()})

    def say(self, key: str, **fields: object) -> str:
        """Fill one template; a field the template names but the caller lacks is an error."""
        return _fill(f"reply {key!r}", self.entries[key].text, fields)

    def phrase(self, key: str, **fields: object) -> str:
        """A piece of a reply ("a white thing on the left"); an empty field leaves no double space."""
        return " ".join(_fill(f"phrase {key!r}", self.phrases[key], fields).split())

    def reply_of(self, code: str, default: str) -> str:
        """The key of the one reply said for `code` (a veto, a refusal); `default` for a code
        the table does not know (a reason from an edited rules file)."""
        entry = self.decisions.get(code)
        if entry is None:
            return default
        return entry.says or entry.replies[0]

    def number(self, n: int) -> str:
        return self.numbers.get(n, str(n))

    def plural(self, noun: str) -> str:
        """'bottle' -> 'bottles', 'box' -> 'boxes' ([plural]; a noun not listed takes an "s")."""
        return self.plurals.get(noun, noun + "s")

    def listed(self, words: tuple[str, ...]) -> str:
        """Words as said in a sentence: wiggle; twirl and wiggle; shimmy, twirl and wiggle."""
        if len(words) == 1:
            return words[0]
        return self.phrase("list_pair", rest=", ".join(words[:-1]), last=words[-1])

    def parser_messages(self) -> Mapping[str, tuple[str, tuple[str, ...]]]:
        """The parser's messages: (template, example utterances) by key."""
        return MappingProxyType({key: (t.text, t.examples) for key, t in self.entries.items()
                                 if key.startswith(PARSER_PREFIX)})


def _fill(what: str, template: str, fields: Mapping[str, object]) -> str:
    missing = _field_names(template) - fields.keys()
    if missing:
        raise KeyError(f"{what} needs {sorted(missing)}")
    return template.format(**fields)


def _field_names(template: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(template) if name}


def _line_of(text: str, *needles: str) -> int | None:
    """The line of the first needle found after the ones before it (a table, then a key in it)."""
    start = 0
    for needle in needles:
        found = re.compile(needle, re.MULTILINE).search(text, start)
        if found is None:
            return None
        start = found.start()
    return text.count("\n", 0, start) + 1


def _header(code: str) -> str:
    return rf'^\[decision\.("{re.escape(code)}"|{re.escape(code)})\]'


def _check_template(path: Path, text: str, where: tuple[str, ...], key: str, value: str) -> None:
    try:
        _field_names(value)
    except ValueError as err:
        raise RepliesError(path, _line_of(text, *where, rf"^{re.escape(key)}\s*="), key,
                           f"not a template ({err})") from None


def _read(path: Path, text: str, data: dict[str, Any]) -> Replies:
    unknown = sorted(set(data) - {"decision", "phrase", "number", "plural"})
    if unknown:
        raise RepliesError(path, _line_of(text, rf"^\[{re.escape(unknown[0])}"), unknown[0],
                           "unknown table; the file has [decision.\"<code>\"], [phrase], [number] and [plural]")
    decisions: dict[str, DecisionEntry] = {}
    entries: dict[str, Template] = {}
    for code, table in data.get("decision", {}).items():
        head = _header(code)
        if not isinstance(table, dict):
            raise RepliesError(path, _line_of(text, rf"^decision\.{re.escape(code)}"), code, "a decision is a table")
        if not isinstance(table.get("means"), str):
            raise RepliesError(path, _line_of(text, head), code, "needs means = \"<when it is decided>\"")
        keys: list[str] = []
        for key, value in table.items():
            if key in ("means", "says"):
                continue
            if isinstance(value, dict):
                if set(value) - {"text", "examples"} or not isinstance(value.get("text"), str) or not (
                        isinstance(value.get("examples", []), list)
                        and all(isinstance(e, str) for e in value.get("examples", []))):
                    raise RepliesError(path, _line_of(text, head, rf"^{re.escape(key)}\s*="), key,
                                       "a reply is \"<template>\" or { text = \"<template>\", examples = [...] }")
                template, examples = value["text"], tuple(value.get("examples", ()))
            elif isinstance(value, str):
                template, examples = value, ()
            else:
                raise RepliesError(path, _line_of(text, head, rf"^{re.escape(key)}\s*="), key,
                                   "a reply is a string template")
            if key in entries:
                raise RepliesError(path, _line_of(text, head, rf"^{re.escape(key)}\s*="), key,
                                   f"already a reply of decision {entries[key].decision!r}; keys are unique")
            _check_template(path, text, (head,), key, template)
            entries[key] = Template(key, template, code, examples)
            keys.append(key)
        says = table.get("says")
        if says is not None and not isinstance(says, str):
            raise RepliesError(path, _line_of(text, head, r"^says\s*="), code, "says names one reply key")
        if not keys and says is None and code != DecisionCode.IGNORED:
            raise RepliesError(path, _line_of(text, head), code, "a decision needs a reply, or says = \"<reply_key>\"")
        decisions[code] = DecisionEntry(code, table["means"], tuple(keys), says)
    for entry in decisions.values():
        if entry.says is not None and entry.says not in entries:
            raise RepliesError(path, _line_of(text, _header(entry.code), r"^says\s*="), entry.code,
                               f"says {entry.says!r}, which is no reply in this file")
    _check_codes(path, text, decisions)
    phrases = data.get("phrase", {})
    for key, value in phrases.items():
        if not isinstance(value, str):
            raise RepliesError(path, _line_of(text, r"^\[phrase\]", rf"^{re.escape(key)}\s*="), key,
                               "a phrase is a string template")
        _check_template(path, text, (r"^\[phrase\]",), key, value)
    numbers: dict[int, str] = {}
    for key, value in data.get("number", {}).items():
        if not key.isdigit() or not isinstance(value, str):
            raise RepliesError(path, _line_of(text, r"^\[number\]", rf"^{re.escape(key)}\s*="), key,
                               "number words are <digits> = \"<word>\"")
        numbers[int(key)] = value
    plurals = data.get("plural", {})
    for key, value in plurals.items():
        if not isinstance(value, str):
            raise RepliesError(path, _line_of(text, r"^\[plural\]", rf"^{re.escape(key)}\s*="), key,
                               "a plural is <noun> = \"<nouns>\"")
    return Replies(MappingProxyType(decisions), MappingProxyType(entries), MappingProxyType(dict(phrases)),
                   MappingProxyType(numbers), MappingProxyType(dict(plurals)))


def _check_codes(path: Path, text: str, decisions: Mapping[str, DecisionEntry]) -> None:
    """The file and DecisionCode list the same codes: a code nothing can produce, or one
    produced with nothing to say, is named."""
    known = {code.value for code in DecisionCode}
    for code in decisions:
        if code not in known:
            raise RepliesError(path, _line_of(text, _header(code)), code,
                               "not a DecisionCode (eli_kg/decisions.py): nothing produces it")
    missing = sorted(known - decisions.keys())
    if missing:
        raise RepliesError(path, None, missing[0], "a DecisionCode (eli_kg/decisions.py) with no [decision] table here")
