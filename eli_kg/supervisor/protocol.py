"""The robot-supervisor wire protocol: typed messages as framed N-Triples (Fig. 17).

A frame is a header line `ELI-SUP/1 <byte-length>\\n` followed by exactly that many
bytes of UTF-8 N-Triples describing one message node. Decoding is strict: unknown
types, predicates, datatypes or repeated fields are refused, so garbage never
decodes to an approval. Values are literals only; nothing on the wire is executed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import datetime, timezone
from typing import Literal as TypingLiteral

import pyoxigraph as ox

from eli_kg.commands import CommandTable
from eli_kg.vocab import SUPERVISOR_NS

PROTOCOL = "ELI-SUP/1"
MAX_FRAME_BYTES = 64 * 1024
MAX_HEADER_BYTES = 32
RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
XSD = "http://www.w3.org/2001/XMLSchema#"
XSD_STRING = XSD + "string"
XSD_BOOLEAN = XSD + "boolean"
XSD_DATETIME = XSD + "dateTime"

# The physical act of letting go of an object into the person's hand, whatever verb,
# procedure or offer led to it: the robot proposes it right before the routine runs.
HAND_OVER = "hand_over"
# Actions that put something into the patient's hands: the ones medication rules govern
# and the ones refused when no supervisor can be asked (fail safe). The commands that do
# are marked releases_to_person in data/commands.toml ("hand_give"); their names are the
# wire values.
DISPENSING_ACTIONS: frozenset[str] = CommandTable.load().release_commands | {HAND_OVER}

VerdictKind = TypingLiteral["accept", "veto", "counter", "unavailable"]
VERDICT_KINDS: frozenset[str] = frozenset({"accept", "veto", "counter", "unavailable"})

_HEADER = re.compile(rb"^ELI-SUP/1 (\d{1,10})\n$")


class ProtocolError(ValueError):
    """A frame or message that breaks the protocol; `reason` is a short code for the reply."""

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


@dataclass(frozen=True)
class Proposal:
    """An action the robot is about to take, with what it sees, for vetting."""

    robot: str
    action: str
    item: str | None
    item_has_model: bool
    item_on_table: bool
    visible_items: tuple[str, ...]
    time: datetime
    patient: str = "patient"
    item_kind: str | None = None  # what the person said the item is: a class IRI (eli:itemKind)


@dataclass(frozen=True)
class Verdict:
    """The supervisor's decision; only what the robot needs to act and to reply."""

    kind: VerdictKind
    reason: str | None = None
    drug: str | None = None
    drug_class: str | None = None
    alternative: str | None = None
    last_dose: datetime | None = None

    @property
    def allows(self) -> bool:
        """True only for an explicit accept from a supervisor."""
        return self.kind == "accept"


@dataclass(frozen=True)
class DoseRecord:
    """A dose that was handed over, to be appended durably to the patient's lifelog."""

    patient: str
    drug: str
    time: datetime
    robot: str
    item_kind: str | None = None  # as in Proposal: for a name only the person has classified


@dataclass(frozen=True)
class DoseAck:
    """The answer to a DoseRecord: recorded is True only after the append was fsync'ed."""

    recorded: bool
    event: str | None = None
    reason: str | None = None


@dataclass(frozen=True)
class ItemQuery:
    """Asks whether a name denotes a medication (class membership in the taxonomy)."""

    item: str


@dataclass(frozen=True)
class ItemAnswer:
    """Whether the queried name is a medication."""

    item: str
    is_medication: bool


@dataclass(frozen=True)
class Refusal:
    """The service refused a request (bad token, bad frame, bad message)."""

    reason: str
    detail: str = ""


Message = Proposal | Verdict | DoseRecord | DoseAck | ItemQuery | ItemAnswer | Refusal
REQUEST_TYPES: tuple[type, ...] = (Proposal, DoseRecord, ItemQuery)


@dataclass(frozen=True)
class Envelope:
    """One decoded message with its request id and (requests only) the robot's token."""

    message: Message
    request_id: str
    token: str | None = None


def may_proceed(proposal: Proposal, verdict: Verdict) -> bool:
    """Whether the robot may carry out the action: the supervisor accepted it, or none could
    be asked and the action dispenses nothing (fail safe: no medication without a check)."""
    return verdict.allows or (verdict.kind == "unavailable" and proposal.action not in DISPENSING_ACTIONS)


# field name -> (wire predicate local name, kind); kind: str | bool | time | strs (repeatable)
_FIELDS: dict[type, tuple[tuple[str, str, str], ...]] = {
    Proposal: (
        ("robot", "robot", "str"),
        ("action", "action", "str"),
        ("item", "item", "str?"),
        ("item_has_model", "itemHasModel", "bool"),
        ("item_on_table", "itemOnTable", "bool"),
        ("visible_items", "visibleItem", "strs"),
        ("time", "atTime", "time"),
        ("patient", "patient", "str"),
        ("item_kind", "itemKind", "str?"),
    ),
    Verdict: (
        ("kind", "kind", "str"),
        ("reason", "reason", "str?"),
        ("drug", "drug", "str?"),
        ("drug_class", "drugClass", "str?"),
        ("alternative", "alternative", "str?"),
        ("last_dose", "lastDose", "time?"),
    ),
    DoseRecord: (
        ("patient", "patient", "str"),
        ("drug", "drug", "str"),
        ("time", "atTime", "time"),
        ("robot", "robot", "str"),
        ("item_kind", "itemKind", "str?"),
    ),
    DoseAck: (
        ("recorded", "recorded", "bool"),
        ("event", "event", "str?"),
        ("reason", "reason", "str?"),
    ),
    ItemQuery: (("item", "item", "str"),),
    ItemAnswer: (("item", "item", "str"), ("is_medication", "isMedication", "bool")),
    Refusal: (("reason", "reason", "str"), ("detail", "detail", "str")),
}
_TYPE_BY_IRI: dict[str, type] = {SUPERVISOR_NS + cls.__name__: cls for cls in _FIELDS}
_MESSAGE_NODE = ox.BlankNode("msg")


def frame(body: bytes) -> bytes:
    """Prefix an N-Triples body with its header; refuses bodies over the size cap."""
    if len(body) > MAX_FRAME_BYTES:
        raise ProtocolError("too_large", f"{len(body)} bytes > {MAX_FRAME_BYTES}")
    return f"{PROTOCOL} {len(body)}\n".encode("ascii") + body


def parse_header(line: bytes, max_bytes: int = MAX_FRAME_BYTES) -> int:
    """The body length announced by a header line; ProtocolError when malformed or too big."""
    match = _HEADER.match(line)
    if not match:
        raise ProtocolError("bad_frame", f"not an {PROTOCOL} header: {line[:40]!r}")
    length = int(match.group(1))
    if length > max_bytes:
        raise ProtocolError("too_large", f"{length} bytes > {max_bytes}")
    return length


def _time_literal(value: datetime) -> ox.Literal:
    if value.tzinfo is None:
        value = value.replace(tzinfo=timezone.utc)
    text = value.astimezone(timezone.utc).isoformat().replace("+00:00", "Z")
    return ox.Literal(text, datatype=ox.NamedNode(XSD_DATETIME))


def parse_time(text: str) -> datetime:
    """An xsd:dateTime lexical form to an aware datetime (naive values are taken as UTC)."""
    value = datetime.fromisoformat(text.replace("Z", "+00:00"))
    return value if value.tzinfo else value.replace(tzinfo=timezone.utc)


def encode(message: Message, request_id: str, token: str | None = None) -> bytes:
    """One message (with its request id and, for requests, the token) as a complete frame."""
    node = _MESSAGE_NODE
    triples = [
        ox.Triple(node, ox.NamedNode(RDF_TYPE), ox.NamedNode(SUPERVISOR_NS + type(message).__name__)),
        ox.Triple(node, ox.NamedNode(SUPERVISOR_NS + "requestId"), ox.Literal(request_id)),
    ]
    if token is not None:
        triples.append(ox.Triple(node, ox.NamedNode(SUPERVISOR_NS + "token"), ox.Literal(token)))
    for attr, local, kind in _FIELDS[type(message)]:
        value = getattr(message, attr)
        predicate = ox.NamedNode(SUPERVISOR_NS + local)
        if value is None:
            continue
        if kind == "strs":
            triples.extend(ox.Triple(node, predicate, ox.Literal(str(v))) for v in value)
        elif kind == "bool":
            triples.append(ox.Triple(node, predicate, ox.Literal("true" if value else "false", datatype=ox.NamedNode(XSD_BOOLEAN))))
        elif kind.startswith("time"):
            triples.append(ox.Triple(node, predicate, _time_literal(value)))
        else:
            triples.append(ox.Triple(node, predicate, ox.Literal(str(value))))
    try:
        body = ox.serialize(triples, format=ox.RdfFormat.N_TRIPLES)
    except (ValueError, UnicodeError) as err:
        raise ProtocolError("bad_message", f"cannot encode: {err}") from err
    return frame(body or b"")


def _literal(obj: object, predicate: str) -> ox.Literal:
    if not isinstance(obj, ox.Literal):
        raise ProtocolError("bad_message", f"{predicate} must be a literal")
    return obj


def _convert(kind: str, lit: ox.Literal, local: str) -> object:
    datatype = lit.datatype.value
    if kind == "bool":
        if datatype != XSD_BOOLEAN or lit.value not in ("true", "false", "1", "0"):
            raise ProtocolError("bad_message", f"{local} must be an xsd:boolean")
        return lit.value in ("true", "1")
    if kind.startswith("time"):
        if datatype != XSD_DATETIME:
            raise ProtocolError("bad_message", f"{local} must be an xsd:dateTime")
        try:
            return parse_time(lit.value)
        except ValueError as err:
            raise ProtocolError("bad_message", f"{local}: {err}") from err
    if datatype != XSD_STRING or lit.language:
        raise ProtocolError("bad_message", f"{local} must be a plain string")
    return lit.value


def decode(body: bytes) -> Envelope:
    """Parse one frame body into an Envelope; ProtocolError for anything not well formed."""
    try:
        quads = list(ox.parse(body, format=ox.RdfFormat.N_TRIPLES))
    except (SyntaxError, ValueError, UnicodeError) as err:
        raise ProtocolError("bad_message", f"not N-Triples: {str(err)[:200]}") from err
    if not quads:
        raise ProtocolError("bad_message", "empty message")
    subjects = {q.subject for q in quads}
    if len(subjects) != 1:
        raise ProtocolError("bad_message", "a message describes exactly one node")
    values: dict[str, list[object]] = {}
    for quad in quads:
        values.setdefault(quad.predicate.value, []).append(quad.object)
    types = values.pop(RDF_TYPE, [])
    if len(types) != 1 or not isinstance(types[0], ox.NamedNode) or types[0].value not in _TYPE_BY_IRI:
        raise ProtocolError("bad_message", "missing or unknown message type")
    cls = _TYPE_BY_IRI[types[0].value]

    def single(local: str, required: bool) -> ox.Literal | None:
        found = values.pop(SUPERVISOR_NS + local, [])
        if len(found) > 1:
            raise ProtocolError("bad_message", f"{local} given {len(found)} times")
        if not found:
            if required:
                raise ProtocolError("bad_message", f"{local} missing")
            return None
        return _literal(found[0], local)

    request_lit = single("requestId", True)
    assert request_lit is not None  # required: single() refused a message without one
    request_id = str(_convert("str", request_lit, "requestId"))
    token_lit = single("token", False)
    token = None if token_lit is None else str(_convert("str", token_lit, "token"))
    kwargs: dict[str, object] = {}
    for attr, local, kind in _FIELDS[cls]:
        if kind == "strs":
            found = values.pop(SUPERVISOR_NS + local, [])
            kwargs[attr] = tuple(sorted(str(_convert("str", _literal(o, local), local)) for o in found))
            continue
        lit = single(local, not kind.endswith("?") and not (cls is Proposal and attr == "patient"))
        if lit is not None:
            kwargs[attr] = _convert(kind.rstrip("?"), lit, local)
        elif kind.endswith("?"):
            kwargs[attr] = None
    if values:
        raise ProtocolError("bad_message", f"unknown predicate {sorted(values)[0]}")
    if cls is Verdict and kwargs["kind"] not in VERDICT_KINDS:
        raise ProtocolError("bad_message", f"unknown verdict kind {kwargs['kind']!r}")
    return Envelope(message=cls(**kwargs), request_id=request_id, token=token)
