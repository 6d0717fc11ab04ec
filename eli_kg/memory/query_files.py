"""SPARQL kept in files: each package that queries memory has a queries/ folder of .rq files
beside its modules (listed as package data in pyproject.toml), read once when first asked for."""

from __future__ import annotations

from functools import cache
from pathlib import Path


@cache
def read_query(module_file: str, name: str) -> str:
    """The text of queries/NAME.rq next to the module whose __file__ is `module_file`."""
    return (Path(module_file).parent / "queries" / f"{name}.rq").read_text(encoding="utf-8")
