"""Taught rules in memory: written as RDF in the lexicon graph (ontology/taught_rules.ttl),
read back as TaughtRule values, removed by talk or by any SPARQL update.

Each rule keeps its provenance (PROV-O): the utterance it was derived from, who said it
(the patient, for "me"), when, and the sentence itself.
"""

from __future__ import annotations

import uuid
from dataclasses import replace
from collections.abc import Sequence

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, XSD
from rdflib.term import Node

from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.taught.rule import FEATURES, Condition, RuleKind, TaughtRule
from eli_kg.learning.taught_vocab import RULE_NS, TAUGHT
from eli_kg.learning.knowledge import ME
from eli_kg.vocab import PATIENT_NS

_RULES = read_query(__file__, "taught_rules")
_CONDITIONS = read_query(__file__, "rule_conditions")
_SIGNATURE = read_query(__file__, "rules_signature")
_FROM_UTTERANCE = read_query(__file__, "rules_from_utterance")
_LAST_FIRED = read_query(__file__, "last_fired_rule")
_TEXT = read_query(__file__, "utterance_text")
_OWNER_LABELS = read_query(__file__, "owner_labels")
_CLASS_OF = {RuleKind.FORBID: TAUGHT.Prohibition, RuleKind.PERMIT: TAUGHT.Permission,
             RuleKind.PROPERTY: TAUGHT.QualityRule}
_KIND_OF = {str(v): k for k, v in _CLASS_OF.items()}
_FEATURE_PROPS = {f: TAUGHT[f] for f in FEATURES}
_IRI_FEATURES = ("owner", "kind")  # their values are IRIs (a person, a class), the rest words


def rule_triples(rule: TaughtRule, iri: URIRef, said_by: URIRef | None = None,
                 utterance: URIRef | None = None) -> list[tuple[Node, Node, Node]]:
    """The rule as RDF, with its provenance."""
    condition = URIRef(f"{iri}/condition")
    triples: list[tuple[Node, Node, Node]] = [
        (iri, RDF.type, TAUGHT.TaughtRule), (iri, RDF.type, _CLASS_OF[rule.kind]),
        (iri, TAUGHT.condition, condition), (condition, RDF.type, TAUGHT.Condition),
        (iri, TAUGHT.weight, Literal(rule.weight)), (iri, TAUGHT.order, Literal(rule.order)),
        (iri, TAUGHT.sentence, Literal(rule.sentence)),
    ]
    for feature, value in rule.condition.pairs:
        triples.append((condition, _FEATURE_PROPS[feature],
                        URIRef(value) if feature in _IRI_FEATURES else Literal(value)))
    if rule.action is not None:
        triples.append((iri, TAUGHT.action, Literal(rule.action)))
    if rule.quality is not None:
        triples += [(iri, TAUGHT.gives, Literal(rule.quality)), (iri, TAUGHT.holds, Literal(rule.holds))]
    if rule.at is not None:
        triples.append((iri, PROV.generatedAtTime, Literal(rule.at, datatype=XSD.dateTime)))
    if rule.protects is not None:
        triples.append((iri, TAUGHT.protects, rule.protects))
    if said_by is not None:
        triples.append((iri, PROV.wasAttributedTo, said_by))
    if utterance is not None:
        triples.append((iri, PROV.wasDerivedFrom, utterance))
    if rule.awaiting:
        triples.append((iri, TAUGHT.awaitsConfirmation, Literal(True)))
    if rule.exception_to is not None:
        triples.append((iri, TAUGHT.exceptionTo, rule.exception_to))
    if rule.noun:
        triples.append((iri, TAUGHT.noun, Literal(rule.noun)))
    return triples


class RuleStore:
    """Reads and writes taught rules through memory (the only state)."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def rules(self, with_awaiting: bool = False) -> list[TaughtRule]:
        """Every taught rule in the order taught (a rule awaiting confirmation only if asked for)."""
        pairs: dict[str, list[tuple[str, str]]] = {}
        for row in self.memory.query(_CONDITIONS).rows:
            feature = str(row["feature"]).rsplit("#", 1)[-1]
            pairs.setdefault(str(row["rule"]), []).append((feature, str(row["value"])))
        found: dict[str, TaughtRule] = {}
        labels: dict[str, str] | None = None
        for row in self.memory.query(_RULES).rows:
            key = str(row["rule"])
            kind = _KIND_OF.get(str(row["type"]))
            if kind is None or key in found:
                continue
            at = row.get("at")
            rule = TaughtRule(
                kind, Condition(tuple(pairs.get(key, ()))),
                action=_text(row.get("action")), quality=_text(row.get("gives")),
                holds=_flag(row.get("holds"), True), weight=_int(row.get("weight"), 100),
                sentence=_text(row.get("sentence")) or "", iri=as_iri(row["rule"]),
                order=_int(row.get("order"), 0),
                at=at.toPython() if isinstance(at, Literal) else None,
                protects=as_iri(row["protects"]) if row.get("protects") is not None else None,
                awaiting=_flag(row.get("awaiting"), False),
                exception_to=as_iri(row["exceptionTo"]) if row.get("exceptionTo") is not None else None,
                noun=_text(row.get("noun")))
            owner = rule.condition.value("owner")
            if owner is not None:
                labels = self._owner_labels() if labels is None else labels
                rule = replace(rule, owner_label=ME if owner.startswith(PATIENT_NS) else labels.get(owner))
            if with_awaiting or not rule.awaiting:
                found[key] = rule
        return sorted(found.values(), key=lambda r: (r.order, str(r.iri)))

    def _owner_labels(self) -> dict[str, str]:
        """Person IRI -> name."""
        return {str(r["person"]): str(r["label"]) for r in self.memory.query(_OWNER_LABELS).rows}

    def signature(self) -> tuple[int, int]:
        """Changes whenever a rule is added, removed or edited in a way that changes its triples' count."""
        rows = self.memory.query(_SIGNATURE).rows
        if not rows:
            return (0, 0)
        return (_int(rows[0].get("n"), 0), _int(rows[0].get("orders"), 0))

    def add(self, rule: TaughtRule, said_by: URIRef | None, utterance: URIRef | None) -> TaughtRule:
        """Store a new rule, after every rule taught before it; the rule as stored (its IRI, order)."""
        order = max((r.order for r in self.rules(with_awaiting=True)), default=0) + 1
        iri = URIRef(RULE_NS + uuid.uuid4().hex[:12])
        stored = replace(rule, iri=iri, order=order)
        self.memory.add(GraphName.LEXICON, rule_triples(stored, iri, said_by, utterance))
        return stored

    def confirm(self, iri: URIRef, exception_to: URIRef | None) -> None:
        self.memory.remove(GraphName.LEXICON, (iri, TAUGHT.awaitsConfirmation, None))
        if exception_to is not None:
            self.memory.add(GraphName.LEXICON, [(iri, TAUGHT.exceptionTo, exception_to)])

    def remove(self, iri: URIRef) -> None:
        """Forget a rule: its triples and its condition's (the utterance that taught it stays)."""
        self.memory.remove(GraphName.LEXICON, (URIRef(f"{iri}/condition"), None, None))
        self.memory.remove(GraphName.LEXICON, (iri, None, None))

    def taught_by(self, utterance: URIRef) -> list[TaughtRule]:
        """The rules an utterance taught (awaiting confirmation or not)."""
        iris = {as_iri(row["rule"]) for row in self.memory.query(_FROM_UTTERANCE, {"utterance": utterance}).rows}
        return [r for r in self.rules(with_awaiting=True) if r.iri in iris]

    def last_fired(self) -> TaughtRule | None:
        """The rule that fired in the latest decision a rule fired in (decision records)."""
        rows = self.memory.query(_LAST_FIRED).rows
        return self.find(as_iri(rows[0]["rule"])) if rows else None

    def find(self, iri: URIRef) -> TaughtRule | None:
        return next((r for r in self.rules(with_awaiting=True) if r.iri == iri), None)


def _text(value: object) -> str | None:
    return str(value) if value is not None else None


def _int(value: object, default: int) -> int:
    try:
        return int(str(value)) if value is not None else default
    except ValueError:
        return default


def _flag(value: object, default: bool) -> bool:
    if isinstance(value, Literal):
        return bool(value.toPython())
    return default


def sentence_of(memory: Memory, utterance: URIRef) -> str:
    """What an utterance said, as typed or heard ('' if it is not in memory)."""
    rows = memory.query(_TEXT, {"utterance": utterance}).rows
    return str(rows[0]["text"]) if rows else ""


def latest(rules: Sequence[TaughtRule]) -> TaughtRule | None:
    return max(rules, key=lambda r: r.order, default=None)
