"""Background noise for the speech tests and `eli bench asr`: sox's noise, mixed at a set SNR.

sox (`synth whitenoise|pinknoise`) makes the noise; this module scales it so that the
speech is `snr_db` louder than the noise and adds it to the samples. sox has no seed
option, only a repeatable mode (`-R`) that always makes the same run of noise, so a seed
picks where in a longer repeatable run the slice starts: the same seed gives the same
noise, different seeds different noise.
"""

from __future__ import annotations

import shutil
import subprocess

import numpy as np

from eli_kg.speech.audio import INT16_MAX, RECOGNIZER_RATE_HZ, whole_frames

SOX = "sox"
SOX_TIMEOUT_S = 30.0
NOISE_COLOURS = ("white", "pink")   # white is flat; pink falls 3 dB an octave, like a room's hum and murmur
SEED_STEP_SAMPLES = RECOGNIZER_RATE_HZ // 10
SEED_SLOTS = 600                    # seeds repeat after this many (a minute of noise ahead of the slice)


class NoiseError(RuntimeError):
    """sox is missing or failed; the message says which and how to install it."""


def sox_missing() -> bool:
    """True when the sox program is not on PATH."""
    return shutil.which(SOX) is None


def sox_noise(samples: int, colour: str, seed: int) -> np.ndarray:
    """`samples` of sox's `colour` noise at 16 kHz, zero mean and unit power (float64)."""
    if colour not in NOISE_COLOURS:
        raise ValueError(f"noise colour must be one of {', '.join(NOISE_COLOURS)}, not {colour!r}")
    if sox_missing():
        raise NoiseError("adding noise needs sox (apt-get install sox)")
    offset = (seed % SEED_SLOTS) * SEED_STEP_SAMPLES
    command = [SOX, "-R", "-r", str(RECOGNIZER_RATE_HZ), "-c", "1", "-n",
               "-t", "raw", "-e", "floating-point", "-b", "32", "-",
               "synth", f"{offset + samples}s", f"{colour}noise"]
    done = subprocess.run(command, capture_output=True, timeout=SOX_TIMEOUT_S, check=False)
    if done.returncode != 0:
        raise NoiseError(f"sox failed: {done.stderr.decode(errors='replace').strip()}")
    noise = np.frombuffer(done.stdout, "<f4")[offset:offset + samples].astype(np.float64)
    noise -= noise.mean()     # a DC offset would count as noise power but is inaudible
    return noise / (noise.std() or 1.0)


def add_noise(pcm: np.ndarray, snr_db: float, seed: int, colour: str = "white") -> np.ndarray:
    """16 kHz int16 samples with sox's `colour` noise mixed in at `snr_db` below the speech.

    Speech power is measured over the louder half of 20 ms frames, so leading and
    trailing silence does not make the speech look quieter than it is.
    """
    signal = pcm.astype(np.float64)
    usable = whole_frames(signal)
    noise = sox_noise(signal.size, colour, seed)   # first: an unknown colour is refused even for silence
    if usable.size == 0:
        return pcm.copy()
    frame_power = np.mean(usable**2, axis=1)
    speech_power = float(np.mean(np.sort(frame_power)[frame_power.size // 2:]))
    noise_power = speech_power / 10.0 ** (snr_db / 10.0)
    noisy: np.ndarray = np.clip(np.round(signal + noise * np.sqrt(noise_power)), -32768, INT16_MAX).astype(np.int16)
    return noisy
