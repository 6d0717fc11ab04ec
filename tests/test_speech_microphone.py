"""The endpointer cuts one utterance out of a stream of audio frames, as from a microphone."""

import numpy as np

from eli_kg.speech.audio import read_audio
from eli_kg.speech.microphone import capture_utterance, new_endpointer, pcm_frames
from eli_kg.speech.tts import Voice, synthesize


def test_speech_between_silences_is_cut_out_and_silence_alone_gives_nothing(tmp_path):
    speech = read_audio(synthesize("Eli, grab the white thing.", tmp_path / "u.wav", Voice("en-us", 150)))
    rng = np.random.default_rng(3)
    hush = lambda seconds: rng.normal(0, 30, int(16000 * seconds)).astype(np.int16)  # noqa: E731
    stream = np.concatenate([hush(1.0), speech, hush(1.5)])
    endpointer = new_endpointer()
    cut = capture_utterance(pcm_frames(stream, endpointer.frame_bytes), endpointer)
    assert 0.6 * speech.size < cut.size < stream.size - 8000
    quiet = new_endpointer()
    assert capture_utterance(pcm_frames(hush(2.0), quiet.frame_bytes), quiet).size == 0
