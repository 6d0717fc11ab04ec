"""A supervisor in a background thread of this process, for `eli chat` and tests.

It runs the same asyncio service as `eli supervisor serve`, on its own event loop,
so a single command can talk to a real supervisor over a real loopback socket.
"""

from __future__ import annotations

import asyncio
import threading
from dataclasses import dataclass, replace
from pathlib import Path

from eli_kg.supervisor.server import ServerConfig, Supervisor, SupervisorServer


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
