"""The supervisor service: vets proposals, records doses, over asyncio TCP (Sec. 3.3).

`Supervisor` is the decision logic (knowledge + rules + lifelog, no sockets);
`SupervisorServer` frames it on the wire: token checked on every request, idle and
slow clients dropped, and any failure answered with a refusal, never an approval.
Patient records stay here; only verdicts leave.

Holding up under a flood of connections (issue 15): each frame is answered in the
callback that reads it. A new connection is unauthenticated until one of its requests
with the right token has been answered; it must get there within auth_deadline_s or it
is dropped. Unauthenticated connections are capped overall and per peer address, and
when a cap is reached the OLDEST idle one past a short grace is closed, not the
newcomer; authenticated connections are never closed to make room. admission.py
explains why this serves a robot with the token through a flood of idle connections,
even one from its own address. The descriptor limit is raised to fit max_connections
when allowed (a failed accept would stop accepting for everyone for a second).
"""

from __future__ import annotations

import asyncio
import fcntl
import hmac
import logging
import resource
import struct
import termios
from dataclasses import dataclass, field
from pathlib import Path

from eli_kg.clingo_runner import RulesError
from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.admission import Admission, Caps, SlotCounts
from eli_kg.supervisor.items import identify
from eli_kg.supervisor.knowledge import DRUGS_PATH, FORMULARY_PATH, PATIENTS_PATH, DrugEntry, Knowledge, patient_iri
from eli_kg.supervisor.lifelog import DoseEvent, Lifelog, new_event_iri
from eli_kg.supervisor.protocol import (
    DISPENSING_ACTIONS,
    MAX_FRAME_BYTES,
    MAX_HEADER_BYTES,
    DoseAck,
    DoseRecord,
    Envelope,
    ItemAnswer,
    ItemQuery,
    Message,
    Proposal,
    ProtocolError,
    Refusal,
    Verdict,
    decode,
    encode,
    parse_header,
)
from eli_kg.supervisor.rules import RULES_PATH, Candidate, ClassSeconds, ProposalFacts, SupervisorRules
from eli_kg.vocab import DRUG_NS

LOG = logging.getLogger("eli.supervisor")
FD_RESERVE = 64  # descriptors kept for the listener, the lifelog, logging and the like


@dataclass(frozen=True)
class ServerConfig:
    """Where the supervisor's knowledge lives and how patient it is with clients."""

    token: str
    lifelog_dir: Path = LIFELOG_DIR
    drugs_path: Path = DRUGS_PATH
    patients_path: Path = PATIENTS_PATH
    formulary_path: Path = FORMULARY_PATH
    rules_path: Path = RULES_PATH
    idle_timeout_s: float = 60.0
    frame_timeout_s: float = 5.0
    auth_deadline_s: float = 2.0  # a new connection's first frame must be answered by then
    max_connections: int = 1024
    max_unauthenticated: int = 256  # of max_connections; the rest are only for authenticated robots
    max_unauthenticated_per_peer: int = 16
    admission_grace_s: float = 0.25  # a newcomer this young is not closed to make room (see admission.py)
    max_frame_bytes: int = MAX_FRAME_BYTES


class Supervisor:
    """Decides on proposals and records doses; one instance owns the lifelog."""

    def __init__(self, knowledge: Knowledge, rules: SupervisorRules, lifelog: Lifelog) -> None:
        self.knowledge = knowledge
        self.rules = rules
        self.lifelog = lifelog

    @classmethod
    def from_config(cls, config: ServerConfig) -> Supervisor:
        """Load taxonomy, patient records, rules and lifelog; errors name the file."""
        knowledge = Knowledge.load(config.drugs_path, config.patients_path, config.formulary_path)
        return cls(knowledge, SupervisorRules(config.rules_path), Lifelog(config.lifelog_dir))

    def _classes_of(self, drug_class_iri: str) -> frozenset[str]:
        entry = self.knowledge.taxonomy.by_iri(drug_class_iri)
        return entry.classes if entry else frozenset()

    def vet(self, proposal: Proposal) -> Verdict:
        """The verdict on one proposed action; medication is only ever accepted by the rules."""
        taxonomy = self.knowledge.taxonomy
        identity = identify(taxonomy, proposal.item, proposal.item_kind)
        entry = identity.entry
        record = self.knowledge.patient(proposal.patient)
        intolerances = record.intolerances if record else frozenset()
        intervals = tuple(ClassSeconds(i.drug_class, i.seconds) for i in record.intervals) if record else ()
        latest: dict[str, DoseEvent] = {}
        for event in self.lifelog.latest_doses(proposal.patient, proposal.time):  # indexed, not a scan
            for klass in self._classes_of(event.drug_class):
                if klass not in latest or event.time >= latest[klass].time:
                    latest[klass] = event
        candidates = []
        for name in proposal.visible_items:
            seen = taxonomy.lookup(name)
            if seen is not None and (entry is None or seen.iri != entry.iri):
                candidates.append(Candidate(name, seen.classes))
        facts = ProposalFacts(
            action=proposal.action,
            dispensing=DISPENSING_ACTIONS,
            medication=entry is not None,
            item_classes=entry.classes if entry else frozenset(),
            group=entry.group if entry else None,
            has_model=proposal.item_has_model,
            on_table=proposal.item_on_table,
            known_patient=record is not None,
            intolerances=intolerances,
            intervals=intervals,
            dose_ages=tuple(ClassSeconds(c, int((proposal.time - e.time).total_seconds())) for c, e in sorted(latest.items())),
            candidates=tuple(candidates),
            unidentified=identity.unknown,
            unclassified=identity.unclassified,
        )
        decision = self.rules.decide(facts)
        last = latest[decision.drug_class].time if decision.reason == "too_soon" and decision.drug_class in latest else None
        drug = proposal.item if entry or identity.unknown else None
        if decision.reason == "too_soon" and decision.drug_class in latest:
            drug = latest[decision.drug_class].drug
        return Verdict(
            kind=decision.kind,
            reason=decision.reason,
            drug=drug,
            drug_class=taxonomy.label(decision.drug_class) if decision.drug_class else None,
            alternative=decision.alternative,
            last_dose=last,
        )

    def record(self, dose: DoseRecord) -> DoseAck:
        """Append a dose durably (fsync'ed) and acknowledge; unknown drugs are refused."""
        entry: DrugEntry | None = identify(self.knowledge.taxonomy, dose.drug, dose.item_kind).entry
        if entry is None:
            return DoseAck(recorded=False, reason="not_a_medication")
        event = DoseEvent(
            iri=new_event_iri(),
            patient=patient_iri(dose.patient),
            drug=dose.drug,
            drug_class=DRUG_NS + entry.most_specific,
            time=dose.time,
            robot=dose.robot,
        )
        try:
            self.lifelog.append(event)
        except OSError as err:
            LOG.error("lifelog append failed: %s", err)
            return DoseAck(recorded=False, reason="lifelog_unwritable")
        return DoseAck(recorded=True, event=event.iri)

    def query(self, query: ItemQuery) -> ItemAnswer:
        return ItemAnswer(item=query.item, is_medication=self.knowledge.taxonomy.lookup(query.item) is not None)

    def answer(self, envelope: Envelope, token: str) -> Message:
        """The reply to one decoded request: a refusal for a wrong token or an internal error."""
        given = envelope.token or ""
        if not hmac.compare_digest(given.encode("utf-8"), token.encode("utf-8")):
            return Refusal("bad_token", "the token does not match")
        message = envelope.message
        try:
            if isinstance(message, Proposal):
                return self.vet(message)
            if isinstance(message, DoseRecord):
                return self.record(message)
            if isinstance(message, ItemQuery):
                return self.query(message)
        except (RulesError, ValueError, OverflowError) as err:
            LOG.error("cannot answer %s: %s", type(message).__name__, err)
            return Refusal("internal", "the supervisor could not decide")
        return Refusal("bad_message", f"{type(message).__name__} is not a request")


class _Connection(asyncio.Protocol):
    """One client's connection: frames in, answers out, each frame answered in the callback that reads it."""

    def __init__(self, server: SupervisorServer) -> None:
        self._server = server
        self._config = server.config
        self._transport: asyncio.Transport | None = None
        self._fd = -1
        self.peer = ""
        self._buffer = bytearray()
        self._body_length: int | None = None  # a header was read; its body is awaited
        self._timer: asyncio.TimerHandle | None = None
        self._writing_paused = False
        self.authenticated = False

    # -- what admission needs -------------------------------------------------
    def is_idle(self) -> bool:
        """True when the kernel holds no unread bytes from the peer (so no frame of theirs is waiting)."""
        try:
            unread: int = struct.unpack("i", fcntl.ioctl(self._fd, termios.FIONREAD, b"\0\0\0\0"))[0]
            return unread == 0
        except (OSError, ValueError):
            return True

    def drop(self) -> None:
        if self._transport is not None:
            self._transport.close()

    # -- asyncio.Protocol -----------------------------------------------------
    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        assert isinstance(transport, asyncio.Transport)
        self._transport = transport
        peer = transport.get_extra_info("peername")
        self.peer = str(peer[0]) if isinstance(peer, tuple) and peer else str(peer)
        sock = transport.get_extra_info("socket")
        self._fd = sock.fileno() if sock is not None else -1
        self._server._connections.add(self)
        if not self._server._admit(self):
            transport.close()
            return
        # Unauthenticated: the first frame must be answered within the deadline, whatever it brings.
        self._restart_timer(min(self._config.auth_deadline_s, self._config.idle_timeout_s))

    def data_received(self, data: bytes) -> None:
        self._buffer += data
        self._process()

    def eof_received(self) -> None:
        if self._body_length is None and self._buffer and self._transport is not None and not self._transport.is_closing():
            self._refuse("bad_frame", "truncated header")
        # a truncated body is dropped without an answer; returning None closes the connection

    def pause_writing(self) -> None:
        self._writing_paused = True  # the peer does not read its answers: stop reading its requests
        if self._transport is not None:
            self._transport.pause_reading()

    def resume_writing(self) -> None:
        self._writing_paused = False
        if self._transport is not None and not self._transport.is_closing():
            self._transport.resume_reading()
            self._process()

    def connection_lost(self, exc: Exception | None) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self._server._release(self)

    # -- frames ---------------------------------------------------------------
    def _restart_timer(self, seconds: float) -> None:
        if self._timer is not None:
            self._timer.cancel()
        self._timer = asyncio.get_running_loop().call_later(seconds, self.drop)

    def _send(self, message: Message, request_id: str) -> None:
        assert self._transport is not None
        self._transport.write(encode(message, request_id))

    def _refuse(self, reason: str, detail: str) -> None:
        self._send(Refusal(reason, detail), "")
        self.drop()

    def _process(self) -> None:
        try:
            while not self._writing_paused and self._transport is not None and not self._transport.is_closing():
                if not self._next_frame():
                    return
        except ValueError:  # an answer that cannot be encoded: drop this client, serve the others
            self.drop()
        except Exception:  # a bug must cost one connection, never the service
            LOG.exception("connection handler failed")
            self.drop()

    def _next_frame(self) -> bool:
        """Answer the next complete frame in the buffer; False when more bytes are needed or the connection ends."""
        if self._body_length is None:
            cut = self._buffer.find(b"\n", 0, MAX_HEADER_BYTES)
            if cut < 0:
                if len(self._buffer) >= MAX_HEADER_BYTES:
                    self._refuse("bad_frame", "header too long")
                return False
            header = bytes(self._buffer[: cut + 1])
            del self._buffer[: cut + 1]
            try:
                self._body_length = parse_header(header, self._config.max_frame_bytes)
            except ProtocolError as err:
                self._refuse(err.reason, err.detail)
                return False
            if self.authenticated:
                self._restart_timer(self._config.frame_timeout_s)
        if len(self._buffer) < self._body_length:
            return False
        body = bytes(self._buffer[: self._body_length])
        del self._buffer[: self._body_length]
        self._body_length = None
        try:
            envelope = decode(body)
        except ProtocolError as err:
            self._refuse(err.reason, err.detail[:200])
            return False
        reply = self._server.supervisor.answer(envelope, self._config.token)
        self._send(reply, envelope.request_id)
        if isinstance(reply, Refusal) and reply.reason == "bad_token":
            self.drop()
            return False
        if not self.authenticated:
            self.authenticated = True
            assert self._server._admission is not None  # connections come only once the server started
            self._server._admission.authenticate(self)
        self._restart_timer(self._config.idle_timeout_s)
        return True


@dataclass
class SupervisorServer:
    """Serves one Supervisor on TCP; `start` binds, `close` stops (port 0 picks a free port)."""

    supervisor: Supervisor
    config: ServerConfig
    _server: asyncio.AbstractServer | None = None
    _connections: set[_Connection] = field(default_factory=set)
    _admission: Admission | None = None
    _trim: asyncio.TimerHandle | None = None

    async def start(self, host: str, port: int) -> tuple[str, int]:
        loop = asyncio.get_running_loop()
        total = _affordable_connections(self.config.max_connections)
        caps = Caps(total=total, unauthenticated=min(self.config.max_unauthenticated, total),
                    per_peer=self.config.max_unauthenticated_per_peer, grace_s=self.config.admission_grace_s)
        self._admission = Admission(caps, loop.time)
        self._server = await loop.create_server(lambda: _Connection(self), host, port, backlog=1024)
        sockname = self._server.sockets[0].getsockname()
        return sockname[0], sockname[1]

    def slot_counts(self) -> SlotCounts:
        """How many connections hold slots now, authenticated and not (for benchmarks)."""
        return self._admission.counts() if self._admission else SlotCounts(0, 0)

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
            if self._trim is not None:
                self._trim.cancel()
            for connection in list(self._connections):
                connection.drop()
            loop = asyncio.get_running_loop()
            give_up = loop.time() + 5
            while self._connections and loop.time() < give_up:
                await asyncio.sleep(0.01)  # each closed transport reports connection_lost on a later turn
            await self._server.wait_closed()
            self._server = None
        self.supervisor.lifelog.close()

    def _admit(self, connection: _Connection) -> bool:
        assert self._admission is not None
        if not self._admission.admit(connection):
            return False
        if self._trim is None and self._admission.over_caps(connection.peer):
            self._schedule_trim()
        return True

    def _schedule_trim(self) -> None:
        self._trim = asyncio.get_running_loop().call_later(self.config.admission_grace_s, self._run_trim)

    def _run_trim(self) -> None:
        self._trim = None
        if self._admission is not None and self._admission.trim():
            self._schedule_trim()

    def _release(self, connection: _Connection) -> None:
        self._connections.discard(connection)
        if self._admission is not None:
            self._admission.release(connection)


def _affordable_connections(wanted: int) -> int:
    """`wanted`, or fewer if the process may not open that many files (an accept that fails for
    lack of descriptors pauses accepting for everyone): raise the soft limit if allowed."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    needed = wanted + FD_RESERVE
    if soft != resource.RLIM_INFINITY and soft < needed:
        target = needed if hard == resource.RLIM_INFINITY else min(needed, hard)
        try:
            resource.setrlimit(resource.RLIMIT_NOFILE, (target, hard))
            soft = target
        except (OSError, ValueError):
            pass
        if soft < needed:
            LOG.warning("only %d file descriptors: serving at most %d connections", soft, max(1, soft - FD_RESERVE))
            return max(1, soft - FD_RESERVE)
    return wanted
