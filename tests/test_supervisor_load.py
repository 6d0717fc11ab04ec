"""The supervisor holds its own under load (issue 15): a flood of idle connections without
a token cannot lock a robot with the token out, idle unauthenticated connections are
dropped, each address gets only so many, and the dose index decides as a full scan would."""

import resource
import selectors
import socket
import tempfile
import threading
import time
from datetime import datetime, timedelta, timezone
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.knowledge import Knowledge, patient_iri
from eli_kg.supervisor.lifelog import DoseEvent, Lifelog, new_event_iri
from eli_kg.supervisor.local import start_local_supervisor
from eli_kg.supervisor.protocol import DoseRecord, Proposal, decode, encode, parse_header
from eli_kg.supervisor.rules import SupervisorRules
from eli_kg.supervisor.server import ServerConfig, Supervisor
from eli_kg.vocab import DRUG_NS

T0 = datetime(2026, 1, 1, 9, tzinfo=timezone.utc)
TOKEN = "robots-only"
TABLE = ("aspirin", "Tums", "Tylenol")
FLOOD = 1100  # more than the default connection cap of 1024


def give(item, time=T0, patient="patient"):
    return Proposal(robot="eli", action="hand_give", item=item, item_has_model=True, item_on_table=True,
                    visible_items=TABLE, time=time, patient=patient)


@pytest.fixture(scope="module", autouse=True)
def enough_file_descriptors():
    """The flood and the service share this process: about two descriptors per flood connection."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    wanted = 4 * FLOOD + 256
    if soft != resource.RLIM_INFINITY and soft < wanted:
        if hard != resource.RLIM_INFINITY and hard < wanted:
            pytest.skip(f"needs {wanted} file descriptors, the hard limit is {hard}")
        resource.setrlimit(resource.RLIMIT_NOFILE, (wanted, hard))
    yield
    resource.setrlimit(resource.RLIMIT_NOFILE, (soft, hard))


class Flood:
    """Idle connections without a token; with `reopen`, each one the service closes is opened
    again at once, so the attacker keeps trying to hold `size` of them."""

    def __init__(self, host, port, size, source="127.0.0.1"):
        self.address, self.size, self.source = (host, port), size, source
        self.selector = selectors.DefaultSelector()  # epoll: select() cannot watch over 1,024 sockets
        self.opened = self.closed_by_service = 0
        self._stop = threading.Event()
        self._thread = None
        while self.opened < size:
            self._open()

    def _open(self):
        sock = socket.create_connection(self.address, timeout=5, source_address=(self.source, 0))
        self.selector.register(sock, selectors.EVENT_READ)
        self.opened += 1

    def _reap(self, timeout):
        """Close our end of every connection the service closed; how many there were."""
        gone = 0
        for key, _events in self.selector.select(timeout):
            self.selector.unregister(key.fileobj)
            key.fileobj.close()
            gone += 1
        self.closed_by_service += gone
        return gone

    def _keep_reopening(self):
        while not self._stop.wait(0.002):  # reopen in rounds; the pause lets the robot's thread have the GIL
            for _ in range(self._reap(0.01)):
                try:
                    self._open()
                except OSError:
                    pass

    def reopen(self):
        self._thread = threading.Thread(target=self._keep_reopening, daemon=True)
        self._thread.start()
        return self

    def open_now(self):
        """How many of our connections the service has not closed (after a short look)."""
        self._reap(0.2)
        return len(self.selector.get_map())

    def close(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=10)
        for key in list(self.selector.get_map().values()):
            key.fileobj.close()
        self.selector.close()


def roundtrip(sock, message, token=TOKEN):
    sock.sendall(encode(message, "1", token))
    data = b""
    while b"\n" not in data:
        chunk = sock.recv(65536)
        assert chunk, "the service closed the connection"
        data += chunk
    header, _, body = data.partition(b"\n")
    length = parse_header(header + b"\n")
    while len(body) < length:
        body += sock.recv(65536)
    return decode(body).message


def closed_by_peer(sock, within_s):
    """True if the service closes this (silent) connection within the time."""
    sock.settimeout(within_s)
    try:
        return sock.recv(10) == b""
    except socket.timeout:
        return False
    except ConnectionError:
        return True


def test_a_robot_with_the_token_is_served_through_a_flood_of_idle_connections_from_its_own_address(tmp_path):
    with start_local_supervisor(tmp_path / "log", TOKEN, config=ServerConfig(token=TOKEN)) as sup:
        before = SupervisorClient(sup.host, sup.port, TOKEN)
        assert before.vet(give("Tylenol")).allows  # connected and authenticated before the flood
        flood = Flood(sup.host, sup.port, FLOOD).reopen()
        try:
            verdicts = []
            for minute in range(20):  # a fresh connection each time: each has to get past the flood
                newcomer = SupervisorClient(sup.host, sup.port, TOKEN)
                verdicts.append(newcomer.vet(give("aspirin", T0 + timedelta(minutes=minute))))
                newcomer.close()
            assert before.record_dose("patient", "Tylenol", T0, "eli")
            again = before.vet(give("Tylenol", T0 + timedelta(minutes=30)))
        finally:
            flood.close()
            before.close()
    assert all((v.kind, v.reason) == ("veto", "intolerant") for v in verdicts)  # real verdicts, none "unavailable"
    assert (again.kind, again.reason) == ("veto", "too_soon")
    assert flood.closed_by_service >= FLOOD - 1024  # the caps closed the flood's connections, not the robots'


def test_idle_connections_without_a_token_are_dropped_after_the_deadline_but_a_robot_that_spoke_stays(tmp_path):
    config = ServerConfig(token=TOKEN, auth_deadline_s=0.5, idle_timeout_s=30)
    with start_local_supervisor(tmp_path / "log", TOKEN, config=config) as sup:
        with socket.create_connection((sup.host, sup.port), timeout=5) as silent, \
                socket.create_connection((sup.host, sup.port), timeout=5) as robot:
            assert roundtrip(robot, give("Tums")).allows
            assert closed_by_peer(silent, within_s=10)
            time.sleep(0.6)  # past the deadline: the robot's connection is authenticated, not dropped
            assert roundtrip(robot, give("Tums")).allows


def still_open(socks, closing, within_s=5.0, settle_s=0.3):
    """Which of these silent connections the service keeps: waits until `closing` of them were
    closed (or the time is up), then a little longer for any more."""
    selector = selectors.DefaultSelector()
    for i, sock in enumerate(socks):
        selector.register(sock, selectors.EVENT_READ, i)  # readable: closed (nothing is ever sent to them)
    closed = set()

    def watch(until, enough):
        while len(closed) < enough and (left := until - time.monotonic()) > 0:
            for key, _events in selector.select(min(left, 0.05)):
                closed.add(key.data)
                selector.unregister(key.fileobj)

    watch(time.monotonic() + within_s, closing)
    watch(time.monotonic() + settle_s, len(socks))
    selector.close()
    return [i not in closed for i in range(len(socks))]


def test_each_address_holds_only_so_many_unauthenticated_connections_and_the_oldest_go_first(tmp_path):
    config = ServerConfig(token=TOKEN, auth_deadline_s=30, idle_timeout_s=30, max_unauthenticated_per_peer=4,
                          admission_grace_s=0.05)
    with start_local_supervisor(tmp_path / "log", TOKEN, config=config) as sup:
        local = [socket.create_connection((sup.host, sup.port), timeout=5) for _ in range(10)]
        other = [socket.create_connection((sup.host, sup.port), timeout=5, source_address=("127.0.0.2", 0))
                 for _ in range(4)]
        try:
            kept = still_open(local + other, closing=6)
            client = SupervisorClient(sup.host, sup.port, TOKEN)
            served = client.vet(give("Tums"))  # its address is full: the oldest idle connection makes room
            client.close()
            kept_after = still_open(local[6:] + other, closing=1)
        finally:
            for s in local + other:
                s.close()
    assert kept == [False] * 6 + [True] * 8  # 127.0.0.1 keeps its 4 newest; 127.0.0.2 has its own 4
    assert served.allows and kept_after == [False] + [True] * 7


def test_all_addresses_together_hold_only_so_many_unauthenticated_connections(tmp_path):
    config = ServerConfig(token=TOKEN, auth_deadline_s=30, idle_timeout_s=30, max_unauthenticated=6,
                          max_unauthenticated_per_peer=4, admission_grace_s=0.05)
    with start_local_supervisor(tmp_path / "log", TOKEN, config=config) as sup:
        socks = [socket.create_connection((sup.host, sup.port), timeout=5, source_address=(f"127.0.0.{2 + i % 4}", 0))
                 for i in range(8)]
        try:
            kept = still_open(socks, closing=2)
            client = SupervisorClient(sup.host, sup.port, TOKEN)
            served = client.vet(give("Tums"))
            client.close()
        finally:
            for s in socks:
                s.close()
    assert kept == [False] * 2 + [True] * 6 and served.allows


# -- the dose index decides as a full scan of the lifelog would --------------------------

DRUGS = ("Tylenol", "Panadol", "paracetamol", "painkiller", "Tums", "Rolaids", "antacid", "Advil")
PATIENTS = ("patient", "someone else")


class FullScan:
    """The reference: every dose at or before the time, in log order, so vet's loop scans them all."""

    def __init__(self, lifelog):
        self.lifelog = lifelog

    def latest_doses(self, patient, time):
        return tuple(e for e in self.lifelog.doses_for(patient) if e.time <= time)


@pytest.fixture(scope="module")
def knowledge():
    return Knowledge.load()


@pytest.fixture(scope="module")
def rules():
    return SupervisorRules()


doses = st.lists(st.tuples(st.sampled_from(PATIENTS), st.sampled_from(DRUGS), st.integers(0, 48)), max_size=14)


@settings(max_examples=40, deadline=None)
@given(before_restart=doses, after_restart=doses, asked_at=st.lists(st.integers(-2, 50), min_size=1, max_size=4))
def test_the_dose_index_gives_the_verdicts_of_a_full_scan(knowledge, rules, before_restart, after_restart, asked_at):
    def record(supervisor, history):
        for patient, drug, quarter_hours in history:  # equal and out-of-order times on purpose
            assert supervisor.record(DoseRecord(patient, drug, T0 + timedelta(minutes=15 * quarter_hours), "eli")).recorded

    with tempfile.TemporaryDirectory() as tmp:
        first = Supervisor(knowledge, rules, Lifelog(Path(tmp)))
        record(first, before_restart)
        first.lifelog.close()
        indexed = Supervisor(knowledge, rules, Lifelog(Path(tmp)))  # the index built on load, then on append
        record(indexed, after_restart)
        scanning = Supervisor(knowledge, rules, FullScan(indexed.lifelog))
        try:
            for quarter_hours in asked_at:
                when = T0 + timedelta(minutes=15 * quarter_hours)
                for patient in PATIENTS:
                    brute = {}
                    for event in indexed.lifelog.doses_for(patient):  # latest dose per ancestor class, by hand
                        for klass in indexed._classes_of(event.drug_class):
                            if event.time <= when and (klass not in brute or event.time >= brute[klass].time):
                                brute[klass] = event
                    by_index = {}
                    for event in indexed.lifelog.latest_doses(patient, when):
                        for klass in indexed._classes_of(event.drug_class):
                            if klass not in by_index or event.time >= by_index[klass].time:
                                by_index[klass] = event
                    assert by_index == brute
                    for drug in ("Tylenol", "Tums", "painkiller"):
                        assert indexed.vet(give(drug, when, patient)) == scanning.vet(give(drug, when, patient))
        finally:
            indexed.lifelog.close()


def test_a_dose_logged_after_the_proposal_time_is_not_counted(knowledge, rules, tmp_path):
    supervisor = Supervisor(knowledge, rules, Lifelog(tmp_path))
    try:
        assert supervisor.record(DoseRecord("patient", "Tylenol", T0 + timedelta(hours=1), "eli")).recorded
        assert supervisor.vet(give("Tylenol", T0)).allows
        assert supervisor.vet(give("Tylenol", T0 + timedelta(hours=2))).reason == "too_soon"
        assert supervisor.vet(give("Tylenol", T0 + timedelta(hours=5))).allows
    finally:
        supervisor.lifelog.close()


def test_a_history_appended_at_once_is_read_back_and_counted(knowledge, rules, tmp_path):
    history = [DoseEvent(iri=new_event_iri(), patient=patient_iri("patient"), drug=drug, drug_class=DRUG_NS + klass,
                         time=T0 - timedelta(hours=hours), robot="import")
               for drug, klass, hours in (("Tums", "Antacid", 0.5), ("Tylenol", "Paracetamol", 5), ("Panadol", "Paracetamol", 3))]
    log = Lifelog(tmp_path)
    log.append_all(history)
    log.close()
    supervisor = Supervisor(knowledge, rules, Lifelog(tmp_path))
    try:
        assert supervisor.lifelog.events == sorted(history, key=lambda e: e.time)
        tylenol, tums = supervisor.vet(give("Tylenol")), supervisor.vet(give("Tums"))
    finally:
        supervisor.lifelog.close()
    assert (tylenol.reason, tylenol.drug, tylenol.last_dose) == ("too_soon", "Panadol", T0 - timedelta(hours=3))
    assert (tums.reason, tums.drug) == ("too_soon", "Tums")
