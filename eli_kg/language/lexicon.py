"""Learned words: names and verbs taught at run time, kept in memory as lexicon triples.

Each word is an `eli:Word` with a `skos:prefLabel` (its canonical spelling), an
`eli:category` naming the grammar rule it extends (NAME, ACT-0, ACT-1), `skos:hiddenLabel`s
for misheard forms and `prov:generatedAtTime`; the parser merges them without a restart.
Spellings are kept NFC-normalized and compared casefolded, so "Éclair" typed precomposed or
decomposed, or "ÉCLAIR", is one word.
"""

from __future__ import annotations

import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass, replace
from datetime import datetime
from types import MappingProxyType

from rdflib import RDF, XSD, Graph, Literal, URIRef
from rdflib.namespace import PROV, SKOS

from eli_kg.language.grammar import normalize_word
from eli_kg.vocab import ELI

NAME_CATEGORY = "NAME"
VERB0_CATEGORY = "ACT-0"
VERB1_CATEGORY = "ACT-1"
CATEGORIES = (NAME_CATEGORY, VERB0_CATEGORY, VERB1_CATEGORY)


def normalize_name(text: str) -> str:
    """A spelling as kept: NFC, words separated by single spaces."""
    return " ".join(unicodedata.normalize("NFC", text).split())


def fold_word(word: str) -> str:
    """How one word of a learned spelling is compared: normalized, casefolded, NFC again."""
    return unicodedata.normalize("NFC", normalize_word(unicodedata.normalize("NFC", word)).casefold())


def name_key(text: str) -> str:
    """How spellings are compared: word by word, casefolded ("STRASSE" is "Straße")."""
    return " ".join(folded for folded in map(fold_word, normalize_name(text).split()) if folded)


@dataclass(frozen=True)
class LearnedWord:
    """One learned word: its spelling, the grammar category it joins, misheard forms, when."""

    label: str
    category: str
    hidden: tuple[str, ...] = ()
    learned_at: datetime | None = None


@dataclass(frozen=True)
class Lexicon:
    """All learned words by category; immutable, so a new word gives a new Lexicon."""

    names: tuple[LearnedWord, ...] = ()
    verbs0: tuple[LearnedWord, ...] = ()
    verbs1: tuple[LearnedWord, ...] = ()

    @property
    def words(self) -> tuple[LearnedWord, ...]:
        """Every learned word, names first."""
        return self.names + self.verbs0 + self.verbs1

    @property
    def misheard(self) -> Mapping[str, str]:
        """Misheard form (lowercase) to the canonical spelling it stands for."""
        return MappingProxyType({h.lower(): w.label for w in self.words for h in w.hidden})

    def by_category(self) -> Mapping[str, tuple[LearnedWord, ...]]:
        """Learned words keyed by the grammar rule they extend."""
        return MappingProxyType(
            {NAME_CATEGORY: self.names, VERB0_CATEGORY: self.verbs0, VERB1_CATEGORY: self.verbs1}
        )

    def with_word(self, word: LearnedWord) -> "Lexicon":
        """This lexicon plus `word` (spelling NFC); a word of the same spelling and category is replaced."""
        if word.category not in CATEGORIES:
            raise ValueError(f"unknown word category {word.category!r}; expected one of {', '.join(CATEGORIES)}")
        word = replace(word, label=normalize_name(word.label))
        key = name_key(word.label)

        def put(words: tuple[LearnedWord, ...]) -> tuple[LearnedWord, ...]:
            return tuple(w for w in words if name_key(w.label) != key) + (word,)

        if word.category == NAME_CATEGORY:
            return Lexicon(put(self.names), self.verbs0, self.verbs1)
        if word.category == VERB0_CATEGORY:
            return Lexicon(self.names, put(self.verbs0), self.verbs1)
        return Lexicon(self.names, self.verbs0, put(self.verbs1))


def word_triples(word: LearnedWord, node: URIRef) -> list[tuple[URIRef, URIRef, Literal | URIRef]]:
    """The triples that record `word` at `node` in the lexicon graph."""
    triples: list[tuple[URIRef, URIRef, Literal | URIRef]] = [
        (node, RDF.type, ELI.Word),
        (node, SKOS.prefLabel, Literal(word.label)),
        (node, ELI.category, Literal(word.category)),
    ]
    triples.extend((node, SKOS.hiddenLabel, Literal(h)) for h in word.hidden)
    if word.learned_at is not None:
        triples.append((node, PROV.generatedAtTime, Literal(word.learned_at, datatype=XSD.dateTime)))
    return triples


def lexicon_from_graph(graph: Graph) -> Lexicon:
    """Read every `eli:Word` of a lexicon graph; words without label or known category are skipped."""
    lexicon = Lexicon()
    found: list[LearnedWord] = []
    for node in set(graph.subjects(RDF.type, ELI.Word)):
        label = graph.value(node, SKOS.prefLabel)
        category = graph.value(node, ELI.category)
        if label is None or category is None or str(category) not in CATEGORIES:
            continue
        hidden = tuple(sorted(str(h) for h in graph.objects(node, SKOS.hiddenLabel)))
        stamp = graph.value(node, PROV.generatedAtTime)
        learned_at = stamp.toPython() if isinstance(stamp, Literal) else None
        found.append(
            LearnedWord(str(label), str(category), hidden, learned_at if isinstance(learned_at, datetime) else None)
        )
    epoch = datetime.min
    for word in sorted(found, key=lambda w: (w.learned_at.replace(tzinfo=None) if w.learned_at else epoch, w.label)):
        lexicon = lexicon.with_word(word)
    return lexicon
