"""Taught rules scoped to an owner or a kind class work over the agreed triples (COMMON.md):
`<word> eli:belongsTo <person>`, `<word> eli:itemKind <class>` up rdfs:subClassOf, written
here by SPARQL as the owners' and kinds' part of ELI writes them."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.clingo_runner import solve
from eli_kg.memory import Memory
from eli_kg.reasoning.facts import rule_constants
from eli_kg.reasoning.rulebook import RuleBook
from eli_kg.taught.facts import TaughtFacts
from eli_kg.taught.rule import Condition, RuleKind, TaughtRule
from eli_kg.taught.store import RuleStore
from eli_kg.vocab import DRUG_NS

ANNA = "https://w3id.org/eli-kg/person/anna"
WORDS = """PREFIX eli: <https://w3id.org/eli-kg/ns#> PREFIX skos: <http://www.w3.org/2004/02/skos/core#>
INSERT DATA { GRAPH <https://w3id.org/eli-kg/graph/lexicon> {
  <https://w3id.org/eli-kg/lexicon/word/mug> a eli:Word ; skos:prefLabel "mug" ; eli:belongsTo <%s> .
  <https://w3id.org/eli-kg/lexicon/word/excedrin> a eli:Word ; skos:prefLabel "Excedrin" ;
      eli:itemKind <%sAspirin> .
  <https://w3id.org/eli-kg/lexicon/word/tums> a eli:Word ; skos:prefLabel "Tums" } }""" % (ANNA, DRUG_NS)
TABLE = ['object(o1).', 'looks_like(o1,"mug").', 'image_x(o1,100).', 'dominant(o1,blue).',
         'object(o2).', 'looks_like(o2,"excedrin").', 'image_x(o2,200).', 'dominant(o2,white).',
         'object(o3).', 'looks_like(o3,"tums").', 'image_x(o3,300).', 'dominant(o3,yellow).']


def forbidden(memory: Memory, doing: str) -> set[str]:
    atoms = TaughtFacts(memory).atoms_for({doing})
    shown = solve(RuleBook().texts, "\n".join([*atoms, *TABLE, "#show forbidden/1."]), rule_constants()).shown
    return {str(s.arguments[0]) for s in shown if s.name == "forbidden"}


def test_owner_and_kind_scoped_rules_apply_to_what_belongs_to_her_and_to_every_kind_below():
    with Memory.open("memory:") as memory:
        memory.update(WORDS)
        store = RuleStore(memory)
        store.add(TaughtRule(RuleKind.FORBID, Condition((("owner", ANNA),)), action="hand_grab"), None, None)
        store.add(TaughtRule(RuleKind.FORBID, Condition((("kind", DRUG_NS + "NSAID"),)), action="hand_give"), None, None)
        assert forbidden(memory, "hand_give") == {"o1", "o2"}  # her mug (touching covers giving), an NSAID
        assert forbidden(memory, "hand_grab") == {"o1"}  # grabbing the Excedrin is not giving it
        assert forbidden(memory, "hand_indicate") == set()
        store.add(TaughtRule(RuleKind.PERMIT, Condition((("owner", ANNA),)), action="hand_grab"), None, None)
        assert forbidden(memory, "hand_give") == {"o2"}  # the later permission lifts the earlier rule
        assert all(isinstance(r.iri, URIRef) for r in store.rules())


def test_a_name_said_as_a_kind_covers_the_names_of_that_kind():
    with Memory.open("memory:") as memory:
        memory.update(WORDS)
        RuleStore(memory).add(TaughtRule(RuleKind.FORBID, Condition((("name", "aspirin"),)), action="hand_give"),
                              None, None)
        assert forbidden(memory, "hand_give") == {"o2"}
