"""Audio of any rate and channel count reaches the recognizer as 16 kHz mono int16."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from eli_kg.speech.asr import apply_misheard
from eli_kg.speech.audio import AudioError, add_noise, read_audio, reduce_noise, write_wav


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


@pytest.mark.parametrize("colour", ["white", "pink"])
def test_noise_is_mixed_at_the_requested_signal_to_noise_ratio(colour):
    tone = (8000 * np.sin(2 * np.pi * 300 * np.arange(16000) / 16000)).astype(np.int16)
    noisy = add_noise(tone, 10.0, seed=1, colour=colour)
    noise = noisy.astype(float) - tone
    snr = 10 * np.log10(np.mean(tone.astype(float) ** 2) / np.mean(noise**2))
    assert 9.5 < snr < 10.5


def band_power(samples: np.ndarray, low_hz: float, high_hz: float) -> float:
    spectrum = np.abs(np.fft.rfft(samples.astype(float))) ** 2
    hz = np.fft.rfftfreq(samples.size, 1 / 16000)
    return float(spectrum[(hz >= low_hz) & (hz < high_hz)].sum())


def test_pink_noise_carries_more_power_low_down_and_white_noise_is_flat():
    silence = np.zeros(32000, np.int16)
    speech_like = np.concatenate([silence, (8000 * np.sin(np.arange(16000) * 0.2)).astype(np.int16)])
    # equal widths, 250-500 Hz against 4000-4250 Hz: pink (power 1/f) gives ln 2 / ln(4250/4000) = 11.4
    for colour, (lo, hi) in (("pink", (7.0, 18.0)), ("white", (0.7, 1.4))):
        noise = add_noise(speech_like, 10.0, seed=2, colour=colour)[: silence.size]
        ratio = band_power(noise, 250, 500) / band_power(noise, 4000, 4250)
        assert lo < ratio < hi, (colour, ratio)


def test_an_unknown_noise_colour_is_refused_by_name():
    with pytest.raises(ValueError, match="brown"):
        add_noise(np.zeros(1600, np.int16), 10.0, seed=0, colour="brown")


def test_the_noise_gate_quietens_steady_noise_and_keeps_the_tone_and_the_length():
    rng = np.random.default_rng(3)
    hiss = rng.normal(0, 800, 48000)
    tone = np.zeros(48000)
    tone[16000:32000] = 8000 * np.sin(2 * np.pi * 440 * np.arange(16000) / 16000)
    pcm = np.clip(hiss + tone, -32768, 32767).astype(np.int16)
    gated = reduce_noise(pcm)
    assert gated.dtype == np.int16 and gated.size == pcm.size
    assert np.std(gated[:12000].astype(float)) < 0.5 * np.std(pcm[:12000].astype(float))
    assert band_power(gated[16000:32000], 430, 450) > 0.8 * band_power(pcm[16000:32000], 430, 450)


def test_a_misheard_word_is_replaced_by_the_word_meant():
    assert apply_misheard("eli give me the offering", {"offering": "aspirin"}) == "eli give me the aspirin"


def test_a_misheard_form_of_several_words_wins_over_a_shorter_one():
    table = {"all of ring": "aspirin", "ring": "bell"}
    assert apply_misheard("grab the all of ring", table) == "grab the aspirin"


@given(st.lists(st.sampled_from(["eli", "grab", "the", "offering", "red"]), max_size=8))
def test_text_without_misheard_forms_passes_through_unchanged(words):
    text = " ".join(words)
    assert apply_misheard(text, {"tums": "Tums"}) == text
