"""Earlier versions of learned verbs, in PROV-O (issue 22): every edit keeps what it replaced.

A verb keeps its IRI when it is edited (the verbs that call it do the new way), so its
earlier steps are kept as a version of their own: an `eli:ProcedureVersion` that
`prov:wasRevisionOf`-links back from the procedure, with the old steps (the same rdf:List
shape), the old arity, `prov:invalidatedAtTime` and `eli:revisedBy` the utterance that
changed it, and a number counting the edits in memory. "Undo that change" puts the newest
version's steps back and forgets that version.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass

from rdflib import Literal, URIRef
from rdflib.namespace import DefinedNamespace, Namespace, PROV, RDF

from eli_kg.learning.procedures import Procedure, ProcedureStore, steps_triples
from eli_kg.memory import GraphName, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import ELI, ELI_NS, PROCEDURE_NS

_NEWEST = read_query(__file__, "newest_version")


class PROCTERMS(DefinedNamespace):
    """The terms of ontology/procedures.ttl (closed: a misspelling raises)."""

    _NS = Namespace(ELI_NS)
    _fail = True

    ProcedureVersion: URIRef
    versionOf: URIRef
    revision: URIRef
    revisedBy: URIRef
    says: URIRef
    verbInFocus: URIRef
    lastAct: URIRef
    lastShown: URIRef
    stepNumber: URIRef
    eachWaiting: URIRef


@dataclass(frozen=True)
class Restored:
    """What "undo that change" did: the verb, back to the steps it had before."""

    procedure: Procedure


class Versions:
    """Keeps and restores earlier versions of learned verbs; the memory is the only state."""

    def __init__(self, procedures: ProcedureStore):
        self.procedures = procedures
        self.memory = procedures.memory

    def keep(self, procedure: Procedure, utterance: URIRef, at: Literal) -> URIRef:
        """Keep `procedure`'s steps as they are now, before an edit changes them."""
        version = URIRef(PROCEDURE_NS + "version/" + uuid.uuid4().hex[:12])
        triples, head = steps_triples(list(procedure.steps))
        number = self._count() + 1
        triples += [(version, RDF.type, PROCTERMS.ProcedureVersion), (version, RDF.type, PROV.Entity),
                    (version, PROCTERMS.versionOf, procedure.iri), (procedure.iri, PROV.wasRevisionOf, version),
                    (version, ELI.steps, head), (version, ELI.arity, Literal(procedure.arity)),
                    (version, PROCTERMS.revision, Literal(number)), (version, PROV.invalidatedAtTime, at),
                    (version, PROCTERMS.revisedBy, utterance)]
        self.memory.add(GraphName.PROCEDURES, triples)
        return version

    def undo_newest(self) -> Restored | None:
        """The last edit undone: the edited verb gets the kept steps back; None if none was kept."""
        rows = self.memory.query(_NEWEST).rows
        if not rows:
            return None
        version, procedure = as_iri(rows[0]["version"]), as_iri(rows[0]["procedure"])
        kept = self.procedures.read(version)  # a version is read like a procedure: steps, arity
        if not self.procedures.exists(procedure):
            self.procedures.discard(version)
            return None
        restored = self.procedures.set_steps(procedure, list(kept.steps), kept.arity)
        self.memory.remove(GraphName.PROCEDURES, (procedure, PROV.wasRevisionOf, version))
        self.procedures.discard(version)
        return Restored(restored)

    def _count(self) -> int:
        rows = self.memory.query(_NEWEST).rows
        return int(rows[0]["revision"]) if rows else 0
