"""Fail safe: with the supervisor unreachable no medication is handed over, other actions
go ahead, and the robot uses the supervisor again as soon as it is back."""

from __future__ import annotations

import socket

from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.local import SupervisorLink, start_local_supervisor

TOKEN = "test-token"


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def test_no_medication_without_the_supervisor_but_other_actions_proceed(tmp_path):
    port = free_port()
    link = SupervisorLink(SupervisorClient("127.0.0.1", port, TOKEN, timeout_s=0.5), None)
    with Memory.open(str(tmp_path / "memory")) as memory:
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            assert session.say("Eli, the object in the middle is called Tylenol.").say == "Okay. This is Tylenol."
            refused = session.say("Eli, give me the Tylenol.")
            assert refused.say == "I can't check that right now."
            assert refused.actions == ()
            grabbed = session.say("Eli, grab the yellow thing.")
            assert [(a.routine, a.truth, a.status) for a in grabbed.actions] == [("GrabCycle", "tums", "done")]
            supervisor = start_local_supervisor(tmp_path / "lifelog", TOKEN, port=port)
            try:
                given = session.say("Eli, give me the Tylenol.")
                assert given.say == "Here you go Thanks."
            finally:
                supervisor.stop()
        finally:
            session.close()
