"""The memory server going away mid-session: the robot says so, keeps working from its own copy
of memory, keeps what it learns in a local journal, and writes it when the server is back."""

from __future__ import annotations

from conftest import chat_session
from eli_kg.memory import Memory
from eli_kg.memory.oxigraph_server import OxigraphServer

LABELS = "SELECT ?label WHERE { GRAPH eligraph:lexicon { ?w a eli:Word ; skos:prefLabel ?label } }"


def labels(setting: str) -> list[str]:
    with Memory.open(setting, ontology=None, robot="reader") as memory:
        return sorted(str(row["label"]) for row in memory.query(LABELS).rows)


def test_a_server_killed_mid_session_loses_no_lesson(tmp_path, monkeypatch):
    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "data"))  # where the journal lives
    monkeypatch.setenv("ELI_ROBOT", "room-a")
    server = OxigraphServer(tmp_path / "store").start()
    try:
        with chat_session("fig19", server.setting, tmp_path / "lifelog") as robot:
            assert robot.say("Eli, the object on the right is called Tums.").say == "Okay. This is Tums."
            server.kill()
            taught = robot.say("Eli, the object on the left is called Rolaids.")
            assert taught.say == "Okay. This is Rolaids."
            assert taught.warnings[-1].startswith(f"I can't reach my memory at {server.base}/query; what I learn "
                                                  f"now is kept on this robot until it is back")
            asked = robot.say("Eli, what is the object on the left?")  # from the robot's own copy
            assert asked.say == "It's Rolaids." and asked.warnings
            assert list((tmp_path / "data" / "journal").iterdir())  # the lesson waits on disk
            server.start()  # the same folder and port
            back = robot.say("Eli, what is the object on the right?")
            assert back.say == "It's Tums." and not back.warnings
            assert labels(server.setting) == ["Rolaids", "Tums"]
            looks = robot.memory.query("SELECT ?m WHERE { GRAPH eligraph:models { ?m a eli:VisualModel } }").rows
            assert len(looks) == 2  # the look taught while the server was away is on it too
    finally:
        server.stop()


def test_lessons_queued_when_the_robot_stopped_are_sent_by_its_next_run(tmp_path, monkeypatch):
    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("ELI_ROBOT", "room-a")
    server = OxigraphServer(tmp_path / "store").start()
    try:
        with chat_session("fig19", server.setting, tmp_path / "lifelog") as robot:
            server.kill()
            assert robot.say("Eli, the object on the left is called Rolaids.").warnings
        server.start()
        assert labels(server.setting) == []  # the reader is another robot: nothing sent yet
        with Memory.open(server.setting, ontology=None):  # room-a again: its journal goes first
            pass
        assert labels(server.setting) == ["Rolaids"]
        assert not list((tmp_path / "data" / "journal").iterdir())
    finally:
        server.stop()
