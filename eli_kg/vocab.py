"""The ELI vocabulary as a closed rdflib namespace, mirroring ontology/eli.ttl term for term.

A misspelled term (`ELI.colour`) raises instead of minting a new IRI; tests/test_memory_vocab.py
checks that this class and the Turtle file agree both ways. Also the graph IRIs of memory.
"""

from __future__ import annotations

from urllib.parse import quote

from rdflib.namespace import DefinedNamespace, Namespace
from rdflib.term import URIRef

# Every IRI base of the project, here and nowhere else (modules import them from here).
ELI_NS = "https://w3id.org/eli-kg/ns#"
GRAPH_NS = "https://w3id.org/eli-kg/graph/"
DRUG_NS = "https://w3id.org/eli-kg/drugs#"  # the drug taxonomy (ontology/drugs.ttl)
PATIENT_NS = "https://w3id.org/eli-kg/patient/"  # + the patient's name, percent-encoded
DOSE_EVENT_NS = "https://w3id.org/eli-kg/lifelog/dose/"  # + a fresh id per recorded dose
SUPERVISOR_NS = "https://w3id.org/eli-kg/supervisor#"  # the supervisor protocol's terms
SKOLEM_NS = "https://w3id.org/eli-kg/.well-known/genid/"  # blank nodes as stored IRIs
SCENE_OBJECT_NS = "https://w3id.org/eli-kg/scene/object/"
PERCEPT_IRI = URIRef("https://w3id.org/eli-kg/scene/percept")  # the current camera percept
GESTURE_IRI = URIRef("https://w3id.org/eli-kg/scene/gesture")  # the user's current gesture
DIALOG_STATE_IRI = URIRef("https://w3id.org/eli-kg/dialog/state")
UTTERANCE_NS = "https://w3id.org/eli-kg/dialog/utterance/"
WORD_NS = "https://w3id.org/eli-kg/lexicon/word/"
MODEL_NS = "https://w3id.org/eli-kg/model/"  # visual models
PROCEDURE_NS = "https://w3id.org/eli-kg/procedure/"
ROBOT_NS = "https://w3id.org/eli-kg/robot/"  # + the robot id (--robot), percent-encoded: a prov:Agent


class ELI(DefinedNamespace):
    """Classes, colour individuals and properties of <https://w3id.org/eli-kg/ns#>."""

    _NS = Namespace(ELI_NS)
    _fail = True

    # classes
    SceneObject: URIRef
    Percept: URIRef
    ColorClass: URIRef
    ColorShare: URIRef
    Gesture: URIRef
    Word: URIRef
    VisualModel: URIRef
    Procedure: URIRef
    Step: URIRef
    Utterance: URIRef
    Slot: URIRef
    DialogState: URIRef
    LifelogEvent: URIRef
    DoseEvent: URIRef
    Patient: URIRef
    NotMedication: URIRef
    SEATriple: URIRef

    # the nine colour classes
    red: URIRef
    orange: URIRef
    yellow: URIRef
    green: URIRef
    blue: URIRef
    violet: URIRef
    black: URIRef
    gray: URIRef
    white: URIRef

    # scene
    imageX: URIRef
    imageY: URIRef
    tableX: URIRef
    tableY: URIRef
    pixelCount: URIRef
    bboxMinX: URIRef
    bboxMinY: URIRef
    bboxMaxX: URIRef
    bboxMaxY: URIRef
    axisAngle: URIRef
    baseImageX: URIRef
    baseImageY: URIRef
    approachAngle: URIRef
    widthMetres: URIRef
    heightMetres: URIRef
    solidShape: URIRef
    footprintX: URIRef
    footprintY: URIRef
    footprintLength: URIRef
    footprintWidth: URIRef
    footprintAngle: URIRef
    colorShare: URIRef
    color: URIRef
    fraction: URIRef
    dominantColor: URIRef
    colorDescription: URIRef
    pointedAt: URIRef
    inTransferZone: URIRef
    observedIn: URIRef
    looksLike: URIRef
    modelDistance: URIRef

    # lexicon and models
    category: URIRef
    namesWord: URIRef
    confirmedBy: URIRef
    featureVector: URIRef
    elongation: URIRef

    # procedures
    verb: URIRef
    arity: URIRef
    steps: URIRef
    routine: URIRef
    numbers: URIRef
    bindsArgument: URIRef
    callsProcedure: URIRef

    # dialog
    text: URIRef
    heard: URIRef
    slot: URIRef
    slotName: URIRef
    slotValue: URIRef
    asks: URIRef
    placedAgainst: URIRef
    asserts: URIRef
    requestKind: URIRef
    command: URIRef
    query: URIRef
    verbText: URIRef
    assertsName: URIRef
    wantColor: URIRef
    wantPosition: URIRef
    wantSize: URIRef
    wantName: URIRef
    wantPronoun: URIRef
    wantPointing: URIRef
    wantOther: URIRef
    wantSuggestion: URIRef
    wantShape: URIRef
    wantHeight: URIRef
    wantWidth: URIRef
    wantMost: URIRef
    wantClosest: URIRef
    wantRelation: URIRef
    landmark: URIRef
    landmark2: URIRef
    meantLandmark: URIRef
    meantLandmark2: URIRef
    askedRelation: URIRef
    wantNumber: URIRef
    wantCheck: URIRef
    focus: URIRef
    focusOrder: URIRef
    pendingQuestion: URIRef
    lastMove: URIRef
    movedFromX: URIRef
    movedFromY: URIRef
    movedToX: URIRef
    movedToY: URIRef
    pendingUtterance: URIRef
    stepsDone: URIRef
    askedAbout: URIRef
    suggested: URIRef
    rejected: URIRef
    offeredItem: URIRef
    askedItem: URIRef
    itemKind: URIRef
    openProcedure: URIRef
    draft: URIRef
    argumentObject: URIRef

    # lifelog and patients
    patient: URIRef
    drug: URIRef
    drugClass: URIRef
    givenBy: URIRef
    intolerantOf: URIRef
    doseInterval: URIRef
    minInterval: URIRef

    # motivation
    situation: URIRef
    event: URIRef
    action: URIRef
    interest: URIRef


class ELIGRAPH(DefinedNamespace):
    """The named graphs of memory, <https://w3id.org/eli-kg/graph/NAME> (see GraphName)."""

    _NS = Namespace(GRAPH_NS)
    _fail = True

    scene: URIRef
    lexicon: URIRef
    models: URIRef
    procedures: URIRef
    dialog: URIRef
    lifelog: URIRef
    motivation: URIRef
    ontology: URIRef


# Prefixes every query and update may use without declaring them (and tables print with).
PREFIXES: dict[str, str] = {
    "eli": ELI_NS,
    "eligraph": GRAPH_NS,
    "drug": DRUG_NS,
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
    "rdfs": "http://www.w3.org/2000/01/rdf-schema#",
    "owl": "http://www.w3.org/2002/07/owl#",
    "xsd": "http://www.w3.org/2001/XMLSchema#",
    "skos": "http://www.w3.org/2004/02/skos/core#",
    "prov": "http://www.w3.org/ns/prov#",
    "sosa": "http://www.w3.org/ns/sosa/",
}


def robot_iri(robot: str) -> URIRef:
    """The robot `robot` (its --robot id) as a PROV agent: who taught or confirmed a model."""
    return URIRef(ROBOT_NS + quote(robot, safe=""))
