"""Background noise out of 16 kHz speech, two ways: a spectral gate and RNNoise.

The recognizer hears every utterance through the gate first (`gate_noise`). When nothing
it hears then is a sentence of the grammar, it listens once more through RNNoise
(`suppress_noise`), Xiph's recurrent-network noise suppressor: it takes out more of
the noise that is not steady, but it also blurs some clean speech, so it is the
second hearing, not the first (see `eli_kg.speech.asr`).
"""

from __future__ import annotations

import numpy as np

from eli_kg.speech.audio import RECOGNIZER_RATE_HZ, resample, to_pcm16, whole_frames

# Spectral gating of steady noise (noisereduce, stationary mode), with the noise profile
# taken from the quietest fifth of the recording's 20 ms frames: a profile from the
# whole recording counts long vowels as noise. Smoothing the gate across frequency (the
# library's default, 500 Hz) smears the gaps between a voice's harmonics onto the
# harmonics, so it is off. Removing most but not all of the gated energy keeps
# consonants. Measured on the figures' utterances in diphone voices (live grammar, slots
# right), the gate with 80% and the library's window against none: clean 77% -> 85%,
# 10 dB white noise 19% -> 47%, pink 41% -> 68%. Then a 32 ms analysis window instead of
# the library's 64 ms (which smears consonant onsets over vowels) and 90% instead of
# 80%, on each half of the MBROLA set: 10 dB white noise 40 -> 52 and 44 -> 55 of 75,
# pink 61 -> 60 and 61 -> 65, clean the same (69, 68). 80% / 95% / 100% with the 32 ms
# window: 47 / 47 / 32 (white, first half).
NOISE_GATE_FRACTION = 0.9
NOISE_GATE_WINDOW = 512        # samples: 32 ms at 16 kHz
NOISE_PROFILE_FRACTION = 0.2   # of the 20 ms frames, the quietest, taken as noise
NOISE_PROFILE_MIN_FRAMES = 10
# RNNoise works on 10 ms frames at 48 kHz and gives each frame back 20 ms later (its
# look-ahead, measured by cross-correlating clean speech in and out).
RNNOISE_RATE_HZ = 48_000
RNNOISE_DELAY_SAMPLES = 960    # at 48 kHz


def load_noise_gate() -> None:
    """Import the gate's library now, so that its import (scipy: most of a second) is not
    paid by the first utterance. RNNoise's (0.4 s) is left to its first use: most
    utterances are heard without it."""
    import noisereduce  # noqa: F401


def gate_noise(pcm: np.ndarray) -> np.ndarray:
    """16 kHz int16 samples with steady background noise gated out (same length)."""
    samples = pcm.astype(np.float32)
    frames = whole_frames(samples)
    if frames.shape[0] < 2 * NOISE_PROFILE_MIN_FRAMES:
        return pcm
    quietest = max(NOISE_PROFILE_MIN_FRAMES, int(NOISE_PROFILE_FRACTION * frames.shape[0]))
    order = np.argsort(np.mean(frames**2, axis=1), kind="stable")
    noise = frames[np.sort(order[:quietest])].reshape(-1)
    import noisereduce  # imported here: it pulls in scipy, which costs a second at start

    cleaned = noisereduce.reduce_noise(y=samples, y_noise=noise, sr=RECOGNIZER_RATE_HZ, stationary=True,
                                       prop_decrease=NOISE_GATE_FRACTION, n_fft=NOISE_GATE_WINDOW,
                                       freq_mask_smooth_hz=None)
    return to_pcm16(np.asarray(cleaned, np.float32) / 32768.0)


def suppress_noise(pcm: np.ndarray) -> np.ndarray:
    """16 kHz int16 samples through RNNoise (same length, same timing)."""
    from pyrnnoise import rnnoise

    high = to_pcm16(resample(pcm.astype(np.float32) / 32768.0, RECOGNIZER_RATE_HZ, RNNOISE_RATE_HZ))
    frame = rnnoise.FRAME_SIZE
    tail = RNNOISE_DELAY_SAMPLES + (-(high.size + RNNOISE_DELAY_SAMPLES)) % frame
    padded = np.concatenate([high, np.zeros(tail, np.int16)])
    out = np.empty_like(padded)
    state = rnnoise.create()   # a fresh state: nothing carries over from another utterance
    try:
        for at in range(0, padded.size, frame):
            out[at : at + frame], _speech_chance = rnnoise.process_mono_frame(state, padded[at : at + frame])
    finally:
        rnnoise.destroy(state)
    aligned = out[RNNOISE_DELAY_SAMPLES : RNNOISE_DELAY_SAMPLES + high.size].astype(np.float32) / 32768.0
    return to_pcm16(resample(aligned, RNNOISE_RATE_HZ, RECOGNIZER_RATE_HZ))[: pcm.size]
