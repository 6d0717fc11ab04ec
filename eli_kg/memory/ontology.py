"""Reading the user's ontology files (Turtle, RDF/XML) into triples, or saying file and line.

Files are parsed by Oxigraph; an RDF/XML error without a position is located by expat.
"""

from __future__ import annotations

import re
import xml.parsers.expat
from pathlib import Path

import pyoxigraph as ox

from eli_kg.memory.backend import Triple
from eli_kg.memory.errors import OntologyError
from eli_kg.memory.terms import from_ox

FORMATS: dict[str, ox.RdfFormat] = {
    ".ttl": ox.RdfFormat.TURTLE,
    ".owl": ox.RdfFormat.RDF_XML,
    ".rdf": ox.RdfFormat.RDF_XML,
    ".nt": ox.RdfFormat.N_TRIPLES,
}


def ontology_files(folder: Path) -> list[Path]:
    """Every ontology file in the folder (not its subfolders), in name order."""
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in FORMATS)


_QUOTED = re.compile(r"<([^<>\s]+)>|'([^']+)'|\"([^\"]+)\"|^(.+?) is not a valid")


def _xml_error_line(path: Path, reason: str) -> int | None:
    """Where an RDF/XML file breaks: expat's line for XML that is not well-formed; for an
    RDF error (Oxigraph gives no position) the first line holding the value it quotes."""
    data = path.read_bytes()
    parser = xml.parsers.expat.ParserCreate()
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as err:
        return err.lineno
    quoted = [next(g for g in match.groups() if g) for match in _QUOTED.finditer(reason)]
    lines = data.decode("utf-8", "replace").splitlines()
    for value in sorted(quoted, key=len, reverse=True):
        for number, line in enumerate(lines, start=1):
            if value in line or value.rsplit("#", 1)[-1] in line.split('"'):
                return number
    return None


def parse_ontology_file(path: Path) -> list[Triple]:
    """The file's triples as rdflib terms; OntologyError(path, line, reason) when it does not parse."""
    fmt = FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise OntologyError(path, None, f"not an ontology file (use {', '.join(sorted(FORMATS))})")
    try:
        data = path.read_bytes()
    except OSError as err:
        raise OntologyError(path, None, f"cannot read: {err.strerror or err}") from None
    try:
        quads = list(ox.parse(data, format=fmt, base_iri=path.resolve().as_uri()))
    except SyntaxError as err:
        reason = str(err.args[0]) if err.args else str(err)
        line = err.lineno if err.lineno else (_xml_error_line(path, reason) if fmt == ox.RdfFormat.RDF_XML else None)
        raise OntologyError(path, line, reason) from None
    return [(from_ox(q.subject), from_ox(q.predicate), from_ox(q.object)) for q in quads]
