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

The robot's own graphs (`own_graphs`: its scene and dialog, which no other robot writes) are
read from that copy while the server is up too: a turn asks a few dozen small questions of
them, and each would be a round trip to a server that 16 robots keep busy. The copy stays in
step because every write of this robot is applied to it after the server took it (write-through),
an update whose WHERE reads other graphs has its own graphs read back from the server, and
opening (a restart) copies everything from the server again. A query that may read any other
graph (lexicon, visual models, procedures, knowledge: what other robots teach) goes to the
server, so their lessons are seen at once.
"""

from __future__ import annotations

from collections.abc import Collection, Iterator, Mapping, Sequence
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
from eli_kg.memory.sparql_text import inject_into_query, inject_into_where, query_form, reads_only_graphs, updates_by_pattern
from eli_kg.memory.terms import from_ox, to_ox, to_ox_predicate, to_ox_subject
from eli_kg.vocab import PREFIXES, SKOLEM_NS

_GRAPH_FORMATS = {"application/n-triples": ox.RdfFormat.N_TRIPLES, "text/turtle": ox.RdfFormat.TURTLE,
                  "application/rdf+xml": ox.RdfFormat.RDF_XML, "text/plain": ox.RdfFormat.N_TRIPLES}
_RESULT_FORMATS = {"application/sparql-results+json": ox.QueryResultsFormat.JSON,
                   "application/sparql-results+xml": ox.QueryResultsFormat.XML}
_VIRTUOSO_ASK = "__ASK_RETVAL"  # Virtuoso 7 answers ASK as a one-row SELECT of this variable
_KEPT_CLASSES = 1000  # query texts whose "own graphs only?" answer is kept (the program's own are fewer)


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

    def __init__(self, query_url: str, update_url: str | None = None, journal: Path | None = None,
                 own_graphs: Collection[URIRef] = ()) -> None:
        self._query = Endpoint(query_url)
        self._update = Endpoint(update_url or query_url)
        self.url = query_url
        self._journal = Journal(journal) if journal is not None else None
        self._mirror: ox.Store | None = None
        self._own = frozenset(str(graph) for graph in own_graphs)
        self._own_only: dict[str, bool] = {}  # query text -> whether it reads this robot's graphs only
        self.down: str | None = None  # what to tell people while the server cannot be reached

    @classmethod
    def connect(cls, query_url: str, update_url: str | None = None, journal: Path | None = None,
                own_graphs: Collection[URIRef] = ()) -> "SparqlEndpointBackend":
        """Open and check both endpoints with requests that change nothing (ASK {} and an empty
        update), so a wrong URL or a server that is down is said at once, naming the URL; then
        send what an earlier run left in the journal and copy the server's graphs locally."""
        backend = cls(query_url, update_url, journal, own_graphs)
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

    def _write(self, text: str, by_pattern: bool = False) -> None:
        """Journal, send, then apply to the local copy. `by_pattern`: the update has a WHERE (or
        copies a graph), so what it writes depends on what it reads, which the copy may hold older."""
        if self._journal is None:
            self._update.post("update", text)
            return
        self._journal.append(text)
        self._flush()
        if self._mirror is None:
            return
        try:
            self._mirror.update(text)
        except (SyntaxError, OSError, ValueError):
            by_pattern = True  # the copy could not apply it: take the server's result instead
        if by_pattern and self.down is None and self._own:
            self._read_own_again()

    def _read_own_again(self) -> None:
        """This robot's graphs in the local copy replaced by the server's."""
        assert self._mirror is not None
        names = " ".join(f"<{graph}>" for graph in sorted(self._own))
        try:
            reply = self._query.post("query", f"SELECT ?g ?s ?p ?o WHERE {{ VALUES ?g {{ {names} }} GRAPH ?g {{ ?s ?p ?o }} }}")
        except StoreUnreachable as err:
            self._went_down(err)  # the copy keeps its own result until the server is back and copied
            return
        quads = [ox.Quad(row["s"], row["p"], row["o"], row["g"])
                 for row in ox.parse_query_results(reply.body, _RESULT_FORMATS[reply.media_type])]  # type: ignore[union-attr]
        for graph in sorted(self._own):
            self._mirror.clear_graph(ox.NamedNode(graph))
        self._mirror.extend(quads)

    def _reads_own_only(self, text: str) -> bool:
        """Whether a query can be answered from the local copy: it reads this robot's graphs only."""
        if self._mirror is None or not self._own:
            return False
        known = self._own_only.get(text)
        if known is None:
            known = reads_only_graphs(text, self._own, PREFIXES)
            if len(self._own_only) < _KEPT_CLASSES:
                self._own_only[text] = known
        return known

    def _is_own(self, graph: URIRef | None) -> bool:
        return self._mirror is not None and graph is not None and str(graph) in self._own

    def _own_quads(self, graph: URIRef, pattern: Pattern) -> list[ox.Quad]:
        assert self._mirror is not None
        s, p, o = (skolem(term) if term is not None else None for term in pattern)
        return list(self._mirror.quads_for_pattern(None if s is None else to_ox_subject(s),
                                                   None if p is None else to_ox_predicate(p),
                                                   None if o is None else to_ox(o), ox.NamedNode(str(graph))))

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
        if self._reads_own_only(text):
            assert self._mirror is not None
            return self._result_answer(self._mirror.query(full, use_default_graph_as_union=True), form)
        return self._remote(full, form)

    def _remote(self, full: str, form: str) -> QueryAnswer:
        accept = GRAPH_TYPES if form in ("CONSTRUCT", "DESCRIBE") else RESULTS_TYPES
        return self._answer(self._read(full, accept), form)

    def _answer(self, reply: Reply, form: str) -> QueryAnswer:
        try:
            if reply.media_type in _RESULT_FORMATS:
                return self._result_answer(ox.parse_query_results(reply.body, _RESULT_FORMATS[reply.media_type]), form)
            if reply.media_type in _GRAPH_FORMATS:
                return self._result_answer(ox.parse(reply.body, format=_GRAPH_FORMATS[reply.media_type]), form)
        except SyntaxError as err:
            raise StoreError(f"{self.url} answered with malformed {reply.media_type}: {err}") from None
        raise StoreError(f"{self.url} answered in a format memory cannot read ({reply.media_type or 'none given'})")

    @staticmethod
    def _result_answer(result: Any, form: str) -> QueryAnswer:
        """A parsed answer (the server's, or the local copy's own) in Memory's shape."""
        if isinstance(result, ox.QueryBoolean):
            return QueryAnswer("ask", boolean=bool(result))
        if isinstance(result, ox.QuerySolutions):
            names = tuple(var.value for var in result.variables)
            rows = [{name: unskolem(from_ox(solution[i])) for i, name in enumerate(names) if solution[i] is not None}
                    for solution in result]
            if form == "ASK" and names == (_VIRTUOSO_ASK,):
                return QueryAnswer("ask", boolean=bool(rows) and str(rows[0].get(_VIRTUOSO_ASK)) not in ("0", "false"))
            return QueryAnswer("select", vars=names, rows=rows)
        graph = Graph()
        for triple in result:
            graph.add((unskolem(from_ox(triple.subject)), unskolem(from_ox(triple.predicate)),
                       unskolem(from_ox(triple.object))))
        return QueryAnswer("graph", graph=graph)

    def _select(self, text: str) -> list[dict[str, Identifier]]:
        """A query the backend itself writes: to the server (its graphs are not this robot's)."""
        return self._remote(_with_prefixes(text), "SELECT").rows

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        if graph is not None and self._is_own(graph):
            return [(unskolem(from_ox(q.subject)), unskolem(from_ox(q.predicate)), unskolem(from_ox(q.object)))
                    for q in self._own_quads(graph, pattern)]
        names = ("s", "p", "o")
        where = " ".join(f"?{name}" if term is None else _nt(term) for name, term in zip(names, pattern))
        wanted = [f"?{name}" for name, term in zip(names, pattern) if term is None]
        body = f"GRAPH {_graph_ref(graph)} {{ {where} }}" if graph is not None else where
        if not wanted:
            return [pattern] if self._remote(_with_prefixes(f"ASK {{ {body} }}"), "ASK").boolean else []  # type: ignore[list-item]
        rows = self._select(f"SELECT {' '.join(wanted)} WHERE {{ {body} }}")
        found: list[Triple] = []
        for row in rows:
            s, p, o = (term if term is not None else row[name] for name, term in zip(names, pattern))
            found.append((s, p, o))
        return found

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        return bool(self.match(graph, triple))

    def missing(self, graph: URIRef | None, triples: Sequence[Triple]) -> list[Triple]:
        """One question for the lot: which of these triples the graph does not hold."""
        if not triples:
            return []
        if graph is not None and self._is_own(graph):
            return [t for t in triples if not self._own_quads(graph, t)]
        rows = " ".join(f"({i} {_nt(s)} {_nt(p)} {_nt(o)})" for i, (s, p, o) in enumerate(triples))
        pattern = "?s ?p ?o" if graph is None else f"GRAPH {_graph_ref(graph)} {{ ?s ?p ?o }}"
        held = {int(str(row["i"])) for row in self._select(f"SELECT ?i WHERE {{ VALUES (?i ?s ?p ?o) {{ {rows} }} {pattern} }}")}
        return [t for i, t in enumerate(triples) if i not in held]

    def count(self, graph: URIRef | None) -> int:
        if graph is not None and self._is_own(graph):
            return len(self._own_quads(graph, (None, None, None)))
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
        self._write(full, by_pattern=updates_by_pattern(text))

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
