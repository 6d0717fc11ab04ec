"""Facts for the rules come out of memory by SPARQL: the scene, names, gestures, requests."""

from __future__ import annotations

from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from eli_kg.interpret import request_from_slots, utterance_triples
from eli_kg.learning.nouns import Nouns
from eli_kg.memory import GraphName
from eli_kg.reasoning.facts import FactBuilder, RuleLimits, name_term, term
from eli_kg.scene_bridge import SceneBridge
from conftest import detected, percept

AT = Literal("2026-01-01T09:00:00Z", datatype=XSD.dateTime)
LIMITS = RuleLimits(grip_mm=68, reach_mm=800, base_xy=(0.0, 0.6))


def test_scene_facts_carry_position_size_and_colour_shares(memory):
    scene = SceneBridge(memory).publish(percept(detected(0, 100, (-0.1, 0.0), {"white": 0.85, "red": 0.15}),
                                                detected(1, 300, (0.1, 0.0), {"blue": 1.0})), [], AT)
    facts = FactBuilder(memory, LIMITS).build(None, ("unique",))
    assert len(scene.objects) == 2
    assert "share(o1,red,15)." in facts.atoms or "share(o2,red,15)." in facts.atoms
    assert sum(a.startswith("object(") for a in facts.atoms) == 2
    assert any(a.startswith("distance_mm(") for a in facts.atoms)


def test_only_objects_that_look_like_a_model_get_its_name(memory):
    nouns = Nouns(memory)
    tylenol = detected(0, 100, (-0.1, 0.0), {"white": 0.8, "red": 0.2})
    nouns.teach_name("Tylenol", tylenol.features, AT)
    SceneBridge(memory).publish(percept(tylenol, detected(1, 300, (0.1, 0.0), {"blue": 1.0}, size=9.0)),
                                nouns.models(), AT)
    facts = FactBuilder(memory, LIMITS).build(None, ("unique",))
    assert [a for a in facts.atoms if a.startswith("looks_like")] == ['looks_like(o1,"tylenol").']


def test_the_request_pattern_is_read_from_the_utterance_triples(memory):
    utterance = URIRef("urn:utterance:1")
    slots = {"CMD": "hand_grab", "COLOR": "white", "POSITION": "left", "PRON": "it"}
    memory.add(GraphName.DIALOG, utterance_triples(utterance, "Eli, grab it.", "Eli, grab it.", slots,
                                                   request_from_slots(slots), AT))
    atoms = FactBuilder(memory, LIMITS).request_atoms(utterance)
    assert sorted(atoms) == ["want(color,white).", "want(position,left).", "want(pronoun)."]


def test_hostile_names_become_quoted_strings_never_rule_text():
    assert name_term('x). object(evil') == '"x). object(evil"'
    assert name_term('say "hi" \\ bye') == '"say \\"hi\\" \\\\ bye"'
    assert term("left") == "left"
    assert term("not a constant") == '"not a constant"'


def test_a_tracked_object_keeps_its_iri_across_looks(memory):
    bridge = SceneBridge(memory)
    first = bridge.publish(percept(detected(0, 100, (-0.1, 0.0), {"blue": 1.0})), [], AT)
    again = bridge.publish(percept(detected(0, 101, (-0.095, 0.004), {"blue": 1.0})), [], AT)
    assert set(first.objects) == set(again.objects) and not again.rearranged
    moved = bridge.publish(percept(detected(0, 200, (0.05, 0.0), {"blue": 1.0})), [], AT)
    assert set(moved.objects) != set(again.objects) and moved.rearranged
