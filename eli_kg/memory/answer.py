"""The answer to one SPARQL query, the same shape whichever store answered it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from rdflib import Graph
from rdflib.term import Identifier, Node, URIRef

AnswerKind = Literal["select", "ask", "graph"]


@dataclass(frozen=True)
class QueryAnswer:
    """SELECT fills `vars` and `rows` (unbound variables are absent from a row); ASK fills
    `boolean`; CONSTRUCT and DESCRIBE fill `graph`."""

    kind: AnswerKind
    vars: tuple[str, ...] = ()
    rows: list[dict[str, Identifier]] = field(default_factory=list)
    boolean: bool | None = None
    graph: Graph | None = None

    def column(self, var: str) -> list[Identifier | None]:
        """Every row's value of one variable, None where unbound."""
        return [row.get(var) for row in self.rows]


def as_iri(term: Node | None) -> URIRef:
    """An answer's term where the query can only bind an IRI, typed as one; TypeError if not."""
    if not isinstance(term, URIRef):
        raise TypeError(f"the query bound {term!r} where it can only bind an IRI")
    return term
