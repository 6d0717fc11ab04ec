"""The supervisor service: vets proposals, records doses, over asyncio TCP (Sec. 3.3).

`Supervisor` is the decision logic (knowledge + rules + lifelog, no sockets);
`SupervisorServer` frames it on the wire: token checked on every request, idle and
slow clients dropped, a connection cap, and any failure answered with a refusal,
never an approval. Patient records stay here; only verdicts leave.
"""

from __future__ import annotations

import asyncio
import hmac
import logging
from dataclasses import dataclass, field
from pathlib import Path

from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.items import identify
from eli_kg.supervisor.knowledge import DRUG_NS, DRUGS_PATH, FORMULARY_PATH, PATIENTS_PATH, DrugEntry, Knowledge, patient_iri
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
from eli_kg.supervisor.rules import RULES_PATH, Candidate, ClassSeconds, DecisionFacts, DecisionRules, RulesError

LOG = logging.getLogger("eli.supervisor")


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
    max_connections: int = 1024
    max_frame_bytes: int = MAX_FRAME_BYTES


class Supervisor:
    """Decides on proposals and records doses; one instance owns the lifelog."""

    def __init__(self, knowledge: Knowledge, rules: DecisionRules, lifelog: Lifelog) -> None:
        self.knowledge = knowledge
        self.rules = rules
        self.lifelog = lifelog

    @classmethod
    def from_config(cls, config: ServerConfig) -> Supervisor:
        """Load taxonomy, patient records, rules and lifelog; errors name the file."""
        knowledge = Knowledge.load(config.drugs_path, config.patients_path, config.formulary_path)
        return cls(knowledge, DecisionRules(config.rules_path), Lifelog(config.lifelog_dir))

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
        facts = DecisionFacts(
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
            kind=decision.kind,  # type: ignore[arg-type]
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


@dataclass
class SupervisorServer:
    """Serves one Supervisor on TCP; `start` binds, `close` stops (port 0 picks a free port)."""

    supervisor: Supervisor
    config: ServerConfig
    _server: asyncio.AbstractServer | None = None
    _connections: dict[asyncio.Task[None], asyncio.StreamWriter] = field(default_factory=dict)

    async def start(self, host: str, port: int) -> tuple[str, int]:
        self._server = await asyncio.start_server(self._handle, host, port, limit=MAX_HEADER_BYTES * 4, backlog=1024)
        sockname = self._server.sockets[0].getsockname()
        return sockname[0], sockname[1]

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
            for writer in list(self._connections.values()):
                writer.close()  # each handler then sees end of stream and returns
            if self._connections:
                await asyncio.wait(list(self._connections), timeout=5)
            await self._server.wait_closed()
            self._server = None
        self.supervisor.lifelog.close()

    async def _send(self, writer: asyncio.StreamWriter, message: Message, request_id: str) -> None:
        writer.write(encode(message, request_id))
        await writer.drain()

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        task = asyncio.current_task()
        if len(self._connections) >= self.config.max_connections or task is None:
            writer.close()
            return
        self._connections[task] = writer
        try:
            await self._serve(reader, writer)
        except (ConnectionError, asyncio.IncompleteReadError, asyncio.TimeoutError, asyncio.LimitOverrunError, ValueError):
            pass  # the client went away, stalled or sent nonsense: drop it, serve the others
        except Exception:  # a bug must cost one connection, never the service
            LOG.exception("connection handler failed")
        finally:
            self._connections.pop(task, None)
            writer.close()

    async def _serve(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        while True:
            try:
                header = await asyncio.wait_for(reader.readuntil(b"\n"), self.config.idle_timeout_s)
            except asyncio.IncompleteReadError as err:
                if err.partial:
                    await self._send(writer, Refusal("bad_frame", "truncated header"), "")
                return
            except asyncio.LimitOverrunError:
                await self._send(writer, Refusal("bad_frame", "header too long"), "")
                return
            try:
                length = parse_header(header, self.config.max_frame_bytes)
            except ProtocolError as err:
                await self._send(writer, Refusal(err.reason, err.detail), "")
                return
            body = await asyncio.wait_for(reader.readexactly(length), self.config.frame_timeout_s)
            try:
                envelope = decode(body)
            except ProtocolError as err:
                await self._send(writer, Refusal(err.reason, err.detail[:200]), "")
                return
            reply = self.supervisor.answer(envelope, self.config.token)
            await self._send(writer, reply, envelope.request_id)
            if isinstance(reply, Refusal) and reply.reason == "bad_token":
                return
