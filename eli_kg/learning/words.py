"""Learned words in the lexicon graph: found by spelling, added with a category.

Names (learning/nouns.py) and taught verbs (the word a procedure is called by, see
`verb_word`) are both words of the lexicon; this module is what they share. Spellings
are kept NFC-normalized, as said, and compared casefolded.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass

from rdflib import Literal, URIRef

from eli_kg.language.lexicon import LearnedWord, name_key, normalize_name, word_triples
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import WORD_NS

_WORDS = read_query(__file__, "lexicon_words")


@dataclass(frozen=True)
class WordEntry:
    iri: URIRef
    label: str
    category: str


def find_word(memory: Memory, text: str) -> WordEntry | None:
    """The learned word spelled (or misheard as) `text`, casefolded and NFC."""
    wanted = name_key(text)
    for row in memory.query(_WORDS).rows:
        hidden = row.get("hidden")
        if name_key(str(row["label"])) == wanted or (hidden is not None and name_key(str(hidden)) == wanted):
            return WordEntry(as_iri(row["word"]), str(row["label"]), str(row["category"]))
    return None


def add_word(memory: Memory, label: str, category: str, at: Literal) -> WordEntry:
    """A new lexicon word; the label is kept NFC-normalized."""
    label = normalize_name(label)
    iri = URIRef(WORD_NS + uuid.uuid4().hex[:12])
    word = LearnedWord(label=label, category=category, learned_at=at.toPython())
    memory.add(GraphName.LEXICON, word_triples(word, iri))
    return WordEntry(iri, label, category)


def verb_word(memory: Memory, verb: str, category: str, at: Literal) -> WordEntry:
    """The word a taught verb goes by: the learned word of that spelling if it is already a
    verb of this arity (`category`, ACT-0 or ACT-1), else a new one."""
    word = find_word(memory, verb)
    if word is None or word.category != category:
        word = add_word(memory, verb, category, at)
    return word
