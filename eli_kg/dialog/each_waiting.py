"""The objects a step done to "each" has still to do when one of them made it ask a question
("point at each white thing" with a caution about bottles: "Shall I do it anyway?"). They are
kept with the step's utterance in the dialog graph, in order, as an rdf:List (eli:eachWaiting),
so that the answer settles that object and then the others are done (handlers/procedure.py)."""

from __future__ import annotations

from rdflib import URIRef
from rdflib.collection import Collection
from rdflib.namespace import RDF

from eli_kg.learning.versions import PROCTERMS
from eli_kg.memory import GraphName, Memory
from eli_kg.memory.backend import Triple


def keep(memory: Memory, step: URIRef, members: list[URIRef]) -> None:
    """`members` wait for the answer to the question `step` asked (none: only that object did)."""
    clear(memory, step)
    links = [URIRef(f"{step}/waiting/{n}") for n in range(1, len(members) + 1)]
    rows: list[Triple] = [(step, PROCTERMS.eachWaiting, links[0] if links else RDF.nil)]
    for link, after, member in zip(links, links[1:] + [RDF.nil], members):
        rows += [(link, RDF.first, member), (link, RDF.rest, after)]
    memory.add(GraphName.DIALOG, rows)


def waiting(memory: Memory, step: URIRef) -> list[URIRef] | None:
    """The objects still to do after the answer, in order; None when `step` is no step done to each."""
    graph = memory.graph(GraphName.DIALOG)
    head = graph.value(step, PROCTERMS.eachWaiting)
    if head is None:
        return None
    return [URIRef(str(member)) for member in Collection(graph, head)]


def clear(memory: Memory, step: URIRef) -> None:
    graph = memory.graph(GraphName.DIALOG)
    link = graph.value(step, PROCTERMS.eachWaiting)
    memory.remove(GraphName.DIALOG, (step, PROCTERMS.eachWaiting, None))
    while isinstance(link, URIRef) and link != RDF.nil:
        after = graph.value(link, RDF.rest)
        memory.remove(GraphName.DIALOG, (link, None, None))
        link = after
