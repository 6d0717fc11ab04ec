"""A request a taught prohibition forbids: refused, with the rule said back."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.describe import noun_phrase_words, object_words
from eli_kg.dialog.state import StateChange
from eli_kg.reasoning.decide import Decision
from eli_kg.embodiment import ActionRecord
from eli_kg.taught.because import Because
from eli_kg.dialog.taught_caution import caution_question
from eli_kg.dialog.taught_guard import TAUGHT_REFUSAL
from eli_kg.taught.compile import rule_id
from eli_kg.taught.store import RuleStore
from eli_kg.taught.words import rule_words


def taught_refusal(services: Services, ctx: TurnContext, decision: Decision) -> TurnOutcome:
    """'You told me never to give you the aspirin.': the latest prohibition that fired on the object."""
    fired = {rid for rid, obj in decision.fired if obj == decision.target}
    rules = [r for r in RuleStore(services.memory).rules() if rule_id(r) in fired and r.kind.value == "forbid"]
    replies = services.replies
    target = decision.target
    because = Because(asked=noun_phrase_words(replies, ctx.request.noun_phrase), target=target,
                      seen_as=object_words(replies, ctx.scene.objects.get(target)) if target else None,
                      candidates=len(decision.candidates), fired=tuple(sorted(fired)),
                      atoms=(f"decision(refuse,taught,{target})",))
    if not rules:  # the rules changed between solving and now: say so plainly
        return TurnOutcome(say=(replies.say("veto_other"),), decision=DecisionCode.REFUSE_TAUGHT,
                           change=StateChange(focus=target), because=because)
    rule = max([r for r in rules if r.absolute] or rules, key=lambda r: r.order)  # the one that refuses, not a graded one
    return TurnOutcome(say=(replies.say("refuse_taught", rule=rule_words(replies, rule)),),
                       decision=DecisionCode.REFUSE_TAUGHT, change=StateChange(focus=target), because=because)


def refused_by_taught_rule(action: ActionRecord) -> bool:
    """The arm did not move because a taught prohibition forbids it (eli_kg/dialog/taught_guard.py)."""
    return action.status == "refused" and (action.reason or "").startswith(TAUGHT_REFUSAL + ":")


def guarded_refusal(services: Services, ctx: TurnContext, action: ActionRecord, target: URIRef | None,
                    done: tuple[ActionRecord, ...] = ()) -> TurnOutcome:
    """A routine the guard stopped: the rule said back, the steps done before it kept."""
    replies = services.replies
    rule = RuleStore(services.memory).find(URIRef((action.reason or "").split(":", 1)[1]))
    if rule is not None and not rule.absolute:  # "usually don't": asked about, as the command path asks
        return caution_question(services, rule, target, ctx.utterance, (rule_id(rule),), done)
    said = replies.say("refuse_taught", rule=rule_words(replies, rule)) if rule else replies.say("veto_other")
    fired = (rule_id(rule),) if rule is not None else ()
    because = Because(target=target, seen_as=object_words(replies, ctx.scene.objects.get(target)) if target else None,
                      fired=fired, atoms=(f"forbidden({target})",))
    return TurnOutcome(say=(said,), actions=done, decision=DecisionCode.REFUSE_TAUGHT,
                       change=StateChange(focus=target), because=because)
