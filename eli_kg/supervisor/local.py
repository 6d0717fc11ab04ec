"""A supervisor in a background thread of this process, for `eli chat` and tests.

It runs the same asyncio service as `eli supervisor serve`, on its own event loop,
so a single command can talk to a real supervisor over a real loopback socket.
`open_supervisor` is what `eli chat` calls: a named HOST:PORT, or a local one.
"""

from __future__ import annotations

import asyncio
import os
import re
import secrets
import threading
from dataclasses import dataclass, replace
from pathlib import Path

from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.server import ServerConfig, Supervisor, SupervisorServer

TOKEN_ENV = "ELI_SUPERVISOR_TOKEN"
_ADDRESS = re.compile(r"^(?:\[([0-9A-Fa-f:.]+)\]|([A-Za-z0-9.\-]+)):(\d{1,5})$")


@dataclass
class LocalSupervisor:
    """A running in-process supervisor: where it listens, and how to stop it."""

    host: str
    port: int
    _loop: asyncio.AbstractEventLoop
    _thread: threading.Thread
    _server: SupervisorServer

    def stop(self) -> None:
        """Close the service and its lifelog; returns once the thread has ended."""
        if self._thread.is_alive():
            future = asyncio.run_coroutine_threadsafe(self._server.close(), self._loop)
            future.result(timeout=10)
            self._loop.call_soon_threadsafe(self._loop.stop)
            self._thread.join(timeout=10)

    def __enter__(self) -> LocalSupervisor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def start_local_supervisor(lifelog_dir: Path, token: str, host: str = "127.0.0.1", port: int = 0,
                           config: ServerConfig | None = None) -> LocalSupervisor:
    """Load the knowledge, bind host:port (0 = any free port) and serve in a daemon thread."""
    base = config or ServerConfig(token=token)
    config = replace(base, token=token, lifelog_dir=Path(lifelog_dir))
    supervisor = Supervisor.from_config(config)  # knowledge errors surface here, in the caller
    server = SupervisorServer(supervisor, config)
    loop = asyncio.new_event_loop()
    bound: list[tuple[str, int]] = []
    failure: list[BaseException] = []
    ready = threading.Event()

    def run() -> None:
        asyncio.set_event_loop(loop)
        try:
            bound.append(loop.run_until_complete(server.start(host, port)))
        except BaseException as err:  # reported to the caller below
            failure.append(err)
            ready.set()
            supervisor.lifelog.close()
            return
        ready.set()
        loop.run_forever()
        loop.close()

    thread = threading.Thread(target=run, name="eli-supervisor", daemon=True)
    thread.start()
    ready.wait(timeout=30)
    if failure:
        raise failure[0]
    if not bound:
        raise RuntimeError("the local supervisor did not start within 30 s")
    return LocalSupervisor(bound[0][0], bound[0][1], loop, thread, server)


@dataclass(frozen=True)
class SupervisorAddress:
    """Where a supervisor listens."""

    host: str
    port: int


def parse_address(text: str) -> SupervisorAddress:
    """'HOST:PORT' (or '[IPv6]:PORT') to an address; ValueError says what is wrong."""
    match = _ADDRESS.match(text.strip())
    if not match:
        raise ValueError(f"not a supervisor address: {text!r} (use HOST:PORT, e.g. 127.0.0.1:7878)")
    port = int(match.group(3))
    if not 0 < port < 65536:
        raise ValueError(f"port {port} is out of range 1-65535 in {text!r}")
    return SupervisorAddress(match.group(1) or match.group(2), port)


@dataclass
class SupervisorLink:
    """A robot's client, and the local supervisor behind it when this process started one."""

    client: SupervisorClient
    local: LocalSupervisor | None

    def close(self) -> None:
        self.client.close()
        if self.local is not None:
            self.local.stop()


def open_supervisor(address: str | None, lifelog_dir: Path = LIFELOG_DIR, token: str | None = None,
                    timeout_s: float = 1.0) -> SupervisorLink:
    """Connect to the named supervisor (token from the argument or $ELI_SUPERVISOR_TOKEN),
    or with no address start a local one on loopback with a fresh random token."""
    if address is None:
        token = token or secrets.token_hex(16)
        local = start_local_supervisor(lifelog_dir, token)
        return SupervisorLink(SupervisorClient(local.host, local.port, token, timeout_s), local)
    where = parse_address(address)
    token = token or os.environ.get(TOKEN_ENV)
    if not token:
        raise ValueError(f"no token for the supervisor at {address}; set {TOKEN_ENV}")
    return SupervisorLink(SupervisorClient(where.host, where.port, token, timeout_s), None)
