"""Language: the semantic grammar, its parser, slot extraction, learned words and JSGF.

An utterance becomes a slot frame (paper section 2.4): `Parser.parse(text)` returns a
`ParseResult` whose `slots` the interpreter turns into triples.
"""

from __future__ import annotations

from eli_kg.language.grammar import Grammar, GrammarError, GrammarReload, normalize_word
from eli_kg.language.jsgf import (
    export_jsgf,
    load_dictation_pronunciations,
    load_dictation_words,
    load_pronouncing_words,
)
from eli_kg.language.lexicon import LearnedWord, Lexicon, lexicon_from_graph, word_triples
from eli_kg.language.parser import ParseResult, ParseTree, Parser

__all__ = [
    "Grammar",
    "GrammarError",
    "GrammarReload",
    "LearnedWord",
    "Lexicon",
    "ParseResult",
    "ParseTree",
    "Parser",
    "export_jsgf",
    "lexicon_from_graph",
    "load_dictation_pronunciations",
    "load_dictation_words",
    "load_pronouncing_words",
    "normalize_word",
    "word_triples",
]
