"""The one top-down chart both the parser and the "Did you mean ...?" search run on.

A memoized cell per (rule, start word) maps each reachable end word to its cheapest
(cost, what it carries), as in Earley's completion, without left recursion (the grammar
loader rejects it). Expansions, sequences, optional parts, rule references and learned
words are walked here once. What a grammar word, a dictation or a filler costs and
carries is the subclass's: the parser (parser.py) matches words exactly and carries parse
nodes; the nearest-sentence search (closest.py) also lets a word be put in, swapped or
take surplus words, and carries the words of the suggestion. What a cell carries is
always a tuple, so a sequence joins its parts by concatenation.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from typing import Generic, TypeVar

from eli_kg.language.grammar import Dictation, Element, FreeWords, Grammar, OneWord, Opt, Ref, Word
from eli_kg.language.lexicon import fold_word

Carried = TypeVar("Carried")  # what a span of the utterance carries: parse nodes, or words said
Cell = dict[int, tuple[float, tuple[Carried, ...]]]  # end word -> (cheapest cost, what it carries)
# Rules whose words alone are no progress in an utterance that does not parse: "and" after a
# command fits only if a step follows, so "give me the Tylenol and the aspirin" is not
# understood from "and" on, as before steps could be joined (grammar/procedures.grammar).
CONNECTIVE_RULES = frozenset({"JOIN"})
# learned words: category -> first folded word -> ((folded words, canonical spelling), ...)
LearnedIndex = Mapping[str, Mapping[str, tuple[tuple[tuple[str, ...], str], ...]]]


class Chart(ABC, Generic[Carried]):
    """One utterance against one grammar: cells (rule, start) -> {end: (cost, carried)}.

    `limit` drops every span dearer than it (the nearest-sentence search's edit budget);
    `furthest` is the end of the longest stretch of words that something in the grammar took,
    for the parser's "I didn't understand <word>"."""

    rule_cost = 0.0  # added per rule used

    def __init__(self, grammar: Grammar, index: LearnedIndex, words: tuple[str, ...], typed: tuple[str, ...],
                 limit: float = math.inf) -> None:
        self.rules = grammar.rules
        self.vocabulary = grammar.vocabulary
        self.index = index
        self.words = words
        self.typed = typed
        self.n = len(words)
        self.limit = limit
        self.unknown = tuple(w not in self.vocabulary for w in words)
        self.folded = tuple(fold_word(w) for w in typed)  # learned words match casefolded
        self.memo: dict[tuple[str, int], Cell[Carried]] = {}
        self.furthest = 0

    # what the subclass decides
    def may_start(self, name: str, pos: int) -> bool:
        """Whether rule `name` can begin at word `pos` (a cheap test that prunes the search)."""
        return True

    @abstractmethod
    def word(self, item: Word, pos: int) -> Cell[Carried]:
        """The ends a grammar word reaches from `pos`, with cost and what it carries."""

    @abstractmethod
    def node(self, name: str, value: str | None, pos: int, end: int,
             kids: tuple[Carried, ...]) -> tuple[Carried, ...]:
        """What a finished rule over words pos..end carries, given what its parts carried."""

    @abstractmethod
    def unknown_words(self, item: OneWord | Dictation | FreeWords, pos: int, end: int) -> tuple[float, tuple[Carried, ...]]:
        """The cost and carried of dictation (`~`, `+`) or fillers (`*`) taking words pos..end."""

    def learned(self, name: str, canonical: str, pos: int, end: int) -> tuple[Carried, ...]:
        """What a learned word of category `name` over words pos..end carries (a leaf node)."""
        return self.node(name, canonical, pos, end, ())

    def admit(self, name: str, cell: Cell[Carried]) -> Cell[Carried]:
        """The ends of rule `name` kept, before learned words are added (all, unless overridden)."""
        return cell

    # the walk, the same for every chart
    def rule(self, name: str, pos: int) -> Cell[Carried]:
        key = (name, pos)
        cached = self.memo.get(key)
        if cached is not None:
            return cached
        results: Cell[Carried] = {}
        self.memo[key] = results
        if not self.may_start(name, pos):
            return results
        reached = self.furthest
        for exp in self.rules[name].expansions:
            for end, (cost, kids) in self.sequence(exp.items, pos).items():
                cost += self.rule_cost
                if cost <= self.limit and (end not in results or cost < results[end][0]):
                    results[end] = (cost, self.node(name, exp.value, pos, end, kids))
        if name in CONNECTIVE_RULES:
            self.furthest = reached
        results = self.memo[key] = self.admit(name, results)
        if pos < self.n:
            for tokens, canonical in self.index.get(name, {}).get(self.folded[pos], ()):
                end = pos + len(tokens)
                if self.folded[pos:end] == tokens:
                    self.furthest = max(self.furthest, end)
                    if end not in results or results[end][0] > 0.0:
                        results[end] = (0.0, self.learned(name, canonical, pos, end))
        return results

    def sequence(self, items: tuple[Element, ...], pos: int) -> Cell[Carried]:
        states: Cell[Carried] = {pos: (0.0, ())}
        for item in items:
            following: Cell[Carried] = {}
            for start, (cost, carried) in states.items():
                for end, (more, part) in self.element(item, start).items():
                    total = cost + more
                    if total <= self.limit and (end not in following or total < following[end][0]):
                        following[end] = (total, carried + part)
            if not following:
                return following
            states = following
        return states

    def element(self, item: Element, pos: int) -> Cell[Carried]:
        """Ends reachable by one element from `pos`, each with its cost and what it carries."""
        if isinstance(item, Word):
            return self.word(item, pos)
        if isinstance(item, Ref):
            return self.rule(item.name, pos)
        if isinstance(item, Opt):
            optional = dict(self.sequence(item.items, pos))
            if pos not in optional or optional[pos][0] > 0.0:
                optional[pos] = (0.0, ())
            return optional
        if isinstance(item, (OneWord, Dictation, FreeWords)):
            found: Cell[Carried] = {pos: (0.0, ())} if isinstance(item, FreeWords) else {}
            most = 1 if isinstance(item, OneWord) else item.limit if isinstance(item, FreeWords) else self.n
            end = pos
            while end < min(self.n, pos + most) and self.unknown[end]:
                end += 1
                found[end] = self.unknown_words(item, pos, end)
            if not isinstance(item, FreeWords):
                self.furthest = max(self.furthest, end)
            return found
        return {}
