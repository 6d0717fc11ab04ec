"""Why a turn ended as it did, as handlers know it (Because), and as PROV-O in the dialog graph.

The agent writes one taught:DecisionRecord per turn (prov:wasDerivedFrom the utterance): the
decision code, what was asked for, the object chosen as it was seen, how many fitted, the
clingo atoms it was read from, the taught rules that fired and the supervisor's verdict.
"Why?" is answered from these records alone (taught/why.py), so it survives a restart.
"""

from __future__ import annotations

from dataclasses import dataclass

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF
from rdflib.term import Node

from eli_kg.memory import GraphName, Memory
from eli_kg.supervisor.protocol import Verdict
from eli_kg.learning.taught_vocab import DECISION_NS, RULE_NS, TAUGHT
from eli_kg.vocab import DIALOG_STATE_IRI

_LAST_TURN = """PREFIX taught: <https://w3id.org/eli-kg/taught#>
SELECT ?last WHERE { GRAPH <https://w3id.org/eli-kg/graph/dialog> {
  <https://w3id.org/eli-kg/dialog/state> taught:latestDecision ?d . ?d taught:turnNumber ?last } }"""


@dataclass(frozen=True)
class Because:
    """What a decision rested on; every part optional (a handler fills in what it knows)."""

    asked: str | None = None  # what was asked for, said back: "the smallest thing"
    target: URIRef | None = None
    seen_as: str | None = None  # the target in words as seen: "the red box"
    candidates: int | None = None
    fired: tuple[str, ...] = ()  # clingo ids of taught rules that applied (r_...)
    atoms: tuple[str, ...] = ()  # rule atoms the decision was read from
    matched: tuple[str, ...] = ()  # percept facts of the target that the request asked about
    verdict: Verdict | None = None


def rule_iri(rule_id: str) -> URIRef:
    """A taught rule's IRI from its clingo id (r_ + the IRI's id)."""
    return URIRef(RULE_NS + rule_id.removeprefix("r_"))


def decision_record(memory: Memory, utterance: URIRef, kind: str, decision: str, said: str,
                    at: Literal, because: Because | None) -> list[tuple[Node, Node, Node]]:
    rows = memory.query(_LAST_TURN).rows
    last = rows[0].get("last") if rows else None
    number = int(str(last)) + 1 if last is not None else 1
    record = URIRef(DECISION_NS + str(utterance).rstrip("/").rsplit("/", 1)[-1])
    triples: list[tuple[Node, Node, Node]] = [
        (record, RDF.type, TAUGHT.DecisionRecord), (record, PROV.wasDerivedFrom, utterance),
        (record, PROV.generatedAtTime, at), (record, TAUGHT.decided, Literal(decision)),
        (record, TAUGHT.said, Literal(said)), (record, TAUGHT.turnNumber, Literal(number)),
        (record, TAUGHT.requestKind, Literal(kind)),
    ]
    if because is None:
        return triples
    for prop, value in ((TAUGHT.asked, because.asked), (TAUGHT.choseSeenAs, because.seen_as)):
        if value:
            triples.append((record, prop, Literal(value)))
    if because.target is not None:
        triples.append((record, TAUGHT.chose, because.target))
    if because.candidates is not None:
        triples.append((record, TAUGHT.candidates, Literal(because.candidates)))
    triples += [(record, TAUGHT.firedRule, rule_iri(r)) for r in because.fired]
    triples += [(record, TAUGHT.ruleAtom, Literal(a)) for a in because.atoms]
    triples += [(record, TAUGHT.matched, Literal(m)) for m in because.matched]
    verdict = because.verdict
    if verdict is not None:
        triples.append((record, TAUGHT.verdict, Literal(verdict.kind)))
        if verdict.reason:
            triples.append((record, TAUGHT.verdictReason, Literal(verdict.reason)))
        if verdict.drug:
            triples.append((record, TAUGHT.verdictDrug, Literal(verdict.drug)))
    return triples


def record_turn(memory: Memory, utterance: URIRef, kind: str, decision: str, said: str, at: Literal,
                because: Because | None) -> None:
    """Write the turn's record, and point the dialog state at it (so numbering it reads one triple)."""
    triples = decision_record(memory, utterance, kind, decision, said, at, because)
    memory.remove(GraphName.DIALOG, (DIALOG_STATE_IRI, TAUGHT.latestDecision, None))
    memory.add(GraphName.DIALOG, [*triples, (DIALOG_STATE_IRI, TAUGHT.latestDecision, triples[0][0])])
