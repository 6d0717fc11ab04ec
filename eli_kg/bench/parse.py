"""`eli bench parse`: median parse time of typical 6 to 14 word utterances, lexicon of 500 names.

The names are made-up words so they cannot collide with the grammar; half the utterances
use one of them, so the learned-word index is exercised, not just the fixed grammar.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time

from eli_kg.language.grammar import Grammar
from eli_kg.language.lexicon import LearnedWord, Lexicon
from eli_kg.language.parser import Parser, tokenize

TEMPLATES = (
    "Eli, please grab the blue bottle now.",
    "Quickly pick up a dark blue thing, robot",
    "Eli, what color is the object on the left?",
    "Eli, the object on the right is called {name}.",
    "Eli, give me some {name} instead.",
    "Eli, how many {name} do you see?",
    "Eli, let me show you how to nudge something.",
    "Eli, that is how you poke the thing on the left.",
    "Eli, please grab the big white object in the middle now.",
    "Eli, where is the bottle of {name}?",
    "Robot, could you point at the small red thing on the right please",
    "Eli, just give me a bottle of {name} for me please.",
)
# The scene language of issue 20, timed on its own so the figures' median stays comparable.
SPATIAL_TEMPLATES = (
    "Eli, grab the bottle next to the blue block.",
    "Eli, point at the can between the two white things.",
    "Eli, grab the block behind the cup next to the {name}.",
    "Eli, what is next to the {name}?",
    "Eli, is the blue block next to the cup?",
    "Eli, which is bigger, the red one or the blue one?",
    "Eli, is it taller than the green thing on the left?",
    "Eli, please grab the tallest white bottle closest to me now.",
)
# A verb defined in words, five steps (issue 22; `eli bench turn` also times its storing).
FIVE_STEP_DEFINITION = ("Eli, to {verb} something, point at it, then extend your hand and retract your hand, "
                        "then grab it and then point at it.")
_SYLLABLES = ("ka", "zo", "ri", "mu", "te", "lo", "vi", "sa", "ne", "pu", "gra", "dex")


def made_up_names(count: int, rng: random.Random) -> list[str]:
    """`count` distinct pseudo-words like 'Kazomu'."""
    names: set[str] = set()
    while len(names) < count:
        names.add("".join(rng.choice(_SYLLABLES) for _ in range(rng.randint(2, 4))).capitalize())
    return sorted(names)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of the parse benchmark."""
    parser.add_argument("--names", type=int, default=500, help="learned names in the lexicon (default: %(default)s)")
    parser.add_argument("--repeat", type=int, default=300, help="parses per utterance (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=5, help="random seed for the made-up names")


def parse_seconds(parser: Parser, text: str, repeat: int) -> list[float]:
    """Seconds of each of `repeat` parses of `text`; empty if it does not parse (said once)."""
    result = parser.parse(text)
    if not result.ok:
        print(f"  NOT PARSED: {text!r}: {result.error}")
        return []
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        parser.parse(text)
        times.append(time.perf_counter() - start)
    return times


def run(args: argparse.Namespace) -> int:
    """Time every utterance, print per-utterance and overall medians (ms) and the ratio to no lexicon."""
    rng = random.Random(args.seed)
    names = made_up_names(args.names, rng)
    lexicon = Lexicon(names=tuple(LearnedWord(n, "NAME") for n in names))
    parser = Parser(Grammar.load(), lexicon)
    utterances = [t.format(name=rng.choice(names)) for t in TEMPLATES]
    overall: list[float] = []
    print(f"parse benchmark: {len(names)} learned names, {args.repeat} parses per utterance")
    for text in utterances:
        times = parse_seconds(parser, text, args.repeat)
        if not times:
            return 1
        overall.extend(times)
        print(f"  {statistics.median(times) * 1e3:7.3f} ms  {len(tokenize(text)[0]):2d} words  {text}")
    spatial: list[float] = []
    for text in (t.format(name=rng.choice(names)) for t in SPATIAL_TEMPLATES):
        times = parse_seconds(parser, text, args.repeat)
        if not times:
            return 1
        spatial.extend(times)
    print(f"relations and comparisons ({len(SPATIAL_TEMPLATES)} utterances): median "
          f"{statistics.median(spatial) * 1e3:.3f} ms")
    defining = parse_seconds(parser, FIVE_STEP_DEFINITION.format(verb="kazomu"), args.repeat)
    if not defining:
        return 1
    print(f"a five-step verb defined in words: median {statistics.median(defining) * 1e3:.3f} ms to parse "
          "(eli bench turn: parsed and stored; target 20 ms)")
    bare = parser.with_lexicon(Lexicon())
    baseline = [t for text in utterances for t in parse_seconds(bare, text, args.repeat)]
    cuts = statistics.quantiles(overall, n=100)
    median = statistics.median(overall)
    print(f"median {median * 1e3:.3f} ms, p90 {cuts[89] * 1e3:.3f} ms, p99 {cuts[98] * 1e3:.3f} ms (target: median <= 1 ms)")
    print(f"same utterances with no learned words: median {statistics.median(baseline) * 1e3:.3f} ms "
          f"(ratio {median / statistics.median(baseline):.2f})")
    return 0
