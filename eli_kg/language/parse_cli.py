"""`eli parse TEXT`: show the parse tree and the slots of an utterance, for grammar editors.

Learned words can be tried without a robot: `--learn NAME=Advil --learn ACT-1=poke`, or a
Turtle file of lexicon triples with `--lexicon FILE`.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from rdflib import Graph

from eli_kg.language.grammar import Grammar, GrammarError
from eli_kg.language.lexicon import CATEGORIES, LearnedWord, Lexicon, lexicon_from_graph
from eli_kg.language.parser import ParseResult, Parser
from eli_kg.paths import GRAMMAR_DIR


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `eli parse`."""
    parser.add_argument("text", nargs="+", help="the utterance, e.g. 'Eli, grab the blue bottle'")
    parser.add_argument("--json", action="store_true", help="print the result as one JSON object")
    parser.add_argument("--answer", action="store_true", help="parse as the answer to a pending question (no attention word needed)")
    parser.add_argument("--grammar", type=Path, default=GRAMMAR_DIR, help="folder of *.grammar files (default: %(default)s)")
    parser.add_argument(
        "--learn",
        action="append",
        default=[],
        metavar="CATEGORY=WORD",
        help=f"pretend a word was learned; CATEGORY is one of {', '.join(CATEGORIES)} (repeatable)",
    )
    parser.add_argument("--lexicon", type=Path, help="Turtle file of learned words (eli:Word, skos:prefLabel, eli:category)")


def _lexicon(args: argparse.Namespace) -> Lexicon | str:
    """The lexicon the options describe, or a message saying what is wrong with them."""
    lexicon = Lexicon()
    if args.lexicon is not None:
        try:
            lexicon = lexicon_from_graph(Graph().parse(args.lexicon, format="turtle"))
        except Exception as err:  # rdflib raises many kinds of parse errors
            return f"cannot read lexicon {args.lexicon}: {err}"
    for item in args.learn:
        category, sep, word = item.partition("=")
        if not sep or not word.strip() or category not in CATEGORIES:
            return f"--learn {item!r}: write CATEGORY=WORD with CATEGORY one of {', '.join(CATEGORIES)}"
        lexicon = lexicon.with_word(LearnedWord(word.strip(), category))
    return lexicon


def result_json(result: ParseResult) -> dict[str, object]:
    """A parse result as plain JSON data."""
    return {
        "text": result.text,
        "ok": result.ok,
        "ignored": result.ignored,
        "attention": result.attention,
        "slots": dict(result.slots),
        "error": result.error,
        "first_bad_word": result.first_bad_word,
        "tree": result.tree.as_json() if result.tree is not None else None,
    }


def run(args: argparse.Namespace) -> int:
    """Parse and print; exit 0 if understood, 1 if not, 2 if the grammar or options are bad."""
    try:
        grammar = Grammar.load(args.grammar)
    except GrammarError as err:
        print(f"eli parse: grammar rejected: {err}", file=sys.stderr)
        return 2
    lexicon = _lexicon(args)
    if isinstance(lexicon, str):
        print(f"eli parse: {lexicon}", file=sys.stderr)
        return 2
    result = Parser(grammar, lexicon).parse(" ".join(args.text), expecting_answer=args.answer)
    if args.json:
        print(json.dumps(result_json(result), ensure_ascii=False))
    elif result.ok and result.tree is not None:
        print("slots: " + (" ".join(f"{k}={v}" for k, v in result.slots.items()) or "(none)"))
        print(result.tree.pretty())
    else:
        print(result.error)
    return 0 if result.ok else 1
