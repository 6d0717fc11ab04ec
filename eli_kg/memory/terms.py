"""Conversion between rdflib terms (the API others see) and pyoxigraph terms (the fast store).

Strings come back exactly as they went in; typed literals come back as rdflib builds them
from the same value (Oxigraph keeps typed values in canonical form, e.g. "0.50" -> 0.5).
"""

from __future__ import annotations

import pyoxigraph as ox
from rdflib.term import BNode, Identifier, Literal, Node, URIRef

XSD_STRING = "http://www.w3.org/2001/XMLSchema#string"
RDF_LANG_STRING = "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString"

OxTerm = ox.NamedNode | ox.BlankNode | ox.Literal
# the datatypes memory holds most, built once: a URIRef checks its IRI each time it is made,
# and a turn reads hundreds of numbers (the scene's coordinates, sizes and colour shares)
_XSD = "http://www.w3.org/2001/XMLSchema#"
_DATATYPES = {iri: URIRef(iri) for iri in (f"{_XSD}{name}" for name in
              ("double", "decimal", "integer", "int", "boolean", "dateTime", "float", "long", "nonNegativeInteger"))}


def to_ox(node: Node) -> OxTerm:
    """An rdflib URIRef, BNode or Literal as the equal Oxigraph term."""
    if isinstance(node, URIRef):
        return ox.NamedNode(str(node))
    if isinstance(node, BNode):
        return ox.BlankNode(str(node))
    if isinstance(node, Literal):
        if node.language:
            return ox.Literal(str(node), language=node.language)
        if node.datatype is not None:
            return ox.Literal(str(node), datatype=ox.NamedNode(str(node.datatype)))
        return ox.Literal(str(node))
    raise TypeError(f"not an RDF term memory can hold: {node!r}")


def to_ox_subject(node: Node) -> ox.NamedNode | ox.BlankNode:
    """A triple's subject as the equal Oxigraph term (a literal cannot be one)."""
    term = to_ox(node)
    if isinstance(term, ox.Literal):
        raise TypeError(f"a literal cannot be a triple's subject: {node!r}")
    return term


def to_ox_predicate(node: Node) -> ox.NamedNode:
    """A triple's predicate as the equal Oxigraph IRI (only an IRI can be one)."""
    if not isinstance(node, URIRef):
        raise TypeError(f"only an IRI can be a triple's predicate: {node!r}")
    return ox.NamedNode(str(node))


def to_ox_graph(graph: URIRef | None) -> ox.NamedNode | ox.DefaultGraph:
    """A graph IRI as an Oxigraph graph name; None is the default graph."""
    return ox.DefaultGraph() if graph is None else ox.NamedNode(str(graph))


def from_ox(term: OxTerm | ox.Triple) -> Identifier:
    """An Oxigraph term as the equal rdflib term, lexical form untouched (a quoted triple is refused)."""
    if isinstance(term, ox.NamedNode):
        return URIRef(term.value)
    if isinstance(term, ox.BlankNode):
        return BNode(term.value)
    if isinstance(term, ox.Literal):
        if term.language:
            return Literal(term.value, lang=term.language)
        datatype = term.datatype.value
        if datatype == XSD_STRING:
            return Literal(term.value)
        return Literal(term.value, datatype=_DATATYPES.get(datatype) or URIRef(datatype))
    raise TypeError(f"Oxigraph term memory does not handle: {term!r}")


def from_ox_graph(graph: ox.NamedNode | ox.BlankNode | ox.DefaultGraph) -> URIRef | None:
    """An Oxigraph graph name as a graph IRI; the default graph is None."""
    if isinstance(graph, ox.DefaultGraph):
        return None
    return URIRef(graph.value)
