"""The sentence of the grammar closest to what was said (issue 20: "Did you mean ...?").

An error-correcting parse on the parser's chart (chart.py), where a grammar word may
also be put in where it was left out (one edit), said instead of another word (one edit),
and take up to MAX_DELETED surplus words around it (one edit each). The cheapest parse is
the grammar sentence nearest in words (a Levenshtein distance over words to the grammar's
language, not to a sample of it); ties go to the grammar's earlier and shallower choices.
Dictation (`+`, `~`) takes only words the grammar does not know, as in the parser, and is
never put in. The result is checked with the real parser before it is offered.
"""

from __future__ import annotations

from dataclasses import dataclass

from eli_kg.language.chart import Chart
from eli_kg.language.grammar import ATTENTION_RULE, START_RULE, Dictation, FreeWords, OneWord, Word
from eli_kg.language.lexicon import CATEGORIES
from eli_kg.language.parser import Parser, tokenize

MAX_DELETED = 2  # surplus words one grammar word may take up
DEPTH_COST = 0.001  # per rule used: of two equally near sentences, the plainer wins
DICTATED_COST = 0.01  # per dictated word: a known word wins over dictation
# Rules whose words only the person can choose: learned names and verbs, whose a thing is
# ("mine", grammar/knowledge.grammar) and the quality a taught rule gives ("... is fragile",
# grammar/taught_rules.grammar), so that no sentence or lesson is made up around them.
_THEIRS = (*CATEGORIES, "OWNER", "QUALITY")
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


Said = dict[int, tuple[float, tuple[str, ...]]]  # end word -> (edits, words of the suggestion)


class _EditChart(Chart[str]):
    """Cells (rule, start) -> {end: (edits, words said)}, edits within the budget."""

    rule_cost = DEPTH_COST

    def __init__(self, parser: Parser, words: tuple[str, ...], typed: tuple[str, ...], limit: int) -> None:
        super().__init__(parser.grammar, parser.learned_index, words, typed, limit + 0.5)

    def node(self, name: str, value: str | None, pos: int, end: int, kids: tuple[str, ...]) -> tuple[str, ...]:
        return kids

    def learned(self, name: str, canonical: str, pos: int, end: int) -> tuple[str, ...]:
        return (canonical,)

    def admit(self, name: str, cell: Said) -> Said:
        if name in _THEIRS:  # a name, verb or owner is the person's to say: never put in or swapped
            return {end: value for end, value in cell.items() if value[0] < 0.5}
        return cell

    def unknown_words(self, item: OneWord | Dictation | FreeWords, pos: int, end: int) -> tuple[float, tuple[str, ...]]:
        if isinstance(item, FreeWords):
            return DICTATED_COST * (end - pos), ()  # fillers are not said back
        return DICTATED_COST * (end - pos), self.typed[pos:end]

    def word(self, item: Word, pos: int) -> Said:
        """A grammar word: put in (1), said (0) or said instead of another (1), with surplus words (1 each)."""
        found: Said = {pos: (1.0, (item.spelling,))}
        for end in range(pos + 1, min(self.n, pos + 1 + MAX_DELETED) + 1):
            span = self.words[pos:end]
            if item.text in span:
                at = pos + span.index(item.text)
                found[end] = ((end - pos - 1) * (1.0 + LOST_WORD_COST), (self.typed[at],))
            else:
                found[end] = ((end - pos) * (1.0 + LOST_WORD_COST), (item.spelling,))
        return {end: value for end, value in found.items() if value[0] <= self.limit}
