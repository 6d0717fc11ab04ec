"""Notice edits to the user's files (rules, grammar, ontology) between turns, by modification
time and size (two quick edits can share a timestamp; a broken edit rarely keeps the size)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path


def stamp(paths: Iterable[Path]) -> tuple[tuple[str, int, int], ...]:
    """(name, mtime in ns, size) of each existing file; a missing file stamps as -1, -1."""
    out = []
    for path in sorted(paths):
        try:
            info = path.stat()
            out.append((str(path), info.st_mtime_ns, info.st_size))
        except OSError:
            out.append((str(path), -1, -1))
    return tuple(out)


class FileWatch:
    """`changed()` is True once after any watched file (or the set of files) changes."""

    def __init__(self, folder: Path, *patterns: str):
        self.folder, self.patterns = folder, patterns
        self._last = self._now()

    def _now(self) -> tuple[tuple[str, int, int], ...]:
        return stamp({path for pattern in self.patterns for path in self.folder.glob(pattern)})

    def changed(self) -> bool:
        now = self._now()
        if now == self._last:
            return False
        self._last = now
        return True
