"""Helpers for the bad-input tests: what memory holds, to compare before and after."""

from __future__ import annotations

from eli_kg.memory import Memory

_EVERY_QUAD = "SELECT ?g ?s ?p ?o WHERE { { ?s ?p ?o } UNION { GRAPH ?g { ?s ?p ?o } } }"


def all_quads(memory: Memory) -> set[tuple[str, ...]]:
    """Every triple of every graph (and the default graph), as text."""
    return {tuple(str(row.get(name, "")) for name in ("g", "s", "p", "o")) for row in memory.query(_EVERY_QUAD).rows}
