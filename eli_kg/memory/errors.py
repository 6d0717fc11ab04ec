"""Errors a person can cause in memory: a bad setting, a malformed query, a malformed ontology file.

Each has a one-line `str()` fit to print as is, and the parts (position, file, line) as fields.
"""

from __future__ import annotations

import re
from pathlib import Path

_OX_POSITION = re.compile(r"^error at (\d+):(\d+):\s*(.*)$", re.S)


class MemoryInputError(ValueError):
    """Bad input to memory (a setting, a query, a store or ontology file) that a person caused
    and can fix; the memory is unchanged. (Named apart from Python's built-in MemoryError.)"""

    def __str__(self) -> str:
        return " ".join(str(self.args[0]).split()) if self.args else "memory error"


class QuerySyntaxError(MemoryInputError):
    """A SPARQL query or update that does not parse: where (1-based line and column) and why."""

    def __init__(self, reason: str, line: int, column: int, position: int) -> None:
        super().__init__(reason)
        self.reason = " ".join(reason.split())
        self.line = line
        self.column = column
        self.position = position

    def __str__(self) -> str:
        return f"SPARQL syntax error at line {self.line}, column {self.column}: {self.reason}"

    @classmethod
    def at(cls, text: str, line: int, column: int, reason: str) -> "QuerySyntaxError":
        """Build from a 1-based line and column in `text`, computing the 0-based character position."""
        lines = text.split("\n")
        line = max(1, min(line, len(lines)))
        position = sum(len(chunk) + 1 for chunk in lines[: line - 1]) + max(0, column - 1)
        return cls(reason, line, column, min(position, len(text)))

    @classmethod
    def from_oxigraph(cls, text: str, error: SyntaxError) -> "QuerySyntaxError":
        """Oxigraph says 'error at L:C: reason'; keep its position and reason."""
        message = str(error.args[0]) if error.args else str(error)
        match = _OX_POSITION.match(message)
        if not match:
            return cls(_tidy(message), 1, 1, 0)
        return cls.at(text, int(match.group(1)), int(match.group(2)), _tidy(match.group(3)))


def _tidy(reason: str) -> str:
    """Oxigraph lists every character class it expected; people need the gist."""
    if "Prefix not found" in reason:
        return "unknown prefix (declare it with PREFIX)"
    reason = " ".join(reason.split())
    return reason if len(reason) <= 160 else reason[:157] + "..."


class OntologyError(MemoryInputError):
    """An ontology file that does not parse; the previous good graph of that file stays."""

    def __init__(self, path: Path, line: int | None, reason: str) -> None:
        super().__init__(reason)
        self.path = Path(path)
        self.line = line
        self.reason = " ".join(reason.split())

    def __str__(self) -> str:
        where = f"{self.path}:{self.line}" if self.line is not None else str(self.path)
        return f"{where}: {self.reason}"


class StoreError(MemoryInputError):
    """The store itself cannot be used as asked (held, read-only, full); nothing was changed."""

    def __init__(self, message: str, folder: Path | None = None) -> None:
        super().__init__(message)
        self.folder = folder


class StoreInUse(StoreError):
    """Another process (or this one) holds the embedded store's lock."""


class StoreReadOnly(StoreError):
    """The store can be read but not written: queries still work, turns and updates cannot."""


class StoreFull(StoreError):
    """The disk under the store has no space left."""


def store_error(folder: Path, reason: str, doing: str) -> StoreError:
    """The StoreError a message from the embedded store (RocksDB via Oxigraph) stands for."""
    reason = " ".join(reason.split())
    lowered = reason.lower()
    if "no space left" in lowered or "disk quota" in lowered:
        return StoreFull(f"the disk holding memory folder {folder} is full: cannot {doing} it (free some space)", folder)
    if "permission denied" in lowered or "read-only file system" in lowered or "read-write instances" in lowered:
        return StoreReadOnly(f"memory folder {folder} is read-only: cannot {doing} it "
                             f"(eli sparql can still query it)", folder)
    if "lock" in lowered:
        return StoreInUse(f"memory folder {folder} is already open (by another ELI process?): cannot {doing} it "
                          f"until the other eli chat, sparql or memory command ends", folder)
    return StoreError(f"cannot {doing} memory folder {folder}: {reason}", folder)


class StoreUnreachable(StoreError):
    """A memory server that does not answer (down, wrong host or port); nothing was changed."""

    def __init__(self, message: str, url: str, reason: str = "") -> None:
        super().__init__(message)
        self.url = url
        self.reason = reason or message
