"""The supervisor client keeps its promise never to raise, also in a process with many files open."""

from __future__ import annotations

import os
import resource

from eli_kg.clock import FixedClock
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.local import start_local_supervisor
from eli_kg.supervisor.protocol import Proposal

TOKEN = "descriptor-test-token"


def test_a_connection_numbered_past_1024_still_gets_verdicts(tmp_path):
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if hard != resource.RLIM_INFINITY and hard < 1200:
        raise AssertionError(f"this test needs 1,200 descriptors; the hard limit is {hard}")
    resource.setrlimit(resource.RLIMIT_NOFILE, (max(soft, 1200), hard))
    local = start_local_supervisor(tmp_path / "lifelog", TOKEN)
    held = [os.open(os.devnull, os.O_RDONLY) for _ in range(1100)]  # the client's socket comes after these
    client = SupervisorClient(local.host, local.port, TOKEN, timeout_s=1.0)
    try:
        proposal = Proposal(robot="eli", action="hand_grab", item=None, item_has_model=False, item_on_table=False,
                            visible_items=(), time=FixedClock().now())
        assert client.vet(proposal).kind == "accept"
        assert client.vet(proposal).kind == "accept"  # the second call checks the idle socket first
    finally:
        client.close()
        for fd in held:
            os.close(fd)
        local.stop()
        resource.setrlimit(resource.RLIMIT_NOFILE, (soft, hard))
