"""A JSGF grammar as a tree of typed nodes: sentences drawn from it, and word strings checked against it.

The recognizer does not decode the JSGF as a finite-state graph (the live grammar's
graph is far too large for that); instead it trains a small n-gram model on sentences
drawn from the grammar and keeps only hypotheses the grammar accepts. This module reads
the JSGF subset `export_jsgf` and the speech tests write: rules `<name> = ...;`,
alternatives `|`, groups `( )`, options `[ ]`, references `<name>`, postfix `+` and `*`,
and `//` or `/* */` comments. Tags and weights are not supported.
"""

from __future__ import annotations

import itertools
import random
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

OPTION_CHANCE = 0.2   # how often a sentence drawn from the grammar takes an optional part
RANK_EXPONENT = 1.0   # structured alternatives are drawn in proportion to 1 / rank ** RANK_EXPONENT
REPEAT_CHANCE = 0.3   # how often a `+` or `*` repetition goes round once more
_TOKEN = re.compile(r"\s*(<[^>]+>|[()\[\]|+*;=]|[^\s()\[\]|+*;=<>]+)")


class JsgfSyntaxError(ValueError):
    """A JSGF text this reader cannot follow; the message says where."""


@dataclass(frozen=True)
class Terminal:
    """One word."""

    word: str


@dataclass(frozen=True)
class RuleRef:
    """A reference to another rule by name."""

    name: str


@dataclass(frozen=True)
class Sequence:
    """Items one after another."""

    items: tuple[Node, ...]


@dataclass(frozen=True)
class Choice:
    """Exactly one of the alternatives."""

    alternatives: tuple[Node, ...]

    @cached_property
    def words_only(self) -> bool:
        """Whether every alternative is a single word (asked once per sampled word otherwise)."""
        return all(isinstance(a, Terminal) for a in self.alternatives)


@dataclass(frozen=True)
class Optional_:
    """The item or nothing (`[ ]`)."""

    item: Node


@dataclass(frozen=True)
class Repeat:
    """The item once or more (`+`), or also zero times (`*`)."""

    item: Node
    at_least: int


Node = Terminal | RuleRef | Sequence | Choice | Optional_ | Repeat


@dataclass(frozen=True)
class JsgfGrammar:
    """Rules by name and the public rules sentences start from."""

    rules: Mapping[str, Node]
    public: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> JsgfGrammar:
        """Read a JSGF document (header and `grammar` line are skipped)."""
        body = re.sub(r"//[^\n]*|/\*.*?\*/", " ", text, flags=re.DOTALL)
        body = "\n".join(line for line in body.splitlines()
                         if not line.strip().startswith(("#JSGF", "grammar ", "import ")))
        rules: dict[str, Node] = {}
        public: list[str] = []
        for statement in body.split(";"):
            if not statement.strip():
                continue
            head, sep, expansion = statement.partition("=")
            head_words = head.split()
            if not sep or not head_words or not re.fullmatch(r"<[^>]+>", head_words[-1]):
                raise JsgfSyntaxError(f"not a rule definition: {statement.strip()[:60]!r}")
            name = head_words[-1][1:-1]
            if "public" in head_words[:-1]:
                public.append(name)
            rules[name] = _Reader(_tokens(expansion)).expansion()
        missing = sorted({ref for node in rules.values() for ref in _refs(node)} - set(rules))
        if missing:
            raise JsgfSyntaxError("undefined rules: " + ", ".join(f"<{m}>" for m in missing))
        return cls(rules, tuple(public))

    def words(self) -> tuple[str, ...]:
        """Every terminal word, in first-seen order."""
        seen: dict[str, None] = {}
        for node in self.rules.values():
            for word in _terminals(node):
                seen.setdefault(word, None)
        return tuple(seen)

    def rule_words(self, name: str) -> tuple[str, ...]:
        """The words of one rule's own body, in first-seen order (none if no such rule)."""
        body = self.rules.get(name)
        return tuple(dict.fromkeys(_terminals(body))) if body is not None else ()

    def accepts(self, words: tuple[str, ...]) -> bool:
        """Whether a public rule derives exactly these words."""
        matcher = _Matcher(self, words)
        return any(len(words) in matcher.ends(RuleRef(name), 0) for name in self.public)

    @cached_property
    def _starts(self) -> _Starts:
        """The words each node can start with (computed once: checking an N-best list
        against the grown grammar otherwise tried every alternative at every word)."""
        return _Starts(self.rules)

    def sentences(self, count: int, seed: int, usage: UsagePrior | None = None,
                  max_words: int = 30, silent: frozenset[str] = frozenset()) -> Iterator[tuple[str, ...]]:
        """`count` random sentences; options are taken with OPTION_CHANCE (people
        say few of a grammar's optional words; 0.2 measured better than 0.1, 0.3 and 0.5).

        Alternatives that are single words are drawn uniformly; alternatives with
        structure, single rule references among them, are drawn in proportion to 1 / rank, on
        the assumption that grammar writers list the usual form first (requests before replies,
        "grab" before "stop"). `usage` overrides both where it knows better (see UsagePrior):
        classes with no usual member, as colours, are listed there evenly. The rules named in
        `silent` say nothing (the attention word left unsaid: speech not meant for the robot).
        """
        usage = usage or UsagePrior()
        # A prior for rules this grammar does not have does not apply to it.
        weighted = {rule: weights for rule, weights in usage.alternative_weights.items() if rule in self.rules}
        choices: dict[str, Choice] = {}
        for rule, weights in weighted.items():
            body = self.rules[rule]
            if not isinstance(body, Choice):
                raise JsgfSyntaxError(f"<{rule}> has no alternatives to weigh")
            choices[rule] = body
            unknown = set(weights) - {_leading_ref(a) for a in body.alternatives}
            if unknown:
                raise JsgfSyntaxError(f"<{rule}> has no alternative starting with "
                                      + ", ".join(f"<{u}>" for u in sorted(unknown)))
        drawing = _Drawing(random.Random(seed), usage.option_chances,
                           {rule: _cumulative_weights(choices[rule], weights) for rule, weights in weighted.items()},
                           silent)
        made = 0
        while made < count:
            out: list[str] = []
            self._draw(RuleRef(self.public[drawing.rng.randrange(len(self.public))]), drawing, out, 0)
            if 0 < len(out) <= max_words:
                made += 1
                yield tuple(out)

    def _draw(self, node: Node, drawing: _Drawing, out: list[str], depth: int) -> None:
        if depth > 60:
            return
        rng = drawing.rng
        if isinstance(node, Terminal):
            out.append(node.word)
        elif isinstance(node, RuleRef):
            if node.name in drawing.silent:
                return
            body = self.rules[node.name]
            weights = drawing.rule_weights.get(node.name)
            if weights is not None and isinstance(body, Choice):
                body = rng.choices(body.alternatives, cum_weights=weights)[0]
            self._draw(body, drawing, out, depth + 1)
        elif isinstance(node, Sequence):
            for item in node.items:
                self._draw(item, drawing, out, depth + 1)
        elif isinstance(node, Choice):
            alternatives = node.alternatives
            if node.words_only:
                pick = alternatives[rng.randrange(len(alternatives))]
            else:
                pick = rng.choices(alternatives, cum_weights=_cumulative_rank_weights(len(alternatives)))[0]
            self._draw(pick, drawing, out, depth + 1)
        elif isinstance(node, Optional_):
            if rng.random() < drawing.option_chances.get(_leading_ref(node.item) or "", OPTION_CHANCE):
                self._draw(node.item, drawing, out, depth + 1)
        elif isinstance(node, Repeat):
            times = node.at_least
            chance = drawing.option_chances.get(_leading_ref(node.item) or "", REPEAT_CHANCE)
            while times < 4 and rng.random() < chance:
                times += 1
            for _ in range(times):
                self._draw(node.item, drawing, out, depth + 1)


@dataclass(frozen=True)
class UsagePrior:
    """How people use a grammar, where it says nothing: for drawing sentences from it.

    `option_chances`: rule name -> how often an option, or a further round of a
    repetition, that starts with a reference to that rule is taken (instead of
    OPTION_CHANCE / REPEAT_CHANCE): rare for filler words, often for articles.
    `alternative_weights`: rule name -> {rule its alternative starts with -> weight}:
    how often each alternative of that rule is said, relative to the others (1 if unlisted).
    `seldom`: alternatives weighted below this are seldom said (see without_seldom).
    `unaddressed`: the share of what the recognizer hears that is a request said to
    someone else, without the attention word (`attention` names its rule).
    """

    option_chances: Mapping[str, float] = field(default_factory=dict)
    alternative_weights: Mapping[str, Mapping[str, float]] = field(default_factory=dict)
    seldom: float = 0.0
    unaddressed: float = 0.0
    attention: str = "attn"

    def without_seldom(self) -> UsagePrior:
        """This prior with every alternative weighted below `seldom` never said: the
        sentences people usually say. A rule whose listed alternatives are all seldom
        and that has no unlisted one keeps them all (see `sentences`: unlisted weigh 1)."""
        usual: dict[str, Mapping[str, float]] = {}
        for rule, weights in self.alternative_weights.items():
            usual[rule] = {first: (weight if weight >= self.seldom else 0.0) for first, weight in weights.items()}
        return UsagePrior(self.option_chances, usual, 0.0, self.unaddressed, self.attention)


@dataclass
class _Drawing:
    """The state of one sentences() call: its random numbers and its usage prior, resolved."""

    rng: random.Random
    option_chances: Mapping[str, float]
    rule_weights: Mapping[str, tuple[float, ...]]
    silent: frozenset[str]


class _Starts:
    """For every node of a grammar: the words it can start with, and whether it can say nothing.

    Nodes are keyed by identity: they live as long as the grammar, and hashing a frozen
    dataclass walks its whole subtree.
    """

    def __init__(self, rules: Mapping[str, Node]) -> None:
        self._rules = rules
        self._rule_first: dict[str, frozenset[str]] = dict.fromkeys(rules, frozenset())
        self._rule_empty: dict[str, bool] = dict.fromkeys(rules, False)
        self._memo: dict[int, tuple[frozenset[str], bool]] = {}
        changed = True
        while changed:   # a fixed point: rules refer to each other (right recursion)
            changed = False
            for name, body in rules.items():
                first, empty = self._compute(body, {})
                if first != self._rule_first[name] or empty != self._rule_empty[name]:
                    self._rule_first[name], self._rule_empty[name] = first, empty
                    changed = True

    def of(self, node: Node) -> tuple[frozenset[str], bool]:
        """(first words, can be empty) of `node`."""
        found = self._memo.get(id(node))
        if found is None:
            found = self._memo[id(node)] = self._compute(node, self._memo)
        return found

    def _compute(self, node: Node, memo: dict[int, tuple[frozenset[str], bool]]) -> tuple[frozenset[str], bool]:
        if id(node) in memo:
            return memo[id(node)]
        if isinstance(node, Terminal):
            result: tuple[frozenset[str], bool] = (frozenset({node.word}), False)
        elif isinstance(node, RuleRef):
            result = (self._rule_first[node.name], self._rule_empty[node.name])
        elif isinstance(node, Sequence):
            first: set[str] = set()
            empty = True
            for item in node.items:
                item_first, item_empty = self._compute(item, memo)
                first |= item_first
                if not item_empty:
                    empty = False
                    break
            result = (frozenset(first), empty)
        elif isinstance(node, Choice):
            parts = [self._compute(a, memo) for a in node.alternatives]
            result = (frozenset().union(*(f for f, _ in parts)), any(e for _, e in parts))
        elif isinstance(node, Optional_):
            result = (self._compute(node.item, memo)[0], True)
        else:
            item_first, item_empty = self._compute(node.item, memo)
            result = (item_first, item_empty or node.at_least == 0)
        if memo is self._memo or not isinstance(node, RuleRef):
            memo[id(node)] = result
        return result


class _Matcher:
    """Which end positions a node can reach from a start position (memoized per utterance)."""

    def __init__(self, grammar: JsgfGrammar, words: tuple[str, ...]) -> None:
        self.grammar = grammar
        self.words = words
        self._starts = grammar._starts
        self._memo: dict[tuple[int, int], frozenset[int]] = {}

    def ends(self, node: Node, pos: int) -> frozenset[int]:
        key = (id(node), pos)
        found = self._memo.get(key)
        if found is None:
            first, empty = self._starts.of(node)
            if pos < len(self.words) and self.words[pos] in first:
                found = self._ends(node, pos)
            else:   # the node cannot start here with a word: it can only say nothing
                found = frozenset({pos}) if empty else frozenset()
            self._memo[key] = found
        return found

    def _ends(self, node: Node, pos: int) -> frozenset[int]:
        words = self.words
        if isinstance(node, Terminal):
            return frozenset({pos + 1}) if pos < len(words) and words[pos] == node.word else frozenset()
        if isinstance(node, RuleRef):
            return self.ends(self.grammar.rules[node.name], pos)
        if isinstance(node, Sequence):
            current = frozenset({pos})
            for item in node.items:
                current = frozenset(e for p in current for e in self.ends(item, p))
                if not current:
                    break
            return current
        if isinstance(node, Choice):
            return frozenset(e for alt in node.alternatives for e in self.ends(alt, pos))
        if isinstance(node, Optional_):
            return frozenset({pos}) | self.ends(node.item, pos)
        reached = {pos} if node.at_least == 0 else set()
        frontier = {pos}
        while frontier:
            step = {e for p in frontier for e in self.ends(node.item, p) if e > p}
            frontier = step - reached
            reached |= step
        return frozenset(reached)


class _Reader:
    """Recursive descent over the tokens of one rule's expansion."""

    def __init__(self, tokens: list[str]) -> None:
        self.tokens = tokens
        self.at = 0

    def peek(self) -> str | None:
        return self.tokens[self.at] if self.at < len(self.tokens) else None

    def take(self, expected: str) -> None:
        if self.peek() != expected:
            raise JsgfSyntaxError(f"expected {expected!r} at {' '.join(self.tokens[self.at:self.at + 5])!r}")
        self.at += 1

    def expansion(self) -> Node:
        node = self.choice()
        if self.peek() is not None:
            raise JsgfSyntaxError(f"unexpected {self.peek()!r}")
        return node

    def choice(self) -> Node:
        alternatives = [self.sequence()]
        while self.peek() == "|":
            self.at += 1
            alternatives.append(self.sequence())
        return alternatives[0] if len(alternatives) == 1 else Choice(tuple(alternatives))

    def sequence(self) -> Node:
        items: list[Node] = []
        while self.peek() not in (None, "|", ")", "]"):
            items.append(self.postfix(self.atom()))
        return items[0] if len(items) == 1 else Sequence(tuple(items))

    def atom(self) -> Node:
        token = self.peek()
        assert token is not None
        self.at += 1
        if token == "(":
            inner = self.choice()
            self.take(")")
            return inner
        if token == "[":
            inner = self.choice()
            self.take("]")
            return Optional_(inner)
        if token.startswith("<"):
            return RuleRef(token[1:-1])
        if token in "+*=;":
            raise JsgfSyntaxError(f"unexpected {token!r}")
        return Terminal(token)

    def postfix(self, node: Node) -> Node:
        while self.peek() in ("+", "*"):
            node = Repeat(node, 1 if self.peek() == "+" else 0)
            self.at += 1
        return node


def _tokens(text: str) -> list[str]:
    tokens: list[str] = []
    pos = 0
    text = text.rstrip()
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None:
            raise JsgfSyntaxError(f"cannot read {text[pos:pos + 20]!r}")
        tokens.append(match.group(1))
        pos = match.end()
        while pos < len(text) and text[pos].isspace():
            pos += 1
    return tokens


def _children(node: Node) -> tuple[Node, ...]:
    if isinstance(node, Sequence):
        return node.items
    if isinstance(node, Choice):
        return node.alternatives
    if isinstance(node, (Optional_, Repeat)):
        return (node.item,)
    return ()


def _refs(node: Node) -> Iterator[str]:
    if isinstance(node, RuleRef):
        yield node.name
    for child in _children(node):
        yield from _refs(child)


def _terminals(node: Node) -> Iterator[str]:
    if isinstance(node, Terminal):
        yield node.word
    for child in _children(node):
        yield from _terminals(child)


@lru_cache(maxsize=64)
def _cumulative_rank_weights(size: int) -> tuple[float, ...]:
    return tuple(itertools.accumulate(1.0 / (rank + 1) ** RANK_EXPONENT for rank in range(size)))


def _cumulative_weights(choice: Choice, weights: Mapping[str, float]) -> tuple[float, ...]:
    """The running sum of the alternatives' weights (1 if unlisted); when every one weighs
    nothing (all left out as seldom, see UsagePrior.without_seldom), they weigh alike."""
    cumulative = tuple(itertools.accumulate(weights.get(_leading_ref(a) or "", 1.0) for a in choice.alternatives))
    if cumulative[-1] <= 0.0:
        return tuple(float(n) for n in range(1, len(choice.alternatives) + 1))
    return cumulative


def _leading_ref(node: Node) -> str | None:
    while isinstance(node, (Sequence, Optional_, Repeat)):
        if isinstance(node, Sequence):
            if not node.items:
                return None
            node = node.items[0]
        else:
            node = node.item
    return node.name if isinstance(node, RuleRef) else None
