"""Which store memory lives in, from one setting: a folder, `memory:`, or `sparql:URL`.

The setting comes from `--memory STORE`, else $ELI_MEMORY, else the default folder under
the user's data directory (XDG, via platformdirs), never inside the source tree.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from eli_kg.last_good import user_data_folder
from eli_kg.memory.errors import MemoryInputError

ENV_VARIABLE = "ELI_MEMORY"
StoreKind = Literal["folder", "memory", "sparql"]


@dataclass(frozen=True)
class StoreSetting:
    """A parsed setting: the kind of store and where it is (folder path or endpoint URL)."""

    kind: StoreKind
    location: str = ""


def default_folder() -> Path:
    """The embedded store's folder when nothing else is said: <user data dir>/eli-kg/memory
    (the user data folder is $ELI_DATA_DIR when that is set)."""
    return user_data_folder() / "memory"


def parse_setting(setting: str | None) -> StoreSetting:
    """`None` -> $ELI_MEMORY or the default folder; 'memory:' (or 'memory'); 'sparql:URL'; a folder."""
    text = (setting if setting is not None else os.environ.get(ENV_VARIABLE, "")).strip()
    if not text:
        return StoreSetting("folder", str(default_folder()))
    if text in ("memory:", "memory"):
        return StoreSetting("memory")
    if text.startswith("sparql:"):
        url = text[len("sparql:"):].strip()
        if not url.startswith(("http://", "https://")):
            raise MemoryInputError(f"memory setting {text!r}: a SPARQL endpoint is sparql:http://HOST/PATH")
        return StoreSetting("sparql", url)
    return StoreSetting("folder", str(Path(text).expanduser()))
