"""Reading SPARQL text without executing it: bindings as a VALUES block, graphs an update names.

Bound values are written as N-Triples terms by Oxigraph's own serializer (every quote, brace,
newline and backslash escaped), so a value from a person can never become query syntax.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

from rdflib.term import BNode, Node

from eli_kg.memory.errors import MemoryInputError, QuerySyntaxError
from eli_kg.memory.terms import to_ox

_TOKEN = re.compile(
    r'(?P<string>"""(?:[^"\\]|\\.|"(?!""))*"""|\'\'\'(?:[^\'\\]|\\.|\'(?!\'\'))*\'\'\''
    r'|"(?:[^"\\\n]|\\.)*"|\'(?:[^\'\\\n]|\\.)*\')'
    r"|(?P<iri><[^<>\"{}|^`\\\x00-\x20]*>)"
    r"|(?P<comment>#[^\n]*)"
    r"|(?P<var>[?$][A-Za-z0-9_]+)"
    r"|(?P<word>[A-Za-z_][A-Za-z0-9_\-]*(?::[A-Za-z0-9_\-.%]*)?|:[A-Za-z0-9_\-.%]*)"
    r"|(?P<punct>\S)",
    re.S,
)
_VARIABLE_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def _tokens(text: str) -> list[tuple[str, str, int]]:
    """(kind, text, start) for each token outside whitespace; comments dropped."""
    found = []
    for match in _TOKEN.finditer(text):
        kind = match.lastgroup or "punct"
        if kind != "comment":
            found.append((kind, match.group(0), match.start()))
    return found


def check_variable_names(bindings: Mapping[str, Node]) -> None:
    """Binding names must be plain SPARQL variable names (given without '?')."""
    for name in bindings:
        if not _VARIABLE_NAME.match(name.lstrip("?$")):
            raise MemoryInputError(f"not a SPARQL variable name: {name!r}")


def values_block(bindings: Mapping[str, Node]) -> str:
    """`VALUES (?a ?b) { (<…> "…") }`; blank nodes cannot be bound this way."""
    check_variable_names(bindings)
    names, terms = [], []
    for name, node in bindings.items():
        if isinstance(node, BNode):
            raise MemoryInputError(f"cannot bind ?{name} to a blank node on this store")
        names.append("?" + name.lstrip("?$"))
        terms.append(str(to_ox(node)))
    return f" VALUES ({' '.join(names)}) {{ ({' '.join(terms)}) }} "


def inject_into_where(text: str, bindings: Mapping[str, Node]) -> str:
    """Put a VALUES block at the start of every WHERE group of an update (DELETE/INSERT … WHERE)."""
    if not bindings:
        return text
    block = values_block(bindings)
    tokens = _tokens(text)
    cuts: list[int] = []
    for index, (kind, word, _start) in enumerate(tokens):
        if kind != "word" or word.upper() != "WHERE" or index + 1 >= len(tokens):
            continue
        if index > 0 and tokens[index - 1][1].upper() == "DELETE":
            continue  # DELETE WHERE { quads } takes no VALUES
        if tokens[index + 1][1] == "{":
            cuts.append(tokens[index + 1][2] + 1)
    if not cuts:
        raise QuerySyntaxError("bindings need an update with a WHERE clause (DELETE/INSERT … WHERE { … })",
                               1, 1, 0)
    pieces, last = [], 0
    for cut in cuts:
        pieces += [text[last:cut], block]
        last = cut
    pieces.append(text[last:])
    return "".join(pieces)


def inject_into_query(text: str, bindings: Mapping[str, Node]) -> str:
    """Put a VALUES block first in the query's outermost WHERE group, so bound variables are
    joined there whether or not they are projected; a trailing VALUES where no group takes one."""
    if not bindings:
        return text
    block = values_block(bindings)
    tokens = _tokens(text)
    depth, groups, form = 0, [], ""
    for index, (kind, word, start) in enumerate(tokens):
        upper = word.upper() if kind == "word" else word
        if depth == 0 and not form and upper in _QUERY_FORMS:
            form = upper
        if word == "{":
            if depth == 0:
                after_where = index > 0 and tokens[index - 1][1].upper() == "WHERE"
                groups.append((start, after_where))
            depth += 1
        elif word == "}":
            depth -= 1
    chosen = next((start for start, after_where in groups if after_where), None)
    if form == "CONSTRUCT":
        # CONSTRUCT {template} WHERE? {pattern}: the pattern is the second group; the short form
        # CONSTRUCT WHERE {template} has one group, and a template takes no VALUES.
        chosen = groups[1][0] if len(groups) > 1 else None
    elif chosen is None and groups:
        chosen = groups[0][0]
    if chosen is None:
        return text + block
    return text[: chosen + 1] + block + text[chosen + 1:]


def graphs_named(text: str, default_prefixes: Mapping[str, str] | None = None) -> set[str] | None:
    """The graph IRIs an update may write, or None when it may write any graph
    (`GRAPH ?g`, `ALL`, `NAMED`, `LOAD`)."""
    tokens = _tokens(text)
    prefixes: dict[str, str] = dict(default_prefixes or {})
    iris: set[str] = set()
    for index, (kind, word, _start) in enumerate(tokens):
        upper = word.upper()
        if kind == "word" and upper in ("ALL", "NAMED", "LOAD"):
            return None
        if kind == "word" and upper == "GRAPH" and index + 1 < len(tokens) and tokens[index + 1][0] == "var":
            return None
        if kind == "word" and upper == "PREFIX" and index + 2 < len(tokens) and tokens[index + 2][0] == "iri":
            prefixes[tokens[index + 1][1].rstrip(":")] = tokens[index + 2][1][1:-1]
    for kind, word, _start in tokens:
        if kind == "iri":
            iris.add(word[1:-1])
        elif kind == "word" and ":" in word:
            prefix, _, local = word.partition(":")
            if prefix in prefixes:
                iris.add(prefixes[prefix] + local)
    return iris


_QUERY_FORMS = {"SELECT", "ASK", "CONSTRUCT", "DESCRIBE"}


def query_form(text: str) -> str:
    """SELECT, ASK, CONSTRUCT or DESCRIBE, the first keyword after PREFIX/BASE lines ('' for none)."""
    tokens = _tokens(text)
    index = 0
    while index < len(tokens):
        word = tokens[index][1].upper()
        if word == "PREFIX":
            index += 3
        elif word == "BASE":
            index += 2
        else:
            return word if word in _QUERY_FORMS else ""
    return ""


def is_query(text: str) -> bool:
    """True for SELECT/ASK/CONSTRUCT/DESCRIBE, False for an update (after PREFIX/BASE lines)."""
    return bool(query_form(text))


def rename_graphs(text: str, renames: Mapping[str, str], default_prefixes: Mapping[str, str] | None = None) -> str:
    """The text with each IRI of `renames` (written <…> or as a prefixed name) replaced by the
    IRI it maps to, written <…>; strings, comments and every other token are left as they are."""
    tokens = _tokens(text)
    prefixes: dict[str, str] = dict(default_prefixes or {})
    for index, (kind, word, _start) in enumerate(tokens):
        if kind == "word" and word.upper() == "PREFIX" and index + 2 < len(tokens) and tokens[index + 2][0] == "iri":
            prefixes[tokens[index + 1][1].rstrip(":")] = tokens[index + 2][1][1:-1]
    pieces, last = [], 0
    for kind, word, start in tokens:
        iri, length = None, len(word)
        if kind == "iri":
            iri = word[1:-1]
        elif kind == "word" and ":" in word:
            name = word.rstrip(".")  # a prefixed name cannot end in '.': that is the triple's end
            prefix, _, local = name.partition(":")
            if prefix in prefixes:
                iri, length = prefixes[prefix] + local, len(name)
        if iri is not None and iri in renames:
            pieces += [text[last:start], f"<{renames[iri]}>"]
            last = start + length
    pieces.append(text[last:])
    return "".join(pieces)
