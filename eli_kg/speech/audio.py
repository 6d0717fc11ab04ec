"""Audio in the one shape the recognizer takes: 16 kHz, mono, signed 16-bit.

WAV files of any rate, channel count and sample width are read with the stdlib
`wave` module, mixed down and resampled here with a windowed-sinc filter in numpy,
so no extra resampling package or external program is needed.
"""

from __future__ import annotations

import wave
from dataclasses import dataclass
from pathlib import Path

import numpy as np

RECOGNIZER_RATE_HZ = 16_000
SINC_HALF_WIDTH_TAPS = 16   # taps each side of the output instant, at the lower rate
KAISER_BETA = 8.0
CUTOFF_FRACTION = 0.94      # of the lower Nyquist frequency, keeps aliasing out
SINC_PHASES = 1024          # fractional offsets at which the filter is tabulated
RESAMPLE_BLOCK = 8192       # output samples computed per vectorized step
INT16_MAX = 32767


class AudioError(ValueError):
    """A sound file that cannot be read as audio; the message names the file."""


@dataclass(frozen=True)
class Audio:
    """Samples as float32 in [-1, 1], shape (frames, channels), with their rate."""

    samples: np.ndarray
    rate_hz: int


def read_wav(path: Path | str) -> Audio:
    """Read a PCM WAV file (8, 16, 24 or 32-bit integer samples) as floats."""
    path = Path(path)
    try:
        with wave.open(str(path), "rb") as wav:
            channels, width, rate = wav.getnchannels(), wav.getsampwidth(), wav.getframerate()
            raw = wav.readframes(wav.getnframes())
    except FileNotFoundError:
        raise AudioError(f"{path}: no such file") from None
    except (wave.Error, EOFError) as err:
        raise AudioError(f"{path}: not a PCM WAV file ({err})") from None
    if rate <= 0 or channels <= 0:
        raise AudioError(f"{path}: WAV header gives {channels} channels at {rate} Hz")
    return Audio(_decode_pcm(raw, width, path).reshape(-1, channels), rate)


def _decode_pcm(raw: bytes, width: int, path: Path) -> np.ndarray:
    usable = len(raw) - len(raw) % width
    raw = raw[:usable]
    if width == 1:
        return (np.frombuffer(raw, np.uint8).astype(np.float32) - 128.0) / 128.0
    if width == 2:
        return np.frombuffer(raw, "<i2").astype(np.float32) / 32768.0
    if width == 3:
        bytes3 = np.frombuffer(raw, np.uint8).reshape(-1, 3).astype(np.int32)
        value = bytes3[:, 0] | (bytes3[:, 1] << 8) | (bytes3[:, 2] << 16)
        value = np.where(value >= 1 << 23, value - (1 << 24), value)
        return value.astype(np.float32) / float(1 << 23)
    if width == 4:
        return (np.frombuffer(raw, "<i4").astype(np.float64) / float(1 << 31)).astype(np.float32)
    raise AudioError(f"{path}: {8 * width}-bit samples are not supported")


def to_mono(samples: np.ndarray) -> np.ndarray:
    """Average the channels of (frames, channels) samples into one channel."""
    return samples.mean(axis=1, dtype=np.float64).astype(np.float32) if samples.ndim == 2 else samples


def resample(mono: np.ndarray, from_hz: int, to_hz: int) -> np.ndarray:
    """Band-limited resampling by Kaiser-windowed sinc interpolation.

    The filter is tabulated at SINC_PHASES fractional offsets, so each output
    sample costs one gather and one dot product.
    """
    if from_hz == to_hz or mono.size == 0:
        return mono.astype(np.float32)
    ratio = to_hz / from_hz
    out_count = int(round(mono.size * ratio))
    cutoff = CUTOFF_FRACTION * min(1.0, ratio)        # of the input Nyquist frequency
    half = int(np.ceil(SINC_HALF_WIDTH_TAPS / min(1.0, ratio)))
    offsets = np.arange(-half + 1, half + 1)
    phases = np.arange(SINC_PHASES + 1) / SINC_PHASES
    distance = phases[:, None] - offsets[None, :]
    window_arg = np.clip(1.0 - (distance / (half + 1)) ** 2, 0.0, 1.0)
    table = (cutoff * np.sinc(cutoff * distance) * np.i0(KAISER_BETA * np.sqrt(window_arg))
             / np.i0(KAISER_BETA)).astype(np.float32)
    padded = np.concatenate([np.zeros(half, np.float32), mono.astype(np.float32), np.zeros(half + 1, np.float32)])
    out = np.empty(out_count, np.float32)
    for start in range(0, out_count, RESAMPLE_BLOCK):
        instants = np.arange(start, min(start + RESAMPLE_BLOCK, out_count)) * (from_hz / to_hz)
        base = np.floor(instants).astype(np.int64)
        phase = np.round((instants - base) * SINC_PHASES).astype(np.int64)
        taps = base[:, None] + offsets[None, :] + half
        out[start:start + instants.size] = np.einsum("ij,ij->i", padded[taps], table[phase])
    return out


def to_pcm16(mono: np.ndarray) -> np.ndarray:
    """Float samples in [-1, 1] to clipped int16."""
    pcm: np.ndarray = np.clip(np.round(mono * 32768.0), -32768, INT16_MAX).astype(np.int16)
    return pcm


def read_audio(path: Path | str) -> np.ndarray:
    """Any PCM WAV file as 16 kHz mono int16, ready for the recognizer."""
    audio = read_wav(path)
    return to_pcm16(resample(to_mono(audio.samples), audio.rate_hz, RECOGNIZER_RATE_HZ))


def write_wav(path: Path | str, pcm: np.ndarray, rate_hz: int = RECOGNIZER_RATE_HZ) -> None:
    """Write int16 samples, shape (frames,) or (frames, channels), as a WAV file."""
    pcm = np.asarray(pcm, np.int16)
    channels = 1 if pcm.ndim == 1 else pcm.shape[1]
    with wave.open(str(path), "wb") as wav:
        wav.setnchannels(channels)
        wav.setsampwidth(2)
        wav.setframerate(rate_hz)
        wav.writeframes(pcm.astype("<i2").tobytes())


def whole_frames(samples: np.ndarray, frame_ms: int = 20) -> np.ndarray:
    """16 kHz samples as rows of whole `frame_ms` frames (a last partial frame dropped)."""
    frame = RECOGNIZER_RATE_HZ * frame_ms // 1000
    return samples[: samples.size - samples.size % frame].reshape(-1, frame)
