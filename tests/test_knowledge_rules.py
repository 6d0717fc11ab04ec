"""Rules taught by talk (issue 21 item 2): prohibitions, permissions, general rules, scoped to
a name, a kind, a colour and a taught quality; kept across a restart, judged by the physics
(what was or was not handed over or grabbed) and by what the robot says."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

from rdflib import Graph
from rdflib.namespace import RDFS

from eli_kg.memory import Memory
from eli_kg.taught.store import RuleStore
from eli_kg.learning.taught_vocab import TAUGHT, TAUGHT_NS
from tests.conftest import chat_session

ROOT = Path(__file__).resolve().parent.parent


def still_there(session, object_id: str, start) -> bool:
    world = session.robot.world
    end = world.pose(object_id)
    return math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.object_in_gripper() is None


def test_a_prohibition_survives_a_restart_refuses_and_never_gets_round_the_supervisor(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object on the left is called aspirin.").say == "Okay. This is aspirin."
        assert session.say("Eli, never give me the aspirin.").say == "All right, I'll remember that."
    with chat_session("fig19", store, lifelog_dir) as session:  # a restart: the rule is in memory
        start = session.robot.world.pose("aspirin")
        refused = session.say("Eli, give me the aspirin.")
        assert refused.say == "You told me never to give you the aspirin."
        assert refused.decision == "refuse:taught" and refused.actions == ()
        assert still_there(session, "aspirin", start)
        lifted = session.say("Eli, you may give me the aspirin again.")
        assert lifted.say == "All right, I may give you the aspirin again."
        assert RuleStore(session.memory).rules() == []
        # the permission lifts only the taught rule: the supervisor still vets the hand-over
        vetoed = session.say("Eli, give me the aspirin.")
        assert vetoed.decision == "veto:intolerant" and still_there(session, "aspirin", start)


def test_a_kind_scoped_prohibition_covers_what_was_said_to_be_that_kind(tmp_path, lifelog_dir):
    with chat_session("fig19", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Excedrin.").say == "Okay. This is Excedrin."
        assert session.say("Eli, Excedrin is a kind of aspirin.").decision == "learn:kind"
        assert session.say("Eli, never give me aspirin.").decision == "learn:rule"
        start = session.robot.world.pose("tums")
        refused = session.say("Eli, give me the Excedrin.")
        assert refused.say == "You told me never to give you the aspirin."
        assert still_there(session, "tums", start)
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        given = session.say("Eli, give me the Tylenol.")  # not a kind of aspirin: handed over
        assert [a.status for a in given.actions] == ["done"] and given.decision == "act"


def test_a_general_rule_gives_a_quality_a_prohibition_is_about_and_a_conflict_is_asked(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, if something is yellow, it is fragile.").decision == "learn:rule"
        assert session.say("Eli, don't ever touch the fragile things.").decision == "learn:rule"
        start = session.robot.world.pose("tums")
        refused = session.say("Eli, grab the yellow thing.")
        assert refused.say == "You told me never to touch the fragile things."
        assert still_there(session, "tums", start)
        assert session.say("Eli, why not?").say == \
            "Because you told me never to touch the fragile things, and that the yellow things are fragile."
        grabbed = session.say("Eli, grab the object on the left.")  # white, not fragile
        assert grabbed.decision == "act" and [a.status for a in grabbed.actions] == ["done"]
        asked = session.say("Eli, you may grab the yellow bottle.")
        assert asked.decision == "ask:rule_conflict"
        assert asked.say == "But you told me never to touch the fragile things. Shall I go by what you just said?"
        assert session.say("no").say == "All right, I'll keep to what you told me before."
        assert session.say("Eli, grab the yellow thing.").decision == "refuse:taught"
        assert session.say("Eli, you may grab the yellow bottle.").decision == "ask:rule_conflict"
        assert session.say("yes").say == "All right, I'll go by what you just said."
    with chat_session("fig19", store, lifelog_dir) as session:
        grabbed = session.say("Eli, grab the yellow thing.")  # the exception holds after a restart
        assert grabbed.decision == "act" and [a.status for a in grabbed.actions] == ["done"]
        rules = RuleStore(session.memory).rules()
        assert [r.kind.value for r in rules] == ["property", "forbid", "permit"]
        assert rules[2].exception_to == rules[1].iri


def test_a_graded_general_rule_keeps_its_weight_and_sometimes_is_not_enough(tmp_path, lifelog_dir):
    with chat_session("fig19", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, bottles are sometimes fragile.").decision == "learn:rule"
        assert session.say("Eli, don't touch the fragile things.").decision == "learn:rule"
        assert session.say("Eli, grab the yellow thing.").decision == "act"  # "sometimes": not held to be so
        session.say("Eli, forget that rule")
        assert session.say("Eli, bottles are usually fragile.").decision == "learn:rule"
        weights = sorted(r.weight for r in RuleStore(session.memory).rules())
        assert weights == [30, 80]


def test_eli_rules_prints_clingo_text_and_the_sentence_and_sparql_can_remove_one(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        session.say("Eli, the object on the left is called aspirin.")
        session.say("Eli, never give me the aspirin.")
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    shown = subprocess.run([sys.executable, "-m", "eli_kg.cli", "rules", "--memory", store], capture_output=True,
                           text=True, env=env, timeout=120)
    assert shown.returncode == 0, shown.stderr
    assert "#   said: Eli, never give me the aspirin." in shown.stdout
    assert ',forbid,hand_give,100,1).' in shown.stdout and 'has(O,name,"aspirin")' in shown.stdout
    with Memory.open(store) as memory:
        memory.update("PREFIX taught: <" + TAUGHT_NS + "> DELETE { GRAPH ?g { ?c ?p ?o } } WHERE { GRAPH ?g { "
                      "?r a taught:Prohibition ; taught:condition ?c . ?c ?p ?o } }")
        memory.update("PREFIX taught: <" + TAUGHT_NS + "> DELETE { GRAPH ?g { ?r ?p ?o } } WHERE { GRAPH ?g { "
                      "?r a taught:Prohibition ; ?p ?o } }")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, give me the aspirin.").decision == "veto:intolerant"  # no taught rule now


def test_the_vocabulary_and_its_turtle_file_agree_and_every_term_is_commented():
    graph = Graph().parse(ROOT / "ontology" / "taught_rules.ttl")
    in_file = {s for s in graph.subjects() if str(s).startswith(TAUGHT_NS)}
    in_python = {TAUGHT[name] for name in TAUGHT.__annotations__}
    assert in_file == in_python
    assert all(len(str(graph.value(term, RDFS.comment) or "")) > 10 for term in in_file)


def test_a_learned_verb_that_hands_over_is_held_to_a_taught_prohibition_too(tmp_path, lifelog_dir):
    with chat_session("fig19", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        assert session.say("Eli, the object on the right is called Tums.").decision == "learn:noun"
        session.say("Eli, let me show you how to serve something.")
        assert session.say("Eli, give me the Tylenol.").say == "Here you go Thanks."
        assert session.say("Eli, that is how you serve something.").decision == "learn:verb"
        assert session.say("Eli, never give me the Tums.").decision == "learn:rule"
        start = session.robot.world.pose("tums")
        served = session.say("Eli, serve the Tums.")
        assert served.say == "You told me never to give you the Tums."
        assert served.decision == "refuse:taught" and still_there(session, "tums", start)
        assert session.say("Eli, why not?").say == "Because you told me never to give you the Tums."


def test_a_graded_prohibition_asks_first_and_yes_does_it_that_once(tmp_path, lifelog_dir):
    with chat_session("fig19", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Tums.").decision == "learn:noun"
        assert session.say("Eli, usually don't give me the Tums.").decision == "learn:rule"
        start = session.robot.world.pose("tums")
        asked = session.say("Eli, give me the Tums.")
        assert asked.say == "You told me usually not to give you the Tums. Shall I do it anyway?"
        assert asked.actions == () and still_there(session, "tums", start)
        assert session.say("Eli, why did you ask?").say == "Because you told me usually not to give you the Tums."
        given = session.say("yes")
        assert given.decision == "act" and [a.routine for a in given.actions] == ["HandOff"]
        assert [a.status for a in given.actions] == ["done"]
