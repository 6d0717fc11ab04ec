"""What the parser says when an utterance does not fit: the `parse_` entries of the one reply
table (data/templates/replies.toml), each with the example utterances that produce it; a
test replays every example, so a message cannot drift from the case it describes.
"""

from __future__ import annotations

from collections.abc import Mapping

from eli_kg.replies import Replies

MESSAGES: Mapping[str, tuple[str, tuple[str, ...]]] = Replies.load().parser_messages()


def message(key: str, word: str | None = None) -> str:
    """The message for `key`, with the offending word filled in."""
    return MESSAGES[key][0].format(word=word or "")
