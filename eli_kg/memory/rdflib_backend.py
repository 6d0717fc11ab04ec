"""Stores reached through rdflib: its in-memory store (`memory:`) and a SPARQL 1.1 endpoint
(`sparql:URL`, via SPARQLUpdateStore). Both answer in the same QueryAnswer shape as Oxigraph.

Syntax is checked before anything runs (Oxigraph's parser for queries, rdflib's for updates),
so a malformed request gives the same one-line message on every store and changes nothing.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any
from urllib.error import URLError

import pyoxigraph as ox
from rdflib import Dataset, Graph
from rdflib.store import Store
from rdflib.term import BNode, Node, URIRef, Variable

from eli_kg.memory.answer import QueryAnswer
from eli_kg.memory.backend import Pattern, Quad, Triple
from eli_kg.memory.errors import MemoryInputError, QuerySyntaxError
from eli_kg.memory.sparql_text import check_variable_names, inject_into_query, inject_into_where
from eli_kg.memory.terms import to_ox, to_ox_graph
from eli_kg.vocab import PREFIXES, SKOLEM_NS

DEFAULT_GRAPH = URIRef("urn:x-rdflib:default")


def _with_prefixes(text: str) -> str:
    """The text with ELI's default prefixes declared on one line before it (later ones win)."""
    return " ".join(f"PREFIX {p}: <{ns}>" for p, ns in PREFIXES.items()) + "\n" + text


def _check_query_syntax(text: str) -> None:
    """Parse (never evaluate) with Oxigraph against an empty store."""
    try:
        result = ox.Store().query(text, prefixes=PREFIXES) if "SERVICE" not in text.upper() else None
        del result
    except SyntaxError as err:
        raise QuerySyntaxError.from_oxigraph(text, err) from None


def _check_update_syntax(text: str) -> None:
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
        quads = [ox.Quad(to_ox(s), to_ox(p), to_ox(o), to_ox_graph(g)) for s, p, o, g in self.quads()]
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

    def query(self, text: str, bindings: Mapping[str, Node]) -> QueryAnswer:
        check_variable_names(bindings)
        prepared = self._prepared.get(text)
        if prepared is None:
            _check_query_syntax(text)
            from rdflib.plugins.sparql import prepareQuery

            try:
                prepared = prepareQuery(text, initNs=PREFIXES)
            except Exception as err:  # rdflib reports unknown prefixes etc. as plain Exceptions
                raise QuerySyntaxError(str(err), 1, 1, 0) from None
            self._prepared[text] = prepared
        init = {Variable(name.lstrip("?$")): node for name, node in bindings.items()}
        return _answer(self.dataset.query(prepared, initBindings=init))

    def update(self, text: str, bindings: Mapping[str, Node]) -> None:
        check_variable_names(bindings)
        _check_update_syntax(text)
        init = {Variable(name.lstrip("?$")): node for name, node in bindings.items()}
        self.dataset.update(text, initNs=PREFIXES, initBindings=init)




def _skolem(term: Any) -> Any:
    return URIRef(SKOLEM_NS + str(term)) if isinstance(term, BNode) else term


def _unskolem(term: Any) -> Any:
    if isinstance(term, URIRef) and term.startswith(SKOLEM_NS):
        return BNode(term[len(SKOLEM_NS):])
    return term


def _skolem_store() -> type:
    """SPARQLUpdateStore that writes blank nodes as skolem IRIs and reads them back as blank nodes."""
    from rdflib.plugins.stores.sparqlstore import SPARQLUpdateStore

    class SkolemStore(SPARQLUpdateStore):
        def add(self, spo: Any, context: Any = None, quoted: bool = False) -> None:
            super().add(tuple(_skolem(t) for t in spo), context, quoted)

        def addN(self, quads: Any) -> None:  # noqa: N802 - rdflib's name
            super().addN([(_skolem(s), _skolem(p), _skolem(o), g) for s, p, o, g in quads])

        def remove(self, spo: Any, context: Any = None) -> None:
            super().remove(tuple(_skolem(t) for t in spo), context)

        def triples(self, spo: Any, context: Any = None) -> Any:
            found = super().triples(tuple(_skolem(t) for t in spo), context)
            return ((tuple(_unskolem(t) for t in triple), graphs) for triple, graphs in found)

    return SkolemStore


class SparqlEndpointBackend(DatasetBackend):
    """A SPARQL 1.1 endpoint (query and update at one URL), e.g. Virtuoso, for a fleet of robots.
    Blank nodes cannot cross the protocol by label, so they are stored as skolem IRIs
    <https://w3id.org/eli-kg/.well-known/genid/ID> and read back as the same blank nodes."""

    def __init__(self, url: str) -> None:
        store = _skolem_store()(query_endpoint=url, update_endpoint=url, method="POST",
                                returnFormat="xml", autocommit=True)
        super().__init__(Dataset(store=store, default_union=True))
        self.url = url

    def _send(self, action: str, call: Any) -> Any:
        try:
            result = call()
        except (URLError, OSError) as err:
            raise MemoryInputError(f"SPARQL endpoint {self.url}: {action} failed: {err}") from None
        if isinstance(result, tuple) and len(result) == 3 and result[2] is None:
            raise MemoryInputError(f"SPARQL endpoint {self.url}: {action} failed: {result[1]}")
        return result

    def query(self, text: str, bindings: Mapping[str, Node]) -> QueryAnswer:
        _check_query_syntax(text)
        full = _with_prefixes(inject_into_query(text, {k: _skolem(v) for k, v in bindings.items()}))
        answer = _answer(self._send("query", lambda: self.dataset.store.query(full, {}, {}, "__UNION__")))
        if answer.kind == "select":
            return QueryAnswer("select", vars=answer.vars,
                               rows=[{k: _unskolem(v) for k, v in row.items()} for row in answer.rows])
        if answer.kind == "graph" and answer.graph is not None:
            graph = Graph()
            for triple in answer.graph:
                triple = (_unskolem(triple[0]), _unskolem(triple[1]), _unskolem(triple[2]))
                graph.add(triple)
            return QueryAnswer("graph", graph=graph)
        return answer

    def update(self, text: str, bindings: Mapping[str, Node]) -> None:
        _check_update_syntax(text)
        full = inject_into_where(_with_prefixes(text), {k: _skolem(v) for k, v in bindings.items()})
        self._send("update", lambda: self.dataset.store.update(full, {}, {}, "__UNION__"))

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """One request: drop the graph and insert the new triples, so the swap is atomic on the server."""
        body = " ".join(" ".join(str(to_ox(_skolem(term))) for term in triple) + " ." for triple in triples)
        if graph is None:
            text = f"CLEAR SILENT DEFAULT ;\nINSERT DATA {{ {body} }}"
        else:
            target = f"<{to_ox_graph(graph).value}>"
            text = f"DROP SILENT GRAPH {target} ;\nINSERT DATA {{ GRAPH {target} {{ {body} }} }}"
        self._send("replace", lambda: self.dataset.store.update(text, {}, {}, "__UNION__"))

    def count(self, graph: URIRef | None) -> int:
        where = "{ ?s ?p ?o }" if graph is None else f"{{ GRAPH <{to_ox_graph(graph).value}> {{ ?s ?p ?o }} }}"
        answer = self.query(f"SELECT (COUNT(*) AS ?n) WHERE {where}", {})
        return int(answer.rows[0]["n"]) if answer.rows else 0

    def count_all(self) -> int:
        answer = self.query("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }", {})  # named graphs only
        return int(answer.rows[0]["n"]) if answer.rows else 0

    def graph_names(self) -> list[URIRef]:
        return self._send("list graphs", lambda: super(SparqlEndpointBackend, self).graph_names())

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        if triples:
            self._send("add", lambda: super(SparqlEndpointBackend, self).add(graph, triples))

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        self._send("remove", lambda: super(SparqlEndpointBackend, self).discard(graph, triples))

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        return self._send("read", lambda: super(SparqlEndpointBackend, self).match(graph, pattern))

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        return bool(self._send("read", lambda: super(SparqlEndpointBackend, self).contains(graph, triple)))

    def quads(self) -> Iterator[Quad]:
        """Named graphs only: an endpoint's default graph is usually the union of them all."""
        for graph in self.graph_names():
            for s, p, o in self.match(graph, (None, None, None)):
                yield s, p, o, graph
