"""Memory on a SPARQL 1.1 server (`sparql:QUERY_URL[,UPDATE_URL]`): many robots, one memory.

Every write is one SPARQL Update request (INSERT DATA, DELETE DATA, or DROP + INSERT DATA for
a graph swap), so what two robots write at the same moment is applied whole, one after the
other, and neither loses the other's triples. Reads are one query each. Blank nodes cannot
cross the protocol by label, so they are stored as skolem IRIs <…/.well-known/genid/ID> and
read back as the same blank nodes. The server's default graph must be the union of its graphs
(`oxigraph serve --union-default-graph`; Virtuoso's /sparql is so already).

With a journal (eli_kg/memory/journal.py) each write is kept on disk before it is sent, and the
robot keeps a local copy of what it read at open and wrote since: when the server goes away
mid-session, queries are answered from that copy, writes wait in the journal (`down` says so),
and they are sent, in order, as soon as the server answers again.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import pyoxigraph as ox
from rdflib import Graph
from rdflib.store import Store
from rdflib.term import BNode, Identifier, Node, URIRef

from eli_kg.memory.answer import QueryAnswer
from eli_kg.memory.backend import Pattern, Quad, Triple
from eli_kg.memory.errors import MemoryInputError, StoreError, StoreUnreachable
from eli_kg.memory.journal import Journal
from eli_kg.memory.rdflib_backend import check_query_syntax, check_update_syntax
from eli_kg.memory.sparql_http import GRAPH_TYPES, RESULTS_TYPES, Endpoint, Reply
from eli_kg.memory.sparql_text import inject_into_query, inject_into_where, query_form
from eli_kg.memory.terms import from_ox, to_ox
from eli_kg.vocab import PREFIXES, SKOLEM_NS

_GRAPH_FORMATS = {"application/n-triples": ox.RdfFormat.N_TRIPLES, "text/turtle": ox.RdfFormat.TURTLE,
                  "application/rdf+xml": ox.RdfFormat.RDF_XML, "text/plain": ox.RdfFormat.N_TRIPLES}
_RESULT_FORMATS = {"application/sparql-results+json": ox.QueryResultsFormat.JSON,
                   "application/sparql-results+xml": ox.QueryResultsFormat.XML}
_VIRTUOSO_ASK = "__ASK_RETVAL"  # Virtuoso 7 answers ASK as a one-row SELECT of this variable


def skolem(term: Node) -> Node:
    return URIRef(SKOLEM_NS + str(term)) if isinstance(term, BNode) else term


def unskolem(term: Identifier) -> Identifier:
    if isinstance(term, URIRef) and term.startswith(SKOLEM_NS):
        return BNode(term[len(SKOLEM_NS):])
    return term


def _nt(term: Node) -> str:
    """One term in N-Triples syntax (Oxigraph's serializer escapes every quote and newline)."""
    return str(to_ox(skolem(term)))


def _graph_ref(graph: URIRef | None) -> str:
    return _nt(graph) if graph is not None else ""


def _data_block(graph: URIRef | None, triples: Sequence[Triple]) -> str:
    body = " ".join(f"{_nt(s)} {_nt(p)} {_nt(o)} ." for s, p, o in triples)
    return f"{{ GRAPH {_graph_ref(graph)} {{ {body} }} }}" if graph is not None else f"{{ {body} }}"


def _with_prefixes(text: str) -> str:
    """ELI's default prefixes declared on one line before the text (later declarations win)."""
    return " ".join(f"PREFIX {p}: <{ns}>" for p, ns in PREFIXES.items()) + "\n" + text


class SparqlEndpointBackend:
    """Memory on a SPARQL server; see the module docstring."""

    supports_blank_nodes = True

    def __init__(self, query_url: str, update_url: str | None = None, journal: Path | None = None) -> None:
        self._query = Endpoint(query_url)
        self._update = Endpoint(update_url or query_url)
        self.url = query_url
        self._journal = Journal(journal) if journal is not None else None
        self._mirror: ox.Store | None = None
        self.down: str | None = None  # what to tell people while the server cannot be reached

    @classmethod
    def connect(cls, query_url: str, update_url: str | None = None,
                journal: Path | None = None) -> "SparqlEndpointBackend":
        """Open and check both endpoints with requests that change nothing (ASK {} and an empty
        update), so a wrong URL or a server that is down is said at once, naming the URL; then
        send what an earlier run left in the journal and copy the server's graphs locally."""
        backend = cls(query_url, update_url, journal)
        try:
            backend._query.post("query", "ASK {}")
            backend._update.post("update", "")
            if backend._journal is not None:
                backend._flush()
                if backend.down is not None:
                    raise StoreUnreachable(backend.down, query_url)
                backend._copy_locally()
        except BaseException:
            backend.close()
            raise
        return backend

    # the server going away and coming back
    def _copy_locally(self) -> None:
        """Every named graph of the server, as stored (skolem IRIs and all), into the local copy."""
        reply = self._query.post("query", "SELECT ?g ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } }")
        mirror = ox.Store()
        mirror.extend(ox.Quad(row["s"], row["p"], row["o"], row["g"])
                      for row in ox.parse_query_results(reply.body, _RESULT_FORMATS[reply.media_type]))  # type: ignore[union-attr]
        self._mirror = mirror

    def _copy_again(self) -> None:
        """The server is back: copy its graphs anew; if it goes away meanwhile (a reply cut
        short), keep the copy we had and say it is down again."""
        try:
            self._copy_locally()
        except StoreUnreachable as err:
            self._went_down(err)

    def _went_down(self, err: StoreUnreachable) -> None:
        self.down = (f"I can't reach my memory at {self.url}; what I learn now is kept on this robot "
                     f"until it is back ({err.reason}).")

    def _flush(self) -> None:
        """Send the journal's updates, oldest first, until one cannot reach the server."""
        assert self._journal is not None
        was_down, sent = self.down is not None, 0
        try:
            for update in self._journal.pending:
                self._update.post("update", update)
                sent += 1
        except StoreUnreachable as err:
            self._went_down(err)
            return
        except MemoryInputError:
            sent += 1  # the server refuses this one for good: keeping it would block the rest
            raise
        finally:
            if sent:
                self._journal.taken(sent)
        self.down = None
        if was_down and self._mirror is not None:
            self._copy_again()  # what the other robots wrote meanwhile

    def _write(self, text: str) -> None:
        if self._journal is None:
            self._update.post("update", text)
            return
        self._journal.append(text)
        self._flush()
        if self._mirror is not None:
            self._mirror.update(text)

    def _read(self, text: str, accept: str) -> Reply:
        queued = self._journal is not None and bool(self._journal.pending)
        if queued:
            self._flush()  # what this robot wrote while the server was away comes first
        if self._mirror is None or not (queued and self.down is not None):
            try:
                reply = self._query.post("query", text, accept)
            except StoreUnreachable as err:
                if self._mirror is None:
                    raise
                self._went_down(err)
            else:
                if self.down is not None:  # back, with nothing of ours waiting
                    self.down = None
                    self._copy_again()
                return reply
        assert self._mirror is not None
        result = self._mirror.query(text, use_default_graph_as_union=True)
        if isinstance(result, (ox.QueryBoolean, ox.QuerySolutions)):
            return Reply("application/sparql-results+json", result.serialize(format=ox.QueryResultsFormat.JSON) or b"")
        return Reply("application/n-triples", ox.serialize(result, format=ox.RdfFormat.N_TRIPLES) or b"")

    # reading
    def query(self, text: str, bindings: Mapping[str, Node]) -> QueryAnswer:
        check_query_syntax(text)
        full = _with_prefixes(inject_into_query(text, {k: skolem(v) for k, v in bindings.items()}))
        form = query_form(text)
        accept = GRAPH_TYPES if form in ("CONSTRUCT", "DESCRIBE") else RESULTS_TYPES
        return self._answer(self._read(full, accept), form)

    def _answer(self, reply: Reply, form: str) -> QueryAnswer:
        try:
            if reply.media_type in _RESULT_FORMATS:
                result = ox.parse_query_results(reply.body, _RESULT_FORMATS[reply.media_type])
                if isinstance(result, ox.QueryBoolean):
                    return QueryAnswer("ask", boolean=bool(result))
                names = tuple(var.value for var in result.variables)
                rows = [{name: unskolem(from_ox(solution[i])) for i, name in enumerate(names) if solution[i] is not None}
                        for solution in result]
                if form == "ASK" and names == (_VIRTUOSO_ASK,):
                    return QueryAnswer("ask", boolean=bool(rows) and str(rows[0].get(_VIRTUOSO_ASK)) not in ("0", "false"))
                return QueryAnswer("select", vars=names, rows=rows)
            if reply.media_type in _GRAPH_FORMATS:
                graph = Graph()
                for quad in ox.parse(reply.body, format=_GRAPH_FORMATS[reply.media_type]):
                    graph.add((unskolem(from_ox(quad.subject)), unskolem(from_ox(quad.predicate)),
                               unskolem(from_ox(quad.object))))
                return QueryAnswer("graph", graph=graph)
        except SyntaxError as err:
            raise StoreError(f"{self.url} answered with malformed {reply.media_type}: {err}") from None
        raise StoreError(f"{self.url} answered in a format memory cannot read ({reply.media_type or 'none given'})")

    def _select(self, text: str) -> list[dict[str, Identifier]]:
        return self.query(text, {}).rows

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        names = ("s", "p", "o")
        where = " ".join(f"?{name}" if term is None else _nt(term) for name, term in zip(names, pattern))
        wanted = [f"?{name}" for name, term in zip(names, pattern) if term is None]
        body = f"GRAPH {_graph_ref(graph)} {{ {where} }}" if graph is not None else where
        if not wanted:
            return [pattern] if self.query(f"ASK {{ {body} }}", {}).boolean else []  # type: ignore[list-item]
        rows = self._select(f"SELECT {' '.join(wanted)} WHERE {{ {body} }}")
        found: list[Triple] = []
        for row in rows:
            s, p, o = (term if term is not None else row[name] for name, term in zip(names, pattern))
            found.append((s, p, o))
        return found

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        return bool(self.match(graph, triple))

    def count(self, graph: URIRef | None) -> int:
        where = "{ ?s ?p ?o }" if graph is None else f"{{ GRAPH {_graph_ref(graph)} {{ ?s ?p ?o }} }}"
        rows = self._select(f"SELECT (COUNT(*) AS ?n) WHERE {where}")
        return int(str(rows[0]["n"])) if rows else 0

    def count_all(self) -> int:
        rows = self._select("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }")  # named graphs only
        return int(str(rows[0]["n"])) if rows else 0

    def graph_names(self) -> list[URIRef]:
        rows = self._select("SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } }")
        return sorted(URIRef(str(row["g"])) for row in rows if isinstance(row.get("g"), URIRef))

    def snapshot(self, graph: URIRef | None) -> list[Triple]:
        """A named graph's content; the default graph, which on a server is every graph's union
        (and which ELI leaves empty), is not taken whole to be put back."""
        return self.match(graph, (None, None, None)) if graph is not None else []

    def quads(self) -> Iterator[Quad]:
        """Named graphs only: an endpoint's default graph is usually the union of them all."""
        for graph in self.graph_names():
            for s, p, o in self.match(graph, (None, None, None)):
                yield s, p, o, graph

    def dump_trig(self, path: Path) -> None:
        text = "".join(" ".join(str(to_ox(t)) for t in quad if t is not None) + " .\n" for quad in self.quads())
        ox.serialize(ox.parse(text, format=ox.RdfFormat.N_QUADS), str(path), format=ox.RdfFormat.TRIG)

    def rdflib_store(self) -> Store:
        return _MatchStore(self)

    # writing: one request each
    def update(self, text: str, bindings: Mapping[str, Node]) -> None:
        check_update_syntax(text)
        full = inject_into_where(_with_prefixes(text), {k: skolem(v) for k, v in bindings.items()})
        self._write(full)

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        if triples:
            self._write(f"INSERT DATA {_data_block(graph, triples)}")

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        if triples:
            self._write(f"DELETE DATA {_data_block(graph, triples)}")

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """One request: drop the graph and insert the new triples, so the swap is atomic on the server."""
        drop = "CLEAR SILENT DEFAULT" if graph is None else f"DROP SILENT GRAPH {_graph_ref(graph)}"
        insert = f" ;\nINSERT DATA {_data_block(graph, triples)}" if triples else ""
        self._write(drop + insert)

    def restore(self, graph: URIRef | None, snapshot: list[Triple]) -> None:
        if graph is not None:
            self.replace(graph, snapshot)

    def close(self) -> None:
        self._query.close()
        self._update.close()


class _MatchStore(Store):
    """A read-only rdflib Store over the server, for Memory's live graph views."""

    def __init__(self, backend: SparqlEndpointBackend) -> None:
        super().__init__()
        self._backend = backend

    @staticmethod
    def _graph_of(context: Any) -> URIRef | None:
        identifier = getattr(context, "identifier", context)
        return URIRef(identifier) if isinstance(identifier, URIRef) else None

    def triples(self, triple_pattern: Any, context: Any = None) -> Iterator[Any]:
        for triple in self._backend.match(self._graph_of(context), tuple(triple_pattern)):
            yield triple, iter([context])

    def __len__(self, context: Any = None) -> int:
        return self._backend.count(self._graph_of(context))

    def contexts(self, triple: Any = None) -> Iterator[Graph]:  # type: ignore[override]
        for name in self._backend.graph_names():
            yield Graph(store=self, identifier=name)

    def add(self, triple: Any, context: Any, quoted: bool = False) -> None:
        raise MemoryInputError("a memory graph view is read-only: write through Memory.add")

    def remove(self, triple: Any, context: Any = None) -> None:
        raise MemoryInputError("a memory graph view is read-only: write through Memory.remove")
