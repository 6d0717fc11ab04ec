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
        """The graph's name in query text; for a robot's own graph, what Memory maps to that
        robot's graph (`robot_graph`)."""
        return URIRef(GRAPH_NS + self.value)

    @property
    def per_robot(self) -> bool:
        """Each robot of a fleet keeps its own: what its camera shows, what was said to it."""
        return self in (GraphName.SCENE, GraphName.DIALOG)

    @classmethod
    def parse(cls, text: str) -> "GraphName":
        """A graph by name ('lifelog') or IRI; ValueError lists the names."""
        for name in cls:
            if text.strip().lower() in (name.value, str(name.iri)):
                return name
        raise ValueError(f"no graph {text!r}; graphs are: {', '.join(n.value for n in cls)}")


ONTOLOGY_FILE_NS = GRAPH_NS + "ontology/"
ROBOT_NS = GRAPH_NS + "robot/"


def robot_graph(robot: str, name: GraphName) -> URIRef:
    """One robot's own graph, e.g. <…/graph/robot/eli-2/scene>; shared graphs keep their name."""
    return URIRef(f"{ROBOT_NS}{quote(robot, safe='')}/{name.value}") if name.per_robot else name.iri


def robot_graphs(robot: str) -> dict[str, str]:
    """The names query text uses for a robot's own graphs, and that robot's graphs they stand for."""
    return {str(name.iri): str(robot_graph(robot, name)) for name in GraphName if name.per_robot}


def ontology_file_graph(file_name: str) -> URIRef:
    """The graph keeping one ontology file's last good triples, e.g. <…/graph/ontology/eli.ttl>."""
    return URIRef(ONTOLOGY_FILE_NS + quote(file_name))


def is_ontology_file_graph(graph: URIRef | None) -> bool:
    """True for the per-file record graphs under the ontology graph (not the union graph itself)."""
    return graph is not None and str(graph).startswith(ONTOLOGY_FILE_NS)
