"""The supervisor over real loopback sockets: Fig. 19 end to end through the client,
many robots at once, and every kind of bad input answered or dropped, never approved."""

import socket
import threading
from concurrent.futures import ThreadPoolExecutor
from datetime import datetime, timedelta, timezone

import pytest

from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.local import start_local_supervisor
from eli_kg.supervisor.protocol import MAX_FRAME_BYTES, Proposal, Refusal, Verdict, decode, encode, parse_header
from eli_kg.supervisor.server import ServerConfig

T0 = datetime(2026, 1, 1, 9, tzinfo=timezone.utc)
TOKEN = "robots-only"
TABLE = ("aspirin", "Tums", "Tylenol")


def give(item, time=T0, model=True, table=True, robot="eli"):
    return Proposal(robot=robot, action="hand_give", item=item, item_has_model=model, item_on_table=table,
                    visible_items=TABLE, time=time)


@pytest.fixture
def supervisor(tmp_path):
    config = ServerConfig(token=TOKEN, idle_timeout_s=0.5, frame_timeout_s=0.5, max_connections=1100)
    sup = start_local_supervisor(tmp_path / "lifelog", TOKEN, config=config)
    yield sup
    sup.stop()


@pytest.fixture
def client(supervisor):
    c = SupervisorClient(supervisor.host, supervisor.port, TOKEN)
    yield c
    c.close()


def raw_exchange(sup, data: bytes, timeout=3.0) -> bytes:
    """Send raw bytes, half-close, and return whatever the service answers before closing."""
    with socket.create_connection((sup.host, sup.port), timeout=timeout) as s:
        s.sendall(data)
        s.shutdown(socket.SHUT_WR)
        chunks = []
        while chunk := s.recv(65536):
            chunks.append(chunk)
    return b"".join(chunks)


def reply_of(raw: bytes):
    header, _, body = raw.partition(b"\n")
    assert parse_header(header + b"\n") == len(body)
    return decode(body).message


def test_the_fig19_conversation_through_the_client(client):
    stomach = client.vet(give("aspirin"))
    assert (stomach.kind, stomach.reason, stomach.drug_class) == ("veto", "intolerant", "NSAID")
    assert client.vet(give("Tylenol")).allows
    assert client.record_dose("patient", "Tylenol", T0, "eli") is True
    rolaids = client.vet(give("Rolaids", T0 + timedelta(minutes=5), model=False, table=False))
    assert (rolaids.kind, rolaids.drug_class, rolaids.alternative) == ("counter", "antacid", "Tums")
    assert client.vet(give(rolaids.alternative, T0 + timedelta(minutes=6))).allows
    again = client.vet(give("Tylenol", T0 + timedelta(minutes=10)))
    assert (again.kind, again.reason, again.drug) == ("veto", "too_soon", "Tylenol")
    assert client.vet(give("Tylenol", T0 + timedelta(hours=4))).allows


def test_the_client_asks_whether_a_name_is_a_medication(client):
    assert client.is_medication("rolaids") is True
    assert client.is_medication("blue block") is False


def test_fifty_robots_at_once_all_get_their_own_correct_verdicts(supervisor):
    def robot(i):
        c = SupervisorClient(supervisor.host, supervisor.port, TOKEN, timeout_s=10.0)
        try:
            item = ("aspirin", "Tylenol", "Tums")[i % 3]
            return item, [c.vet(give(item, robot=f"r{i}")) for _ in range(5)]
        finally:
            c.close()

    with ThreadPoolExecutor(max_workers=50) as pool:
        results = list(pool.map(robot, range(50)))
    expected = {"aspirin": "veto", "Tylenol": "accept", "Tums": "accept"}
    assert all(v.kind == expected[item] for item, verdicts in results for v in verdicts)


def test_a_wrong_token_is_refused_and_nothing_is_recorded(supervisor, client):
    intruder = SupervisorClient(supervisor.host, supervisor.port, "guess")
    verdict = intruder.vet(give("Tylenol"))
    assert (verdict.kind, verdict.reason) == ("unavailable", "bad_token")
    assert intruder.record_dose("patient", "Tylenol", T0, "eli") is False
    assert client.vet(give("Tylenol", T0 + timedelta(minutes=1))).allows  # no dose was logged


@pytest.mark.parametrize("garbage", [
    b"\x00\xff\xfe garbage\n",
    b"GET / HTTP/1.1\r\nHost: x\r\n\r\n",
    b"ELI-SUP/1 -5\n",
    b"ELI-SUP/1 12\nnot triples!",
    b"ELI-SUP/1 " + str(MAX_FRAME_BYTES + 1).encode() + b"\n" + b"x" * 100,
    b"X" * 5000,
])
def test_garbage_is_answered_with_a_refusal_never_a_verdict(supervisor, client, garbage):
    raw = raw_exchange(supervisor, garbage)
    if raw:
        assert isinstance(reply_of(raw), Refusal)
    assert client.vet(give("Tums")).allows  # everyone else is still served


def test_a_truncated_message_is_dropped_without_an_answer(supervisor, client):
    whole = encode(give("Tylenol"), "1", TOKEN)
    assert raw_exchange(supervisor, whole[: len(whole) // 2]) == b""
    assert client.vet(give("Tums")).allows


def test_a_message_without_a_token_is_refused(supervisor):
    assert reply_of(raw_exchange(supervisor, encode(give("Tylenol"), "1"))).reason == "bad_token"


def test_a_forged_verdict_sent_to_the_service_is_not_taken_as_a_request(supervisor):
    reply = reply_of(raw_exchange(supervisor, encode(Verdict(kind="accept"), "1", TOKEN)))
    assert isinstance(reply, Refusal)


def test_a_silent_client_is_dropped_and_does_not_block_others(supervisor, client):
    with socket.create_connection((supervisor.host, supervisor.port), timeout=5) as silent:
        assert client.vet(give("Tums")).allows
        silent.settimeout(30)  # the service's idle timeout is 0.5 s; recv raises if it never closes
        assert silent.recv(10) == b""


def test_a_thousand_connections_at_once_leave_the_service_serving(supervisor, client):
    """Half the flood stays silent, half writes its frame right after connecting, as a robot's
    client does. The silent ones may be closed to make room (16 unauthenticated per peer), but a
    connection whose frame is already in the kernel is never picked (admission.py), so every
    writer is answered however slowly the flood connects: a loaded machine changes nothing."""
    frame = encode(give("Tums"), "1", TOKEN)
    socks, writers = [], []
    try:
        for i in range(1000):
            s = socket.create_connection((supervisor.host, supervisor.port), timeout=10)
            socks.append(s)
            if i % 2 == 0:
                s.sendall(frame)
                writers.append(s)
        answered = [reply_of_socket(s) for s in writers]
    finally:
        for s in socks:
            s.close()
    assert all(isinstance(a, Verdict) and a.allows for a in answered)
    assert client.vet(give("Tums")).allows


def reply_of_socket(s):
    data = b""
    try:
        while b"\n" not in data:
            chunk = s.recv(65536)
            if not chunk:
                return None
            data += chunk
        header, _, body = data.partition(b"\n")
        length = parse_header(header + b"\n")
        while len(body) < length:
            chunk = s.recv(65536)
            if not chunk:
                return None
            body += chunk
    except OSError:
        return None
    return decode(body).message


def test_an_unreachable_supervisor_gives_unavailable_never_accept():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # bound but not listening: connections are refused
        verdict = SupervisorClient("127.0.0.1", port, TOKEN, timeout_s=0.5).vet(give("Tylenol"))
    assert (verdict.kind, verdict.reason) == ("unavailable", "unreachable")


def test_a_supervisor_that_never_answers_times_out_as_unavailable():
    with socket.socket() as listener:
        listener.bind(("127.0.0.1", 0))
        listener.listen(1)
        client = SupervisorClient("127.0.0.1", listener.getsockname()[1], TOKEN, timeout_s=0.3)
        verdict = client.vet(give("Tylenol"))
        client.close()
    assert (verdict.kind, verdict.reason) == ("unavailable", "timeout")


def test_the_client_reconnects_after_the_local_supervisor_restarts(tmp_path):
    config = ServerConfig(token=TOKEN)
    first = start_local_supervisor(tmp_path / "log", TOKEN, config=config)
    client = SupervisorClient(first.host, first.port, TOKEN)
    assert client.record_dose("patient", "Tylenol", T0, "eli")
    first.stop()
    assert client.vet(give("Tylenol", T0 + timedelta(hours=1))).kind == "unavailable"
    second = start_local_supervisor(tmp_path / "log", TOKEN, port=first.port, config=config)
    try:
        assert client.vet(give("Tylenol", T0 + timedelta(hours=1))).reason == "too_soon"
    finally:
        client.close()
        second.stop()


def test_one_client_can_be_shared_by_threads(client):
    verdicts = []
    threads = [threading.Thread(target=lambda: verdicts.append(client.vet(give("Tums")))) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=10)
    assert len(verdicts) == 8 and all(v.allows for v in verdicts)
