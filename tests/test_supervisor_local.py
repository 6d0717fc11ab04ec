"""`eli chat` gets its supervisor from one call: a named HOST:PORT, or a local one."""

from datetime import datetime, timezone

import pytest

from eli_kg.supervisor.local import SupervisorAddress, open_supervisor, parse_address
from eli_kg.supervisor.protocol import Proposal

GIVE_TUMS = Proposal(robot="eli", action="hand_give", item="Tums", item_has_model=True, item_on_table=True,
                     visible_items=("Tums",), time=datetime(2026, 1, 1, 9, tzinfo=timezone.utc))


@pytest.mark.parametrize("text,address", [
    ("127.0.0.1:7878", SupervisorAddress("127.0.0.1", 7878)),
    ("brains.local:9000", SupervisorAddress("brains.local", 9000)),
    ("[::1]:7878", SupervisorAddress("::1", 7878)),
])
def test_addresses_are_read_as_host_and_port(text, address):
    assert parse_address(text) == address


@pytest.mark.parametrize("text", ["7878", "host:", "host:99999", "host:0", "a b:1", "http://x:1"])
def test_a_bad_address_gets_a_clear_message(text):
    with pytest.raises(ValueError, match="address|out of range"):
        parse_address(text)


def test_without_an_address_a_local_supervisor_serves_this_process(tmp_path):
    link = open_supervisor(None, tmp_path / "lifelog")
    try:
        assert link.local is not None and link.client.vet(GIVE_TUMS).allows
        assert link.client.record_dose("patient", "Tums", GIVE_TUMS.time, "eli")
    finally:
        link.close()
    assert (tmp_path / "lifelog" / "doses.nt").read_text().count("DoseEvent") == 1


def test_a_named_supervisor_needs_a_token(monkeypatch):
    monkeypatch.delenv("ELI_SUPERVISOR_TOKEN", raising=False)
    with pytest.raises(ValueError, match="no token"):
        open_supervisor("127.0.0.1:7878")


def test_a_named_supervisor_that_is_down_gives_unavailable(monkeypatch):
    monkeypatch.setenv("ELI_SUPERVISOR_TOKEN", "t")
    link = open_supervisor("127.0.0.1:1", timeout_s=0.3)
    assert link.local is None and link.client.vet(GIVE_TUMS).kind == "unavailable"
    link.close()
