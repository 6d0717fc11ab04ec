"""The last version of each user-editable file (rules, grammar) that loaded, kept aside.

If a file is broken when ELI starts, its last good copy is used instead (with a warning),
so one bad edit does not keep the robot from starting. The copies live in the user data
folder (platformdirs, like the default memory), or under $ELI_DATA_DIR when that is set.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import platformdirs

DATA_ENV = "ELI_DATA_DIR"


def user_data_folder() -> Path:
    """Where ELI keeps the user's own data: $ELI_DATA_DIR, else <user data dir>/eli-kg."""
    override = os.environ.get(DATA_ENV, "").strip()
    return Path(override).expanduser() if override else platformdirs.user_data_path("eli-kg", appauthor=False)


def last_good_folder() -> Path:
    """Where `eli chat` keeps the copies: <user data folder>/last_good/{rules,grammar}."""
    return user_data_folder() / "last_good"


@dataclass(frozen=True)
class LastGoodCopies:
    """One folder of copies, one per source file name (rules/decide.lp -> FOLDER/decide.lp)."""

    folder: Path

    def path_of(self, name: str) -> Path:
        return self.folder / name

    def read(self, name: str) -> str | None:
        """The last good text of the file called `name`, or None when none was kept."""
        try:
            return self.path_of(name).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            return None

    def keep(self, name: str, text: str) -> None:
        """Remember `text` as the last good version; written whole (temp file, then rename).
        A copy that cannot be written is skipped: it is a fallback, never a reason to stop."""
        if self.read(name) == text:
            return
        target = self.path_of(name)
        temporary = target.with_name(f".{name}.tmp")
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            temporary.write_text(text, encoding="utf-8")
            temporary.replace(target)
        except OSError:
            pass
