"""The memory server going away mid-session: the robot says so, keeps working from its own copy
of memory, keeps what it learns in a local journal, and writes it when the server is back."""

from __future__ import annotations

import pytest

from conftest import chat_session
from eli_kg.memory import Memory
from eli_kg.memory.errors import StoreUnreachable
from eli_kg.memory.oxigraph_server import OxigraphServer

LABELS = "SELECT ?label WHERE { GRAPH eligraph:lexicon { ?w a eli:Word ; skos:prefLabel ?label } }"


def labels(setting: str) -> list[str]:
    with Memory.open(setting, ontology=None, robot="reader") as memory:
        return sorted(str(row["label"]) for row in memory.query(LABELS).rows)


@pytest.fixture
def server(tmp_path, monkeypatch):
    """A real Oxigraph server the test may kill and start again; robot room-a journals to the test's folder."""
    monkeypatch.setenv("ELI_DATA_DIR", str(tmp_path / "data"))  # where the journal lives
    monkeypatch.setenv("ELI_ROBOT", "room-a")
    server = OxigraphServer(tmp_path / "store").start()
    try:
        yield server
    finally:
        server.stop()


def test_a_server_killed_mid_session_loses_no_lesson(server, tmp_path):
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


def test_lessons_queued_when_the_robot_stopped_are_sent_by_its_next_run(server, tmp_path):
    with chat_session("fig19", server.setting, tmp_path / "lifelog") as robot:
        server.kill()
        assert robot.say("Eli, the object on the left is called Rolaids.").warnings
    server.start()
    assert labels(server.setting) == []  # the reader is another robot: nothing sent yet
    with Memory.open(server.setting, ontology=None):  # room-a again: its journal goes first
        pass
    assert labels(server.setting) == ["Rolaids"]
    assert not list((tmp_path / "data" / "journal").iterdir())


def test_a_server_that_dies_while_the_robot_copies_it_back_leaves_the_robot_working(server, tmp_path, monkeypatch):
    """Found by `eli bench fleet --restarts`: a kill cut the reply to the copy made on reconnecting
    short (IncompleteRead), and the robot crashed instead of saying its memory was away again."""
    with chat_session("fig19", server.setting, tmp_path / "lifelog") as robot:
        server.kill()
        assert robot.say("Eli, the object on the left is called Rolaids.").warnings
        server.start()
        backend = robot.memory._backend
        copy = backend._copy_locally

        def cut_short() -> None:
            raise StoreUnreachable(f"cannot reach the SPARQL endpoint {server.base}/query: "
                                   "IncompleteRead(15769 bytes read)", f"{server.base}/query")

        monkeypatch.setattr(backend, "_copy_locally", cut_short)
        taught = robot.say("Eli, the object on the right is called Tums.")
        assert taught.say == "Okay. This is Tums." and taught.warnings  # away again, and says so
        monkeypatch.setattr(backend, "_copy_locally", copy)
        assert robot.say("Eli, what is the object on the left?").say == "It's Rolaids."
        assert labels(server.setting) == ["Rolaids", "Tums"]


def test_the_restart_bench_counts_what_robots_were_told_against_what_the_server_kept(capsys):
    """`eli bench fleet --restarts`: robots teach while the server is killed; the tally is read back."""
    import argparse

    from eli_kg.bench import fleet

    fleet.run(argparse.Namespace(robots="1", restarts=2, seed=3))
    last = capsys.readouterr().out.strip().splitlines()[-1]
    assert "1 robot, 2 kills" in last
    acknowledged = int(last.split("lessons acknowledged ")[1].split(",")[0])
    assert acknowledged >= 2 and last.endswith("lost 0")


SCENE_A = "https://w3id.org/eli-kg/graph/robot/room-a/scene"
COLORS = "SELECT ?o ?c WHERE { GRAPH eligraph:scene { ?o eli:colorDescription ?c } } ORDER BY ?o ?c"


def served_scene(setting: str) -> list[tuple[str, str]]:
    """Robot room-a's scene as the server holds it, read by another robot by its full name."""
    with Memory.open(setting, ontology=None, robot="reader") as memory:
        rows = memory.query(f"SELECT ?o ?c WHERE {{ GRAPH <{SCENE_A}> {{ ?o eli:colorDescription ?c }} }} ORDER BY ?o ?c").rows
        return [(str(row["o"]), str(row["c"])) for row in rows]


def test_a_robots_own_scene_is_read_from_its_copy_and_matches_the_server_across_a_reconnect(server, monkeypatch):
    from rdflib import Literal, URIRef

    from eli_kg.memory import GraphName
    from eli_kg.memory import sparql_http
    from eli_kg.vocab import ELI

    requests: list[str] = []
    post = sparql_http.Endpoint.post
    monkeypatch.setattr(sparql_http.Endpoint, "post", lambda self, field, text, *a: requests.append(text) or post(self, field, text, *a))

    def own(memory: Memory) -> list[tuple[str, str]]:
        return [(str(row["o"]), str(row["c"])) for row in memory.query(COLORS).rows]

    with Memory.open(server.setting, ontology=None) as robot:  # room-a
        robot.replace_graph(GraphName.SCENE, [(URIRef("urn:cup"), ELI.colorDescription, Literal("red"))])
        requests.clear()
        assert own(robot) == [("urn:cup", "red")] and robot.count(GraphName.SCENE) == 1
        assert requests == []  # its own graph, answered from its copy
        assert served_scene(server.setting) == [("urn:cup", "red")]
        server.kill()
        robot.add(GraphName.SCENE, [(URIRef("urn:box"), ELI.colorDescription, Literal("blue"))])  # journaled
        assert robot.unreachable() is not None and own(robot) == [("urn:box", "blue"), ("urn:cup", "red")]
        server.start()
        robot.remove(GraphName.SCENE, (URIRef("urn:cup"), None, None))  # the journal goes first, then this
        assert robot.unreachable() is None
        assert own(robot) == served_scene(server.setting) == [("urn:box", "blue")]
        # an update whose WHERE reads a shared graph another robot wrote since room-a's copy was made
        with Memory.open(server.setting, ontology=None, robot="room-b") as other:
            other.add(GraphName.LEXICON, [(URIRef("urn:box"), ELI.colorDescription, Literal("green"))])
        robot.update("INSERT { GRAPH eligraph:scene { ?o eli:colorDescription ?c } } "
                     "WHERE { GRAPH eligraph:lexicon { ?o eli:colorDescription ?c } }")
        assert own(robot) == served_scene(server.setting) == [("urn:box", "blue"), ("urn:box", "green")]
    with Memory.open(server.setting, ontology=None) as again:  # a restart reads its graphs from the server
        assert own(again) == [("urn:box", "blue"), ("urn:box", "green")]
