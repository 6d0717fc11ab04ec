"""Speech to text with pocketsphinx, constrained by a JSGF grammar.

The recognizer only hears sentences the grammar allows (the paper's answer to
far-field noise). Steady background noise is first gated out (`denoise.gate_noise`); when
nothing then heard is in the grammar, the recognizer listens once more through RNNoise
(`denoise.suppress_noise`) and takes that hearing only if its best guess is a sentence of
the grammar.
Decoding the grammar itself as a finite-state graph is far too slow for the live
grammar (a minute per utterance), so by default the recognizer trains small n-gram
models on sentences drawn from the grammar (one of the sentences usually said, one of
every sentence: see `Recognizer._hear`), decodes with them, and takes the best of the
N-best hypotheses the grammar accepts ("" when none does, or when the best is a request
said without the attention word: speech meant for someone else). Every word the grammar uses
must be pronounceable: words missing from cmudict get phones from espeak-ng; words that
still have none are listed in `Recognizer.unpronounceable` so callers can say "I can
hear that name only when typed".
"""

from __future__ import annotations

import itertools
import tempfile
import time
import tomllib
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pocketsphinx import Config, Decoder, get_model_path

from eli_kg.speech.jsgf_tree import JsgfGrammar, JsgfSyntaxError, UsagePrior
from eli_kg.speech.ngram import NGramCounts, arpa_text

from eli_kg.speech.audio import RECOGNIZER_RATE_HZ, read_audio
from eli_kg.speech.denoise import gate_noise, load_noise_gate, suppress_noise
from eli_kg.speech.pronounce import (
    Pronouncer,
    load_dictionary_words,
    load_extra_pronunciations,
)

SEARCH_NAME = "eli"          # the n-gram model of every sentence (or the grammar's graph)
USUAL_SEARCH = "eli_usual"   # the n-gram model of the sentences usually said (UsagePrior.seldom)
NBEST = 30                  # hypotheses checked against the grammar, best first (100: no better, slower)
CORPUS_SENTENCES = 40000    # sentences drawn from the grammar to train the n-gram model
CORPUS_SEED = 9             # fixed (default): the same grammar always gives the same model
DITHER_SEED = 16000         # fixed: the same recording is always heard the same way
USAGE_FILE = Path(__file__).resolve().parent / "data" / "usage.toml"
LM_ORDER = 4
# "auto" decodes grammars of at most this many words as a finite-state graph (exact, and
# fast enough for a grammar the size of the figures' test grammar); larger grammars (the
# live one has about 500 words and takes a minute per utterance that way) use the n-gram.
FSG_MAX_WORDS = 120
SEARCHES = ("auto", "ngram", "fsg")
# pocketsphinx settings that differ from its defaults, and why:
DECODER_OPTIONS: dict[str, float | int | bool | str | None] = {
    "dither": False,     # dithered here instead (`dither`): pocketsphinx seeds its own from the clock
    "lm": None,          # no general English model: the JSGF search is added below
}
# ...and for the n-gram search: the second (flat-lexicon) pass costs a third of the time
# and gained nothing measurable on the figures' utterances. The language model's weight
# against the acoustic model's (pocketsphinx: 6.5, set for general English): a model of one
# grammar's sentences knows far more of what comes next, so it may weigh more. Figures'
# utterances, MBROLA voices, clean, of 150: 6.5 -> 131, 9 -> 133 right.
NGRAM_OPTIONS: dict[str, float | int | bool | str] = {"fwdflat": False, "lw": 9.0}
MAX_VARIANTS = 20


class GrammarError(ValueError):
    """A JSGF text pocketsphinx cannot compile; the message says why."""


def load_usage(path: Path = USAGE_FILE) -> UsagePrior:
    """How people say the grammar's optional parts and alternatives (data/usage.toml).

    A malformed file is a GrammarError naming the file (and line): without it no language
    model can be built for the grammar.
    """
    try:
        with Path(path).open("rb") as handle:
            table = tomllib.load(handle)
    except tomllib.TOMLDecodeError as err:
        raise GrammarError(f"{path}: {err}") from None
    chances = {rule: _number(path, f"optional_chance.{rule}", chance, most=1.0)
               for rule, chance in table.get("optional_chance", {}).items()}
    weights: dict[str, dict[str, float]] = {}
    for rule, alternatives in table.get("alternative_weight", {}).items():
        if not isinstance(alternatives, dict):
            raise GrammarError(f"{path}: alternative_weight.{rule} must be a table like {{ det = 12, point = 1 }}")
        weights[rule] = {first: _number(path, f"alternative_weight.{rule}.{first}", weight, most=None)
                         for first, weight in alternatives.items()}
    listening = table.get("listening", {})
    seldom = _number(path, "listening.seldom", listening["seldom"], most=None) if "seldom" in listening else 0.0
    unaddressed = _number(path, "listening.unaddressed", listening.get("unaddressed", 0.0), most=1.0)
    return UsagePrior(chances, weights, seldom, unaddressed)


def _number(path: Path, key: str, value: object, most: float | None) -> float:
    """`value` as a float from 0 to `most`, or above 0 if `most` is None; else a GrammarError naming `key`."""
    number = float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None
    if most is not None and (number is None or not 0.0 <= number <= most):
        raise GrammarError(f"{path}: {key} must be a number from 0 to {most:g}, not {value!r}")
    if number is None or (most is None and number <= 0.0):  # None here only when `most` is None
        raise GrammarError(f"{path}: {key} must be a number above 0, not {value!r}")
    return number


@dataclass(frozen=True)
class Heard:
    """What the recognizer heard in one utterance, with how long it took.

    `text` is lowercase words separated by single spaces ("" when nothing in the
    grammar matched). `confidence` is a posterior in [0, 1] from decoders that give
    one; pocketsphinx's grammar search computes none, so here it is None.
    `second_hearing`: the text came from the second hearing (RNNoise), which is wrong
    about three times as often as the first, so the robot asks before acting on it.
    """

    text: str
    seconds_audio: float
    seconds_decoding: float
    confidence: float | None
    second_hearing: bool = False

    @property
    def real_time_factor(self) -> float:
        """Decoding time over audio length (0.1 means ten times faster than real time)."""
        return self.seconds_decoding / self.seconds_audio if self.seconds_audio > 0 else 0.0


@dataclass(frozen=True)
class _Guess:
    """One search's guess: its words, and whether they were said to the robot (with the
    attention word) or are a request said to someone else."""

    text: str
    addressed: bool


def dither(pcm: np.ndarray) -> np.ndarray:
    """The samples with one step of random noise added, the same for the same samples.

    Digital silence (exact zeros) upsets pocketsphinx's feature front end. Its own dither
    is seeded from the clock, so the same recording could be heard differently twice.
    """
    steps = np.random.default_rng(DITHER_SEED).integers(-1, 2, pcm.size)
    dithered: np.ndarray = np.clip(pcm.astype(np.int32) + steps, -32768, 32767).astype("<i2")
    return dithered


def hypothesis_words(hypstr: str) -> tuple[str, ...]:
    """Lowercase words of a decoder hypothesis, without fillers (<sil>, [NOISE]) or variant marks."""
    words = []
    for token in hypstr.lower().split():
        if token.startswith(("<", "[", "+")):
            continue
        words.append(token.split("(", 1)[0])
    return tuple(words)


def lowercase_words(jsgf: str) -> str:
    """The JSGF with everything but its header line lowercased (words and rule names alike)."""
    lines = jsgf.splitlines()
    return "\n".join(line if line.lstrip().startswith("#JSGF") else line.lower() for line in lines) + "\n"


def apply_misheard(text: str, misheard: Mapping[str, str]) -> str:
    """Replace heard forms by the words meant ("offering" -> "aspirin"), whole words only.

    Keys may be several words; longer keys win; matching ignores case.
    """
    if not misheard or not text:
        return text
    table = {tuple(heard.lower().split()): meant for heard, meant in misheard.items() if heard.split()}
    longest = max((len(key) for key in table), default=0)
    words = text.split()
    out: list[str] = []
    i = 0
    while i < len(words):
        for size in range(min(longest, len(words) - i), 0, -1):
            key = tuple(w.lower() for w in words[i:i + size])
            if key in table:
                out.append(table[key])
                i += size
                break
        else:
            out.append(words[i])
            i += 1
    return " ".join(out)


class Recognizer:
    """A pocketsphinx decoder for one JSGF grammar; reused across utterances.

    `search="ngram"` decodes with a 4-gram model (LM_ORDER) trained on sentences drawn from the
    grammar and keeps the best N-best hypothesis the grammar accepts; `search="fsg"`
    decodes the grammar as a finite-state graph (exact but far too slow for large
    grammars); `search="auto"` (default) takes "fsg" up to FSG_MAX_WORDS words, else "ngram".
    """

    def __init__(self, jsgf: str, dictionary_words: Iterable[str] = (), *,
                 pronouncer: Pronouncer | None = None, _dictionary: frozenset[str] | None = None,
                 search: str = "auto", denoise: bool = True, usage_file: Path = USAGE_FILE,
                 corpus_seed: int = CORPUS_SEED) -> None:
        """Compile `jsgf`; `dictionary_words` are further words to make pronounceable;
        `usage_file` is the usage prior of the n-gram search (see load_usage); `corpus_seed`
        seeds the sentences its n-gram models are trained on (another seed, another model of
        the same grammar: how much a measurement owes to the draw).

        With `denoise` (default) background noise is taken out before decoding (see
        `recognize_pcm`).
        """
        if search not in SEARCHES:
            raise ValueError(f"search must be one of {', '.join(SEARCHES)}, not {search!r}")
        self.jsgf = jsgf
        self.requested_search = search
        self.denoise = denoise
        self.usage_file = Path(usage_file)
        self.corpus_seed = corpus_seed
        if denoise:
            load_noise_gate()
        self._dictionary = _dictionary if _dictionary is not None else load_dictionary_words()
        self._pronouncer = pronouncer if pronouncer is not None else Pronouncer()
        lowered = lowercase_words(jsgf)
        try:
            self.grammar = JsgfGrammar.parse(lowered)
        except JsgfSyntaxError as err:
            raise GrammarError(f"cannot read this JSGF grammar: {err}") from None
        if search == "auto":
            search = "fsg" if len(self.grammar.words()) <= FSG_MAX_WORDS else "ngram"
        self.search = search
        self._searches = (SEARCH_NAME,) if search == "fsg" else (USUAL_SEARCH, SEARCH_NAME)
        self._attention_words = self.grammar.rule_words(load_usage(self.usage_file).attention)
        config = Config(hmm=get_model_path("en-us/en-us"), dict=get_model_path("en-us/cmudict-en-us.dict"),
                        samprate=RECOGNIZER_RATE_HZ, loglevel="FATAL")
        for key, value in (DECODER_OPTIONS | (NGRAM_OPTIONS if search == "ngram" else {})).items():
            config[key] = value
        self._decoder = Decoder(config)
        self._add_extra_pronunciations()
        wanted = list(self.grammar.words()) + [w.lower() for w in dictionary_words if w.strip()]
        self.unpronounceable: tuple[str, ...] = self._ensure_pronounceable(wanted)
        try:
            if search == "fsg":
                self._decoder.add_jsgf_string(SEARCH_NAME, lowered)
            else:
                self._add_language_model()
            self._decoder.activate_search(self._searches[0])
        except GrammarError:
            raise
        except (RuntimeError, ValueError) as err:
            raise GrammarError(f"pocketsphinx cannot compile this JSGF grammar: {err}") from None

    def with_grammar(self, jsgf: str) -> Recognizer:
        """A new recognizer for another grammar (e.g. after the lexicon learned a name)."""
        return Recognizer(jsgf, pronouncer=self._pronouncer, _dictionary=self._dictionary,
                          search=self.requested_search, denoise=self.denoise, usage_file=self.usage_file,
                          corpus_seed=self.corpus_seed)

    def recognize_file(self, path: Path | str) -> Heard:
        """Recognize a WAV file of any rate and channel count."""
        return self.recognize_pcm(read_audio(path))

    def recognize_pcm(self, pcm16k: np.ndarray) -> Heard:
        """Recognize 16 kHz mono int16 samples as one utterance."""
        pcm = np.ascontiguousarray(pcm16k, dtype="<i2")
        seconds_audio = pcm.size / RECOGNIZER_RATE_HZ
        start = time.perf_counter()
        # No digital silence is added around the audio: zeros next to a noisy recording
        # spoil the decoder's noise estimate (figures grammar, 10 dB white noise: 19% -> 41%
        # of utterances right without them).
        if not self.denoise:
            return Heard(self._decode(dither(pcm)), seconds_audio, time.perf_counter() - start, None)
        text = self._decode(dither(gate_noise(pcm)))
        if not text:
            # (Also after speech heard as said to someone else: in noise the attention word
            # is what is lost first, and what the second hearing alone made out is asked about.)
            # A second hearing through RNNoise, taken only when its best guess is in the
            # grammar. Measured on the benchmark (MBROLA voices, live grammar, of 150):
            # 10 dB pink noise 125 -> 135 right (3 more wrong), white 105 -> 116 (5 more
            # wrong), clean 143 -> 144. Searching its N-best list too, as the first
            # hearing does, got no more right and 3 (pink) and 2 (white) more wrong.
            # RNNoise after the gate instead: MBROLA the same in all (pink 133, white 118),
            # formant voices far worse (pink 77% -> 65%, white 59.5% -> 54%).
            again = self._decode(dither(suppress_noise(pcm)), best_only=True)
            return Heard(again, seconds_audio, time.perf_counter() - start, None, second_hearing=bool(again))
        return Heard(text, seconds_audio, time.perf_counter() - start, None)

    def _decode(self, pcm: np.ndarray, *, best_only: bool = False) -> str:
        """What the grammar makes of the recording ("" if nothing, or speech not meant for the robot)."""
        guess = self._hear(pcm, best_only=best_only)
        return guess.text if guess is not None and guess.addressed else ""

    def _hear(self, pcm: np.ndarray, *, best_only: bool = False) -> _Guess | None:
        """The guess of the first of the searches that makes something of the recording.

        The n-gram search hears it first with the model of the usual sentences and takes
        its guess; only when that model makes nothing of it, with the model of every
        sentence. One model of both would share n-gram histories between them, so every
        seldom request kind added to the grammar would blur the usual commands ("grab the
        white thing" heard as "grab wide thing"); the usual model stays the same however
        many seldom kinds are added. (pocketsphinx's N-best scores are normalized per
        search, so the two models' guesses cannot be weighed against each other.)
        """
        for search in self._searches:
            if len(self._searches) > 1:
                self._decoder.activate_search(search)
            # A fresh front end for every utterance: its noise estimate would otherwise carry
            # over from the last one, and the same recording be heard differently after another.
            self._decoder.reinit_feat()
            self._decoder.start_utt()
            self._decoder.process_raw(pcm.tobytes(), no_search=False, full_utt=True)
            self._decoder.end_utt()
            guess = self._best_in_grammar(best_only)
            if guess is not None:
                return guess
        return None

    def _best_in_grammar(self, best_only: bool) -> _Guess | None:
        """The best hypothesis the grammar accepts or that is a request said to someone
        else (without the attention word), or None (with `best_only`: only the best
        hypothesis is looked at)."""
        best = self._decoder.hyp()
        if best is None:
            return None
        if self.search == "fsg":
            return _Guess(" ".join(best.hypstr.lower().split()), True)
        tried: set[tuple[str, ...]] = set()
        # Lazily: the N-best search runs only when the best hypothesis is not in the grammar.
        # On near-silence pocketsphinx's N-best list can hold None.
        nbest = (h.hypstr for h in itertools.islice(self._decoder.nbest(), 0 if best_only else NBEST)
                 if h is not None)
        for hypstr in itertools.chain((best.hypstr,), nbest):
            words = hypothesis_words(hypstr)
            if not words or words in tried:   # the N-best list repeats word strings (fillers, variants)
                continue
            tried.add(words)
            if self.grammar.accepts(words):
                return _Guess(" ".join(words), True)
            if self._unaddressed(words):
                return _Guess(" ".join(words), False)
        return None

    def _unaddressed(self, words: tuple[str, ...]) -> bool:
        """Whether the words are a request of the grammar said without the attention word."""
        if not self._attention_words or any(w in self._attention_words for w in words):
            return False
        attention = (self._attention_words[0],)
        return self.grammar.accepts(attention + words) or self.grammar.accepts(words + attention)

    def _add_language_model(self) -> None:
        """Train the n-gram models on sentences from the grammar and add them as searches:
        every sentence (SEARCH_NAME) and the usual ones (USUAL_SEARCH), each with its share
        of requests said to someone else."""
        usage = load_usage(self.usage_file)
        sayable = [w for w in self.grammar.words() if w not in set(self.unpronounceable)]
        for search, prior in ((SEARCH_NAME, usage), (USUAL_SEARCH, usage.without_seldom())):
            try:
                counts = NGramCounts.from_sentences(self._corpus(prior), LM_ORDER)
            except JsgfSyntaxError as err:   # the prior names a rule or alternative this grammar lacks
                raise GrammarError(f"{self.usage_file}: {err}") from None
            text = arpa_text(counts, sayable)
            with tempfile.TemporaryDirectory(prefix="eli-lm-") as folder:
                path = Path(folder) / "grammar.arpa"
                path.write_text(text, encoding="utf-8")
                self._decoder.add_lm_file(search, str(path))

    def _corpus(self, usage: UsagePrior) -> Iterator[tuple[str, ...]]:
        """Sentences drawn from the grammar, and a share of them said to someone else: a
        model that can hear "grab the white thing" as it was said, without "Eli", is not
        made to hear an attention word that was not said ("eli bow white thing")."""
        unaddressed = round(CORPUS_SENTENCES * usage.unaddressed) if self._attention_words else 0
        yield from self.grammar.sentences(CORPUS_SENTENCES - unaddressed, self.corpus_seed, usage)
        if unaddressed:
            yield from self.grammar.sentences(unaddressed, self.corpus_seed + 1, usage,
                                              silent=frozenset({usage.attention}))

    def _add_extra_pronunciations(self) -> None:
        """Add the shipped pronunciation variants (e.g. "eli" as "ee-lee") under free names."""
        for entry in load_extra_pronunciations():
            phones = " ".join(entry.phones)
            names = [entry.word] + [f"{entry.word}({n})" for n in range(2, MAX_VARIANTS)]
            for name in names:
                existing = self._decoder.lookup_word(name)
                if existing == phones:
                    break
                if existing is None:
                    self._decoder.add_word(name, phones, update=True)
                    break

    def _ensure_pronounceable(self, words: Iterable[str]) -> tuple[str, ...]:
        """Add dictionary entries for grammar words cmudict lacks; return those left unsayable."""
        unsayable: dict[str, None] = {}
        entries: list[tuple[str, str]] = []
        for word in dict.fromkeys(words):
            if self._decoder.lookup_word(word) is not None:
                continue
            phones: str | None = None
            if word.lower() in self._dictionary:
                phones = self._decoder.lookup_word(word.lower())
            if phones is None:
                made = self._pronouncer.phones_for(word)
                phones = " ".join(made) if made else None
            if phones is None:
                unsayable.setdefault(word, None)
            else:
                entries.append((word, phones))
        self._add_words(entries)
        return tuple(unsayable)

    def _add_words(self, entries: list[tuple[str, str]]) -> None:
        """Add dictionary entries, refreshing the decoder once, after the last."""
        for index, (word, phones) in enumerate(entries):
            self._decoder.add_word(word, phones, update=index == len(entries) - 1)
