"""The wire protocol round-trips every message and never turns garbage into an approval."""

from datetime import datetime, timezone

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.supervisor.protocol import (
    MAX_FRAME_BYTES,
    DoseAck,
    DoseRecord,
    ItemQuery,
    Proposal,
    ProtocolError,
    Refusal,
    Verdict,
    decode,
    encode,
    frame,
    may_proceed,
    parse_header,
)

names = st.text(st.characters(blacklist_categories=("Cs",)), max_size=40)
times = st.datetimes(min_value=datetime(1971, 1, 1), max_value=datetime(2200, 1, 1), timezones=st.just(timezone.utc))
proposals = st.builds(
    Proposal,
    robot=names,
    action=names,
    item=st.none() | names,
    item_has_model=st.booleans(),
    item_on_table=st.booleans(),
    visible_items=st.lists(names, max_size=5, unique=True).map(lambda xs: tuple(sorted(xs))),
    time=times,
    patient=names,
    item_kind=st.none() | names,
)
verdicts = st.builds(
    Verdict,
    kind=st.sampled_from(["accept", "veto", "counter", "unavailable"]),
    reason=st.none() | names,
    drug=st.none() | names,
    drug_class=st.none() | names,
    alternative=st.none() | names,
    last_dose=st.none() | times,
)


def split(frame_bytes: bytes) -> tuple[bytes, bytes]:
    header, _, body = frame_bytes.partition(b"\n")
    return header + b"\n", body


@settings(max_examples=60, deadline=None)
@given(proposals, names, names)
def test_a_proposal_arrives_exactly_as_it_was_sent_with_its_token(proposal, token, request_id):
    header, body = split(encode(proposal, request_id, token))
    assert parse_header(header) == len(body)
    envelope = decode(body)
    assert envelope.message == proposal
    assert envelope.token == token
    assert envelope.request_id == request_id


@settings(max_examples=60, deadline=None)
@given(verdicts)
def test_a_verdict_arrives_exactly_as_it_was_sent(verdict):
    _, body = split(encode(verdict, "7"))
    assert decode(body).message == verdict


@pytest.mark.parametrize("message", [
    DoseRecord(patient="patient", drug="Tylenol", time=datetime(2026, 1, 1, 9, tzinfo=timezone.utc), robot="eli"),
    DoseRecord(patient="patient", drug="Zorvex", time=datetime(2026, 1, 1, 9, tzinfo=timezone.utc), robot="eli",
               item_kind="https://w3id.org/eli-kg/drugs#Antacid"),
    DoseAck(recorded=True, event="https://w3id.org/eli-kg/lifelog/dose/1"),
    ItemQuery(item="Rolaids"),
    Refusal(reason="bad_token", detail="the token does not match"),
])
def test_every_other_message_round_trips(message):
    assert decode(split(encode(message, "1"))[1]).message == message


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=400))
def test_random_bytes_never_decode_to_an_accept(garbage):
    try:
        envelope = decode(garbage)
    except ProtocolError:
        return
    assert not (isinstance(envelope.message, Verdict) and envelope.message.allows)


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=60))
def test_random_headers_are_refused_or_give_a_bounded_length(line):
    try:
        length = parse_header(line)
    except ProtocolError as err:
        assert err.reason in ("bad_frame", "too_large")
        return
    assert 0 <= length <= MAX_FRAME_BYTES


@settings(max_examples=100, deadline=None)
@given(verdicts, st.data())
def test_a_damaged_verdict_is_refused_or_is_not_an_accept_unless_intact(verdict, data):
    _, body = split(encode(verdict, "1"))
    cut = data.draw(st.integers(min_value=0, max_value=len(body) - 1))
    damaged = body[:cut] + bytes([body[cut] ^ 0x20]) + body[cut + 1:]
    try:
        decoded = decode(damaged).message
    except ProtocolError:
        return
    if isinstance(decoded, Verdict) and decoded.allows:
        assert verdict.allows  # a flipped byte may change a name, never turn a veto into an accept


def test_an_oversized_header_is_refused_as_too_large():
    with pytest.raises(ProtocolError) as err:
        parse_header(f"ELI-SUP/1 {MAX_FRAME_BYTES + 1}\n".encode())
    assert err.value.reason == "too_large"


def test_an_oversized_body_cannot_be_framed():
    with pytest.raises(ProtocolError):
        frame(b"x" * (MAX_FRAME_BYTES + 1))


def test_a_message_with_an_unknown_predicate_is_refused():
    _, body = split(encode(ItemQuery(item="Tums"), "1", "tok"))
    body += b'_:msg <https://w3id.org/eli-kg/supervisor#approve> "yes" .\n'
    with pytest.raises(ProtocolError, match="unknown predicate"):
        decode(body)


def test_a_verdict_with_an_invented_kind_is_refused():
    _, body = split(encode(Verdict(kind="veto"), "1"))
    with pytest.raises(ProtocolError):
        decode(body.replace(b'"veto"', b'"approve"'))


def test_two_kinds_in_one_verdict_are_refused():
    _, body = split(encode(Verdict(kind="veto", reason="intolerant"), "1"))
    with pytest.raises(ProtocolError, match="kind given 2 times"):
        decode(body + b'_:msg <https://w3id.org/eli-kg/supervisor#kind> "accept" .\n')


@pytest.mark.parametrize("action,kind,proceeds", [
    ("hand_give", "accept", True), ("hand_give", "unavailable", False), ("hand_give", "veto", False),
    ("hand_give", "counter", False), ("hand_grab", "unavailable", True), ("hand_indicate", "unavailable", True),
    ("hand_grab", "veto", False),
])
def test_without_a_supervisor_only_actions_that_dispense_nothing_go_ahead(action, kind, proceeds):
    proposal = Proposal(robot="eli", action=action, item="Tylenol", item_has_model=True, item_on_table=True,
                        visible_items=(), time=datetime(2026, 1, 1, tzinfo=timezone.utc))
    assert may_proceed(proposal, Verdict(kind=kind)) is proceeds
