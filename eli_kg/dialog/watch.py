"""Notice edits to the user's files (rules, grammar) between turns, by modification time."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path


def stamp(paths: Iterable[Path]) -> tuple[tuple[str, int], ...]:
    """(name, mtime in ns) of each existing file; a missing file stamps as -1."""
    out = []
    for path in sorted(paths):
        try:
            out.append((str(path), path.stat().st_mtime_ns))
        except OSError:
            out.append((str(path), -1))
    return tuple(out)


class FileWatch:
    """`changed()` is True once after any watched file (or the set of files) changes."""

    def __init__(self, folder: Path, pattern: str):
        self.folder, self.pattern = folder, pattern
        self._last = stamp(folder.glob(pattern))

    def changed(self) -> bool:
        now = stamp(self.folder.glob(self.pattern))
        if now == self._last:
            return False
        self._last = now
        return True
