"""The named graphs that keep kinds of state apart in the one memory (DESIGN.md, Memory)."""

from __future__ import annotations

import enum
from urllib.parse import quote

from rdflib.term import URIRef

from eli_kg.vocab import GRAPH_NS


class GraphName(enum.Enum):
    """One named graph of memory; `.iri` is its graph IRI."""

    SCENE = "scene"  # what the camera shows now; replaced every perception cycle
    LEXICON = "lexicon"  # learned words and their categories
    MODELS = "models"  # visual models
    PROCEDURES = "procedures"  # learned verbs as rdf:Lists of steps
    DIALOG = "dialog"  # utterances, focus, last suggestion, pending question
    LIFELOG = "lifelog"  # timestamped events
    MOTIVATION = "motivation"  # S-E-A triples
    ONTOLOGY = "ontology"  # union of every file in ontology/ (read-only: rebuilt from the files)

    @property
    def iri(self) -> URIRef:
        return URIRef(GRAPH_NS + self.value)

    @classmethod
    def parse(cls, text: str) -> "GraphName":
        """A graph by name ('lifelog') or IRI; ValueError lists the names."""
        for name in cls:
            if text.strip().lower() in (name.value, str(name.iri)):
                return name
        raise ValueError(f"no graph {text!r}; graphs are: {', '.join(n.value for n in cls)}")


ONTOLOGY_FILE_NS = GRAPH_NS + "ontology/"


def ontology_file_graph(file_name: str) -> URIRef:
    """The graph keeping one ontology file's last good triples, e.g. <…/graph/ontology/eli.ttl>."""
    return URIRef(ONTOLOGY_FILE_NS + quote(file_name))


def is_ontology_file_graph(graph: URIRef | None) -> bool:
    """True for the per-file record graphs under the ontology graph (not the union graph itself)."""
    return graph is not None and str(graph).startswith(ONTOLOGY_FILE_NS)
