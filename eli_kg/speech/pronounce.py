"""Pronunciations for the words a grammar uses: the model's dictionary first, then espeak-ng.

A learned name missing from cmudict gets phones from espeak-ng's letter-to-sound
rules (`espeak-ng -x`), mapped to ARPAbet by the table in data/espeak_to_arpabet.toml.
"""

from __future__ import annotations

import shutil
import subprocess
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from pocketsphinx import get_model_path

DATA_DIR = Path(__file__).resolve().parent / "data"
PHONE_TABLE = DATA_DIR / "espeak_to_arpabet.toml"
EXTRA_PRONUNCIATIONS = DATA_DIR / "extra_pronunciations.dict"
MODEL_DICTIONARY = Path(get_model_path("en-us/cmudict-en-us.dict"))
STRESS_MARKS = "',%=_|"
ESPEAK_TIMEOUT_S = 10.0


@dataclass(frozen=True)
class Pronunciation:
    """One way to say a word: the word as the grammar spells it and its ARPAbet phones."""

    word: str
    phones: tuple[str, ...]


def load_dictionary_words(path: Path = MODEL_DICTIONARY) -> frozenset[str]:
    """The words (lowercase, variants folded) the model's dictionary can say."""
    words: set[str] = set()
    with path.open(encoding="utf-8", errors="replace") as lines:
        for line in lines:
            head = line.split(" ", 1)[0]
            if head:
                words.add(head.split("(", 1)[0])
    return frozenset(words)


def load_extra_pronunciations(path: Path = EXTRA_PRONUNCIATIONS) -> tuple[Pronunciation, ...]:
    """Extra variants from a small WORD PHONES... file with # comments."""
    entries = []
    for line in path.read_text(encoding="utf-8").splitlines():
        fields = line.split("#", 1)[0].split()
        if len(fields) >= 2:
            entries.append(Pronunciation(fields[0], tuple(fields[1:])))
    return tuple(entries)


def load_phone_table(path: Path = PHONE_TABLE) -> Mapping[str, tuple[str, ...]]:
    """espeak-ng phoneme mnemonic -> ARPAbet phones."""
    with path.open("rb") as handle:
        table = tomllib.load(handle)["phones"]
    return {symbol: tuple(phones) for symbol, phones in table.items()}


def espeak_available() -> bool:
    """Whether the espeak-ng program is on PATH."""
    return shutil.which("espeak-ng") is not None


class Pronouncer:
    """Makes ARPAbet phones for a word cmudict lacks, through espeak-ng's phonemes."""

    def __init__(self, phone_table: Mapping[str, tuple[str, ...]] | None = None) -> None:
        self._table = dict(phone_table if phone_table is not None else load_phone_table())

    def phones_for(self, word: str) -> tuple[str, ...] | None:
        """ARPAbet phones for `word`, or None when espeak-ng is missing or its output does not map."""
        if not espeak_available() or not word.strip():
            return None
        try:
            done = subprocess.run(
                ["espeak-ng", "-q", "-x", "--sep=_", "-v", "en-us", "--", word],
                capture_output=True, text=True, timeout=ESPEAK_TIMEOUT_S, check=False,
            )
        except (OSError, subprocess.TimeoutExpired):
            return None
        if done.returncode != 0:
            return None
        return self.map_phonemes(done.stdout)

    def map_phonemes(self, espeak_output: str) -> tuple[str, ...] | None:
        """Map espeak-ng `-x --sep=_` output to ARPAbet; None if a symbol is unknown."""
        phones: list[str] = []
        for chunk in espeak_output.split():
            for symbol in chunk.split("_"):
                symbol = symbol.strip(STRESS_MARKS)
                if not symbol:
                    continue
                mapped = self._lookup(symbol)
                if mapped is None:
                    return None
                phones.extend(mapped)
        return tuple(phones) or None

    def _lookup(self, symbol: str) -> tuple[str, ...] | None:
        for candidate in (symbol, symbol.rstrip("#0123456789") or symbol):
            if candidate in self._table:
                return self._table[candidate]
        # A stress mark glued inside a symbol (rare): drop it and retry once.
        cleaned = "".join(ch for ch in symbol if ch not in STRESS_MARKS)
        return self._table.get(cleaned) if cleaned != symbol else None


def missing_words(words: Iterable[str], dictionary: frozenset[str]) -> tuple[str, ...]:
    """The words (lowercased, in first-seen order) the dictionary cannot say."""
    seen: dict[str, None] = {}
    for word in words:
        lower = word.lower()
        if lower not in dictionary:
            seen.setdefault(lower, None)
    return tuple(seen)
