"""What a store must do for Memory: the small interface each backend implements.

Graphs are named by IRI, `None` being the default graph (which ELI leaves empty).
Memory builds transactions, ontology loading and backups on top of these primitives.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

from rdflib.store import Store
from rdflib.term import Node, URIRef

from eli_kg.memory.answer import QueryAnswer

Triple = tuple[Node, Node, Node]
Pattern = tuple[Node | None, Node | None, Node | None]
Quad = tuple[Node, Node, Node, URIRef | None]


class Backend(Protocol):
    """One store: embedded Oxigraph, rdflib's in-memory store, or a SPARQL 1.1 endpoint."""

    supports_blank_nodes: bool

    def query(self, text: str, bindings: Mapping[str, Node]) -> QueryAnswer: ...

    def update(self, text: str, bindings: Mapping[str, Node]) -> None: ...

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None: ...

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None: ...

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]: ...

    def contains(self, graph: URIRef | None, triple: Triple) -> bool: ...

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None: ...

    def snapshot(self, graph: URIRef | None) -> Any: ...

    def restore(self, graph: URIRef | None, snapshot: Any) -> None: ...

    def count(self, graph: URIRef | None) -> int: ...

    def count_all(self) -> int: ...

    def graph_names(self) -> list[URIRef]: ...

    def quads(self) -> Iterator[Quad]: ...

    def dump_trig(self, path: Path) -> None: ...

    def rdflib_store(self) -> Store: ...

    def close(self) -> None: ...
