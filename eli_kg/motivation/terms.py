"""The motivation vocabulary (ontology/motivation.ttl) as a closed namespace: a misspelt term raises."""

from __future__ import annotations

from rdflib import Namespace, URIRef
from rdflib.namespace import DefinedNamespace

from eli_kg.vocab import ELI_NS


class MOTIVE(DefinedNamespace):
    """eli: terms of ontology/motivation.ttl (a test checks the two agree both ways)."""

    _NS = Namespace(ELI_NS)
    _fail = True

    Situation: URIRef
    Event: URIRef
    Action: URIRef
    Desire: URIRef
    timeBand: URIRef
    onDay: URIRef
    onWeekday: URIRef
    onTable: URIRef
    speaker: URIRef
    lastRequest: URIRef
    eventKind: URIRef
    eventItem: URIRef
    actionRoutine: URIRef
    targetItem: URIRef
    commandWord: URIRef
    timesSeen: URIRef
    firstSeen: URIRef
    lastSeen: URIRef
    offersRefused: URIRef
    notAgain: URIRef
    desireFor: URIRef
    latchedOn: URIRef
    latchReason: URIRef
    offeredOn: URIRef
    attendedOn: URIRef
    heldBack: URIRef
    offerOf: URIRef
    motivationOff: URIRef
    graphStamp: URIRef


TRIPLE_NS = "https://w3id.org/eli-kg/motivation/triple/"
DESIRE_NS = "https://w3id.org/eli-kg/motivation/desire/"
SETTINGS_IRI = URIRef("https://w3id.org/eli-kg/motivation/settings")
