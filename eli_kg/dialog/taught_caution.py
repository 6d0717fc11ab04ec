"""A graded prohibition ("usually don't give me the aspirin"): asked about before acting
("You told me usually not to give you the aspirin. Shall I do it anyway?"); "yes" sets the
rule aside for that one request (taught:overrides in the dialog graph) and decides again."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.memory import GraphName, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.reasoning.decide import Decision
from eli_kg.embodiment import ActionRecord
from eli_kg.taught.because import Because, rule_iri
from eli_kg.taught.rule import TaughtRule
from eli_kg.taught.store import RuleStore
from eli_kg.learning.taught_vocab import TAUGHT
from eli_kg.taught.words import rule_words

CAUTION_QUESTION = "rule_caution"  # eli:pendingQuestion while asking
_CAUTIONED_BY = read_query(__file__, "cautioned_by")


def ask_caution(services: Services, ctx: TurnContext, decision: Decision, pending_utterance: URIRef) -> TurnOutcome:
    fired = {rule_iri(rid) for rid, obj in decision.fired if obj == decision.target}
    graded = [r for r in RuleStore(services.memory).rules() if r.iri in fired and not r.absolute]
    rule = max(graded, key=lambda r: r.order, default=None)
    return caution_question(services, rule, decision.target, pending_utterance,
                            tuple(sorted(rid for rid, _ in decision.fired)))


def caution_question(services: Services, rule: TaughtRule | None, target: URIRef | None, pending_utterance: URIRef,
                     fired: tuple[str, ...], done: tuple[ActionRecord, ...] = ()) -> TurnOutcome:
    """'You told me usually not to ... Shall I do it anyway?', about `pending_utterance`; also
    when a learned verb's step or an offer taken up meets the rule right before the arm moves
    (eli_kg/dialog/taught_guard.py), the steps done before it kept."""
    replies = services.replies
    said = replies.say("rule_caution", rule=rule_words(replies, rule)) if rule else replies.say("veto_other")
    extra = ((pending_utterance, TAUGHT.cautionedBy, rule.iri),) if rule is not None and rule.iri else ()
    because = Because(target=target, fired=fired, atoms=(f"decision(caution,{target})",))
    return TurnOutcome(say=(said,), actions=done, decision=DecisionCode.ASK_RULE_CAUTION, because=because,
                       change=StateChange(focus=target, ask=CAUTION_QUESTION, ask_utterance=pending_utterance,
                                          extra=extra))


def set_aside(services: Services, utterance: URIRef | None) -> None:
    """'yes': the rule asked about does not hold the request back this once."""
    if utterance is None:
        return
    rules = [as_iri(row["rule"]) for row in services.memory.query(_CAUTIONED_BY, {"utterance": utterance}).rows]
    services.memory.add(GraphName.DIALOG, [(utterance, TAUGHT.overrides, rule) for rule in rules])
