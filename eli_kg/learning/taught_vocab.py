"""The taught-rules vocabulary (beside learning/knowledge_vocab.py: both are read by interpret.py, below eli_kg/taught/) as a closed rdflib namespace, mirroring ontology/taught_rules.ttl.

A misspelled term raises instead of minting an IRI; tests/test_knowledge_rules.py checks that
this class and the Turtle file agree both ways.
"""

from __future__ import annotations

from rdflib.namespace import DefinedNamespace, Namespace
from rdflib.term import URIRef

TAUGHT_NS = "https://w3id.org/eli-kg/taught#"
RULE_NS = "https://w3id.org/eli-kg/taught/rule/"  # + a fresh id per taught rule
DECISION_NS = "https://w3id.org/eli-kg/taught/decision/"  # + the utterance's id: why it was decided


class TAUGHT(DefinedNamespace):
    """Classes and properties of <https://w3id.org/eli-kg/taught#>."""

    _NS = Namespace(TAUGHT_NS)
    _fail = True

    # taught rules
    TaughtRule: URIRef
    Prohibition: URIRef
    Permission: URIRef
    QualityRule: URIRef
    Condition: URIRef
    condition: URIRef
    color: URIRef
    name: URIRef
    shape: URIRef
    position: URIRef
    quality: URIRef
    owner: URIRef
    kind: URIRef
    action: URIRef
    gives: URIRef
    holds: URIRef
    weight: URIRef
    order: URIRef
    protects: URIRef
    sentence: URIRef
    noun: URIRef
    awaitsConfirmation: URIRef
    exceptionTo: URIRef
    cautionedBy: URIRef
    overrides: URIRef
    wantQuality: URIRef
    askedQuality: URIRef
    # why each decision was made
    DecisionRecord: URIRef
    decided: URIRef
    asked: URIRef
    chose: URIRef
    choseSeenAs: URIRef
    candidates: URIRef
    firedRule: URIRef
    ruleAtom: URIRef
    matched: URIRef
    verdict: URIRef
    verdictReason: URIRef
    verdictDrug: URIRef
    said: URIRef
    turnNumber: URIRef
    latestDecision: URIRef
    requestKind: URIRef
