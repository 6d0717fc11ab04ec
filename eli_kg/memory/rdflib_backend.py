"""rdflib's in-memory store (`memory:`), answering in the same QueryAnswer shape as Oxigraph.

Syntax is checked before anything runs (Oxigraph's parser for queries, rdflib's for updates),
so a malformed request gives the same one-line message on every store and changes nothing
(the SPARQL server backend checks with the same functions before sending anything).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import pyoxigraph as ox
from rdflib import Dataset, Graph
from rdflib.store import Store
from rdflib.term import Identifier, Node, URIRef, Variable

from eli_kg.memory.answer import QueryAnswer
from eli_kg.memory.backend import Pattern, Quad, Triple
from eli_kg.memory.errors import QuerySyntaxError
from eli_kg.memory.sparql_text import check_variable_names
from eli_kg.memory.terms import to_ox, to_ox_graph, to_ox_predicate, to_ox_subject
from eli_kg.vocab import PREFIXES

DEFAULT_GRAPH = URIRef("urn:x-rdflib:default")


def _with_prefixes(text: str) -> str:
    """The text with ELI's default prefixes declared on one line before it (later ones win)."""
    return " ".join(f"PREFIX {p}: <{ns}>" for p, ns in PREFIXES.items()) + "\n" + text


def check_query_syntax(text: str) -> None:
    """Parse (never evaluate) with Oxigraph against an empty store."""
    try:
        result = ox.Store().query(text, prefixes=PREFIXES) if "SERVICE" not in text.upper() else None
        del result
    except SyntaxError as err:
        raise QuerySyntaxError.from_oxigraph(text, err) from None


def check_update_syntax(text: str) -> None:
    """Parse with Oxigraph on an empty scratch store (harmless there), or, when the update could
    reach the network (LOAD, SERVICE), with rdflib's update parser only."""
    upper = text.upper()
    if "LOAD" not in upper and "SERVICE" not in upper:
        try:
            ox.Store().update(text, prefixes=PREFIXES)
        except SyntaxError as err:
            raise QuerySyntaxError.from_oxigraph(text, err) from None
        except OSError:
            pass
        return
    from pyparsing import ParseBaseException
    from rdflib.plugins.sparql.parser import parseUpdate

    try:
        parseUpdate(_with_prefixes(text))
    except ParseBaseException as err:
        raise QuerySyntaxError.at(text, max(1, err.lineno - 1), err.col, err.msg) from None


def _answer(result: Any) -> QueryAnswer:
    if result.type == "ASK":
        return QueryAnswer("ask", boolean=bool(result.askAnswer))
    if result.type == "SELECT":
        names = tuple(str(v) for v in (result.vars or ()))
        rows = [{name: row[index] for index, name in enumerate(names) if row[index] is not None}
                for row in result]
        return QueryAnswer("select", vars=names, rows=rows)
    graph = Graph()
    for triple in result.graph if result.graph is not None else result:
        graph.add(triple)
    return QueryAnswer("graph", graph=graph)


class DatasetBackend:
    """Common ground: an rdflib Dataset whose named graphs are ELI's graphs."""

    supports_blank_nodes = True

    def __init__(self, dataset: Dataset) -> None:
        self.dataset = dataset

    def _graph(self, graph: URIRef | None) -> Graph:
        return Graph(store=self.dataset.store, identifier=graph if graph is not None else DEFAULT_GRAPH)

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        target = self._graph(graph)
        self.dataset.store.addN((s, p, o, target) for s, p, o in triples)

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        target = self._graph(graph)
        for triple in triples:
            target.remove(triple)

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        return list(self._graph(graph).triples(pattern))

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        return triple in self._graph(graph)

    def missing(self, graph: URIRef | None, triples: Sequence[Triple]) -> list[Triple]:
        return [t for t in triples if not self.contains(graph, t)]

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        target = self._graph(graph)
        target.remove((None, None, None))
        self.add(graph, triples)

    def count(self, graph: URIRef | None) -> int:
        return len(self._graph(graph))

    def snapshot(self, graph: URIRef | None) -> list[Triple]:
        """The graph's content, to put back on rollback."""
        return self.match(graph, (None, None, None))

    def restore(self, graph: URIRef | None, snapshot: list[Triple]) -> None:
        self.replace(graph, snapshot)

    def count_all(self) -> int:
        return sum(self.count(g) for g in self.graph_names()) + self.count(None)

    def graph_names(self) -> list[URIRef]:
        names = {getattr(c, "identifier", c) for c in self.dataset.store.contexts()}
        return sorted(URIRef(n) for n in names if isinstance(n, URIRef) and n != DEFAULT_GRAPH)

    def quads(self) -> Iterator[Quad]:
        for graph in [None, *self.graph_names()]:
            for s, p, o in self._graph(graph).triples((None, None, None)):
                yield s, p, o, graph

    def dump_trig(self, path: Path) -> None:
        quads = [ox.Quad(to_ox_subject(s), to_ox_predicate(p), to_ox(o), to_ox_graph(g)) for s, p, o, g in self.quads()]
        ox.serialize(quads, str(path), format=ox.RdfFormat.TRIG)

    def rdflib_store(self) -> Store:
        return self.dataset.store

    def close(self) -> None:
        self.dataset.store.close()


class RdflibMemoryBackend(DatasetBackend):
    """rdflib's in-memory store: nothing persists; the reference for the shared test suite."""

    def __init__(self) -> None:
        super().__init__(Dataset(store="Memory", default_union=True))
        self._prepared: dict[str, Any] = {}

    def query(self, text: str, bindings: Mapping[str, Identifier]) -> QueryAnswer:
        check_variable_names(bindings)
        prepared = self._prepared.get(text)
        if prepared is None:
            check_query_syntax(text)
            from rdflib.plugins.sparql import prepareQuery

            try:
                prepared = prepareQuery(text, initNs=PREFIXES)
            except Exception as err:  # rdflib reports unknown prefixes etc. as plain Exceptions
                raise QuerySyntaxError(str(err), 1, 1, 0) from None
            self._prepared[text] = prepared
        init: dict[str, Identifier] = {Variable(name.lstrip("?$")): node for name, node in bindings.items()}
        return _answer(self.dataset.query(prepared, initBindings=init))

    def update(self, text: str, bindings: Mapping[str, Identifier]) -> None:
        check_variable_names(bindings)
        check_update_syntax(text)
        init: dict[str, Identifier] = {Variable(name.lstrip("?$")): node for name, node in bindings.items()}
        self.dataset.update(text, initNs=PREFIXES, initBindings=init)
