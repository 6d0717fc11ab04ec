"""Memory: ELI's one RDF dataset, with its named graphs, over whichever store the setting names.

Each robot of a fleet has its own SCENE and DIALOG graphs (`robot_graph`): the methods taking a
GraphName, and query and update text naming <…/graph/scene> or eligraph:dialog, reach this
robot's; every other graph is shared by the robots on one store.

Writes inside `transaction()` apply together or not at all: each change records its inverse
(the triples it really added, removed or replaced), and an escaping exception plays them back.
The ONTOLOGY graph is the union of every file in ontology/, rebuilt whenever a file is (re)loaded.
Each file's last good triples are also kept, as one N-Triples literal (prov:value) in a small graph
`<…/graph/ontology/FILE>`, so reloading one file replaces only its own triples, across restarts too.
"""

from __future__ import annotations

import contextlib
import hashlib
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from typing import Literal as Kind

import pyoxigraph as ox
from rdflib import Graph
from rdflib.namespace import PROV
from rdflib.term import Identifier, Literal, Node, URIRef

from eli_kg.memory.answer import QueryAnswer
from eli_kg.memory.backend import Backend, Pattern, Triple
from eli_kg.memory.errors import MemoryInputError, OntologyError, QuerySyntaxError
from eli_kg.memory.graphs import GraphName, is_ontology_file_graph, ontology_file_graph, robot_graph, robot_graphs
from eli_kg.memory.ontology import FORMATS, ontology_files, parse_ontology_file
from eli_kg.memory.rdflib_backend import check_query_syntax, check_update_syntax
from eli_kg.memory.settings import StoreSetting, parse_setting, robot_id
from eli_kg.memory.sparql_text import graphs_named, rename_graphs
from eli_kg.memory.terms import from_ox, from_ox_graph, to_ox, to_ox_predicate, to_ox_subject
from eli_kg.last_good import user_data_folder
from eli_kg.paths import ONTOLOGY_DIR
from eli_kg.vocab import GRAPH_NS, PREFIXES
from eli_kg.watch import FileWatch

IMPORT_FORMATS: dict[str, ox.RdfFormat] = {
    ".trig": ox.RdfFormat.TRIG, ".nq": ox.RdfFormat.N_QUADS, ".ttl": ox.RdfFormat.TURTLE,
    ".nt": ox.RdfFormat.N_TRIPLES, ".owl": ox.RdfFormat.RDF_XML, ".rdf": ox.RdfFormat.RDF_XML,
}


@dataclass(frozen=True)
class Written:
    """Triples one write added (`added`) or removed from one graph (None: the default graph)."""

    added: bool
    graph: URIRef | None
    triples: tuple[Triple, ...]


@dataclass(frozen=True)
class _Undo:
    """The inverse of one change: triples to take out again or put back, or (for "replaced")
    the graph's old content as the store's own snapshot."""

    kind: Kind["added", "removed", "replaced"]
    graph: URIRef | None
    triples: Any


def journal_path(setting: StoreSetting, robot: str) -> Path:
    """Where this robot journals its writes to this server: <user data folder>/journal/ROBOT-HASH.jsonl
    (one file per robot and update endpoint, so queued lessons go back to the server they were for)."""
    endpoint = setting.update_location or setting.location
    return user_data_folder() / "journal" / f"{robot}-{hashlib.sha1(endpoint.encode()).hexdigest()[:10]}.jsonl"


def _open_backend(setting: StoreSetting, robot: str, read_only: bool = False) -> Backend:
    if setting.kind == "memory":
        from eli_kg.memory.rdflib_backend import RdflibMemoryBackend

        return RdflibMemoryBackend()
    if setting.kind == "sparql":
        from eli_kg.memory.sparql_backend import SparqlEndpointBackend

        return SparqlEndpointBackend.connect(setting.location, setting.update_location or None,
                                             journal_path(setting, robot),
                                             [robot_graph(robot, name) for name in GraphName if name.per_robot])
    from eli_kg.memory.oxigraph_backend import OxigraphBackend

    return OxigraphBackend.open_folder(Path(setting.location), read_only=read_only)


class Memory:
    """Everything the robot knows, as named graphs of one dataset; see DESIGN.md, Memory."""

    def __init__(self, backend: Backend, setting: StoreSetting, robot: str | None = None) -> None:
        self._backend = backend
        self.setting = setting
        self.robot = robot_id(robot)
        self._own_graphs = robot_graphs(self.robot)
        self._renamed: dict[str, str] = {}  # query text -> the same naming this robot's graphs
        self._depth = 0
        self._undo: list[_Undo] = []
        self._changed: dict[URIRef | None, int] = {}  # graph -> writes by this process (None: an update, any graph)
        self.ontology_problems: tuple[OntologyError, ...] = ()
        self._ontology_watch: FileWatch | None = None

    @classmethod
    def open(cls, setting: str | None = None, *, ontology: Path | None = ONTOLOGY_DIR,
             read_only: bool = False, robot: str | None = None) -> "Memory":
        """Open the store the setting names (None: $ELI_MEMORY or the default folder) as robot
        `robot` (None: $ELI_ROBOT or the host name) and load the ontology folder; files that do
        not parse are kept in `ontology_problems`.
        A store that cannot be used is a StoreError (in use, read-only, disk full).
        `read_only` (an embedded folder only) opens it for queries, ontology as stored."""
        parsed = parse_setting(setting)
        robot = robot_id(robot)
        if read_only and parsed.kind != "folder":
            raise MemoryInputError(f"only an embedded store folder opens read-only, not {parsed.kind!r}")
        memory = cls(_open_backend(parsed, robot, read_only), parsed, robot)
        if ontology is not None and not read_only:
            memory._ontology_watch = FileWatch(Path(ontology), *(f"*{suffix}" for suffix in FORMATS))
            try:
                with memory.transaction():
                    memory.ontology_problems = memory.load_ontology(ontology)
            except BaseException:
                with contextlib.suppress(MemoryInputError):  # the first error is the one to report
                    memory._backend.close()
                raise
            if parsed.kind == "sparql":
                memory._check_union_default_graph()
        return memory

    def _check_union_default_graph(self) -> None:
        """Queries without GRAPH must see every graph: refuse a server whose default graph is not
        their union (oxigraph serve without --union-default-graph), before a turn gets it wrong."""
        if self.query("ASK { GRAPH ?g { ?s ?p ?o } }").boolean and not self.query("ASK { ?s ?p ?o }").boolean:
            self.close()
            raise MemoryInputError(f"SPARQL endpoint {self.setting.location}: its default graph is not the union "
                                   f"of its graphs (start oxigraph serve with --union-default-graph)")

    def describe(self) -> str:
        """Where this memory lives and which robot's it is, for messages."""
        where = {"folder": f"embedded store in {self.setting.location}", "memory": "in-process memory",
                 "sparql": f"SPARQL endpoint {self.setting.location}"}[self.setting.kind]
        if self.setting.update_location:
            where += f" (updates to {self.setting.update_location})"
        return f"{where}, robot {self.robot}"

    def unreachable(self) -> str | None:
        """While a memory server cannot be reached: what to tell people (writes wait in the journal)."""
        down = getattr(self._backend, "down", None)
        return down if isinstance(down, str) else None

    def iri(self, name: GraphName) -> URIRef:
        """The graph IRI `name` stands for here: this robot's own for SCENE and DIALOG."""
        return robot_graph(self.robot, name)

    def _own(self, sparql: str) -> str:
        """The text with the names of per-robot graphs turned into this robot's graphs."""
        renamed = self._renamed.get(sparql)
        if renamed is None:
            renamed = rename_graphs(sparql, self._own_graphs, PREFIXES)
            if len(self._renamed) < 1000:  # the program's own queries; a CLI's are few
                self._renamed[sparql] = renamed
        return renamed

    # reading
    def graph(self, name: GraphName) -> Graph:
        """A live rdflib view of one named graph (the ONTOLOGY view is rebuilt from the files)."""
        return Graph(store=self._backend.rdflib_store(), identifier=self.iri(name))

    def query(self, sparql: str, bindings: Mapping[str, Identifier] | None = None) -> QueryAnswer:
        """Run SELECT/ASK/CONSTRUCT/DESCRIBE; without GRAPH the default graph is every graph's union.
        Values from people go in `bindings` (name without '?' -> rdflib term), never into the text."""
        own = self._own(sparql)
        try:
            return self._backend.query(own, bindings or {})
        except QuerySyntaxError:
            self._raise_at_original_position(sparql, own, check_query_syntax)
            raise

    def count(self, name: GraphName | None = None) -> int:
        """Triples in one graph, or in the whole store (per-file ontology graphs included)."""
        return self._backend.count_all() if name is None else self._backend.count(self.iri(name))

    # writing
    def changes(self, name: GraphName) -> int | None:
        """A number that grows whenever this process writes graph `name` (or runs any update), so
        what was read from it can be kept until it grows; None for a store other processes may
        write too (a SPARQL server), whose reads cannot be kept. (An embedded folder is locked to
        one process; `memory:` lives in it.)"""
        if self.setting.kind == "sparql":
            return None
        return self._changed.get(self.iri(name), 0) + self._changed.get(None, 0)

    def _wrote(self, graph: URIRef | None) -> None:
        self._changed[graph] = self._changed.get(graph, 0) + 1

    def update(self, sparql: str, bindings: Mapping[str, Identifier] | None = None) -> None:
        """Run a SPARQL 1.1 Update; bound variables are joined into each WHERE clause."""
        own = self._own(sparql)
        self._wrote(None)  # before: a failed update may still have written part of it
        if self._depth:
            for graph in self._graphs_written_by(own):
                self._undo.append(_Undo("replaced", graph, self._backend.snapshot(graph)))
        try:
            self._backend.update(own, bindings or {})
        except QuerySyntaxError:
            self._raise_at_original_position(sparql, own, check_update_syntax)
            raise

    @staticmethod
    def _raise_at_original_position(text: str, own: str, check: Callable[[str], None]) -> None:
        """A syntax error is said at its place in the text as given, not as renamed for this robot."""
        if own != text:
            check(text)

    def add(self, name: GraphName, triples: Iterable[tuple[Node, Node, Node]]) -> None:
        """Add triples to one graph in one bulk call."""
        graph, batch = self.iri(name), list(dict.fromkeys(triples))
        if self._depth:
            batch = self._backend.missing(graph, batch)
            self._undo.append(_Undo("added", graph, tuple(batch)))
        if batch:
            self._wrote(graph)
            self._backend.add(graph, batch)

    def remove(self, name: GraphName, pattern: Pattern) -> None:
        """Remove every triple of one graph that matches the pattern (None matches anything)."""
        graph = self.iri(name)
        found = self._backend.match(graph, pattern)
        if self._depth:
            self._undo.append(_Undo("removed", graph, tuple(found)))
        if found:
            self._wrote(graph)
            self._backend.discard(graph, found)

    def replace_graph(self, name: GraphName, triples: Iterable[tuple[Node, Node, Node]]) -> None:
        """Swap one graph's whole content for these triples (the scene, every perception cycle)."""
        self._replace(self.iri(name), list(dict.fromkeys(triples)))

    def _replace(self, graph: URIRef, triples: list[Triple]) -> None:
        if self._depth:
            self._undo.append(_Undo("replaced", graph, self._backend.snapshot(graph)))
        self._wrote(graph)
        self._backend.replace(graph, triples)

    @contextlib.contextmanager
    def transaction(self) -> Iterator[None]:
        """Changes inside apply together: if an exception escapes, every one is undone.
        Nested transactions join the outermost one."""
        self._depth += 1
        mark = len(self._undo)
        try:
            yield
        except BaseException:
            self._roll_back(mark)
            raise
        finally:
            self._depth -= 1
            if not self._depth:
                self._undo.clear()

    @contextlib.contextmanager
    def recording(self) -> Iterator[list[Written]]:
        """Inside a transaction: every triple added or removed inside, in order, as `Written`
        (a lesson's record of what it changed, so it can be undone later)."""
        written: list[Written] = []
        with self.transaction():
            mark = len(self._undo)
            yield written
            for undo in self._undo[mark:]:
                if undo.kind != "replaced" and undo.triples:
                    written.append(Written(undo.kind == "added", undo.graph, tuple(undo.triples)))

    def _roll_back(self, mark: int) -> None:
        while len(self._undo) > mark:
            undo = self._undo.pop()
            self._wrote(undo.graph)
            if undo.kind == "added" and undo.triples:
                self._backend.discard(undo.graph, list(undo.triples))
            elif undo.kind == "removed" and undo.triples:
                self._backend.add(undo.graph, list(undo.triples))
            elif undo.kind == "replaced":
                self._backend.restore(undo.graph, undo.triples)

    def _graphs_written_by(self, sparql: str) -> list[URIRef | None]:
        named = graphs_named(sparql, PREFIXES)
        existing = self._backend.graph_names()
        if named is None:
            return [None, *existing]
        mentioned = [URIRef(iri) for iri in sorted(named) if iri.startswith(GRAPH_NS) or URIRef(iri) in existing]
        return [None, *mentioned]

    # ontology
    def load_ontology(self, folder: Path = ONTOLOGY_DIR) -> tuple[OntologyError, ...]:
        """Load every file of the ontology folder and rebuild the ONTOLOGY graph; a file that does
        not parse keeps its last good triples and is returned as a problem (file, line, reason)."""
        problems: list[OntologyError] = []
        files = ontology_files(Path(folder))
        for path in files:
            try:
                self._record_ontology_file(path, parse_ontology_file(path))
            except OntologyError as problem:
                problems.append(problem)
        present = {ontology_file_graph(p.name) for p in files}
        for graph in self._backend.graph_names():
            if is_ontology_file_graph(graph) and graph not in present:
                self._replace(graph, [])
        self._rebuild_ontology_union()
        return tuple(problems)

    def reload_edited_ontology(self) -> tuple[OntologyError, ...]:
        """Between turns: if a file of the ontology folder loaded at open changed, load the folder
        again (all or nothing); the problems (file, line, reason) of files that keep old triples."""
        watch = self._ontology_watch
        if watch is None or not watch.changed():
            return ()
        with self.transaction():
            self.ontology_problems = self.load_ontology(watch.folder)
        return self.ontology_problems

    def reload_ontology_file(self, path: Path) -> None:
        """Re-read one edited file, replacing only its triples; OntologyError leaves all as it was."""
        path = Path(path)
        self._record_ontology_file(path, parse_ontology_file(path))
        self._rebuild_ontology_union()

    def _record_ontology_file(self, path: Path, triples: list[Triple]) -> None:
        """Keep the file's last good triples as one N-Triples literal in its own small graph."""
        graph = ontology_file_graph(path.name)
        data = ox.serialize([ox.Triple(to_ox_subject(s), to_ox_predicate(p), to_ox(o)) for s, p, o in triples],
                            format=ox.RdfFormat.N_TRIPLES)
        self._replace(graph, [(graph, PROV.value, Literal((data or b"").decode("utf-8")))])

    def _rebuild_ontology_union(self) -> None:
        union: dict[Triple, None] = {}
        for graph in self._backend.graph_names():
            if not is_ontology_file_graph(graph):
                continue
            for _s, _p, text in self._backend.match(graph, (graph, PROV.value, None)):
                for q in ox.parse(str(text), format=ox.RdfFormat.N_TRIPLES):
                    union[(from_ox(q.subject), from_ox(q.predicate), from_ox(q.object))] = None
        self._replace(GraphName.ONTOLOGY.iri, list(union))

    # backup
    def export_trig(self, path: Path) -> None:
        """Write every graph (per-file ontology graphs too) to one TriG file."""
        try:
            self._backend.dump_trig(Path(path))
        except OSError as err:
            raise MemoryInputError(f"cannot write {path}: {err.strerror or err}") from None

    def import_file(self, path: Path, into: GraphName | None = None) -> int:
        """Restore from a backup: each graph in the file replaces that graph, all together.
        Triples outside any graph go `into` the graph given (needed for Turtle files); a graph
        named <…/graph/scene> or <…/graph/dialog> is this robot's. Returns the number of triples read."""
        path = Path(path)
        fmt = IMPORT_FORMATS.get(path.suffix.lower())
        if fmt is None:
            raise MemoryInputError(f"{path}: cannot import this kind of file (use {', '.join(sorted(IMPORT_FORMATS))})")
        try:
            quads = list(ox.parse(path=str(path), format=fmt))
        except SyntaxError as err:
            line = f":{err.lineno}" if err.lineno else ""
            raise MemoryInputError(f"{path}{line}: {err.args[0] if err.args else err}") from None
        except OSError as err:
            raise MemoryInputError(f"cannot read {path}: {err.strerror or err}") from None
        graphs: dict[URIRef | None, list[Triple]] = {}
        for q in quads:
            graph = from_ox_graph(q.graph_name)
            graph = URIRef(self._own_graphs[graph]) if graph is not None and graph in self._own_graphs else graph
            graphs.setdefault(graph, []).append((from_ox(q.subject), from_ox(q.predicate), from_ox(q.object)))
        if None in graphs:
            if into is None:
                raise MemoryInputError(f"{path}: has triples outside any named graph; say which graph they go into")
            graphs.setdefault(self.iri(into), []).extend(graphs.pop(None))
        with self.transaction():
            for graph, triples in graphs.items():
                assert graph is not None  # the default graph's triples went into `into` above
                self._replace(graph, list(dict.fromkeys(triples)))
        return len(quads)

    # lifetime
    def close(self) -> None:
        """Flush and release the store (an embedded folder can then be opened by another process)."""
        self._backend.close()

    def __enter__(self) -> "Memory":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
