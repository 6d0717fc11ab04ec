"""Audio of any rate and channel count reaches the recognizer as 16 kHz mono int16."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from eli_kg.speech.asr import apply_misheard
from eli_kg.speech.audio import AudioError, read_audio, write_wav


@pytest.mark.parametrize("rate", [8000, 22050, 44100, 48000])
def test_a_stereo_tone_at_any_rate_comes_out_at_16khz_mono_with_its_pitch(tmp_path, rate):
    t = np.arange(rate) / rate
    tone = (0.5 * 32767 * np.sin(2 * np.pi * 440.0 * t)).astype(np.int16)
    write_wav(tmp_path / "tone.wav", np.stack([tone, tone], axis=1), rate)
    pcm = read_audio(tmp_path / "tone.wav")
    assert pcm.dtype == np.int16 and pcm.ndim == 1
    assert abs(pcm.size - 16000) <= 1
    spectrum = np.abs(np.fft.rfft(pcm.astype(float)))
    assert abs(np.argmax(spectrum) * 16000 / pcm.size - 440.0) < 2.0


def test_a_file_that_is_not_a_wav_gets_a_message_naming_it(tmp_path):
    bad = tmp_path / "notes.wav"
    bad.write_text("not audio")
    with pytest.raises(AudioError, match="notes.wav"):
        read_audio(bad)


def test_a_misheard_word_is_replaced_by_the_word_meant():
    assert apply_misheard("eli give me the offering", {"offering": "aspirin"}) == "eli give me the aspirin"


def test_a_misheard_form_of_several_words_wins_over_a_shorter_one():
    table = {"all of ring": "aspirin", "ring": "bell"}
    assert apply_misheard("grab the all of ring", table) == "grab the aspirin"


@given(st.lists(st.sampled_from(["eli", "grab", "the", "offering", "red"]), max_size=8))
def test_text_without_misheard_forms_passes_through_unchanged(words):
    text = " ".join(words)
    assert apply_misheard(text, {"tums": "Tums"}) == text
