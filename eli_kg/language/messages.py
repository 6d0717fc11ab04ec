"""What the parser says when an utterance does not fit, in one table with examples.

Each entry is (message template, example utterances that produce it); a test replays
every example, so a message cannot drift from the case it describes.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

MESSAGES: Mapping[str, tuple[str, tuple[str, ...]]] = MappingProxyType(
    {
        "empty": (
            "I heard no words.",
            ("", "  ", "?!", "..."),
        ),
        "no_attention": (
            "Ignored: say my name (Eli or robot) at the start or the end.",
            ("grab the red thing", "what color is the object on the left?"),
        ),
        "bad_word": (
            "I did not understand from {word!r} on.",
            ("Eli, grab the red is", "Eli, is is is", "Eli what is is the"),
        ),
        "unfinished": (
            "That seems unfinished after {word!r}.",
            ("Eli, grab the", "Eli, what color is"),
        ),
    }
)


def message(key: str, word: str | None = None) -> str:
    """The message for `key`, with the offending word filled in."""
    return MESSAGES[key][0].format(word=word or "")
