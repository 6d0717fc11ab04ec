"""A care home of robots on one Oxigraph server: each robot has its own scene and dialog graphs,
and what one robot is taught (names, looks) the others know at once; two robot processes
teaching at the same time lose nothing."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from conftest import chat_session
from bad_input_support import ROOT

ROOM_B = Path(__file__).parent / "data" / "scenes" / "room_b.toml"
ROBOT_GRAPHS = "SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } FILTER(CONTAINS(STR(?g), '/graph/robot/')) }"


def test_what_robot_a_is_taught_robot_b_knows_at_once(oxigraph, tmp_path, monkeypatch):
    monkeypatch.setenv("ELI_ROBOT", "room-a")
    with chat_session("fig19", oxigraph.setting, tmp_path / "lifelog-a") as robot_a:
        monkeypatch.setenv("ELI_ROBOT", "room-b")
        with chat_session(str(ROOM_B), oxigraph.setting, tmp_path / "lifelog-b") as robot_b:
            assert robot_b.say("Eli, point at the Tums.").say == "I don't know what Tums looks like."
            assert robot_a.say("Eli, the object on the right is called Tums.").say == "Okay. This is Tums."
            found = robot_b.say("Eli, point at the Tums.")  # B's session was open all along
            assert [(a.routine, a.truth, a.status) for a in found.actions] == [("TablePoint", "tums", "done")]
            assert robot_b.say("Eli, what is the object on the left?").say == "It's Tums."
            assert robot_a.say("Eli, what is the object on the left?").say != "It's Tums."  # A's own table
            graphs = {str(row["g"]).rsplit("/graph/robot/", 1)[1] for row in robot_b.memory.query(ROBOT_GRAPHS).rows}
    assert graphs == {"room-a/scene", "room-a/dialog", "room-b/scene", "room-b/dialog"}


NAMES = {"room-a": ["Alfa", "Bravo", "Charlie", "Delta", "Echo", "Foxtrot"],
         "room-b": ["Golf", "Hotel", "India", "Juliett", "Kilo", "Lima"]}
PLACES = ["left", "middle", "right"]
LABELS = "SELECT ?label WHERE { GRAPH eligraph:lexicon { ?w a eli:Word ; skos:prefLabel ?label } }"
MODELS = "SELECT (COUNT(?m) AS ?n) WHERE { GRAPH eligraph:models { ?m a eli:VisualModel } }"


def test_two_robot_processes_teaching_at_once_lose_no_lesson(oxigraph, tmp_path):
    processes = {}
    for robot, names in NAMES.items():
        script = tmp_path / f"{robot}.txt"
        script.write_text("".join(f"Eli, the object on the {PLACES[i % 3]} is called {name}.\n"
                                  for i, name in enumerate(names)))
        env = {**os.environ, "PYTHONPATH": str(ROOT), "ELI_DATA_DIR": str(tmp_path / f"data-{robot}")}
        processes[robot] = subprocess.Popen(
            [sys.executable, "-m", "eli_kg.cli", "chat", "--scene", "fig19", "--memory", oxigraph.setting,
             "--robot", robot, "--lifelog", str(tmp_path / f"lifelog-{robot}"), "--script", str(script), "--json"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=ROOT)
    for robot, process in processes.items():
        out, err = process.communicate(timeout=300)
        assert process.returncode == 0, err.decode()
        says = [json.loads(line)["say"] for line in out.decode().splitlines()]
        assert says == [f"Okay. This is {name}." for name in NAMES[robot]], robot
    from eli_kg.memory import Memory

    with Memory.open(oxigraph.setting, ontology=None) as memory:
        labels = sorted(str(row["label"]) for row in memory.query(LABELS).rows)
        assert labels == sorted(NAMES["room-a"] + NAMES["room-b"])
        assert int(memory.query(MODELS).rows[0]["n"]) == 12  # a look for each name, from both rooms


def test_each_robot_reads_its_own_scene_and_any_robots_by_its_full_name(oxigraph):
    from rdflib import Literal, URIRef

    from eli_kg.memory import GraphName, Memory
    from eli_kg.vocab import ELI

    with Memory.open(oxigraph.setting, robot="room-a") as room_a, Memory.open(oxigraph.setting, robot="room-b") as room_b:
        room_a.replace_graph(GraphName.SCENE, [(URIRef("urn:cup"), ELI.colorDescription, Literal("red"))])
        room_b.replace_graph(GraphName.SCENE, [(URIRef("urn:box"), ELI.colorDescription, Literal("blue"))])
        own = "SELECT ?o WHERE { GRAPH eligraph:scene { ?o eli:colorDescription ?c } }"
        assert room_a.query(own).rows == [{"o": URIRef("urn:cup")}]
        assert room_b.query(own).rows == [{"o": URIRef("urn:box")}]
        other = "SELECT ?o WHERE { GRAPH <https://w3id.org/eli-kg/graph/robot/room-a/scene> { ?o ?p ?c } }"
        assert room_b.query(other).rows == [{"o": URIRef("urn:cup")}]
        assert room_b.count(GraphName.SCENE) == 1 and room_b.count(GraphName.ONTOLOGY) == room_a.count(GraphName.ONTOLOGY)


def test_a_name_two_robots_see_differently_is_asked_about_once(oxigraph, tmp_path, monkeypatch):
    """Robot B knows its own Tums; robot A taught a different-looking Tums. B keeps both views,
    says so, and asks before acting on A's ("Is this the Tums?"); the person's yes settles it."""
    monkeypatch.setenv("ELI_ROBOT", "room-a")
    with chat_session("fig19", oxigraph.setting, tmp_path / "lifelog-a") as robot_a:
        assert robot_a.say("Eli, the object on the right is called Tums.").say == "Okay. This is Tums."
    monkeypatch.setenv("ELI_ROBOT", "room-b")
    with chat_session("fig14", oxigraph.setting, tmp_path / "lifelog-b") as robot_b:
        taught = robot_b.say("Eli, the object on the left is called Tums.")
        assert taught.say == "Okay. This is Tums. Another robot knows a Tums that looks different; I'll remember both."
    with chat_session(str(ROOM_B), oxigraph.setting, tmp_path / "lifelog-b") as robot_b:
        asked = robot_b.say("Eli, point at the Tums.")
        assert asked.say == "Is this the Tums?" and asked.decision == "ask:confirm_name"
        assert [(a.routine, a.truth) for a in asked.actions] == [("Point", "tums")]  # shows which
        yes = robot_b.say("Yes.")
        assert [(a.routine, a.truth, a.status) for a in yes.actions] == [("TablePoint", "tums", "done")]
    with chat_session(str(ROOM_B), oxigraph.setting, tmp_path / "lifelog-b") as robot_b:  # a restart
        again = robot_b.say("Eli, point at the Tums.")
        assert [(a.routine, a.truth, a.status) for a in again.actions] == [("TablePoint", "tums", "done")]
        assert again.decision != "ask:confirm_name"
