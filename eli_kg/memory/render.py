"""Query answers as text for people and programs: a table, SPARQL JSON/CSV results, Turtle."""

from __future__ import annotations

import csv
import io
import json

from rdflib import Graph
from rdflib.term import BNode, Literal, Node, URIRef

from eli_kg.memory.answer import QueryAnswer
from eli_kg.vocab import PREFIXES

FORMATS = ("table", "json", "csv", "ttl")


class RenderError(ValueError):
    """The asked format does not fit this kind of answer (e.g. CSV for a CONSTRUCT)."""


def short(node: Node | None) -> str:
    """A term as people read it: prefixed IRI, literal's text, _:label, empty when unbound."""
    if node is None:
        return ""
    if isinstance(node, URIRef):
        for prefix, ns in PREFIXES.items():
            if node.startswith(ns) and all(c.isalnum() or c in "_-" for c in node[len(ns):]):
                return f"{prefix}:{node[len(ns):]}"
        return f"<{node}>"
    if isinstance(node, BNode):
        return f"_:{node}"
    return str(node)


def _json_term(node: Node) -> dict[str, str]:
    if isinstance(node, URIRef):
        return {"type": "uri", "value": str(node)}
    if isinstance(node, BNode):
        return {"type": "bnode", "value": str(node)}
    assert isinstance(node, Literal)
    term = {"type": "literal", "value": str(node)}
    if node.language:
        term["xml:lang"] = node.language
    elif node.datatype is not None:
        term["datatype"] = str(node.datatype)
    return term


def _graph_text(graph: Graph, fmt: str) -> str:
    for prefix, ns in PREFIXES.items():
        graph.bind(prefix, ns)
    return graph.serialize(format=fmt)


def _table(answer: QueryAnswer) -> str:
    headers = list(answer.vars)
    cells = [[" ".join(short(row.get(v)).split()) for v in headers] for row in answer.rows]
    widths = [max([len(h), *(len(r[i]) for r in cells)]) for i, h in enumerate(headers)]
    lines = [" | ".join(h.ljust(w) for h, w in zip(headers, widths)),
             "-+-".join("-" * w for w in widths)]
    lines += [" | ".join(c.ljust(w) for c, w in zip(row, widths)) for row in cells]
    count = len(answer.rows)
    lines.append(f"({count} row{'s' if count != 1 else ''})")
    return "\n".join(lines) + "\n"


def render(answer: QueryAnswer, fmt: str = "table") -> str:
    """The answer in one of FORMATS; RenderError when the format does not fit the answer."""
    if answer.kind == "graph":
        assert answer.graph is not None
        if fmt in ("table", "ttl"):
            return _graph_text(answer.graph, "turtle")
        if fmt == "json":
            return _graph_text(answer.graph, "json-ld")
        raise RenderError("a CONSTRUCT or DESCRIBE answer is a graph: use --format ttl or json")
    if answer.kind == "ask":
        if fmt == "json":
            return json.dumps({"head": {}, "boolean": bool(answer.boolean)}) + "\n"
        if fmt == "ttl":
            raise RenderError("an ASK answer is yes or no: use --format table, json or csv")
        return ("true" if answer.boolean else "false") + "\n"
    if fmt == "table":
        return _table(answer)
    if fmt == "json":
        bindings = [{v: _json_term(n) for v, n in row.items()} for row in answer.rows]
        return json.dumps({"head": {"vars": list(answer.vars)}, "results": {"bindings": bindings}},
                          ensure_ascii=False, indent=1) + "\n"
    if fmt == "csv":
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\r\n")
        writer.writerow(answer.vars)
        for row in answer.rows:
            writer.writerow(["" if row.get(v) is None else str(row[v]) for v in answer.vars])
        return out.getvalue()
    raise RenderError("a SELECT answer is a table: use --format table, json or csv")
