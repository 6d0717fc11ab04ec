"""The semantic grammar in the paper's notation (Fig. 9), read from `grammar/*.grammar`.

A file holds `=[name]` rules, one expansion per line, with `<name>` references, `( )`
optional groups, `+` dictation, `~` one unknown word, `*` up to five free words and `#`
comments. A malformed file is rejected with its path, line and reason.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType

from eli_kg.last_good import LastGoodCopies
from eli_kg.paths import GRAMMAR_DIR

START_RULE = "top_level"
REPLY_RULE = "reply"
ATTENTION_RULE = "attn"
FREE_WORD_LIMIT = 5

_HEADER = re.compile(r"^=\s*[\[<]\s*([A-Za-z][A-Za-z0-9_\-]*)\s*[\]>]\s*$")
_TOKEN = re.compile(r"\s*(<[^<>\s]*>|\(|\)|\+|~|\*|[^\s()<>+~*]+)")
_RULE_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_\-]*$")
_WORD_EDGE = "'-."


def normalize_word(word: str) -> str:
    """Lowercase a word and trim the punctuation around it, as both grammar and input are."""
    return word.replace("\u2019", "'").lower().strip(_WORD_EDGE)


def is_slot_name(name: str) -> bool:
    """The paper's rule: a capitalized category is a slot, a lowercase one a filler."""
    return any(ch.isalpha() for ch in name) and name == name.upper()


class GrammarError(Exception):
    """A grammar file that cannot be used, with the file, the line and the reason."""

    def __init__(self, path: Path | str, line: int, reason: str) -> None:
        super().__init__(f"{path}:{line}: {reason}")
        self.path = Path(path)
        self.line = line
        self.reason = reason


@dataclass(frozen=True)
class Word:
    """A literal word: `text` normalized for matching, `spelling` as written in the file."""

    text: str
    spelling: str


@dataclass(frozen=True)
class Ref:
    """A reference `<name>` to another rule."""

    name: str


@dataclass(frozen=True)
class Opt:
    """An optional group `( ... )`."""

    items: tuple["Element", ...]


@dataclass(frozen=True)
class Dictation:
    """`+`: one or more words the grammar does not know, carried as their text."""


@dataclass(frozen=True)
class OneWord:
    """`~`: exactly one word the grammar does not know (an unknown verb)."""


@dataclass(frozen=True)
class FreeWords:
    """`*`: up to `limit` words the grammar does not know, discarded as fillers."""

    limit: int = FREE_WORD_LIMIT


Element = Word | Ref | Opt | Dictation | OneWord | FreeWords


@dataclass(frozen=True)
class Expansion:
    """One line of a rule; `value` is what a slot of this rule is set to when it is used."""

    items: tuple[Element, ...]
    source: str
    path: Path
    line: int
    value: str | None


@dataclass(frozen=True)
class Rule:
    """A named category with its expansions, and where it was first defined."""

    name: str
    expansions: tuple[Expansion, ...]
    path: Path
    line: int

    @property
    def is_slot(self) -> bool:
        """Whether this category becomes a slot (its name is capitalized)."""
        return is_slot_name(self.name)


@dataclass(frozen=True)
class GrammarReload:
    """The outcome of reloading: the grammar now in use, and the error if the new one failed."""

    grammar: "Grammar"
    error: GrammarError | None


@dataclass(frozen=True)
class Grammar:
    """All rules of a grammar folder; `vocabulary` is every literal word, normalized.
    `warnings` says which broken files were replaced by their last good copies at load;
    `copies` is where each file's text is kept whenever the grammar loads."""

    rules: Mapping[str, Rule]
    vocabulary: frozenset[str]
    files: tuple[Path, ...] = field(default=())
    warnings: tuple[str, ...] = field(default=(), compare=False)
    copies: LastGoodCopies | None = field(default=None, compare=False)

    @classmethod
    def load(cls, folder: Path | str = GRAMMAR_DIR, copies: LastGoodCopies | None = None) -> "Grammar":
        """Read every `*.grammar` file in `folder` (sorted); raise GrammarError if any is bad.
        With `copies`, a bad file is replaced by its last good copy (named in `warnings`),
        and every file that loads is kept as the new last good copy."""
        folder = Path(folder)
        paths = tuple(sorted(folder.glob("*.grammar")))
        if not paths:
            raise GrammarError(folder, 0, "no *.grammar files in this folder")
        texts: dict[Path, str | GrammarError] = {path: _read(path) for path in paths}
        warnings: list[str] = []
        replaced: set[Path] = set()
        while True:
            try:
                grammar = cls.from_texts(texts)
                break
            except GrammarError as err:
                if copies is None:
                    raise
                kept = copies.read(err.path.name) if err.path in texts and err.path not in replaced else None
                if kept is None:
                    raise GrammarError(err.path, err.line, f"{err.reason}; no last good copy in {copies.folder} "
                                                           "to use instead") from None
                warnings.append(f"{err}; using the last good copy {copies.path_of(err.path.name)}")
                texts[err.path] = kept
                replaced.add(err.path)
        if copies is not None:
            for path, text in texts.items():
                if path not in replaced and isinstance(text, str):
                    copies.keep(path.name, text)
        return replace(grammar, warnings=tuple(warnings), copies=copies)

    @classmethod
    def reload(cls, folder: Path | str, last_good: "Grammar") -> GrammarReload:
        """Load `folder` again; if it is malformed keep `last_good` and report why."""
        try:
            grammar = cls.load(folder)
        except GrammarError as err:
            return GrammarReload(last_good, err)
        if last_good.copies is not None:
            for path in grammar.files:
                last_good.copies.keep(path.name, path.read_text(encoding="utf-8"))
        return GrammarReload(replace(grammar, copies=last_good.copies), None)

    @classmethod
    def from_files(cls, paths: Iterable[Path]) -> "Grammar":
        """Parse and check the given files as one grammar; rules of one name are merged."""
        return cls.from_texts({path: _read(path) for path in paths})

    @classmethod
    def from_texts(cls, texts: Mapping[Path, "str | GrammarError"]) -> "Grammar":
        """Parse and check files' texts (a GrammarError for one that could not be read)."""
        paths = tuple(texts)
        collected: dict[str, tuple[Path, int, list[Expansion]]] = {}
        references: list[tuple[str, Path, int]] = []
        for path, text in texts.items():
            if isinstance(text, GrammarError):
                raise text
            _parse_file(path, text, collected, references)
        for name, path, line in references:
            if name not in collected:
                raise GrammarError(path, line, f"reference to undefined rule <{name}>")
        for name in (START_RULE, REPLY_RULE, ATTENTION_RULE):
            if name not in collected:
                where = paths[0] if paths else Path(".")
                raise GrammarError(where, 0, f"the grammar has no =[{name}] rule, which ELI starts from")
        rules = {
            name: Rule(name, tuple(expansions), path, line)
            for name, (path, line, expansions) in collected.items()
        }
        _check_left_recursion(rules)
        vocabulary = frozenset(
            word.text for rule in rules.values() for exp in rule.expansions for word in _words(exp.items)
        )
        return cls(MappingProxyType(rules), vocabulary, paths)


def _read(path: Path) -> "str | GrammarError":
    """A file's text, or the GrammarError saying why it cannot be read (line of a bad byte)."""
    try:
        data = path.read_bytes()
    except OSError as err:
        return GrammarError(path, 0, f"cannot read the file: {err.strerror or err}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        return GrammarError(path, data.count(b"\n", 0, err.start) + 1,
                            f"not UTF-8 text (byte 0x{data[err.start]:02x})")


def _parse_file(
    path: Path,
    text: str,
    collected: dict[str, tuple[Path, int, list[Expansion]]],
    references: list[tuple[str, Path, int]],
) -> None:
    current: str | None = None
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("="):
            match = _HEADER.match(line)
            if not match:
                raise GrammarError(path, number, f"bad rule header {line!r}; write =[name]")
            current = match.group(1)
            if current not in collected:
                collected[current] = (path, number, [])
            continue
        if current is None:
            raise GrammarError(path, number, "expansion before any =[rule] header")
        items, refs = _parse_expansion(line, path, number)
        references.extend((name, path, number) for name in refs)
        value = _expansion_value(items)
        collected[current][2].append(Expansion(items, line, path, number, value))


def _parse_expansion(line: str, path: Path, number: int) -> tuple[tuple[Element, ...], list[str]]:
    stack: list[list[Element]] = [[]]
    refs: list[str] = []
    pos = 0
    while pos < len(line):
        match = _TOKEN.match(line, pos)
        if not match or not match.group(1):
            raise GrammarError(path, number, f"cannot read {line[pos:].strip()!r}")
        token = match.group(1)
        pos = match.end()
        if token == "(":
            stack.append([])
        elif token == ")":
            if len(stack) == 1:
                raise GrammarError(path, number, "')' without a matching '('")
            group = stack.pop()
            if not group:
                raise GrammarError(path, number, "empty optional group '()'")
            stack[-1].append(Opt(tuple(group)))
        elif token.startswith("<"):
            name = token[1:-1]
            if not _RULE_NAME.match(name):
                raise GrammarError(path, number, f"bad rule reference {token!r}")
            refs.append(name)
            stack[-1].append(Ref(name))
        elif token == "+":
            stack[-1].append(Dictation())
        elif token == "~":
            stack[-1].append(OneWord())
        elif token == "*":
            stack[-1].append(FreeWords())
        else:
            text = normalize_word(token)
            if not text:
                raise GrammarError(path, number, f"{token!r} is not a word")
            stack[-1].append(Word(text, token))
    if len(stack) != 1:
        raise GrammarError(path, number, "'(' without a matching ')'")
    if all(isinstance(item, Opt) for item in stack[0]):
        raise GrammarError(path, number, "an expansion needs at least one element that is not optional")
    return tuple(stack[0]), refs


def _expansion_value(items: tuple[Element, ...]) -> str | None:
    """First mandatory reference's name, else the mandatory words joined by '_'; None for dictation."""
    for item in items:
        if isinstance(item, Ref):
            return item.name
    words = [item.spelling for item in items if isinstance(item, Word)]
    if words:
        return "_".join(words)
    return None


def _words(items: Iterable[Element]) -> Iterable[Word]:
    for item in items:
        if isinstance(item, Word):
            yield item
        elif isinstance(item, Opt):
            yield from _words(item.items)


def nullable_rules(rules: Mapping[str, Rule]) -> frozenset[str]:
    """Rules that can match no words at all (fixed point over the expansions)."""
    nullable: set[str] = set()

    def seq_nullable(items: tuple[Element, ...]) -> bool:
        return all(
            isinstance(item, (Opt, FreeWords)) or (isinstance(item, Ref) and item.name in nullable)
            for item in items
        )

    changed = True
    while changed:
        changed = False
        for rule in rules.values():
            if rule.name not in nullable and any(seq_nullable(exp.items) for exp in rule.expansions):
                nullable.add(rule.name)
                changed = True
    return frozenset(nullable)


def leading_refs(items: tuple[Element, ...], nullable: frozenset[str]) -> Iterable[str]:
    """Rules that may be entered at the very first word of a sequence."""
    for item in items:
        if isinstance(item, Ref):
            yield item.name
            if item.name not in nullable:
                return
        elif isinstance(item, Opt):
            yield from leading_refs(item.items, nullable)
        elif isinstance(item, FreeWords):
            continue
        else:
            return


def _check_left_recursion(rules: Mapping[str, Rule]) -> None:
    nullable = nullable_rules(rules)
    edges = {
        name: {(ref, exp) for exp in rule.expansions for ref in leading_refs(exp.items, nullable)}
        for name, rule in rules.items()
    }
    done: set[str] = set()

    def visit(name: str, trail: tuple[str, ...]) -> None:
        if name in done:
            return
        for ref, exp in edges.get(name, ()):
            if ref in trail or ref == name:
                raise GrammarError(
                    exp.path, exp.line, f"rule <{ref}> can start with itself (left recursion via {' -> '.join(trail + (name, ref))})"
                )
            visit(ref, trail + (name,))
        done.add(name)

    for name in rules:
        visit(name, ())
