"""`eli listen FILE.wav [--json]`: recognize a recording and show the text heard and its slots.

The grammar is exported as JSGF from the live grammar and lexicon (learned names
included), the recognizer output goes through the lexicon's misheard-word map and
then through the same parser as typed text.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from eli_kg.speech.asr import GrammarError, Recognizer, apply_misheard
from eli_kg.speech.audio import AudioError

if TYPE_CHECKING:  # imported when run, like the rest of the language package
    from eli_kg.language import Lexicon, Parser


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `eli listen`."""
    parser.add_argument("wav", type=Path, help="a PCM WAV file (any sample rate and channel count)")
    parser.add_argument("--json", action="store_true", help='print {"heard", "slots", "ok", "ignored"} as JSON')
    parser.add_argument("--memory", help="robot memory (folder, memory:, or sparql:URL) whose learned names to use")


def _language(memory_setting: str | None) -> tuple[Parser, Lexicon, str]:
    """Grammar, lexicon, parser and the JSGF for them, from the language package."""
    from eli_kg.language import Grammar, Lexicon, Parser, export_jsgf, load_dictation_words
    from eli_kg.paths import GRAMMAR_DIR

    grammar = Grammar.load(GRAMMAR_DIR)
    lexicon = Lexicon()
    if memory_setting:
        from eli_kg.language import lexicon_from_graph
        from eli_kg.memory import GraphName, Memory

        lexicon = lexicon_from_graph(Memory.open(memory_setting).graph(GraphName.LEXICON))
    jsgf = export_jsgf(grammar, lexicon, load_dictation_words())
    return Parser(grammar, lexicon), lexicon, jsgf


def run(args: argparse.Namespace) -> int:
    """Recognize the file, parse what was heard, print it."""
    try:
        parser, lexicon, jsgf = _language(args.memory)
        recognizer = Recognizer(jsgf)
        heard = recognizer.recognize_file(args.wav)
    except (AudioError, GrammarError) as err:
        print(f"eli listen: {err}", file=sys.stderr)
        return 2
    text = apply_misheard(heard.text, getattr(lexicon, "misheard", {}))
    result = parser.parse(text) if text else None
    slots = dict(result.slots) if result is not None and result.ok else {}
    ok = bool(result is not None and result.ok)
    ignored = bool(result is not None and result.ignored)
    if args.json:
        print(json.dumps({"heard": text, "slots": slots, "ok": ok, "ignored": ignored}))
        return 0
    print(f"heard: {text or '(nothing in the grammar)'}")
    if ok and not ignored:
        print("slots: " + ", ".join(f"{k}={v}" for k, v in slots.items()))
    elif ignored:
        print("ignored: no attention word (say 'Eli' or 'robot')")
    elif result is not None:
        print(f"not understood: {result.error}")
    if recognizer.unpronounceable:
        print("I can hear these words only when typed: " + ", ".join(recognizer.unpronounceable))
    return 0
