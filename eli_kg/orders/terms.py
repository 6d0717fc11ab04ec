"""The standing-order vocabulary (ontology/standing_orders.ttl) as a closed namespace."""

from __future__ import annotations

from rdflib import Namespace, URIRef
from rdflib.namespace import DefinedNamespace

from eli_kg.vocab import ELI_NS


class ORDER(DefinedNamespace):
    """eli: terms of ontology/standing_orders.ttl (a test checks the two agree both ways)."""

    _NS = Namespace(ELI_NS)
    _fail = True

    StandingOrder: URIRef
    orderCondition: URIRef
    watchedName: URIRef
    watchedColor: URIRef
    watchedShape: URIRef
    watchedWords: URIRef
    dueAt: URIRef
    dueHour: URIRef
    orderAction: URIRef
    reminderTask: URIRef
    orderedBy: URIRef
    activeUntil: URIRef
    oneShot: URIRef
    doneAt: URIRef
    cancelledAt: URIRef
    orderNumber: URIRef
    pointedAction: URIRef
    pointedCommand: URIRef
    doingWords: URIRef
    thenSteps: URIRef
    OrderStep: URIRef
    stepCommand: URIRef
    stepWords: URIRef


ORDER_NS = "https://w3id.org/eli-kg/order/"
PATIENT = URIRef("https://w3id.org/eli-kg/patient/patient")  # pt:patient, ontology/supervisor/patient.ttl
