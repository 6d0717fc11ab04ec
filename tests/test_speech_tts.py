"""Spoken replies: off unless asked for, and a clear message when espeak-ng is missing."""

import io

from eli_kg.speech.tts import Speaker, Voice, synthesize
from eli_kg.speech.audio import read_audio


def test_a_disabled_speaker_says_nothing():
    assert Speaker(enabled=False).speak("I see three objects.") is False


def test_without_espeak_the_speaker_explains_once_and_turns_itself_off(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    errors = io.StringIO()
    speaker = Speaker(enabled=True, errors=errors)
    assert speaker.speak("Hello.") is False
    assert "espeak-ng" in errors.getvalue() and not speaker.enabled


def test_text_that_looks_like_an_option_is_spoken_not_obeyed(tmp_path):
    target = tmp_path / "sneaky.wav"
    out = synthesize(f"-w {target}", tmp_path / "said.wav", Voice("en-us", 150))
    assert not target.exists()
    assert read_audio(out).size > 8000
