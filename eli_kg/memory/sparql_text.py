"""Reading SPARQL text without executing it: bindings as a VALUES block, graphs an update names.

Bound values are written as N-Triples terms by Oxigraph's own serializer (every quote, brace,
newline and backslash escaped), so a value from a person can never become query syntax.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Mapping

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


_BETWEEN_GRAPHS = {"OPTIONAL", "UNION", "MINUS"}  # may join GRAPH blocks without reading a graph themselves


def reads_only_graphs(text: str, graphs: Collection[str], default_prefixes: Mapping[str, str] | None = None) -> bool:
    """True when the query (SELECT, ASK or CONSTRUCT) can read nothing but the named graphs
    `graphs`: every pattern of its WHERE group sits in a `GRAPH <one of them> { … }` block, with
    only OPTIONAL/UNION/MINUS, groups, FILTER(…)/BIND(…) without patterns and VALUES between.
    False whenever unsure (a pattern on the default graph, GRAPH ?g, FROM, SERVICE, a subquery)."""
    tokens = _tokens(text)
    prefixes: dict[str, str] = dict(default_prefixes or {})

    def iri(index: int) -> str | None:
        kind, word, _start = tokens[index]
        if kind == "iri":
            return word[1:-1]
        prefix, colon, local = word.partition(":")
        return prefixes[prefix] + local if kind == "word" and colon and prefix in prefixes else None

    for index, (kind, word, _start) in enumerate(tokens):
        upper = word.upper() if kind == "word" else word
        if upper == "PREFIX" and index + 2 < len(tokens) and tokens[index + 2][0] == "iri":
            prefixes[tokens[index + 1][1].rstrip(":")] = tokens[index + 2][1][1:-1]
        elif upper in ("SERVICE", "FROM", "LOAD"):
            return False
        elif upper == "GRAPH" and (index + 1 >= len(tokens) or iri(index + 1) not in graphs):
            return False
    form = query_form(text)
    groups = _top_level_groups(tokens)
    wanted = 1 if form == "CONSTRUCT" else 0  # CONSTRUCT's first group is its template
    if form not in ("SELECT", "ASK", "CONSTRUCT") or len(groups) <= wanted:
        return False
    start, end = groups[wanted]
    later = [t[1].upper() for t in tokens[end:]]
    if len(groups) > wanted + 1 and "VALUES" not in later:
        return False  # only a trailing VALUES block may follow the WHERE group
    return _only_graph_blocks(tokens, start + 1, end)


def _top_level_groups(tokens: list[tuple[str, str, int]]) -> list[tuple[int, int]]:
    """(index of '{', index of its '}') for each outermost brace group."""
    groups, depth, opened = [], 0, 0
    for index, (_kind, word, _start) in enumerate(tokens):
        if word == "{":
            if depth == 0:
                opened = index
            depth += 1
        elif word == "}":
            depth -= 1
            if depth == 0:
                groups.append((opened, index))
    return groups


def _closing(tokens: list[tuple[str, str, int]], index: int, opening: str, closing: str) -> int:
    """The index of the token closing the bracket opened at `index` (len(tokens) if none)."""
    depth = 0
    for at in range(index, len(tokens)):
        if tokens[at][1] == opening:
            depth += 1
        elif tokens[at][1] == closing:
            depth -= 1
            if depth == 0:
                return at
    return len(tokens)


def _only_graph_blocks(tokens: list[tuple[str, str, int]], index: int, end: int) -> bool:
    """Whether tokens[index:end] (inside a WHERE group) read graphs only through GRAPH blocks
    (whose names the caller checked)."""
    while index < end:
        kind, word, _start = tokens[index]
        upper = word.upper() if kind == "word" else word
        if upper in ("{", "}", ".") or upper in _BETWEEN_GRAPHS:
            index += 1
        elif upper == "GRAPH" and index + 2 < end and tokens[index + 2][1] == "{":
            close = _closing(tokens, index + 2, "{", "}")
            if any(t[1].upper() == "SELECT" for t in tokens[index + 2:close]):
                return False  # a subquery: which graph it reads is not worth guessing
            index = close + 1
        elif upper in ("FILTER", "BIND") and index + 1 < end:
            at = index + 1
            if tokens[at][1] != "(" and at + 1 < end and tokens[at][0] in ("word", "iri") \
                    and tokens[at][1].upper() not in ("EXISTS", "NOT") and tokens[at + 1][1] == "(":
                at += 1  # FILTER regex(…), FILTER <function>(…)
            if tokens[at][1] != "(":
                return False
            close = _closing(tokens, at, "(", ")")
            if any(t[1] == "{" for t in tokens[at:close]):
                return False  # (NOT) EXISTS { … } on the default graph
            index = close + 1
        elif upper == "VALUES" and index + 1 < end:
            at = index + 1
            if tokens[at][1] == "(":
                at = _closing(tokens, at, "(", ")") + 1
            elif tokens[at][0] == "var":
                at += 1
            if at >= end or tokens[at][1] != "{":
                return False
            index = _closing(tokens, at, "{", "}") + 1
        else:
            return False  # a triple pattern on the default graph, a subquery, EXISTS, …
    return True


_PATTERN_WORDS = {"WHERE", "USING", "WITH", "ADD", "MOVE", "COPY", "LOAD"}


def updates_by_pattern(text: str) -> bool:
    """Whether what an update writes depends on what it reads (a WHERE, or a graph copied into
    another), unlike INSERT DATA, DELETE DATA, DROP, CLEAR and CREATE."""
    return any(kind == "word" and word.upper() in _PATTERN_WORDS for kind, word, _start in _tokens(text))
