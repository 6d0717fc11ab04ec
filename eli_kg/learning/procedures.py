"""Learned verbs as ordered rdf:Lists of steps in the procedures graph (Fig. 21).

While a verb is being taught its draft lives in memory too, step by step, so a crash in
the middle of teaching loses nothing the robot had already acknowledged. A verb taught
again keeps its IRI and gets the new steps in place, so the verbs that call it (a step's
`eli:callsProcedure`) do the new way; a step also keeps the called verb's spelling, so a
call whose procedure is gone can be named ("I no longer know how to dance.").
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass, replace

from rdflib import BNode, Graph, Literal, URIRef
from rdflib.collection import Collection
from rdflib.namespace import PROV, RDF, XSD
from rdflib.term import Node

from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.backend import Triple
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import ELI, ELI_NS, PROCEDURE_NS

SAYS = URIRef(ELI_NS + "says")  # ontology/procedures.ttl: the words a step says



@dataclass(frozen=True)
class Step:
    """One step: a built-in routine with numbers, or a call of another learned verb."""

    routine: str | None
    numbers: tuple[float, ...] = ()
    binds_argument: bool = False  # the procedure's object argument is this step's target
    calls: URIRef | None = None  # another procedure (a learned verb used as a step)
    calls_verb: str | None = None  # that procedure's verb as spelled when the step was recorded
    says: str | None = None  # a step that says these words ("add: say done at the end")


@dataclass(frozen=True)
class Procedure:
    iri: URIRef
    verb: str | None  # None while a draft opened without a verb ("do something")
    arity: int
    steps: tuple[Step, ...]
    draft: bool
    argument: URIRef | None = None  # draft only: the scene object the argument stood for


@dataclass(frozen=True)
class MissingCall:
    """A step of `caller` calls a procedure that is no longer in memory (`callee`: its verb, if known)."""

    caller: str
    callee: str | None


_BY_VERB = read_query(__file__, "procedure_by_verb")
_CALLERS = read_query(__file__, "procedure_callers")


class ProcedureStore:
    """Reads and writes procedures in memory; the memory is the only state."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def open_draft(self, verb: str | None, arity: int, argument: URIRef | None, at: Literal) -> URIRef:
        iri = URIRef(PROCEDURE_NS + uuid.uuid4().hex[:12])
        triples = [(iri, RDF.type, ELI.Procedure), (iri, ELI.draft, Literal(True)),
                   (iri, ELI.arity, Literal(arity)), (iri, PROV.generatedAtTime, at), (iri, ELI.steps, RDF.nil)]
        if verb:
            triples.append((iri, ELI.verbText, Literal(verb)))
        if argument is not None:
            triples.append((iri, ELI.argumentObject, argument))
        self.memory.add(GraphName.PROCEDURES, triples)
        return iri

    def read(self, iri: URIRef) -> Procedure:
        graph: Graph = self.memory.graph(GraphName.PROCEDURES)
        head = graph.value(iri, ELI.steps)
        steps: list[Step] = []
        if head is not None and head != RDF.nil:
            for node in Collection(graph, head):
                numbers_head = graph.value(node, ELI.numbers)
                numbers = tuple(float(_literal(n)) for n in Collection(graph, numbers_head)) if numbers_head not in (None, RDF.nil) else ()
                routine = graph.value(node, ELI.routine)
                binds = graph.value(node, ELI.bindsArgument)
                called = graph.value(node, ELI.verbText)
                calls = graph.value(node, ELI.callsProcedure)
                says = graph.value(node, SAYS)
                steps.append(Step(str(routine) if routine is not None else None, numbers,
                                  bool(_literal(binds).toPython()) if binds is not None else False,
                                  as_iri(calls) if calls is not None else None,
                                  str(called) if called is not None else None,
                                  str(says) if says is not None else None))
        verb = graph.value(iri, ELI.verbText)
        draft = graph.value(iri, ELI.draft)
        arity = graph.value(iri, ELI.arity)
        argument = graph.value(iri, ELI.argumentObject)
        return Procedure(iri, str(verb) if verb is not None else None, int(_literal(arity)) if arity is not None else 0,
                         tuple(steps), draft is not None and bool(_literal(draft).toPython()),
                         as_iri(argument) if argument is not None else None)

    def add_step(self, iri: URIRef, step: Step) -> None:
        """Append one step to a draft: the whole list is rewritten (drafts are short)."""
        if step.calls is not None and step.calls_verb is None:
            step = replace(step, calls_verb=self.read(step.calls).verb)
        steps = list(self.read(iri).steps) + [step]
        self._write_steps(iri, steps)

    def drop_last_step(self, iri: URIRef) -> None:
        """A draft without its last step (shown wrong: "no, extend your hand twice")."""
        steps = list(self.read(iri).steps)
        if steps:
            self._write_steps(iri, steps[:-1])

    def _write_steps(self, iri: URIRef, steps: list[Step]) -> None:
        graph = self.memory.graph(GraphName.PROCEDURES)
        old_head = graph.value(iri, ELI.steps)
        stale = _list_triples(graph, old_head) if old_head is not None else []
        for triple in stale:
            self.memory.remove(GraphName.PROCEDURES, triple)
        self.memory.remove(GraphName.PROCEDURES, (iri, ELI.steps, None))
        triples, head = steps_triples(steps)
        self.memory.add(GraphName.PROCEDURES, triples + [(iri, ELI.steps, head)])

    def define(self, verb: str, arity: int, steps: list[Step], word: URIRef, at: Literal) -> Procedure:
        """A verb defined in words: a finished procedure at once, stored as a taught one is
        (the same triples a finished lesson leaves), in one write."""
        iri = URIRef(PROCEDURE_NS + uuid.uuid4().hex[:12])
        triples, head = steps_triples(steps)
        triples += [(iri, RDF.type, ELI.Procedure), (iri, ELI.arity, Literal(arity)), (iri, PROV.generatedAtTime, at),
                    (iri, ELI.steps, head), (iri, ELI.verbText, Literal(verb)), (iri, ELI.verb, word)]
        self.memory.add(GraphName.PROCEDURES, triples)
        return Procedure(iri, verb, arity, tuple(steps), draft=False)

    def set_steps(self, iri: URIRef, steps: list[Step], arity: int) -> Procedure:
        """New steps (and arity) for a learned verb, in place: its callers do the new way."""
        self._write_steps(iri, steps)
        self.memory.remove(GraphName.PROCEDURES, (iri, ELI.arity, None))
        self.memory.add(GraphName.PROCEDURES, [(iri, ELI.arity, Literal(arity))])
        return self.read(iri)

    def set_argument(self, iri: URIRef, argument: URIRef) -> None:
        """The first object a draft's steps refer to becomes its argument."""
        self.memory.remove(GraphName.PROCEDURES, (iri, ELI.argumentObject, None))
        self.memory.add(GraphName.PROCEDURES, [(iri, ELI.argumentObject, argument)])

    def finish(self, iri: URIRef, verb: str, arity: int, word: URIRef) -> Procedure:
        """Bind a draft to its verb: it stops being a draft and can be run by name."""
        for prop in (ELI.draft, ELI.verbText, ELI.arity, ELI.argumentObject):
            self.memory.remove(GraphName.PROCEDURES, (iri, prop, None))
        self.memory.add(GraphName.PROCEDURES, [(iri, ELI.verbText, Literal(verb)), (iri, ELI.arity, Literal(arity)),
                                               (iri, ELI.verb, word)])
        return self.read(iri)

    def replace_in_place(self, iri: URIRef, draft: URIRef, arity: int, word: URIRef) -> Procedure:
        """A verb taught again: `iri` gets the draft's steps, arity and word; the draft goes.

        The IRI stays, so every step elsewhere that calls it now runs the new steps.
        """
        steps = list(self.read(draft).steps)
        self.discard(draft)
        self._write_steps(iri, steps)
        for prop in (ELI.arity, ELI.verb):
            self.memory.remove(GraphName.PROCEDURES, (iri, prop, None))
        self.memory.add(GraphName.PROCEDURES, [(iri, ELI.arity, Literal(arity)), (iri, ELI.verb, word)])
        return self.read(iri)

    def callers(self, iri: URIRef) -> tuple[str, ...]:
        """The verbs of the finished procedures that have a step calling `iri`, sorted."""
        rows = self.memory.query(_CALLERS, {"callee": iri}).rows
        return tuple(dict.fromkeys(str(row["verb"]) for row in rows if row["caller"] != iri))

    def exists(self, iri: URIRef) -> bool:
        """Whether `iri` is a procedure in memory (a draft or a finished verb)."""
        return (iri, RDF.type, ELI.Procedure) in self.memory.graph(GraphName.PROCEDURES)

    def missing_call(self, procedure: Procedure, seen: frozenset[URIRef] = frozenset()) -> MissingCall | None:
        """The first call, at any depth of `procedure`'s steps, of a procedure no longer in memory."""
        for step in procedure.steps:
            if step.calls is None or step.calls in seen:
                continue
            if not self.exists(step.calls):
                return MissingCall(procedure.verb or "that", step.calls_verb)
            deeper = self.missing_call(self.read(step.calls), seen | {procedure.iri})
            if deeper is not None:
                return deeper
        return None

    def discard(self, iri: URIRef) -> None:
        graph = self.memory.graph(GraphName.PROCEDURES)
        head = graph.value(iri, ELI.steps)
        for triple in _list_triples(graph, head) if head is not None else []:
            self.memory.remove(GraphName.PROCEDURES, triple)
        self.memory.remove(GraphName.PROCEDURES, (iri, None, None))

    def by_verb(self, verb: str) -> Procedure | None:
        rows = self.memory.query(_BY_VERB, {"wanted": Literal(verb)}).rows
        return self.read(as_iri(rows[0]["procedure"])) if rows else None

    def calls_procedure(self, iri: URIRef, wanted: URIRef, seen: frozenset[URIRef] = frozenset()) -> bool:
        """Whether running `iri` would, through its steps, run `wanted`."""
        for step in self.read(iri).steps:
            if step.calls is None or step.calls in seen:
                continue
            if step.calls == wanted or self.calls_procedure(step.calls, wanted, seen | {iri}):
                return True
        return False


def steps_triples(steps: list[Step]) -> tuple[list[Triple], URIRef | BNode]:
    """Steps as an rdf:List of eli:Step nodes; returns the triples and the list head."""
    triples: list[Triple] = []
    head: URIRef | BNode = RDF.nil
    for step in reversed(steps):
        node = BNode()
        triples += [(node, RDF.type, ELI.Step), (node, ELI.bindsArgument, Literal(step.binds_argument))]
        if step.routine is not None:
            triples.append((node, ELI.routine, Literal(step.routine)))
        if step.calls is not None:
            triples.append((node, ELI.callsProcedure, step.calls))
        if step.calls_verb is not None:
            triples.append((node, ELI.verbText, Literal(step.calls_verb)))
        if step.says is not None:
            triples.append((node, SAYS, Literal(step.says)))
        numbers_head: URIRef | BNode = RDF.nil
        for number in reversed(step.numbers):
            cell = BNode()
            triples += [(cell, RDF.first, Literal(float(number), datatype=XSD.double)), (cell, RDF.rest, numbers_head)]
            numbers_head = cell
        triples.append((node, ELI.numbers, numbers_head))
        cell = BNode()
        triples += [(cell, RDF.first, node), (cell, RDF.rest, head)]
        head = cell
    return triples, head


def _list_triples(graph: Graph, head: Node | None) -> list[Triple]:
    """Every triple of an rdf:List of steps (cells, step nodes, number lists)."""
    triples: list[Triple] = []
    while head is not None and head != RDF.nil:
        step = graph.value(head, RDF.first)
        if step is not None:
            numbers = graph.value(step, ELI.numbers)
            while numbers is not None and numbers != RDF.nil:
                triples += list(graph.triples((numbers, None, None)))
                numbers = graph.value(numbers, RDF.rest)
            triples += list(graph.triples((step, None, None)))
        triples += list(graph.triples((head, None, None)))
        head = graph.value(head, RDF.rest)
    return triples


def _literal(node: Node) -> Literal:
    """A node where a procedure's description holds a literal (a number, a flag, the arity)."""
    if not isinstance(node, Literal):
        raise TypeError(f"the procedures graph holds {node!r} where a literal belongs")
    return node
