"""Start and stop a real Oxigraph SPARQL server (`oxigraph serve`, PyPI's `oxigraph` package)
as a child process: for the fleet tests and `eli bench fleet`, and to try a care home's shared
memory on one machine. Nothing here answers SPARQL itself.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

from eli_kg.memory.errors import StoreError

READY_SECONDS = 20.0  # a first start creates the RocksDB folder; well under a second here


def oxigraph_command() -> str | None:
    """The `oxigraph` program: next to this Python (a venv's bin/), else on PATH."""
    beside = Path(sys.executable).parent / "oxigraph"
    return str(beside) if beside.is_file() else shutil.which("oxigraph")


def free_port(host: str = "127.0.0.1") -> int:
    """A port nobody listens on at this moment."""
    with socket.socket() as probe:
        probe.bind((host, 0))
        return int(probe.getsockname()[1])


@dataclass
class OxigraphServer:
    """`oxigraph serve --location FOLDER --bind HOST:PORT --union-default-graph`, started by `start()`
    (ELI's queries without GRAPH mean every graph: `union_default_graph` False only to show that)."""

    folder: Path
    host: str = "127.0.0.1"
    port: int = field(default_factory=free_port)
    union_default_graph: bool = True
    process: subprocess.Popen[bytes] | None = None

    @property
    def base(self) -> str:
        return f"http://{self.host}:{self.port}"

    @property
    def setting(self) -> str:
        """The memory setting robots use for this server: query and update endpoints."""
        return f"sparql:{self.base}/query,{self.base}/update"

    def start(self) -> "OxigraphServer":
        """Start the server and wait until it answers a query; StoreError if it cannot."""
        command = oxigraph_command()
        if command is None:
            raise StoreError("the oxigraph server is not installed (pip install oxigraph)")
        self.folder.mkdir(parents=True, exist_ok=True)
        log = open(self.folder.parent / f"{self.folder.name}.log", "ab")  # noqa: SIM115 - lives with the process
        self.process = subprocess.Popen(
            [command, "serve", "--location", str(self.folder), "--bind", f"{self.host}:{self.port}",
             *(["--union-default-graph"] if self.union_default_graph else [])], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        log.close()
        deadline = time.monotonic() + READY_SECONDS
        while not self._answers():
            if self.process.poll() is not None:
                raise StoreError(f"oxigraph serve on {self.base} exited with status {self.process.returncode} "
                                 f"(see {self.folder.parent / (self.folder.name + '.log')})")
            if time.monotonic() > deadline:
                self.stop()
                raise StoreError(f"oxigraph serve on {self.base} did not answer within {READY_SECONDS:.0f} s")
            time.sleep(0.02)
        return self

    def _answers(self) -> bool:
        try:
            with urllib.request.urlopen(f"{self.base}/query?query=ASK%7B%7D", timeout=2) as reply:
                return bool(reply.status == 200)
        except (urllib.error.URLError, OSError):
            return False

    def stop(self) -> None:
        """Stop the server (SIGTERM, then SIGKILL after 10 s); what it stored stays in the folder."""
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self.process = None

    def kill(self) -> None:
        """Kill the server at once, as a power cut would."""
        if self.process is not None and self.process.poll() is None:
            self.process.kill()
            self.process.wait()
        self.process = None

    def __enter__(self) -> "OxigraphServer":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
