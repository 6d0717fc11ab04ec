"""Facts told by talk (issue 21): whose a thing is, who a person is, what a thing is for, what
kind a named item is; used in reference and questions, kept across a restart, in SPARQL and
through export/import. Judged by the physics (what the arm grabbed or the hand was given) and
by the replies."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from hypothesis import given, settings, strategies as st
from rdflib import Graph, URIRef
from rdflib.namespace import RDFS

from actuation.scene import load_scene
from eli_kg import cli
from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.interpret import RequestKind, request_from_slots
from eli_kg.language import Grammar, Parser
from eli_kg.learning.knowledge_vocab import KNOW
from eli_kg.memory import Memory
from eli_kg.paths import GRAMMAR_DIR, ONTOLOGY_DIR, SCENES_DIR
from eli_kg.supervisor.local import open_supervisor

SCENE = Path(__file__).parent / "data" / "scenes" / "knowledge_table.toml"


@contextmanager
def robot(store: Path | str, lifelog: Path) -> Iterator[Session]:
    """A session on the knowledge table over `store` (a folder: a restart is a new one on it)."""
    with Memory.open(str(store)) as memory:
        session = Session.open(load_scene(SCENE, SCENES_DIR), memory, FixedClock(), open_supervisor(None, lifelog))
        try:
            yield session
        finally:
            session.close()


def grabbed(record) -> list[str]:
    """What the physics says the arm grabbed this turn (scene-file ids)."""
    return [a.truth for a in record.actions if a.routine == "GrabCycle" and a.status == "done"]


def test_owners_and_people_survive_a_restart_and_pick_the_object(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, the blue cup is Anna's.").say == "Okay. It's Anna's."
        assert eli.say("Eli, the green cup is mine.").say == "Okay. It's yours."
        anna = eli.say("Eli, Anna is my daughter.")
        assert (anna.decision, anna.say) == ("learn:person", "Okay. Anna is your daughter.")
        assert not any(w.label == "Anna's" for w in eli.agent.lexicon.names)  # a possessive is no name
    with robot(store, lifelog) as eli:  # a restart: the facts are in memory
        assert grabbed(eli.say("Eli, grab Anna's cup.")) == ["blue_cup"]
        assert eli.say("Eli, whose cup is it?").say == "It's Anna's."
        assert eli.say("Eli, who is Anna?").say == "Anna is your daughter."
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab my cup.")) == ["green_mug"]
        assert eli.say("Eli, whose cup is this?").say == "It's yours."


def test_a_kind_told_of_a_name_is_used_to_find_and_hand_over(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        eli.point_at("tylenol")
        assert eli.say("Eli, this is Tylenol.").decision == "learn:noun"
        told = eli.say("Eli, remember that the Tylenol is a pain reliever.")
        assert (told.decision, told.say) == ("learn:kind", "Okay. Tylenol is a kind of pain reliever.")
        assert eli.say("Eli, Advil is a kind of ibuprofen.").decision == "learn:kind"
    with robot(store, lifelog) as eli:
        before = eli.robot.world.hand.handoffs_done
        given_over = eli.say("Eli, give me a pain reliever.")
        assert [a.truth for a in given_over.actions if a.routine == "HandOff"] == ["tylenol"]
        assert eli.robot.world.hand.handoffs_done == before + 1  # the hand really took it
        assert eli.say("Eli, what is Advil?").say == "Advil is a kind of ibuprofen."


def test_remember_that_stores_a_fact_and_never_opens_a_verb_lesson(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        told = eli.say("Eli, remember that the red pills are for the morning.")
        assert (told.decision, told.say) == ("learn:purpose", "Okay. That's for the morning.")
        assert told.actions == ()
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, what are the red pills for?").say == "For the morning."
        assert eli.say("Eli, what is the green cup for?").say == "I don't know what it's for."


def test_misreadings_are_not_namings(tmp_path):
    with robot("memory:", tmp_path / "lifelog") as eli:
        for sentence in ("Eli, this is it.", "Eli, this is 5.", "Eli, the blue cup is mine."):
            record = eli.say(sentence)
            assert record.decision != "learn:noun", sentence
        assert eli.agent.lexicon.names == () or all(w.label not in ("it", "5", "mine") for w in eli.agent.lexicon.names)
        assert eli.say("Eli, Anna is my daughter.").decision == "learn:person"  # not "which object?"


def test_facts_are_queryable_and_round_trip_through_eli_memory(tmp_path, capsys):
    store, copy, lifelog = tmp_path / "memory", tmp_path / "copy", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        eli.say("Eli, the blue cup is Anna's.")
        eli.say("Eli, Anna is my daughter.")
    query = ("SELECT ?name ?kin WHERE { GRAPH eligraph:lexicon { ?thing eli:belongsTo ?p . "
             "?p a eli:Person ; rdfs:label ?name ; eli:kinship ?kin } }")
    with Memory.open(str(store)) as memory:
        rows = [(str(r["name"]), str(r["kin"])) for r in memory.query(query).rows]
    assert rows == [("Anna", "daughter")]
    assert cli.main(["memory", "--memory", str(store), "export", str(tmp_path / "backup.trig")]) == 0
    assert cli.main(["memory", "--memory", str(copy), "import", str(tmp_path / "backup.trig")]) == 0
    capsys.readouterr()
    with Memory.open(str(copy)) as memory:
        assert [(str(r["name"]), str(r["kin"])) for r in memory.query(query).rows] == rows
    with robot(copy, lifelog) as eli:  # the restored store serves the robot: facts and lessons
        assert grabbed(eli.say("Eli, grab Anna's cup.")) == ["blue_cup"]
        assert eli.say("Eli, that's wrong.").decision == "undone"  # the last lesson: who Anna is
        assert eli.say("Eli, who is Anna?").say == "I don't know who Anna is."
        assert eli.say("Eli, whose cup is it?").say == "It's Anna's."


def test_every_knowledge_term_is_documented_and_mirrored():
    graph = Graph().parse(ONTOLOGY_DIR / "knowledge.ttl", format="turtle")
    defined = {s for s in graph.subjects(RDFS.comment, None) if isinstance(s, URIRef) and s.startswith(str(KNOW._NS))}
    mirrored = {URIRef(str(KNOW._NS) + name) for name in KNOW.__annotations__}
    assert defined == mirrored
    for term in defined:
        assert graph.value(term, RDFS.label) is not None and len(str(graph.value(term, RDFS.comment))) > 20


_PARSER = Parser(Grammar.load(GRAMMAR_DIR))
_NAMES = st.text(alphabet="bcdfghjklmnpqrstvwxz", min_size=3, max_size=8).map(lambda s: "Zy" + s)
_KIN = st.sampled_from(["daughter", "son", "nurse", "neighbour", "granddaughter"])
_COLORS = st.sampled_from(["blue", "green", "red", "white", "yellow"])


@settings(max_examples=40, deadline=None)
@given(name=_NAMES, kin=_KIN, color=_COLORS)
def test_told_facts_parse_to_what_was_said(name, kin, color):
    person = request_from_slots(_PARSER.parse(f"Eli, {name} is my {kin}").meaning)
    assert (person.kind, person.person, person.kinship) == (RequestKind.TELL, name, kin)
    owned = request_from_slots(_PARSER.parse(f"Eli, the {color} cup is {name}'s").meaning)
    assert (owned.kind, owned.owner, owned.noun_phrase.color) == (RequestKind.TELL, name, color)
    wanted = request_from_slots(_PARSER.parse(f"Eli, grab {name}'s {color} cup").meaning)
    assert (wanted.kind, wanted.noun_phrase.owner, wanted.noun_phrase.color) == (RequestKind.COMMAND, name, color)
    assert request_from_slots(_PARSER.parse(f"Eli, remember that {name} is my {kin}").meaning).remembered
    # an unknown noun is dictated too: the possessive is still the owner, the noun what it is
    unknown = request_from_slots(_PARSER.parse(f"Eli, the {color} mug is {name}'s").meaning)
    assert (unknown.kind, unknown.owner, unknown.noun_phrase.color, unknown.noun_phrase.dictated) == \
        (RequestKind.TELL, name, color, "mug")
    named = request_from_slots(_PARSER.parse(f"Eli, the {color} mug is {name}").meaning)
    assert (named.kind, named.asserted_name) == (RequestKind.FACT, name)  # the name, not the noun


def test_a_condition_on_a_name_parses_with_its_object_word():
    condition = request_from_slots(_PARSER.parse("Eli, a juice box has to be orange").meaning)
    assert (condition.kind, condition.amend, condition.asserted_name, condition.noun_phrase.color) == \
        (RequestKind.AMEND, "condition", "juice", "orange")


def test_a_rule_about_a_persons_things_holds_for_hers_only_across_a_restart(tmp_path):
    """'Never touch Anna's cup' forbids her cup, not every cup ('you may grab Anna's cup' lifts it)."""
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, the blue cup is Anna's.").decision == "learn:owner"
        assert eli.say("Eli, never touch Anna's cup.").decision == "learn:rule"
    with robot(store, lifelog) as eli:
        refused = eli.say("Eli, grab Anna's cup.")
        assert refused.decision == "refuse:taught" and grabbed(refused) == [] and not refused.actions
        assert refused.say == "You told me never to touch Anna's cup."  # the rule's own words, not its shape
        assert eli.say("Eli, why not?").say == "Because you told me never to touch Anna's cup."
        assert grabbed(eli.say("Eli, grab the green cup.")) == ["green_mug"]  # not hers: allowed
        assert eli.say("Eli, you may grab Anna's cup.").decision == "forget:rule"
        assert grabbed(eli.say("Eli, grab Anna's cup.")) == ["blue_cup"]


def test_a_rule_about_my_things_is_said_back_with_its_colour_and_noun_after_a_restart(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, the green cup is mine.").decision == "learn:owner"
        assert eli.say("Eli, never give me my green cup.").decision == "learn:rule"
    with robot(store, lifelog) as eli:
        refused = eli.say("Eli, give me my cup.")
        assert refused.say == "You told me never to give you your green cup." and not refused.actions


def test_an_owner_told_of_an_unknown_noun_picks_the_object_by_its_colour_and_learns_the_noun(tmp_path):
    """'the green mug is Anna's' with 'mug' never taught: the green one is hers, and is a mug from now on."""
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        told = eli.say("Eli, the green mug is Anna's.")
        assert (told.decision, told.say) == ("learn:owner", "Okay. It's Anna's.")
        assert [w.label for w in eli.agent.lexicon.names] == ["mug"]  # a learned name, not a grammar word
        assert "mug" not in eli.agent.reserved
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab Anna's mug.")) == ["green_mug"]
        assert eli.say("Eli, whose mug is it?").say == "It's Anna's."
        assert eli.say("Eli, whose cup is the blue cup?").say == "I don't know whose it is."
