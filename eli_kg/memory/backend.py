"""What a store must do for Memory: the small interface each backend implements.

Graphs are named by IRI, `None` being the default graph (which ELI leaves empty).
Memory builds transactions, ontology loading and backups on top of these primitives.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

from rdflib.store import Store
from rdflib.term import Identifier, Node, URIRef

from eli_kg.memory.answer import QueryAnswer

Triple = tuple[Node, Node, Node]
Pattern = tuple[Node | None, Node | None, Node | None]
Quad = tuple[Node, Node, Node, URIRef | None]


class Backend(Protocol):
    """One store: embedded Oxigraph, rdflib's in-memory store, or a SPARQL 1.1 endpoint."""

    supports_blank_nodes: bool

    def query(self, text: str, bindings: Mapping[str, Identifier]) -> QueryAnswer:
        """Run a query; the default graph is the union of all graphs; QuerySyntaxError if malformed."""

    def update(self, text: str, bindings: Mapping[str, Identifier]) -> None:
        """Run an update with bound variables joined into its WHERE clauses."""

    def add(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """Add triples to one graph in one call."""

    def discard(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """Remove exactly these triples from one graph."""

    def match(self, graph: URIRef | None, pattern: Pattern) -> list[Triple]:
        """The triples of one graph that match the pattern (None matches anything)."""

    def contains(self, graph: URIRef | None, triple: Triple) -> bool:
        """Whether one graph holds the triple."""

    def missing(self, graph: URIRef | None, triples: Sequence[Triple]) -> list[Triple]:
        """The triples of `triples` the graph does not hold, in their order (one question on a server)."""

    def replace(self, graph: URIRef | None, triples: Sequence[Triple]) -> None:
        """Make the graph hold exactly these triples."""

    def snapshot(self, graph: URIRef | None) -> Any:
        """The graph's content in whatever form `restore` takes back most cheaply."""

    def restore(self, graph: URIRef | None, snapshot: Any) -> None:
        """Put a snapshot's content back as the graph's whole content."""

    def count(self, graph: URIRef | None) -> int:
        """Triples in one graph (None: the default graph)."""

    def count_all(self) -> int:
        """Triples in the whole store."""

    def graph_names(self) -> list[URIRef]:
        """The IRIs of every non-empty named graph."""

    def quads(self) -> Iterator[Quad]:
        """Every quad of the store, for backups."""

    def dump_trig(self, path: Path) -> None:
        """Write every graph to one TriG file."""

    def rdflib_store(self) -> Store:
        """An rdflib Store over the same data, for live Graph views."""

    def close(self) -> None:
        """Flush and release the store."""
