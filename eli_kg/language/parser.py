"""Parse an utterance with the semantic grammar and learned words into a tree and slots.

A memoized top-down chart parser (chart.py: one cell per rule and start word, as in
Earley's completion, without left recursion). Every dictated or
free word costs and must be a word the grammar does not know; the cheapest complete
parse wins, so known words beat dictation and a misplaced known word is an error. A
filler costs more than a dictated word, so `+` takes every unknown word it can and the
`*` only what no dictation can ("this is Pepto Bismol" names "Pepto Bismol", whole).
Text is NFC-normalized first; learned words are looked up, casefolded, in a dict by their
first word, not scanned.
"""

from __future__ import annotations

import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from eli_kg.language.chart import Chart, LearnedIndex
from eli_kg.language.grammar import (
    ATTENTION_RULE,
    REPLY_RULE,
    START_RULE,
    Dictation,
    Element,
    FreeWords,
    Grammar,
    OneWord,
    Opt,
    Ref,
    Word,
    is_slot_name,
    normalize_word,
    nullable_rules,
)
from eli_kg.language.lexicon import CATEGORIES, Lexicon, fold_word
from eli_kg.language.messages import message
from eli_kg.language.slots import extract_meaning, extract_nouns, extract_slots

DICTATION_COST = 1.0  # per dictated word: a known word always wins over dictation
FREE_WORD_COST = 1.1  # per filler word of `*`: dearer than dictation, so names are kept as said

# A chart node: (rule or "~"/"+"/"*", the slot value, first token, end token, child nodes).
_ChartNode = tuple[str, str | None, int, int, tuple["_ChartNode", ...]]
_Spans = dict[int, tuple[float, tuple[_ChartNode, ...]]]  # end token -> the cheapest (cost, nodes)

_JOINERS = "'\u2019-"  # inside a word: "O'Brien", "WD-40"


@dataclass(frozen=True)
class ParseTree:
    """A node of the parse: the rule (or `+`, `~`, `*`), its slot value, the words it covers."""

    label: str
    value: str | None
    words: tuple[str, ...]
    children: tuple["ParseTree", ...]

    def pretty(self, indent: int = 0) -> str:
        """The tree as indented lines, one node per line, for people editing the grammar."""
        shown = self.value if self.value is not None else " ".join(self.words)
        value = f" = {shown}" if is_slot_name(self.label) else ""
        line = f"{'  ' * indent}<{self.label}>{value}  \"{' '.join(self.words)}\""
        return "\n".join([line] + [child.pretty(indent + 1) for child in self.children])

    def as_json(self) -> dict[str, object]:
        """The tree as plain JSON data: label, value, words, children."""
        return {
            "label": self.label,
            "value": self.value,
            "words": list(self.words),
            "children": [child.as_json() for child in self.children],
        }


@dataclass(frozen=True)
class ParseResult:
    """What an utterance meant: slots if it parsed, else why not and the first word that did not fit."""

    text: str
    ok: bool
    ignored: bool
    slots: Mapping[str, str]
    tree: ParseTree | None
    error: str | None
    first_bad_word: str | None
    attention: bool

    @property
    def meaning(self) -> dict[str, str]:
        """The slots plus the noun features the paper's frame leaves out (SHAPE): what is meant."""
        return extract_meaning(self.tree) if self.tree is not None else dict(self.slots)

    @property
    def nouns(self) -> dict[str, str]:
        """The shape nouns as the person said them, by SHAPE slot: {"LANDMARK-SHAPE": "cup"}."""
        return extract_nouns(self.tree) if self.tree is not None else {}


@dataclass(frozen=True)
class _Starts:
    """What can begin a rule: literal first words, a word the grammar does not know, learned words."""

    words: frozenset[str]
    unknown: bool
    categories: frozenset[str]
    nullable: bool


def tokenize(text: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Split NFC text into words ignoring punctuation: (normalized words, words as typed, NFC)."""
    typed = tuple(w for w in split_words(unicodedata.normalize("NFC", text)) if normalize_word(w))
    return tuple(normalize_word(w) for w in typed), typed


def split_words(text: str) -> list[str]:
    """Runs of letters and digits with their combining marks, joined inside by ' or -.

    A regex `\\w` would cut a combining mark with no precomposed form (q + U+0301) out of its word.
    """
    words: list[str] = []
    pos, n = 0, len(text)
    while pos < n:
        if not text[pos].isalnum():
            pos += 1
            continue
        start = pos
        while pos < n:
            ch = text[pos]
            if ch.isalnum() or unicodedata.category(ch).startswith("M"):
                pos += 1
            elif ch in _JOINERS and pos + 1 < n and text[pos + 1].isalnum():
                pos += 1
            else:
                break
        words.append(text[start:pos])
    return words


class Parser:
    """Parses text against one grammar and one lexicon; `with_lexicon` is cheap."""

    def __init__(self, grammar: Grammar, lexicon: Lexicon | None = None) -> None:
        self.grammar = grammar
        self.lexicon = lexicon if lexicon is not None else Lexicon()
        self._starts = _first_sets(grammar)
        self._index = _lexicon_index(self.lexicon)

    @property
    def learned_index(self) -> LearnedIndex:
        """Learned words by category and first folded word (for searches over the same words)."""
        return self._index

    def with_lexicon(self, lexicon: Lexicon) -> "Parser":
        """The same grammar with another lexicon, reusing the compiled grammar."""
        clone = object.__new__(Parser)
        clone.grammar = self.grammar
        clone.lexicon = lexicon
        clone._starts = self._starts
        clone._index = _lexicon_index(lexicon)
        return clone

    def parse(self, text: str, expecting_answer: bool = False) -> ParseResult:
        """Parse one utterance; never raises. Without the attention word only an answer may parse,
        and anything else without it is ignored."""
        words, typed = tokenize(str(text))
        if not words:
            return ParseResult(text, False, False, MappingProxyType({}), None, message("parse_empty"), None, False)
        chart = _Chart(self.grammar, self._starts, self._index, words, typed)
        attention = chart.has_attention()
        starts = ([START_RULE] if attention else []) + ([REPLY_RULE] if expecting_answer or attention else [])
        if not starts:
            return ParseResult(text, False, True, MappingProxyType({}), None, message("parse_no_attention"), None, False)
        best: tuple[float, _ChartNode] | None = None
        for start in starts:
            found = chart.rule(start, 0).get(len(words))
            if found is not None and (best is None or found[0] < best[0]):
                best = (found[0], found[1][0])
        if best is None:
            if not attention:
                return ParseResult(text, False, True, MappingProxyType({}), None, message("parse_no_attention"), None, False)
            if chart.furthest >= len(words):
                return ParseResult(
                    text, False, False, MappingProxyType({}), None, message("parse_unfinished", typed[-1]), None, attention
                )
            bad = typed[chart.furthest]
            return ParseResult(text, False, False, MappingProxyType({}), None, message("parse_bad_word", bad), bad, attention)
        tree = _to_tree(best[1], typed)
        return ParseResult(text, True, False, MappingProxyType(extract_slots(tree)), tree, None, None, attention)


class _Chart(Chart["_ChartNode"]):
    """One parse: exact grammar words, dictation and fillers at a cost, parse nodes carried."""

    def __init__(self, grammar: Grammar, starts: Mapping[str, _Starts], index: LearnedIndex,
                 words: tuple[str, ...], typed: tuple[str, ...]) -> None:
        super().__init__(grammar, index, words, typed)
        self.starts = starts

    def has_attention(self) -> bool:
        """Whether an attention word opens or closes the utterance."""
        if self.rule(ATTENTION_RULE, 0):
            return True
        return any(self.n in self.rule(ATTENTION_RULE, i) for i in range(max(0, self.n - 3), self.n))

    def may_start(self, name: str, pos: int) -> bool:
        start = self.starts[name]
        if start.nullable:
            return True
        if pos >= self.n:
            return False
        word = self.words[pos]
        if word in start.words or (start.unknown and self.unknown[pos]):
            return True
        return any(self.folded[pos] in self.index.get(cat, {}) for cat in start.categories)

    def word(self, item: Word, pos: int) -> _Spans:
        if pos < self.n and self.words[pos] == item.text:
            self.furthest = max(self.furthest, pos + 1)
            return {pos + 1: (0.0, ())}
        return {}

    def node(self, name: str, value: str | None, pos: int, end: int,
             kids: tuple[_ChartNode, ...]) -> tuple[_ChartNode, ...]:
        return ((name, value, pos, end, kids),)

    def unknown_words(self, item: OneWord | Dictation | FreeWords, pos: int,
                      end: int) -> tuple[float, tuple[_ChartNode, ...]]:
        if isinstance(item, FreeWords):
            return FREE_WORD_COST * (end - pos), (("*", None, pos, end, ()),)
        label = "~" if isinstance(item, OneWord) else "+"
        return DICTATION_COST * (end - pos), ((label, None, pos, end, ()),)


def _to_tree(node: _ChartNode, typed: tuple[str, ...]) -> ParseTree:
    label, value, start, end, kids = node
    return ParseTree(label, value, typed[start:end], tuple(_to_tree(kid, typed) for kid in kids))


def _lexicon_index(lexicon: Lexicon) -> LearnedIndex:
    """category -> first folded word -> ((folded words, canonical spelling), ...), longest first."""
    index: dict[str, dict[str, list[tuple[tuple[str, ...], str]]]] = {}
    for category, words in lexicon.by_category().items():
        table = index.setdefault(category, {})
        for word in words:
            for label in (word.label,) + word.hidden:
                tokens = tuple(fold_word(w) for w in tokenize(label)[1])
                if tokens:
                    table.setdefault(tokens[0], []).append((tokens, word.label))
    return {
        cat: {first: tuple(sorted(entries, key=lambda e: -len(e[0]))) for first, entries in table.items()}
        for cat, table in index.items()
    }


def _first_sets(grammar: Grammar) -> Mapping[str, _Starts]:
    """For each rule, what its first word may be (fixed point over the expansions)."""
    nullable = nullable_rules(grammar.rules)
    words: dict[str, set[str]] = {name: set() for name in grammar.rules}
    unknown: dict[str, bool] = {name: False for name in grammar.rules}
    categories: dict[str, set[str]] = {name: ({name} if name in CATEGORIES else set()) for name in grammar.rules}

    def leading(items: tuple[Element, ...]) -> list[Element]:
        out: list[Element] = []
        for item in items:
            if isinstance(item, Opt):
                out.extend(leading(item.items))
                continue
            out.append(item)
            if isinstance(item, FreeWords) or (isinstance(item, Ref) and item.name in nullable):
                continue
            break
        return out

    changed = True
    while changed:
        changed = False
        for name, rule in grammar.rules.items():
            for exp in rule.expansions:
                for item in leading(exp.items):
                    before = (len(words[name]), unknown[name], len(categories[name]))
                    if isinstance(item, Word):
                        words[name].add(item.text)
                    elif isinstance(item, (Dictation, OneWord, FreeWords)):
                        unknown[name] = True
                    elif isinstance(item, Ref):
                        words[name] |= words[item.name]
                        unknown[name] |= unknown[item.name]
                        categories[name] |= categories[item.name]
                    after = (len(words[name]), unknown[name], len(categories[name]))
                    changed |= before != after
    return {
        name: _Starts(frozenset(words[name]), unknown[name], frozenset(categories[name]), name in nullable)
        for name in grammar.rules
    }
