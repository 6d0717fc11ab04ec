"""A small back-off n-gram language model written as an ARPA file (the format pocketsphinx loads).

Counts come from sentences drawn from the grammar; probabilities use absolute
discounting with back-off weights (Katz-style normalization), and every vocabulary word
gets a unigram even if no sentence used it, so a word the grammar knows is never
impossible. Pocketsphinx has no model builder of its own, hence this module.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from collections.abc import Iterable
from dataclasses import dataclass

SENTENCE_START = "<s>"
SENTENCE_END = "</s>"
DISCOUNT = 0.7             # absolute discount subtracted from every seen n-gram count
UNSEEN_UNIGRAM_COUNT = 0.1  # pseudo-count for vocabulary words no sentence used
NO_PROBABILITY = -99.0      # log10 "probability" ARPA uses for <s> as a predicted word


@dataclass(frozen=True)
class NGramCounts:
    """n-gram counts of order 1..order over sentences padded with <s> and </s>."""

    order: int
    counts: tuple[Counter[tuple[str, ...]], ...]

    @classmethod
    def from_sentences(cls, sentences: Iterable[tuple[str, ...]], order: int = 3) -> NGramCounts:
        """Count every n-gram up to `order` in the sentences."""
        counts: tuple[Counter[tuple[str, ...]], ...] = tuple(Counter() for _ in range(order))
        for sentence in sentences:
            padded = (SENTENCE_START, *sentence, SENTENCE_END)
            for n in range(1, order + 1):
                table = counts[n - 1]
                for i in range(len(padded) - n + 1):
                    gram = padded[i:i + n]
                    if n == 1 and gram[0] == SENTENCE_START:
                        continue
                    table[gram] += 1
        return cls(order, counts)


def arpa_text(counts: NGramCounts, vocabulary: Iterable[str] = ()) -> str:
    """The ARPA document of the model: absolute discounting, back-off weights."""
    order = counts.order
    unigram_counts: dict[str, float] = {g[0]: float(c) for g, c in counts.counts[0].items()}
    for word in vocabulary:
        unigram_counts.setdefault(word, UNSEEN_UNIGRAM_COUNT)
    total = sum(unigram_counts.values())
    prob: list[dict[tuple[str, ...], float]] = [{(w,): c / total for w, c in unigram_counts.items()}]
    prob[0][(SENTENCE_START,)] = 0.0

    def lower(gram: tuple[str, ...]) -> float:
        """Back-off probability of the last word of `gram` given its shorter history."""
        n = len(gram)
        if n == 1:
            return prob[0].get(gram, 0.0)
        if gram in prob[n - 1]:
            return prob[n - 1][gram]
        return backoff.get(gram[:-1], 1.0) * lower(gram[1:])

    backoff: dict[tuple[str, ...], float] = {}
    for n in range(2, order + 1):
        history_totals: dict[tuple[str, ...], int] = defaultdict(int)
        followers: dict[tuple[str, ...], list[tuple[str, ...]]] = defaultdict(list)
        for gram, c in counts.counts[n - 1].items():
            history_totals[gram[:-1]] += c
            followers[gram[:-1]].append(gram)
        table: dict[tuple[str, ...], float] = {}
        for history, grams in followers.items():
            h_total = history_totals[history]
            for gram in grams:
                table[gram] = (counts.counts[n - 1][gram] - DISCOUNT) / h_total
        prob.append(table)
        for history, grams in followers.items():
            left = 1.0 - sum(table[g] for g in grams)
            lower_seen = sum(lower(g[1:]) for g in grams)
            backoff[history] = left / (1.0 - lower_seen) if lower_seen < 1.0 - 1e-12 else 1.0

    lines = ["\\data\\"]
    lines.extend(f"ngram {n}={len(prob[n - 1])}" for n in range(1, order + 1))
    for n in range(1, order + 1):
        lines.append("")
        lines.append(f"\\{n}-grams:")
        for gram, p in sorted(prob[n - 1].items()):
            logp = NO_PROBABILITY if p <= 0.0 else math.log10(p)
            text = f"{logp:.4f} {' '.join(gram)}"
            if n < order:
                weight = backoff.get(gram)
                if weight is not None and weight > 0.0:
                    text += f" {math.log10(weight):.4f}"
            lines.append(text)
    lines.extend(["", "\\end\\", ""])
    return "\n".join(lines)
