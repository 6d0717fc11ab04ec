"""`eli bench asr`: slot accuracy, real-time factor and end-of-audio-to-slots latency.

The paper's figure utterances are synthesized with espeak-ng in several voices and
rates and recognized clean and with sox's white and pink noise at 10 dB SNR. Two families of
voices are scored apart: espeak-ng's MBROLA diphone voices (mb-us1..3, recorded human
diphones: the nearer stand-in for a person) and its own formant voices (en-us ..., which
pocketsphinx's model, trained on people, barely follows). With `--grammar live` (default)
the recognizer gets the live grammar with the words the figures teach (the names Tylenol,
Advil and aspirin in Figs. 16-20, the verb "poke" in Fig. 20) and an utterance counts as
right when it parses to the same slots as its typed text (dictated words compared
without case: speech has none); with `--grammar figures` it gets the speech tests'
figure grammar and must match word for word.
"""

from __future__ import annotations

import argparse
import re
import statistics
import string
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from eli_kg.paths import PROJECT_ROOT
from eli_kg.speech.asr import CORPUS_SEED, USAGE_FILE, Recognizer
from eli_kg.speech.audio import read_audio
from eli_kg.speech.noise import NOISE_COLOURS, add_noise, sox_missing
from eli_kg.speech.tts import Voice, espeak_missing, mbrola_missing, synthesize

if TYPE_CHECKING:  # the language package is imported where it is used
    from eli_kg.language import Lexicon, Parser

DATA = PROJECT_ROOT / "tests" / "data" / "speech"
VOICE_FAMILIES = {
    "diphone": ("mb-us1", "mb-us2", "mb-us3"),
    "formant": ("en-us", "en-us+m3", "en-us+f3", "en-gb"),
}
RATES_WPM = (130, 150)
NOISE_SNR_DB = 10.0
FIGURE_NAMES = ("Tylenol", "Advil", "aspirin")
FIGURE_VERBS = {"poke": "ACT-1"}   # taught in Fig. 20; takes an object
CONDITIONS = ("clean",) + NOISE_COLOURS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of the benchmark."""
    parser.add_argument("--families", default=",".join(VOICE_FAMILIES),
                        help=f"voice families to score, comma-separated ({', '.join(VOICE_FAMILIES)})")
    parser.add_argument("--no-denoise", action="store_true",
                        help="decode without noise removal (the gate, and RNNoise when the gate gives nothing)")
    parser.add_argument("--rates", default=",".join(map(str, RATES_WPM)), help="speaking rates, words per minute")
    parser.add_argument("--grammar", choices=("live", "figures"), default="live",
                        help="live: grammar/ with the figures' names, scored on slots; figures: the test grammar, word for word")
    parser.add_argument("--grammar-dir", type=Path, default=None,
                        help="with --grammar live: another folder of *.grammar files (e.g. grammar/ with request kinds added)")
    parser.add_argument("--usage", type=Path, default=USAGE_FILE,
                        help="the usage prior of the recognizer's n-gram models (default: the shipped usage.toml)")
    parser.add_argument("--conditions", default=",".join(CONDITIONS),
                        help=f"conditions to score, comma-separated ({', '.join(CONDITIONS)})")
    parser.add_argument("--utterances", type=Path, default=DATA / "figure_utterances.txt",
                        help="a file of utterances, one a line, # for comments (default: the paper's figures'; "
                             f"{(DATA / 'held_out_utterances.txt').relative_to(PROJECT_ROOT)} for sentences no "
                             "setting was measured on)")
    parser.add_argument("--wrong", action="store_true",
                        help="list every utterance not heard right, with what was heard")
    parser.add_argument("--seed", type=int, default=CORPUS_SEED,
                        help=f"seed of the sentences the n-gram models are trained on (default {CORPUS_SEED}, the "
                             "recognizer's own); a grammar change redraws them, so compare before and after with "
                             "the same seeds, several of them")


def _words(text: str) -> str:
    return " ".join(re.sub(r"[^a-z' ]", " ", text.lower()).split())


def _jsgf(grammar: str, folder: Path | None = None) -> str:
    """The JSGF the benchmark recognizes with (`folder`: the live grammar's files, if not grammar/)."""
    if grammar == "figures":
        dictation = [w for w in (DATA / "dictation.txt").read_text().split() if w]
        return string.Template((DATA / "figures.jsgf").read_text()).substitute(
            names=" | ".join(FIGURE_NAMES), dictation=" | ".join(dictation))
    from eli_kg.language import Grammar, export_jsgf, load_dictation_words

    return export_jsgf(Grammar.load(folder) if folder else Grammar.load(), figure_lexicon(), load_dictation_words())


def figure_lexicon() -> Lexicon:
    """The lexicon at the end of the paper's figures: the names and the verb they teach."""
    from eli_kg.language import LearnedWord, Lexicon

    lexicon = Lexicon()
    for name in FIGURE_NAMES:
        lexicon = lexicon.with_word(LearnedWord(name, "NAME"))
    for verb, category in FIGURE_VERBS.items():
        lexicon = lexicon.with_word(LearnedWord(verb, category))
    return lexicon


def _figure_parser(folder: Path | None = None) -> Parser:
    """The live grammar's parser with the figures' words: what a turn does next with speech."""
    from eli_kg.language import Grammar, Parser

    return Parser(Grammar.load(folder) if folder else Grammar.load(), figure_lexicon())


def _scorer(grammar: str, parser: Parser) -> Callable[[str, str], bool]:
    """heard, typed -> right: same words (figures grammar) or same slots (live grammar)."""
    if grammar == "figures":
        return lambda heard, typed: heard == _words(typed)
    return lambda heard, typed: same_slots(parser, heard, typed)


def same_slots(parser: Parser, heard: str, typed: str) -> bool:
    """Whether `heard` parses, as `typed` does, to the same slots.

    Slot values are compared without case: dictated words ("Tums") come back from
    speech in lower case.
    """
    want = parser.parse(typed, expecting_answer=True)
    got = parser.parse(heard, expecting_answer=True) if heard else None
    return got is not None and got.ok == want.ok and _caseless(got.slots) == _caseless(want.slots)


def _caseless(slots: Mapping[str, str]) -> dict[str, str]:
    return {name: str(value).lower() for name, value in dict(slots).items()}


def _from_second_hearing(second_hearings: int, count: int) -> str:
    # the robot asks "Did you say ...?" before it acts on those (questions it answers at once)
    return f"; from the second hearing: {second_hearings / count:.1%}" if second_hearings else ""


def run(args: argparse.Namespace) -> int:
    """Synthesize, recognize, print accuracy, real-time factor and latency medians."""
    if espeak_missing():
        print("eli bench asr: needs espeak-ng (apt-get install espeak-ng)")
        return 2
    if sox_missing():
        print("eli bench asr: needs sox for the noise (apt-get install sox)")
        return 2
    try:
        rates = [int(r) for r in args.rates.split(",") if r.strip()]
    except ValueError:
        print(f"eli bench asr: --rates takes whole words-per-minute numbers, not {args.rates!r}")
        return 2
    families = [f for f in args.families.split(",") if f]
    unknown = [f for f in families if f not in VOICE_FAMILIES]
    if unknown:
        print(f"eli bench asr: no voice family {', '.join(unknown)} (known: {', '.join(VOICE_FAMILIES)})")
        return 2
    if "diphone" in families and mbrola_missing("mb-us1"):
        print("eli bench asr: the diphone voices need mbrola and mbrola-us1..3 (make debs)")
        return 2
    conditions = tuple(c for c in args.conditions.split(",") if c)
    if not conditions or set(conditions) - set(CONDITIONS):
        print(f"eli bench asr: --conditions takes some of {', '.join(CONDITIONS)}, not {args.conditions!r}")
        return 2
    if not args.utterances.is_file():
        print(f"eli bench asr: no utterances file {args.utterances}")
        return 2
    lines = args.utterances.read_text().splitlines()
    utterances = [line for line in lines if line and not line.startswith("#")]
    parser = _figure_parser(args.grammar_dir)
    same = _scorer(args.grammar, parser)
    start = time.perf_counter()
    recognizer = Recognizer(_jsgf(args.grammar, args.grammar_dir), denoise=not args.no_denoise, usage_file=args.usage,
                            corpus_seed=args.seed)
    trained = f", training sentences seed {args.seed}" if recognizer.search == "ngram" else ""
    print(f"grammar: {args.grammar}, {recognizer.search} search{trained}, noise removal "
          f"{'off' if args.no_denoise else 'on'}, built in {time.perf_counter() - start:.1f} s")
    rtf: list[float] = []
    latency: list[float] = []
    with tempfile.TemporaryDirectory(prefix="eli-bench-asr-") as folder:
        for family in families:
            right = dict.fromkeys(conditions, 0)
            second = dict.fromkeys(conditions, 0)   # heard only on the second hearing
            count = 0
            for voice_name in VOICE_FAMILIES[family]:
                for rate in rates:
                    for i, text in enumerate(utterances):
                        pcm = read_audio(synthesize(text, Path(folder) / "u.wav", Voice(voice_name, rate)))
                        count += 1
                        for condition in conditions:
                            audio = pcm if condition == "clean" else add_noise(pcm, NOISE_SNR_DB, i, condition)
                            start = time.perf_counter()
                            heard = recognizer.recognize_pcm(audio)
                            parser.parse(heard.text, expecting_answer=True)   # to slots, as a turn would
                            latency.append(time.perf_counter() - start)
                            rtf.append(heard.real_time_factor)
                            heard_right = same(heard.text, text)
                            right[condition] += heard_right
                            if args.wrong and not heard_right:
                                print(f"  wrong, {condition}, {voice_name} {rate}: {text!r} heard {heard.text!r}")
                            second[condition] += heard.second_hearing
            voices = ", ".join(VOICE_FAMILIES[family])
            print(f"{family} voices ({voices}): {count} utterances ({len(utterances)} texts x voices x rates)")
            for condition in conditions:
                said = "clean" if condition == "clean" else f"{condition} noise {NOISE_SNR_DB:.0f} dB SNR"
                target = "95%" if condition == "clean" else "85%"
                print(f"  right, {said}: {right[condition] / count:.1%}, {right[condition]} of {count} "
                      f"(target {target}){_from_second_hearing(second[condition], count)}")
    print(f"real-time factor: median {statistics.median(rtf):.3f}, max {max(rtf):.3f} (target 0.1)")
    print(f"end of audio to slots: median {statistics.median(latency) * 1000:.0f} ms, max {max(latency) * 1000:.0f} ms")
    return 0
