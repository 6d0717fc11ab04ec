"""Noise: sox's white and pink noise mixed at a set SNR (tests, benchmark), and the gate and RNNoise that remove it."""

import numpy as np
import pytest

import eli_kg.speech.noise as noise_module
from eli_kg.speech.denoise import gate_noise, suppress_noise
from eli_kg.speech.noise import NoiseError, add_noise, sox_noise


def band_power(samples: np.ndarray, low_hz: float, high_hz: float) -> float:
    spectrum = np.abs(np.fft.rfft(samples.astype(float))) ** 2
    hz = np.fft.rfftfreq(samples.size, 1 / 16000)
    return float(spectrum[(hz >= low_hz) & (hz < high_hz)].sum())


@pytest.mark.parametrize("colour", ["white", "pink"])
def test_noise_is_mixed_at_the_requested_signal_to_noise_ratio(colour):
    tone = (8000 * np.sin(2 * np.pi * 300 * np.arange(16000) / 16000)).astype(np.int16)
    noisy = add_noise(tone, 10.0, seed=1, colour=colour)
    noise = noisy.astype(float) - tone
    snr = 10 * np.log10(np.mean(tone.astype(float) ** 2) / np.mean(noise**2))
    assert 9.5 < snr < 10.5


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



def test_the_same_seed_gives_the_same_noise_and_another_seed_other_noise():
    assert np.array_equal(sox_noise(8000, "pink", 4), sox_noise(8000, "pink", 4))
    assert np.corrcoef(sox_noise(8000, "pink", 4), sox_noise(8000, "pink", 5))[0, 1] < 0.2


def test_noise_without_sox_says_how_to_install_it(monkeypatch):
    monkeypatch.setattr(noise_module, "SOX", "no-such-sox-program")
    with pytest.raises(NoiseError, match="apt-get install sox"):
        add_noise(np.zeros(1600, np.int16), 10.0, seed=0)


def test_the_noise_gate_quietens_steady_noise_and_keeps_the_tone_and_the_length():
    rng = np.random.default_rng(3)
    hiss = rng.normal(0, 800, 48000)
    tone = np.zeros(48000)
    tone[16000:32000] = 8000 * np.sin(2 * np.pi * 440 * np.arange(16000) / 16000)
    pcm = np.clip(hiss + tone, -32768, 32767).astype(np.int16)
    gated = gate_noise(pcm)
    assert gated.dtype == np.int16 and gated.size == pcm.size
    assert np.std(gated[:12000].astype(float)) < 0.5 * np.std(pcm[:12000].astype(float))
    assert band_power(gated[16000:32000], 430, 450) > 0.8 * band_power(pcm[16000:32000], 430, 450)


@pytest.fixture(scope="module")
def spoken(tmp_path_factory):
    from eli_kg.speech.audio import read_audio
    from eli_kg.speech.tts import Voice, espeak_missing, synthesize

    assert not espeak_missing(), "the speech tests need espeak-ng (make debs)"
    return read_audio(synthesize("Eli, grab the white thing.", tmp_path_factory.mktemp("rnn") / "u.wav", Voice("en-us", 150)))


def test_rnnoise_keeps_the_length_and_the_timing_of_speech(spoken):
    cleaned = suppress_noise(spoken)
    assert cleaned.dtype == np.int16 and cleaned.size == spoken.size
    lags = range(-400, 401)   # 25 ms either way; RNNoise itself answers 20 ms late
    middle = slice(800, spoken.size - 800)
    products = [np.dot(spoken[middle].astype(float), np.roll(cleaned, -lag)[middle].astype(float)) for lag in lags]
    assert lags[int(np.argmax(products))] == 0


def test_rnnoise_quietens_hiss_around_speech_and_keeps_the_speech(spoken):
    hiss = np.random.default_rng(4).normal(0, 600, spoken.size + 16000)
    padded = np.concatenate([np.zeros(8000), spoken.astype(float), np.zeros(8000)])
    noisy = np.clip(padded + hiss, -32768, 32767).astype(np.int16)
    cleaned = suppress_noise(noisy)
    assert np.std(cleaned[1600:7200].astype(float)) < 0.3 * np.std(noisy[1600:7200].astype(float))
    speech = slice(8000, 8000 + spoken.size)
    assert band_power(cleaned[speech], 200, 3000) > 0.5 * band_power(padded[speech], 200, 3000)
