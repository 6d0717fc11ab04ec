"""One spoken utterance from the microphone, cut out by pocketsphinx's voice-activity endpointer.

`sounddevice` (and the PortAudio library under it) is optional: without it, or
without an input device, `microphone_available()` is False and `listen_microphone`
raises `MicrophoneUnavailable` with a message a person can act on.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np
from pocketsphinx import Endpointer

from eli_kg.speech.audio import RECOGNIZER_RATE_HZ

DEFAULT_MAX_SECONDS = 15.0
ENDPOINT_WINDOW_S = 0.3     # the endpointer decides on this much audio
ENDPOINT_RATIO = 0.9        # share of the window that must agree to switch state


class MicrophoneUnavailable(RuntimeError):
    """No usable microphone; the message says what is missing."""


def _sounddevice() -> Any:
    """Import sounddevice, turning a missing module or PortAudio into MicrophoneUnavailable."""
    try:
        import sounddevice
    except ImportError:
        raise MicrophoneUnavailable(
            "eli: speaking to ELI needs the sounddevice package (pip install sounddevice)") from None
    except OSError as err:
        raise MicrophoneUnavailable(
            f"eli: speaking to ELI needs the PortAudio library ({err}; on Debian: apt-get install libportaudio2)"
        ) from None
    return sounddevice


def microphone_available() -> bool:
    """Whether a microphone can be opened now."""
    try:
        sounddevice = _sounddevice()
        device = sounddevice.query_devices(kind="input")
    except Exception:   # MicrophoneUnavailable, or sounddevice.PortAudioError from the driver
        return False
    return bool(device) and int(device.get("max_input_channels", 0)) > 0


def new_endpointer() -> Endpointer:
    """A voice-activity endpointer for 16 kHz speech."""
    return Endpointer(window=ENDPOINT_WINDOW_S, ratio=ENDPOINT_RATIO, sample_rate=RECOGNIZER_RATE_HZ)


def capture_utterance(frames: Iterable[bytes], endpointer: Endpointer,
                      max_seconds: float = DEFAULT_MAX_SECONDS) -> np.ndarray:
    """The first stretch of speech in a stream of endpointer-sized frames, as int16.

    Stops at the end of speech, at the end of the stream, or after `max_seconds`
    of audio; an empty array means no speech was heard.
    """
    collected: list[bytes] = []
    max_frames = int(max_seconds / endpointer.frame_length)
    for count, frame in enumerate(frames):
        if count >= max_frames:
            break
        if len(frame) < endpointer.frame_bytes:
            tail = endpointer.end_stream(frame)
            if tail is not None and (collected or endpointer.in_speech):
                collected.append(tail)
            break
        speech = endpointer.process(frame)
        if speech is not None:
            collected.append(speech)
            if not endpointer.in_speech:
                break
    return np.frombuffer(b"".join(collected), dtype="<i2").astype(np.int16)


def pcm_frames(pcm: np.ndarray, frame_bytes: int) -> Iterator[bytes]:
    """Split int16 samples into endpointer frames (the last one may be short)."""
    raw = np.ascontiguousarray(pcm, dtype="<i2").tobytes()
    for start in range(0, len(raw), frame_bytes):
        yield raw[start:start + frame_bytes]


def listen_microphone(max_seconds: float = DEFAULT_MAX_SECONDS) -> np.ndarray:
    """Wait for one utterance on the default microphone and return it as 16 kHz mono int16."""
    sounddevice = _sounddevice()
    if not microphone_available():
        raise MicrophoneUnavailable("eli: no microphone found; type instead, or give a WAV file to 'eli listen'")
    endpointer = new_endpointer()
    samples_per_frame = endpointer.frame_bytes // 2

    def frames(stream: Any) -> Iterator[bytes]:
        while True:
            data, _overflowed = stream.read(samples_per_frame)
            yield bytes(data)

    with sounddevice.RawInputStream(samplerate=RECOGNIZER_RATE_HZ, channels=1, dtype="int16",
                                    blocksize=samples_per_frame) as stream:
        return capture_utterance(frames(stream), endpointer, max_seconds)
