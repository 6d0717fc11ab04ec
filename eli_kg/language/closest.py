"""The sentence of the grammar closest to what was said (issue 20: "Did you mean ...?").

An error-correcting parse: the same top-down chart as the parser, where a grammar word may
also be put in where it was left out (one edit), said instead of another word (one edit),
and take up to MAX_DELETED surplus words around it (one edit each). The cheapest parse is
the grammar sentence nearest in words (a Levenshtein distance over words to the grammar's
language, not to a sample of it); ties go to the grammar's earlier and shallower choices.
Dictation (`+`, `~`) takes only words the grammar does not know, as in the parser, and is
never put in. The result is checked with the real parser before it is offered.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from eli_kg.language.grammar import (
    ATTENTION_RULE,
    START_RULE,
    Dictation,
    Element,
    FreeWords,
    OneWord,
    Opt,
    Ref,
    Word,
)
from eli_kg.language.lexicon import CATEGORIES, fold_word
from eli_kg.language.parser import Parser, tokenize

MAX_DELETED = 2  # surplus words one grammar word may take up
DEPTH_COST = 0.001  # per rule used: of two equally near sentences, the plainer wins
DICTATED_COST = 0.01  # per dictated word: a known word wins over dictation
LOST_WORD_COST = 0.005  # per word said that the suggestion drops: of two as near, the one keeping more


@dataclass(frozen=True)
class Closest:
    """A sentence the grammar understands (attention word left out) and how many word edits away."""

    sentence: str
    edits: int


def edit_budget(words: int) -> int:
    """How many word edits a suggestion may be from what was said: 1 for up to four words, else 2
    (three edits away is seldom what was meant)."""
    return min(2, 1 + words // 5)


def closest_sentence(parser: Parser, text: str, budget: int | None = None) -> Closest | None:
    """The grammar sentence nearest to `text` within `budget` word edits, or None."""
    words, typed = tokenize(text)
    if not words:
        return None
    limit = edit_budget(len(words)) if budget is None else budget
    chart = _EditChart(parser, words, typed, limit)
    best: tuple[float, tuple[str, ...]] | None = None
    for end, (cost, said) in chart.rule(START_RULE, 0).items():
        total = cost + (len(words) - end) * (1.0 + LOST_WORD_COST)  # words after the sentence: dropped
        if total <= limit + 0.5 and (best is None or total < best[0]):
            best = (total, said)
    if best is None:
        return None
    attention = {w.text for exp in parser.grammar.rules[ATTENTION_RULE].expansions
                 for w in exp.items if isinstance(w, Word)}
    kept = list(best[1])
    while kept and kept[0].lower() in attention:
        kept.pop(0)
    while kept and kept[-1].lower() in attention:
        kept.pop()
    sentence = " ".join(kept)
    if not sentence or not parser.parse(with_attention(parser, sentence)).ok:
        return None
    return Closest(sentence, int(best[0] + 0.5))


def with_attention(parser: Parser, sentence: str) -> str:
    """The sentence as said to the robot: its first attention word, a comma, the sentence."""
    first = parser.grammar.rules[ATTENTION_RULE].expansions[0].source
    return f"{first}, {sentence}"


Cell = dict[int, tuple[float, tuple[str, ...]]]


class _EditChart:
    """Memoized cells (rule, start) -> {end: (edits, words said)}, edits within the budget."""

    def __init__(self, parser: Parser, words: tuple[str, ...], typed: tuple[str, ...], limit: int) -> None:
        self.rules = parser.grammar.rules
        self.vocabulary = parser.grammar.vocabulary
        self.index = parser.learned_index  # learned words: category -> first folded word -> entries
        self.words = words
        self.typed = typed
        self.n = len(words)
        self.limit = limit + 0.5
        self.unknown = tuple(w not in self.vocabulary for w in words)
        self.folded = tuple(fold_word(w) for w in typed)
        self.memo: dict[tuple[str, int], Cell] = {}

    def rule(self, name: str, pos: int) -> Cell:
        key = (name, pos)
        cached = self.memo.get(key)
        if cached is not None:
            return cached
        results: Cell = {}
        self.memo[key] = results  # no left recursion (the grammar loader refuses it)
        for exp in self.rules[name].expansions:
            for end, (cost, said) in self.sequence(exp.items, pos).items():
                cost += DEPTH_COST
                if cost <= self.limit and (end not in results or cost < results[end][0]):
                    results[end] = (cost, said)
        if name in CATEGORIES:  # a name or verb is the person's to say: never put in or swapped
            results = {end: value for end, value in results.items() if value[0] < 0.5}
            self.memo[key] = results
        for tokens, canonical in self.index.get(name, {}).get(self.folded[pos] if pos < self.n else "", ()):
            end = pos + len(tokens)
            if self.folded[pos:end] == tokens and (end not in results or results[end][0] > 0.0):
                results[end] = (0.0, (canonical,))
        return results

    def sequence(self, items: tuple[Element, ...], pos: int) -> Cell:
        states: Cell = {pos: (0.0, ())}
        for item in items:
            following: Cell = {}
            for start, (cost, said) in states.items():
                for end, (more, words) in self.element(item, start).items():
                    total = cost + more
                    if total <= self.limit and (end not in following or total < following[end][0]):
                        following[end] = (total, said + words)
            if not following:
                return following
            states = following
        return states

    def element(self, item: Element, pos: int) -> Cell:
        if isinstance(item, Word):
            return self.word(item, pos)
        if isinstance(item, Ref):
            return self.rule(item.name, pos)
        if isinstance(item, Opt):
            optional: Cell = dict(self.sequence(item.items, pos))
            if pos not in optional or optional[pos][0] > 0.0:
                optional[pos] = (0.0, ())
            return optional
        if isinstance(item, (Dictation, OneWord)):
            found: Cell = {}
            end = pos
            most = 1 if isinstance(item, OneWord) else self.n
            while end < self.n and end - pos < most and self.unknown[end]:
                end += 1
                found[end] = (DICTATED_COST * (end - pos), self.typed[pos:end])
            return found
        if isinstance(item, FreeWords):
            found = {pos: (0.0, ())}
            end = pos
            while end < min(self.n, pos + item.limit) and self.unknown[end]:
                end += 1
                found[end] = (DICTATED_COST * (end - pos), ())  # fillers are not said back
            return found
        return {}

    def word(self, item: Word, pos: int) -> Cell:
        """A grammar word: put in (1), said (0) or said instead of another (1), with surplus words (1 each)."""
        found: Cell = {pos: (1.0, (item.spelling,))}
        for end in range(pos + 1, min(self.n, pos + 1 + MAX_DELETED) + 1):
            span = self.words[pos:end]
            if item.text in span:
                at = pos + span.index(item.text)
                found[end] = ((end - pos - 1) * (1.0 + LOST_WORD_COST), (self.typed[at],))
            else:
                found[end] = ((end - pos) * (1.0 + LOST_WORD_COST), (item.spelling,))
        return {end: value for end, value in found.items() if value[0] <= self.limit}
