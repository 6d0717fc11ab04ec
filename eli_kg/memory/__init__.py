"""ELI's memory: one RDF dataset of named graphs over an interchangeable store.

`Memory.open(setting)` picks the store: a folder (embedded Oxigraph, the default), `memory:`
(rdflib in-process), or `sparql:QUERY_URL[,UPDATE_URL]` (a SPARQL 1.1 server shared by a fleet
of robots, each with its own scene and dialog graphs: `Memory.open(..., robot=NAME)`).
"""

from eli_kg.memory.answer import QueryAnswer, as_iri
from eli_kg.memory.core import Memory
from eli_kg.memory.errors import MemoryInputError, OntologyError, QuerySyntaxError
from eli_kg.memory.graphs import GraphName
from eli_kg.memory.settings import StoreSetting, default_folder, parse_setting

__all__ = [
    "GraphName", "Memory", "MemoryInputError", "OntologyError", "QueryAnswer", "QuerySyntaxError",
    "StoreSetting", "as_iri", "default_folder", "parse_setting",
]
