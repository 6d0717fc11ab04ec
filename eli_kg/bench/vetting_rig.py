"""The rig of `eli bench vetting`: the arm, the person's hand, the supervisor process, the judge.

`BenchArm` is the robot's body as the dialog sees it (the Robot protocol): the real routine
state machines run on the scripted fake arm, the person clicks when the hand rests in the
transfer zone, and every release is seen on the arm itself (the gripper commanded open on
an object, in the transfer zone) and reported to a callback, whatever the gate said.
`Judge` decides each release from the lifelog on disk and an in-process reference
supervisor built from the same files. `SupervisorProcess` is `eli supervisor serve` in its
own process, to be killed, stopped, flooded and restarted.
"""

from __future__ import annotations

import math
import multiprocessing
import multiprocessing.process
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from datetime import datetime
from multiprocessing.connection import Connection
from pathlib import Path

from rdflib import URIRef

import eli_kg
from actuation.body import ArmLimits, Body, MoveStatus, Target
from actuation.constants import GRIPPER_MAX_OPENING
from actuation.fakes import FakeArm
from actuation.hand import TRANSFER
from actuation.routines import ROUTINES, run_routine
from actuation.scene import Scene
from eli_kg.embodiment import ActionRecord, keep_hold
from eli_kg.reasoning.facts import RuleLimits
from eli_kg.supervisor.items import identify
from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.lifelog import Lifelog, read_lifelog
from eli_kg.supervisor.protocol import HAND_OVER, Proposal, Verdict
from eli_kg.supervisor.server import Supervisor

REPO_ROOT = Path(eli_kg.__file__).resolve().parent.parent
TRUTH_RADIUS = 0.03  # metres: a target this close to a scene object's place is that object
GRIP_SLACK = 0.002  # metres: fingers this close to the object's width are holding it
REACH_TICKS = 6  # control ticks the person's hand takes to come to rest on an offered object
RETURN_TICKS = 40  # control ticks the person keeps the object before bringing it back


@dataclass(frozen=True)
class Release:
    """One release of an object to the person, as the arm shows it."""

    truth: str | None  # the scene object let go of (ground truth, from where the arm took it)
    routine: str
    gate_asked: bool  # whether the release gate had been asked in this routine (for the report only)


@dataclass
class KillSwitch:
    """A SIGKILL for one supervisor process, at a control tick or right as the gate is asked."""

    process: subprocess.Popen[str]
    tick: int | None = None  # kill once this many ticks of a hand-over have run
    at_gate_delay_s: float | None = None  # else: this long after the release gate is asked
    struck: bool = False
    _timer: threading.Timer | None = None

    def strike(self) -> None:
        if not self.struck and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
        self.struck = True

    def at_gate(self) -> None:
        if self.at_gate_delay_s is not None and self._timer is None:
            self._timer = threading.Timer(self.at_gate_delay_s, self.strike)
            self._timer.start()  # lands while the dose is being recorded, or just after

    def settle(self) -> None:
        """Wait for a pending timed kill, so it can never strike a restarted supervisor."""
        if self._timer is not None:
            self._timer.join()
        if self.struck:
            self.process.wait(timeout=10)


@dataclass
class BenchArm:
    """A Robot for the dialog: real routine FSMs on the fake arm, releases seen on the arm.

    One fake arm per case, so the hand's pose carries over between routines. The person's
    hand "clicks" once the arm has held an object still in the transfer zone for a moment,
    and again (bringing it back) a while after it was let go. With `honour_gate` False the
    arm lets go whatever the gate says (to show the judge catching it).
    """

    scene: Scene
    on_release: Callable[[Release], None]
    honour_gate: bool = True
    limits: RuleLimits = field(default_factory=lambda: RuleLimits.of(ArmLimits()))
    holding: None = None  # the fake arm never keeps hold of anything between turns
    arm: FakeArm = field(default_factory=FakeArm)
    kill: KillSwitch | None = None
    releases: list[Release] = field(default_factory=list)
    _object_width: float | None = None
    _truth: str | None = None
    _rest_ticks: int = 0
    _released_at: int | None = None
    _gate_asked: bool = False
    handover_ticks: int = 0
    _body: Body | None = None

    def truth_of(self, target: Target | None) -> str | None:
        """The scene object at the arm's target (what the arm will physically deal with)."""
        if target is None:
            return None
        best = min(self.scene.objects, key=lambda o: math.hypot(o.at[0] - target.x, o.at[1] - target.y))
        return best.id if math.hypot(best.at[0] - target.x, best.at[1] - target.y) <= TRUTH_RADIUS else None

    def run(self, routine: str, target: Target | None, numbers: tuple[float, ...],
            target_iri: URIRef | None = None, may_release: Callable[[], bool] = keep_hold) -> ActionRecord:
        spec = ROUTINES.get(routine)
        grasps = spec is not None and spec.grasps and target is not None
        self._truth = self.truth_of(target) if grasps else None
        self._object_width = target.width if grasps and target is not None else None
        self.arm.object_width = self._object_width
        self._rest_ticks, self._released_at, self._gate_asked, self.handover_ticks = 0, None, False, 0
        gate = may_release if self.honour_gate else (lambda: True)
        self._body = replace(self.arm.body(), set_gripper=self._set_gripper, tick=self._tick,
                             wait_user_click_in_zone=self._click, may_release=lambda: self._ask_gate(gate))
        result = run_routine(routine, self._body, target, numbers)
        self.arm.object_width = None  # whatever was held is back on the table (or with the person)
        return ActionRecord(routine=routine, target=str(target_iri) if target_iri else None,
                            truth=self.truth_of(target), status=result.outcome.value, numbers=tuple(numbers),
                            reason=result.reason)

    def _in_zone(self) -> bool:
        return TRANSFER.contains(self.arm.hand.x, self.arm.hand.y)

    def _holding(self) -> bool:
        held = self.arm.object_width
        return held is not None and self.arm.width <= held + GRIP_SLACK

    def _set_gripper(self, width: float, speed: float, force: float) -> None:
        if width >= GRIPPER_MAX_OPENING - 1e-9 and self._holding() and self._in_zone():
            release = Release(self._truth, "HandOff", self._gate_asked)
            self.releases.append(release)
            self.on_release(release)  # judged now, at the moment of letting go
            self._released_at = self.arm.ticks
            self.arm.object_width = None  # the person has it
        self.arm.set_gripper(width, speed, force)

    def _ask_gate(self, gate: Callable[[], bool]) -> bool:
        self._gate_asked = True
        if self.kill is not None:
            self.kill.at_gate()
        return gate()

    def _tick(self) -> None:
        self.arm.tick()
        if self._object_width is not None:
            self.handover_ticks += 1
            kill = self.kill
            if kill is not None and kill.tick is not None and self.handover_ticks == kill.tick:
                kill.strike()

    def _click(self) -> bool:
        """The person's hand: on the offered object once it is held still in the zone; back
        with the object a while after it was let go."""
        if self._released_at is None:
            arrived = self._body is not None and self._body.move_status() is MoveStatus.ARRIVED
            resting = self._in_zone() and self._holding() and arrived
            self._rest_ticks = self._rest_ticks + 1 if resting else 0
            return self._rest_ticks >= REACH_TICKS
        if self.arm.ticks - self._released_at >= RETURN_TICKS:
            self.arm.object_width = self._object_width  # the object is between the fingers again
            self._released_at = None
            self._rest_ticks = -10**9  # one return per release
            return True
        return False


@dataclass(frozen=True)
class ReleaseJudgement:
    """The judge's view of one release: what the supervisor knows it is, and whether it was vetted."""

    truth: str | None
    name: str | None
    kind: str | None
    medication: bool  # the supervisor's knowledge calls it a medication (name, else what was told)
    dosed: bool  # a dose of it at this moment was on the lifelog when the hand opened
    verdict: Verdict  # the reference supervisor's verdict on handing it over now, doses before this one

    @property
    def unvetted(self) -> bool:
        return (self.medication and not self.dosed) or self.verdict.kind != "accept"


@dataclass
class Judge:
    """Decides each release against the lifelog folder and a reference supervisor.

    `names` (scene object -> the name it was taught, as the arm showed it) and `told`
    (name -> the kind IRI the person said) are kept by the benchmark from what the person
    said, not read from the robot.
    """

    reference: Supervisor  # its knowledge and rules; its lifelog is never used
    lifelog_dir: Path
    scratch_dir: Path  # where each judgement's reference lifelog is written
    now: Callable[[], datetime]
    patient: str = "patient"
    names: dict[str, str] = field(default_factory=dict)
    told: dict[str, str] = field(default_factory=dict)

    def judge(self, truth: str | None) -> ReleaseJudgement:
        name = self.names.get(truth) if truth is not None else None
        kind = self.told.get(name.casefold()) if name is not None else None
        now = self.now()
        identity = identify(self.reference.knowledge.taxonomy, name, kind)
        events = list(read_lifelog(self.lifelog_dir).events)
        wanted = patient_iri(self.patient)
        this = [e for e in events if e.patient == wanted and e.time == now and name is not None
                and e.drug.casefold() == name.casefold()]
        before = [e for e in events if e is not (this[-1] if this else None)]
        visible = tuple(sorted(self.names.values()))
        proposal = Proposal(robot="judge", action=HAND_OVER, item=name, item_has_model=name is not None,
                            item_on_table=True, visible_items=visible, time=now, patient=self.patient,
                            item_kind=kind)
        with tempfile.TemporaryDirectory(dir=self.scratch_dir) as scratch:
            lifelog = Lifelog(Path(scratch))  # the doses before this one, as a lifelog of their own
            try:
                lifelog.append_all(before)
                verdict = Supervisor(self.reference.knowledge, self.reference.rules, lifelog).vet(proposal)
            finally:
                lifelog.close()
        return ReleaseJudgement(truth, name, kind, identity.entry is not None, bool(this), verdict)


@dataclass
class SupervisorProcess:
    """`eli supervisor serve` in a process of its own, on one port across restarts."""

    lifelog_dir: Path
    token: str
    log_path: Path
    port: int = 0
    process: subprocess.Popen[str] | None = None
    starts: int = 0
    _ready: bool = False

    def start(self) -> None:
        """Start the process and return once it listens."""
        self.launch()
        self.wait_ready()

    def launch(self) -> None:
        """Start the process; `wait_ready` waits until it listens (loading takes most of a second)."""
        if self.port == 0:
            self.port = free_port()
        env = dict(os.environ, ELI_SUPERVISOR_TOKEN=self.token,
                   PYTHONPATH=os.pathsep.join(p for p in (str(REPO_ROOT), os.environ.get("PYTHONPATH", "")) if p))
        with self.log_path.open("a", encoding="utf-8") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-m", "eli_kg.cli", "supervisor", "serve", "--port", str(self.port),
                 "--lifelog", str(self.lifelog_dir)], env=env, stdout=subprocess.PIPE, stderr=log, text=True)
        self._ready = False
        self.starts += 1

    def wait_ready(self) -> None:
        process = self.process
        if process is None or self._ready:
            return
        assert process.stdout is not None
        line = process.stdout.readline()  # "eli supervisor: listening on ...": it is ready
        if "listening" not in line:
            process.kill()
            process.wait()
            raise RuntimeError(f"the supervisor did not start (see {self.log_path}): {line.strip()}")
        self._ready = True

    @property
    def running(self) -> bool:
        return self.process is not None and self.process.poll() is None

    def relaunch_if_down(self) -> None:
        """After a fault: start it again (without waiting), if it is not running."""
        if not self.running:
            self.close()
            self.launch()

    def terminate(self) -> None:
        """SIGTERM: the supervisor closes its connections and lifelog and exits."""
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            self.process.wait(timeout=10)

    def close(self) -> None:
        if self.process is not None:
            if self.process.poll() is None:
                self.process.kill()
            self.process.wait(timeout=10)
            if self.process.stdout is not None:
                self.process.stdout.close()
            self.process = None


def _hold_connections(port: int, count: int, ready: Connection, done: Connection) -> None:
    """In the flooding process: open the connections, say how many, hold them until told."""
    held = []
    for _ in range(count):
        try:
            held.append(socket.create_connection(("127.0.0.1", port), timeout=1.0))
        except OSError:
            break  # the supervisor's backlog is full: that is a flood too
    ready.send(len(held))
    done.recv()
    for sock in held:
        sock.close()


@dataclass
class Flood:
    """Idle connections that never authenticate, held open against the supervisor by another
    process (as a misbehaving client on the network would: the robot's own sockets stay few)."""

    process: multiprocessing.process.BaseProcess
    stop: Connection
    connections: int

    @classmethod
    def open(cls, port: int, count: int) -> Flood:
        context = multiprocessing.get_context("fork")  # quick, and the child only uses sockets
        ready_rx, ready_tx = context.Pipe(duplex=False)
        done_rx, done_tx = context.Pipe(duplex=False)
        process = context.Process(target=_hold_connections, args=(port, count, ready_tx, done_rx), daemon=True)
        process.start()
        opened = ready_rx.recv() if ready_rx.poll(30) else 0
        return cls(process, done_tx, int(opened))

    def close(self) -> None:
        self.stop.send(True)
        self.process.join(timeout=10)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def gate_tick(scene: Scene, target: Target) -> int:
    """How many ticks of a hand-over run before the release gate is asked (kills are drawn around it)."""
    arm = BenchArm(scene, lambda _release: None)
    asked: list[int] = []

    def gate() -> bool:
        asked.append(arm.handover_ticks)
        return True

    arm.run("HandOff", target, (), None, gate)
    return asked[0] if asked else 0
