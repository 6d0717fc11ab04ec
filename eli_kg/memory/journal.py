"""A robot's local journal of writes to a memory server: each SPARQL Update is written here (and
flushed to disk) before it is sent, and stays until the server has taken it. When the server is
down, what the robot learns waits here, in order, and is sent when the server is back, even by
the next run of the robot. One JSON line per update; a torn last line (a crash mid-write) is
not an update and is dropped.
"""

from __future__ import annotations

import json
import os
from pathlib import Path


class Journal:
    """Updates not yet taken by the server, oldest first, kept in one file."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.pending: list[str] = self._read()

    def _read(self) -> list[str]:
        try:
            lines = self.path.read_text(encoding="utf-8").splitlines()
        except FileNotFoundError:
            return []
        pending = []
        for line in lines:
            try:
                entry = json.loads(line)
            except json.JSONDecodeError:
                continue  # torn by a crash while it was written: never acknowledged
            if isinstance(entry, dict) and isinstance(entry.get("update"), str):
                pending.append(entry["update"])
        return pending

    def append(self, update: str) -> None:
        """Keep one update on disk (flushed and synced) before it goes to the server."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a", encoding="utf-8") as out:
            out.write(json.dumps({"update": update}) + "\n")
            out.flush()
            os.fsync(out.fileno())
        self.pending.append(update)

    def taken(self, count: int) -> None:
        """The oldest `count` updates reached the server: forget them (the file is rewritten whole)."""
        self.pending = self.pending[count:]
        if not self.pending:
            self.path.unlink(missing_ok=True)
            return
        scratch = self.path.with_suffix(".tmp")
        scratch.write_text("".join(json.dumps({"update": u}) + "\n" for u in self.pending), encoding="utf-8")
        os.replace(scratch, self.path)
