"""Which store memory lives in, from one setting: a folder, `memory:`, or
`sparql:QUERY_URL[,UPDATE_URL]`; and which robot of a fleet this one is.

The setting comes from `--memory STORE`, else $ELI_MEMORY, else the default folder under
the user's data directory (XDG, via platformdirs), never inside the source tree. The robot
id comes from `--robot NAME`, else $ELI_ROBOT, else the host name.
"""

from __future__ import annotations

import os
import re
import socket
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from eli_kg.last_good import user_data_folder
from eli_kg.memory.errors import MemoryInputError
from eli_kg.memory.sparql_http import check_endpoint_url

ENV_VARIABLE = "ELI_MEMORY"
ROBOT_VARIABLE = "ELI_ROBOT"
_ROBOT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,62}$")
StoreKind = Literal["folder", "memory", "sparql"]


@dataclass(frozen=True)
class StoreSetting:
    """A parsed setting: the kind of store and where it is (folder path or query endpoint URL);
    a SPARQL server's update endpoint when it is not the query URL."""

    kind: StoreKind
    location: str = ""
    update_location: str = ""


def default_folder() -> Path:
    """The embedded store's folder when nothing else is said: <user data dir>/eli-kg/memory
    (the user data folder is $ELI_DATA_DIR when that is set)."""
    return user_data_folder() / "memory"


def parse_setting(setting: str | None) -> StoreSetting:
    """`None` -> $ELI_MEMORY or the default folder; 'memory:' (or 'memory');
    'sparql:QUERY_URL[,UPDATE_URL]' (updates go to the query URL unless one is given); a folder."""
    text = (setting if setting is not None else os.environ.get(ENV_VARIABLE, "")).strip()
    if not text:
        return StoreSetting("folder", str(default_folder()))
    if text in ("memory:", "memory"):
        return StoreSetting("memory")
    if text.startswith("sparql:"):
        urls = [url.strip() for url in text[len("sparql:"):].split(",")]
        if len(urls) > 2 or not urls[0]:
            raise MemoryInputError(f"memory setting {text!r}: a SPARQL server is sparql:http://HOST/PATH "
                                   f"or sparql:QUERY_URL,UPDATE_URL")
        for url in urls:
            check_endpoint_url(url, text)
        update = urls[1] if len(urls) == 2 and urls[1] != urls[0] else ""
        return StoreSetting("sparql", urls[0], update)
    return StoreSetting("folder", str(Path(text).expanduser()))


def robot_id(name: str | None = None) -> str:
    """This robot's id in a fleet: `name`, else $ELI_ROBOT, else the host name (its first label).
    It names the robot's own scene and dialog graphs; letters, digits, '.', '_' and '-'."""
    text = (name or os.environ.get(ROBOT_VARIABLE, "")).strip()
    if not text:
        text = socket.gethostname().split(".")[0] or "eli"
    if not _ROBOT_ID.match(text):
        raise MemoryInputError(f"robot name {text!r}: use up to 63 letters, digits, '.', '_' or '-' "
                               f"(starting with a letter or digit)")
    return text
