"""ELI-KG: the Extensible Language Interface for a tabletop robot arm, with RDF memory."""

__version__ = "0.1.0"
