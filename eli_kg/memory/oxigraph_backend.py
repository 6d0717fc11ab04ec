"""The embedded default store: Oxigraph in a folder on disk (or in RAM), SPARQL run natively.

Queries go straight to pyoxigraph, not through rdflib's SPARQL engine, so the first query
pays no parser warm-up and lookups stay in Rust; rdflib sees the same store via oxrdflib.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import pyoxigraph as ox
from rdflib import Graph
from rdflib.store import Store
from rdflib.term import Identifier, Literal, Node, URIRef

from eli_kg.memory.answer import QueryAnswer
from eli_kg.memory.backend import Pattern, Quad, Triple
from eli_kg.memory.errors import MemoryInputError, QuerySyntaxError, StoreError, store_error
from eli_kg.memory.sparql_text import check_variable_names, inject_into_query, inject_into_where
from eli_kg.vocab import PREFIXES
from eli_kg.memory.terms import (XSD_STRING, OxTerm, from_ox, from_ox_graph, to_ox, to_ox_graph, to_ox_predicate,
                                 to_ox_subject)


BULK_THRESHOLD = 10_000  # triples; above this a write skips the transaction for speed


def _pattern(term: Node | None) -> OxTerm | None:
    return None if term is None else to_ox(term)


def _plain(term: Node) -> Node:
    """oxrdflib reads "x" as "x"^^xsd:string; ELI's rdflib terms use the plain literal."""
    if isinstance(term, Literal) and term.datatype is not None and str(term.datatype) == XSD_STRING:
        return Literal(str(term))
    return term


def _view_store(store: ox.Store) -> Store:
    """oxrdflib's rdflib Store over the same pyoxigraph store, reading plain string literals."""
    from oxrdflib import OxigraphStore  # imports rdflib's SPARQL engine: only when a view is asked for

    class _ViewStore(OxigraphStore):
        def triples(self, triple_pattern: Any, context: Any = None) -> Iterator[Any]:
            found = super().triples(triple_pattern, context)
            return (((_plain(s), _plain(p), _plain(o)), graphs) for (s, p, o), graphs in found)

    return _ViewStore(store=store)


class OxigraphBackend:
    """Memory on a pyoxigraph Store; the default graph of a query is the union of all graphs."""

    supports_blank_nodes = True

    def __init__(self, store: ox.Store, folder: Path | None = None, read_only: bool = False) -> None:
        self._store = store
        self._folder = folder
        self.read_only = read_only
        self._rdflib_store: Store | None = None
        self._joined: set[str] = set()  # queries whose bindings go in as a VALUES block

    @classmethod
    def open_folder(cls, folder: Path, read_only: bool = False) -> "OxigraphBackend":
        """Open (creating) the store folder; a folder that is held, read-only or on a full disk
        is a StoreError saying which. `read_only` opens an existing store for queries only."""
        doing = "read" if read_only else "open"
        try:
            if read_only:
                if not (folder / "CURRENT").is_file():
                    raise StoreError(f"memory folder {folder} holds no store to read")
                return cls(ox.Store.read_only(str(folder)), folder, read_only=True)
            folder.mkdir(parents=True, exist_ok=True)
            return cls(ox.Store(str(folder)), folder)
        except (OSError, RuntimeError) as err:  # RocksDB reports a bad folder as either
            raise store_error(folder, str(err), doing) from None

    @contextlib.contextmanager
    def _writing(self, doing: str) -> Iterator[None]:
        """A write the store refuses (full disk, read-only store) becomes a StoreError."""
        try:
            yield
        except (OSError, RuntimeError) as err:
            if isinstance(err, RuntimeError) and "read-write" not in str(err):
                raise
            raise store_error(self._folder or Path("(in RAM)"), str(err), doing) from None

    @classmethod
    def in_ram(cls) -> "OxigraphBackend":
        return cls(ox.Store())

    def query(self, text: str, bindings: Mapping[str, Identifier]) -> QueryAnswer:
        check_variable_names(bindings)
        substitutions: dict[ox.Variable, OxTerm | ox.Triple] = {
            ox.Variable(name.lstrip("?$")): to_ox(node) for name, node in bindings.items()}
        try:
            if substitutions and text not in self._joined:
                try:
                    result = self._store.query(text, prefixes=PREFIXES, use_default_graph_as_union=True, substitutions=substitutions)
                except RuntimeError:  # Oxigraph substitutes projected variables only
                    self._joined.add(text)
            if not substitutions or text in self._joined:
                result = self._store.query(inject_into_query(text, bindings), prefixes=PREFIXES, use_default_graph_as_union=True)
        except SyntaxError as err:
            raise QuerySyntaxError.from_oxigraph(text, err) from None
        try:
            if isinstance(result, ox.QueryBoolean):
                return QueryAnswer("ask", boolean=bool(result))
            if isinstance(result, ox.QuerySolutions):
                names = tuple(var.value for var in result.variables)
                rows = []
                for solution in result:
                    row = {}
                    for index, name in enumerate(names):
                        term = solution[index]
                        if term is not None:
                            row[name] = from_ox(term)
                    rows.append(row)
                return QueryAnswer("select", vars=names, rows=rows)
            graph = Graph()
            for triple in result:
                graph.add((from_ox(triple.subject), from_ox(triple.predicate), from_ox(triple.object)))
            return QueryAnswer("graph", graph=graph)
        except OSError as err:
            raise MemoryInputError(f"query failed: {err}") from None

    def update(self, text: str, bindings: Mapping[str, Identifier]) -> None:
        full = inject_into_where(text, bindings)
        try:
            self._store.update(full, prefixes=PREFIXES)
        except SyntaxError as err:
            raise QuerySyntaxError.from_oxigraph(full, err) from None
        except (OSError, RuntimeError) as err:
            if isinstance(err, RuntimeError) and "read-write" not in str(err):
                raise
            raise store_error(self._folder or Path("(in RAM)"), str(err), "update") from None

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """One transactional write; very large batches use Oxigraph's bulk loader, then compact."""
        name = to_ox_graph(graph)
        quads = [ox.Quad(to_ox_subject(s), to_ox_predicate(p), to_ox(o), name) for s, p, o in triples]
        with self._writing("write to"):
            if len(quads) > BULK_THRESHOLD:
                self._store.bulk_extend(quads)
                self._store.optimize()  # compact now, so later small writes (a turn's) stay fast
            else:
                self._store.extend(quads)

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        name = to_ox_graph(graph)
        with self._writing("write to"):
            for s, p, o in triples:
                self._store.remove(ox.Quad(to_ox_subject(s), to_ox_predicate(p), to_ox(o), name))

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        s, p, o = pattern
        found = self._store.quads_for_pattern(None if s is None else to_ox_subject(s),
                                              None if p is None else to_ox_predicate(p), _pattern(o), to_ox_graph(graph))
        return [(from_ox(q.subject), from_ox(q.predicate), from_ox(q.object)) for q in found]

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        s, p, o = triple
        return ox.Quad(to_ox_subject(s), to_ox_predicate(p), to_ox(o), to_ox_graph(graph)) in self._store

    def missing(self, graph: URIRef | None, triples: Sequence[Triple]) -> list[Triple]:
        return [t for t in triples if not self.contains(graph, t)]

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """Write only the difference when most triples stay (a still scene); else clear and refill."""
        name = to_ox_graph(graph)
        new = dict.fromkeys(ox.Quad(to_ox_subject(s), to_ox_predicate(p), to_ox(o), name) for s, p, o in triples)
        with self._writing("write to"):
            self._swap(name, list(new))

    def _swap(self, name: ox.NamedNode | ox.DefaultGraph, quads: list[ox.Quad]) -> None:
        old = set(self._store.quads_for_pattern(None, None, None, name))
        keep = set(quads)
        gone = [q for q in old if q not in keep]
        if len(gone) * 2 > len(old):
            self._store.clear_graph(name)
            self._store.extend(quads)
            return
        for quad in gone:
            self._store.remove(quad)
        self._store.extend([q for q in quads if q not in old])

    def snapshot(self, graph: URIRef | None) -> list[ox.Quad]:
        """The graph's content as Oxigraph quads, to put back on rollback (no rdflib conversion)."""
        return list(self._store.quads_for_pattern(None, None, None, to_ox_graph(graph)))

    def restore(self, graph: URIRef | None, snapshot: list[ox.Quad]) -> None:
        with self._writing("write to"):
            self._swap(to_ox_graph(graph), snapshot)

    def count(self, graph: URIRef | None) -> int:
        if graph is None:
            result = self._store.query("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }")
        else:
            result = self._store.query("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }",
                                       default_graph=ox.NamedNode(str(graph)))
        assert isinstance(result, ox.QuerySolutions)  # a SELECT answers with solutions
        return int(next(iter(result))[0].value)

    def count_all(self) -> int:
        return len(self._store)

    def graph_names(self) -> list[URIRef]:
        return sorted(URIRef(g.value) for g in self._store.named_graphs() if isinstance(g, ox.NamedNode))

    def quads(self) -> Iterator[Quad]:
        for q in self._store.quads_for_pattern(None, None, None, None):
            yield from_ox(q.subject), from_ox(q.predicate), from_ox(q.object), from_ox_graph(q.graph_name)

    def dump_trig(self, path: Path) -> None:
        self._store.dump(str(path), format=ox.RdfFormat.TRIG)

    def rdflib_store(self) -> Store:
        if self._rdflib_store is None:
            self._rdflib_store = _view_store(self._store)
        return self._rdflib_store

    def close(self) -> None:
        """Flush and release; a flush the disk refuses is a StoreError (the store is released all the same)."""
        try:
            if not self.read_only:
                with self._writing("save"):
                    self._store.flush()
        finally:
            self._rdflib_store = None
            del self._store
