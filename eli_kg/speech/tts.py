"""Spoken replies and synthesized test speech through the espeak-ng program.

The text always goes to espeak-ng as one argument (no shell), after `--`, so what
a person typed can never be read as an option or a command.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

ESPEAK = "espeak-ng"
DEFAULT_VOICE = "en-us"
DEFAULT_WORDS_PER_MINUTE = 160
SPEAK_TIMEOUT_S = 60.0
MISSING_MESSAGE = (
    "eli: spoken replies need the espeak-ng program, which is not installed "
    "(on Debian: apt-get install espeak-ng); replies are printed only"
)


class SpeechSynthesisError(RuntimeError):
    """espeak-ng is missing or failed; the message says which."""


@dataclass(frozen=True)
class Voice:
    """An espeak-ng voice name (e.g. "en-us+f3") and speaking rate in words per minute."""

    name: str = DEFAULT_VOICE
    words_per_minute: int = DEFAULT_WORDS_PER_MINUTE


def espeak_missing() -> bool:
    """True when the espeak-ng program cannot be found on PATH."""
    return shutil.which(ESPEAK) is None


def mbrola_missing(voice_name: str) -> bool:
    """True when the MBROLA diphone voice `voice_name` ("mb-us1") cannot speak here.

    espeak-ng's mb-* voices need the mbrola program and the voice's diphone database
    (Debian: mbrola, mbrola-us1 ...); a one-word synthesis tells whether both are there.
    """
    if espeak_missing() or shutil.which("mbrola") is None:
        return True
    command = [ESPEAK, "-v", voice_name, "--stdout", "--", "yes"]
    done = subprocess.run(command, capture_output=True, timeout=SPEAK_TIMEOUT_S, check=False)
    return done.returncode != 0 or not done.stdout


def synthesize(text: str, path: Path | str, voice: Voice = Voice()) -> Path:
    """Write `text` spoken by `voice` to a mono WAV file at the voice's own rate."""
    if espeak_missing():
        raise SpeechSynthesisError(MISSING_MESSAGE)
    path = Path(path)
    command = [ESPEAK, "-v", voice.name, "-s", str(voice.words_per_minute), "-w", str(path), "--", text]
    done = subprocess.run(command, capture_output=True, text=True, timeout=SPEAK_TIMEOUT_S, check=False)
    if done.returncode != 0 or not path.exists():
        raise SpeechSynthesisError(f"espeak-ng could not speak with voice {voice.name!r}: {done.stderr.strip()}")
    return path


class Speaker:
    """Says replies aloud when enabled (`eli chat --speak`); a no-op otherwise.

    If espeak-ng is missing, the first `speak` prints one clear message to `errors`
    and the speaker turns itself off, so a chat goes on with printed replies.
    """

    def __init__(self, enabled: bool, voice: Voice = Voice(), errors: TextIO | None = None) -> None:
        self.enabled = enabled
        self.voice = voice
        self._errors = errors

    def speak(self, text: str) -> bool:
        """Say `text` and wait until it has been said; True if it was spoken."""
        if not self.enabled or not text.strip():
            return False
        if espeak_missing():
            print(MISSING_MESSAGE, file=self._errors or sys.stderr)
            self.enabled = False
            return False
        command = [ESPEAK, "-v", self.voice.name, "-s", str(self.voice.words_per_minute), "--", text]
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=SPEAK_TIMEOUT_S, check=False)
        except (OSError, subprocess.TimeoutExpired) as err:
            print(f"eli: could not speak the reply: {err}", file=self._errors or sys.stderr)
            return False
        failures = [line for line in done.stderr.splitlines() if line.startswith("error:")]
        if done.returncode != 0 or failures:
            reason = (failures or done.stderr.strip().splitlines() or ["unknown error"])[-1]
            print(f"eli: could not play the spoken reply (no audio output? espeak-ng said: {reason}); "
                  "replies are printed only", file=self._errors or sys.stderr)
            self.enabled = False
            return False
        return True
