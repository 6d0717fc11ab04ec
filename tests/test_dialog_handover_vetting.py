"""No unvetted hand-over, ever (issue 15): whatever verb leads to it, every release of an
object to the person is vetted as that act, its dose recorded before the hand opens, and
an item nobody identified is asked about first. Judged by the physics: the simulated
user's hand-offs and where the objects end up."""

from __future__ import annotations

import math
import os
import signal
import socket
import subprocess
import sys
from datetime import timedelta
from pathlib import Path

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.knowledge import FORMULARY_PATH
from eli_kg.supervisor.lifelog import read_lifelog
from eli_kg.supervisor.local import SupervisorLink, start_local_supervisor
from eli_kg.supervisor.server import ServerConfig

TOKEN = "hand-over-test-token"
ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def handoffs(session: Session) -> int:
    """How many times the simulated user has taken an object from the robot (physics)."""
    return session.robot.world.hand.handoffs_done


def doses(lifelog: Path) -> list[str]:
    return [event.drug for event in read_lifelog(lifelog).events]


def at_rest_where_it_was(session: Session, object_id: str, start) -> bool:
    world = session.robot.world
    end = world.pose(object_id)
    return math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright(object_id) \
        and world.object_in_gripper() is None


@pytest.fixture
def fig19(tmp_path):
    """The Fig. 19 table with the Tylenol and aspirin named, a local supervisor, a session."""
    lifelog = tmp_path / "lifelog"
    local = start_local_supervisor(lifelog, TOKEN)
    link = SupervisorLink(SupervisorClient(local.host, local.port, TOKEN, timeout_s=1.0), local)
    with Memory.open("memory:") as memory:
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            assert session.say("Eli, the object in the middle is called Tylenol.").say == "Okay. This is Tylenol."
            assert session.say("Eli, the object on the left is called aspirin.").say == "Okay. This is aspirin."
            yield session, lifelog
        finally:
            session.close()


def teach_serve(session: Session) -> None:
    assert session.say("Eli, let me show you how to serve something.").say == "Okay. Show me how to serve something."
    assert session.say("Eli, give me the Tylenol.").say == "Here you go Thanks."
    assert session.say("Eli, that is how you serve something.").say == "Okay. Now I know how to serve something."


def test_a_taught_verb_that_hands_over_is_vetted_as_a_hand_over(fig19):
    session, lifelog = fig19
    teach_serve(session)
    assert doses(lifelog) == ["Tylenol"]  # the demonstration itself was vetted and its dose logged
    world = session.robot.world
    aspirin, tylenol = world.pose("aspirin"), world.pose("tylenol")
    before = handoffs(session)

    vetoed = session.say("Eli, serve the aspirin.")
    assert vetoed.say == "But that will hurt your stomach."
    assert vetoed.decision == "veto:intolerant"
    too_soon = session.say("Eli, serve the Tylenol.")
    assert too_soon.say == "You just had Tylenol."
    assert too_soon.decision == "veto:too_soon"

    assert handoffs(session) == before  # nothing reached the patient's hand
    assert at_rest_where_it_was(session, "aspirin", aspirin) and at_rest_where_it_was(session, "tylenol", tylenol)
    assert doses(lifelog) == ["Tylenol"]


def test_a_taught_verb_hands_over_nothing_while_the_supervisor_is_down(fig19):
    session, lifelog = fig19
    teach_serve(session)
    session.clock.advance(timedelta(hours=5))  # long after that dose
    assert session.supervisor is not None and session.supervisor.local is not None
    session.supervisor.local.stop()
    before = handoffs(session)
    refused = session.say("Eli, serve the Tylenol.")
    assert refused.say == "I can't check that right now."
    assert refused.decision == "unavailable"
    assert handoffs(session) == before
    assert doses(lifelog) == ["Tylenol"]


def serve_process(port: int, lifelog: Path, formulary: Path = FORMULARY_PATH) -> subprocess.Popen:
    env = dict(os.environ, ELI_SUPERVISOR_TOKEN=TOKEN, PYTHONPATH=str(ROOT))
    process = subprocess.Popen(
        [sys.executable, "-m", "eli_kg.cli", "supervisor", "serve", "--port", str(port), "--lifelog", str(lifelog),
         "--formulary", str(formulary)], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert process.stdout is not None
    line = process.stdout.readline()  # "eli supervisor: listening on ...": it is ready
    assert "listening" in line, process.stderr.read() if process.stderr else line
    return process


def test_the_supervisor_killed_during_a_hand_over_means_the_object_is_not_released(tmp_path):
    lifelog, port = tmp_path / "lifelog", free_port()
    supervisor = serve_process(port, lifelog)
    link = SupervisorLink(SupervisorClient("127.0.0.1", port, TOKEN, timeout_s=1.0), None)
    with Memory.open("memory:") as memory:
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            assert session.say("Eli, the object in the middle is called Tylenol.").say == "Okay. This is Tylenol."
            hand = session.robot.world.hand
            fetch = hand.start_fetch

            def kill_then_fetch() -> None:  # the hand-over was approved; the arm is about to lift
                supervisor.send_signal(signal.SIGKILL)
                supervisor.wait(timeout=10)
                fetch()

            hand.start_fetch = kill_then_fetch  # type: ignore[method-assign]
            start = session.robot.world.pose("tylenol")
            record = session.say("Eli, give me the Tylenol.")
            hand.start_fetch = fetch  # type: ignore[method-assign]
            assert record.say == "I couldn't record the dose, so I put the Tylenol back."
            assert [(a.routine, a.truth, a.status, a.reason) for a in record.actions] == \
                [("HandOff", "tylenol", "failed", "dose_not_recorded")]
            assert handoffs(session) == 0  # never let go into the patient's hand
            assert at_rest_where_it_was(session, "tylenol", start)
            assert doses(lifelog) == []

            restarted = serve_process(port, lifelog)
            try:
                given = session.say("Eli, give me the Tylenol.")  # nothing was given: it may be now
                assert given.say == "Here you go Thanks."
                assert handoffs(session) == 1 and doses(lifelog) == ["Tylenol"]
                assert session.say("Eli, give me the Tylenol.").say == "You just had Tylenol."
                assert handoffs(session) == 1
            finally:
                restarted.terminate()
                restarted.wait(timeout=10)
        finally:
            session.close()
            if supervisor.poll() is None:
                supervisor.kill()


@pytest.fixture
def no_formulary(tmp_path):
    """A supervisor whose formulary lists no brands, so "Excedrin" is a name it does not know."""
    empty = tmp_path / "formulary.ttl"
    empty.write_text("# no brands\n", encoding="utf-8")
    lifelog = tmp_path / "lifelog"
    config = ServerConfig(token=TOKEN, formulary_path=empty)
    local = start_local_supervisor(lifelog, TOKEN, config=config)
    yield SupervisorLink(SupervisorClient(local.host, local.port, TOKEN, timeout_s=1.0), None), lifelog
    local.stop()


def test_an_unknown_name_is_asked_about_then_vetted_as_what_it_was_said_to_be(no_formulary, tmp_path):
    link, lifelog = no_formulary
    store = str(tmp_path / "memory")
    with Memory.open(store) as memory:
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            assert session.say("Eli, the object on the left is called Excedrin.").say == "Okay. This is Excedrin."
            start = session.robot.world.pose("aspirin")
            asked = session.say("Eli, give me the Excedrin.")
            assert asked.say == "Is Excedrin a medicine?"
            assert asked.decision == "ask:is_medicine" and asked.actions == ()
            told = session.say("Excedrin is a kind of aspirin.")  # an answer needs no attention word
            assert told.say == "Okay. Excedrin is a kind of aspirin. But that will hurt your stomach."
            assert handoffs(session) == 0 and at_rest_where_it_was(session, "aspirin", start)
        finally:
            session.close()
    with Memory.open(store) as memory:  # a restart: what Excedrin is was learned, not asked again
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            again = session.say("Eli, give me the Excedrin.")
            assert again.say == "But that will hurt your stomach."
            assert handoffs(session) == 0 and doses(lifelog) == []
        finally:
            session.close()


@pytest.mark.parametrize("answer,say,handed", [
    ("yes", "Okay. Zorvex is a medicine. I don't know a safe dose of Zorvex, so I can't give it to you.", 0),
    ("no", "Okay. Zorvex is not a medicine. Here you go Thanks.", 1),
])
def test_yes_or_no_to_is_it_a_medicine(no_formulary, answer, say, handed):
    link, lifelog = no_formulary
    with Memory.open("memory:") as memory:
        session = Session.open("fig19", memory, FixedClock(), link)
        try:
            assert session.say("Eli, the object on the right is called Zorvex.").say == "Okay. This is Zorvex."
            assert session.say("Eli, give me the Zorvex.").say == "Is Zorvex a medicine?"
            assert session.say(answer).say == say
            assert handoffs(session) == handed
            assert doses(lifelog) == []  # no medication was given, and no dose of a non-medicine is kept
            assert session.say("Eli, give me the Zorvex.").say != "Is Zorvex a medicine?"  # asked once
        finally:
            session.close()


def test_a_brand_in_the_formulary_is_known_at_once(fig19):
    session, _lifelog = fig19
    assert session.say("Eli, the object on the right is called Excedrin.").say == "Okay. This is Excedrin."
    vetoed = session.say("Eli, give me the Excedrin.")
    assert vetoed.say == "But that will hurt your stomach."  # aspirin and paracetamol: not for her
    assert handoffs(session) == 0
