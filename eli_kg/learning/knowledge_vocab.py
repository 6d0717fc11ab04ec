"""The terms of ontology/knowledge.ttl (people, owners, purposes, lessons) as a closed namespace.

They share the eli: namespace with ontology/eli.ttl but live in their own file, so this
namespace mirrors that file only (tests/test_knowledge_facts.py checks both ways)."""

from __future__ import annotations

from rdflib import Namespace, URIRef
from rdflib.namespace import DefinedNamespace

from urllib.parse import quote

from eli_kg.vocab import ELI_NS, PATIENT_NS


class KNOW(DefinedNamespace):
    """Classes and properties of ontology/knowledge.ttl."""

    _NS = Namespace(ELI_NS)
    _fail = True

    Person: URIRef
    Purpose: URIRef
    KnownLook: URIRef
    Lesson: URIRef
    TripleSet: URIRef
    belongsTo: URIRef
    kinOf: URIRef
    kinship: URIRef
    usedFor: URIRef
    requiresColor: URIRef
    lessonKind: URIRef
    said: URIRef
    added: URIRef
    removed: URIRef
    inGraph: URIRef
    triples: URIRef
    lessonOrder: URIRef
    wantOwner: URIRef


def patient_iri(patient: str) -> URIRef:
    """The person 'me', 'my' and 'mine' mean: the patient the robot serves."""
    return URIRef(PATIENT_NS + quote(patient, safe=""))
