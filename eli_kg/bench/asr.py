"""`eli bench asr`: slot accuracy, real-time factor and end-of-audio-to-slots latency.

The paper's figure utterances are synthesized with espeak-ng in several voices and
rates, recognized clean and with white noise at 10 dB SNR, and compared word for
word with the typed text, under the speech tests' figure grammar.
"""

from __future__ import annotations

import argparse
import re
import statistics
import string
import tempfile
import time
from pathlib import Path

from eli_kg.paths import PROJECT_ROOT
from eli_kg.speech.asr import Recognizer
from eli_kg.speech.audio import add_noise, read_audio
from eli_kg.speech.tts import Voice, espeak_missing, synthesize

DATA = PROJECT_ROOT / "tests" / "data" / "speech"
VOICES = ("en-us", "en-us+m3", "en-us+f3", "en-gb")
RATES_WPM = (130, 150)
NOISE_SNR_DB = 10.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of the benchmark."""
    parser.add_argument("--voices", default=",".join(VOICES), help="espeak-ng voices, comma-separated")
    parser.add_argument("--rates", default=",".join(map(str, RATES_WPM)), help="speaking rates, words per minute")


def _words(text: str) -> str:
    return " ".join(re.sub(r"[^a-z' ]", " ", text.lower()).split())


def run(args: argparse.Namespace) -> int:
    """Synthesize, recognize, print accuracy, real-time factor and latency medians."""
    if espeak_missing():
        print("eli bench asr: needs espeak-ng (apt-get install espeak-ng)")
        return 2
    lines = (DATA / "figure_utterances.txt").read_text().splitlines()
    utterances = [line for line in lines if line and not line.startswith("#")]
    dictation = [w for w in (DATA / "dictation.txt").read_text().split() if w]
    jsgf = string.Template((DATA / "figures.jsgf").read_text()).substitute(
        names="Tylenol | Advil | aspirin", dictation=" | ".join(dictation))
    recognizer = Recognizer(jsgf)
    right = {"clean": 0, "noisy": 0}
    rtf: list[float] = []
    latency: list[float] = []
    count = 0
    with tempfile.TemporaryDirectory(prefix="eli-bench-asr-") as folder:
        for voice_name in args.voices.split(","):
            for rate in (int(r) for r in args.rates.split(",")):
                for i, text in enumerate(utterances):
                    pcm = read_audio(synthesize(text, Path(folder) / "u.wav", Voice(voice_name, rate)))
                    count += 1
                    for kind, audio in (("clean", pcm), ("noisy", add_noise(pcm, NOISE_SNR_DB, seed=i))):
                        start = time.perf_counter()
                        heard = recognizer.recognize_pcm(audio)
                        latency.append(time.perf_counter() - start)
                        rtf.append(heard.real_time_factor)
                        right[kind] += heard.text == _words(text)
    print(f"utterances: {count} ({len(utterances)} texts x voices x rates)")
    print(f"right, clean: {right['clean'] / count:.1%} (target 95%)")
    print(f"right, {NOISE_SNR_DB:.0f} dB SNR: {right['noisy'] / count:.1%} (target 85%)")
    print(f"real-time factor: median {statistics.median(rtf):.3f}, max {max(rtf):.3f} (target 0.1)")
    print(f"end of audio to text: median {statistics.median(latency) * 1000:.0f} ms")
    return 0
