"""Every lesson as an eli:Lesson (ontology/knowledge.ttl): what it added and removed, so it can be undone.

The agent records, around each turn that learns something (a name, a look, a kind, a fact, a
verb, a correction, a forgetting), the triples the turn wrote to the shared learning graphs
(`Memory.recording`), and keeps them here with PROV-O provenance: the utterance that taught it
(prov:wasGeneratedBy), when (prov:generatedAtTime), and what ELI said it changed. "That's wrong"
undoes the latest lesson not yet undone: its added triples go, its removed ones come back, and
the lesson is marked undone (prov:invalidatedAtTime, prov:wasInvalidatedBy the utterance).
Triples are kept as N-Triples text, blank nodes as the store names them, so a procedure's
steps (rdf:Lists) are undone exactly, across restarts and export/import too.
"""

from __future__ import annotations

import uuid
from collections.abc import Sequence
from dataclasses import dataclass

import pyoxigraph as ox
from rdflib import BNode, Literal, URIRef
from rdflib.namespace import PROV, RDF

from eli_kg.decisions import DecisionCode
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.backend import Triple
from eli_kg.memory.core import Written
from eli_kg.memory.query_files import read_query
from eli_kg.memory.terms import from_ox, to_ox, to_ox_predicate, to_ox_subject
from eli_kg.learning.knowledge_vocab import KNOW

LESSON_NS = "https://w3id.org/eli-kg/lesson/"
LEARNING_GRAPHS = (GraphName.LEXICON, GraphName.MODELS, GraphName.PROCEDURES)  # what a lesson may change
_LAST = read_query(__file__, "last_lesson")
_CHANGES = read_query(__file__, "lesson_changes")
_COUNT = read_query(__file__, "lesson_count")


@dataclass(frozen=True)
class Lesson:
    """One recorded lesson: its IRI, its kind (the turn's decision) and what ELI said."""

    iri: URIRef
    kind: str
    said: str


@dataclass(frozen=True)
class Change:
    """What one lesson did to one graph, net: triples added and triples removed."""

    graph: GraphName
    added: tuple[Triple, ...]
    removed: tuple[Triple, ...]


def net_changes(writes: Sequence[Written]) -> tuple[Change, ...]:
    """The writes of one turn, per learning graph, net of what was added and then taken out again."""
    changes: list[Change] = []
    for graph in LEARNING_GRAPHS:
        added: dict[Triple, None] = {}
        removed: dict[Triple, None] = {}
        for write in writes:
            if write.graph != graph.iri:
                continue
            for triple in write.triples:
                if write.added:
                    if triple in removed:
                        del removed[triple]
                    else:
                        added[triple] = None
                elif triple in added:
                    del added[triple]
                else:
                    removed[triple] = None
        if added or removed:
            changes.append(Change(graph, tuple(added), tuple(removed)))
    return tuple(changes)


def is_lesson(decision: str) -> bool:
    """Whether a turn that ended in `decision` taught something (opening a verb lesson is not yet one)."""
    return decision.startswith("learn:") and decision != DecisionCode.LEARN_OPEN


class Lessons:
    """Records lessons and undoes them, through memory (the only state)."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def record(self, kind: str, utterance: URIRef, at: Literal, said: str,
               changes: Sequence[Change]) -> Lesson | None:
        """Keep one lesson (None when it changed nothing)."""
        if not changes:
            return None
        rows = self.memory.query(_COUNT).rows
        order = int(rows[0]["n"]) + 1 if rows and rows[0].get("n") is not None else 1
        iri = URIRef(LESSON_NS + uuid.uuid4().hex[:12])
        triples: list[Triple] = [
            (iri, RDF.type, KNOW.Lesson), (iri, KNOW.lessonKind, Literal(kind)), (iri, KNOW.said, Literal(said)),
            (iri, PROV.wasGeneratedBy, utterance), (iri, PROV.generatedAtTime, at),
            (iri, KNOW.lessonOrder, Literal(order)),
        ]
        for change in changes:
            for prop, part in ((KNOW.added, change.added), (KNOW.removed, change.removed)):
                if part:
                    node = URIRef(f"{iri}/{'added' if prop == KNOW.added else 'removed'}/{change.graph.value}")
                    triples += [(iri, prop, node), (node, RDF.type, KNOW.TripleSet),
                                (node, KNOW.inGraph, change.graph.iri), (node, KNOW.triples, Literal(ntriples(part)))]
        self.memory.add(GraphName.LEXICON, triples)
        return Lesson(iri, kind, said)

    def last(self) -> Lesson | None:
        """The latest lesson not undone."""
        rows = self.memory.query(_LAST).rows
        if not rows:
            return None
        return Lesson(as_iri(rows[0]["lesson"]), str(rows[0]["kind"]), str(rows[0]["said"]))

    def undo(self, lesson: Lesson, utterance: URIRef, at: Literal) -> None:
        """Take back what `lesson` added, put back what it removed, and mark it undone."""
        for row in self.memory.query(_CHANGES, {"lesson": lesson.iri}).rows:
            graph = GraphName.parse(str(row["graph"]))
            triples = parse_ntriples(str(row["triples"]))
            if str(row["direction"]) == "added":
                for triple in triples:
                    self.memory.remove(graph, triple)
            else:
                self.memory.add(graph, triples)
        self.memory.add(GraphName.LEXICON, [(lesson.iri, PROV.invalidatedAtTime, at),
                                            (lesson.iri, PROV.wasInvalidatedBy, utterance)])


def ntriples(triples: Sequence[Triple]) -> str:
    """Triples as N-Triples text, one per line."""
    return "\n".join(f"{ox.Triple(to_ox_subject(s), to_ox_predicate(p), to_ox(o))} ." for s, p, o in triples)


def parse_ntriples(text: str) -> list[Triple]:
    """N-Triples text back to triples, keeping blank node labels (they name the store's nodes)."""
    out: list[Triple] = []
    for quad in ox.parse(text.encode("utf-8"), format=ox.RdfFormat.N_TRIPLES):
        subject, predicate, obj = from_ox(quad.subject), from_ox(quad.predicate), from_ox(quad.object)
        assert isinstance(subject, (URIRef, BNode)) and isinstance(predicate, URIRef)
        out.append((subject, predicate, obj))
    return out
