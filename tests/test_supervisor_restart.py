"""The service in its own process: killed with -9 it loses no acknowledged dose, and
robots reconnect when it comes back; meanwhile no medication is handed over."""

import os
import signal
import subprocess
import sys
from datetime import datetime, timedelta, timezone

import pytest

from eli_kg.supervisor.client import SupervisorClient
from eli_kg.supervisor.lifelog import read_lifelog
from eli_kg.supervisor.protocol import Proposal

T0 = datetime(2026, 1, 1, 9, tzinfo=timezone.utc)
TOKEN = "s3cret-token"


def start(tmp_path, port=0):
    token_file = tmp_path / "token"
    token_file.write_text(TOKEN)
    proc = subprocess.Popen(
        [sys.executable, "-m", "eli_kg.supervisor.cli", "serve", "--host", "127.0.0.1", "--port", str(port),
         "--lifelog", str(tmp_path / "lifelog"), "--token-file", str(token_file)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if "listening on" not in line:
        proc.kill()
        pytest.fail(f"supervisor did not start: {line!r} {proc.stderr.read()}")
    return proc, int(line.rsplit(":", 1)[1])


def give(item, time):
    return Proposal(robot="eli", action="hand_give", item=item, item_has_model=True, item_on_table=True,
                    visible_items=("Tylenol", "Tums"), time=time)


@pytest.fixture
def service(tmp_path):
    procs = []

    def launch(port=0):
        proc, bound = start(tmp_path, port)
        procs.append(proc)
        return proc, bound

    yield launch
    for proc in procs:
        if proc.poll() is None:
            proc.kill()
        proc.wait(timeout=10)
        proc.stdout.close()
        proc.stderr.close()


def test_every_acknowledged_dose_survives_kill_minus_nine(service, tmp_path):
    proc, port = service()
    client = SupervisorClient("127.0.0.1", port, TOKEN, timeout_s=5.0)
    acknowledged = [T0 + timedelta(minutes=i) for i in range(20) if client.record_dose("patient", "Tums", T0 + timedelta(minutes=i), "eli")]
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    client.close()
    assert len(acknowledged) == 20
    assert [e.time for e in read_lifelog(tmp_path / "lifelog").events] == acknowledged


def test_a_killed_supervisor_means_no_medication_until_it_is_back_and_then_it_remembers(service, tmp_path):
    proc, port = service()
    client = SupervisorClient("127.0.0.1", port, TOKEN, timeout_s=2.0)
    assert client.vet(give("Tylenol", T0)).allows
    assert client.record_dose("patient", "Tylenol", T0, "eli")
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    down = client.vet(give("Tylenol", T0 + timedelta(hours=1)))
    assert (down.kind, down.reason) == ("unavailable", "unreachable")
    assert client.record_dose("patient", "Tylenol", T0, "eli") is False
    assert client.is_medication("Tylenol") is None
    service(port)
    back = client.vet(give("Tylenol", T0 + timedelta(hours=1)))
    assert (back.kind, back.reason, back.last_dose) == ("veto", "too_soon", T0)
    assert client.vet(give("Tylenol", T0 + timedelta(hours=4))).allows
    client.close()


def test_serve_without_a_token_refuses_to_start_with_a_clear_message(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "ELI_SUPERVISOR_TOKEN"}
    done = subprocess.run([sys.executable, "-m", "eli_kg.supervisor.cli", "serve", "--port", "0",
                           "--lifelog", str(tmp_path)], capture_output=True, text=True, env=env, timeout=60)
    assert done.returncode == 2 and "no token" in done.stderr and "Traceback" not in done.stderr


def test_serve_with_a_broken_rules_file_names_the_file_and_does_not_start(tmp_path):
    rules = tmp_path / "broken.lp"
    rules.write_text("% decisions\nverdict(accept, none :- dispense.\n")
    done = subprocess.run([sys.executable, "-m", "eli_kg.supervisor.cli", "serve", "--port", "0", "--lifelog", str(tmp_path),
                           "--rules", str(rules)], capture_output=True, text=True, timeout=60,
                          env={**os.environ, "ELI_SUPERVISOR_TOKEN": TOKEN})
    assert done.returncode == 2 and f"{rules}:2:" in done.stderr and "Traceback" not in done.stderr
