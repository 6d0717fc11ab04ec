"""Rules said in words: "never give me the aspirin", "you may grab the blue cup", "if something
is a cup, it is fragile", "forget that rule" (eli_kg/taught/).

A permission for just what a prohibition forbids lifts it ("you may give me the aspirin
again"); a new rule that says the opposite of an earlier one about some things is asked
about first, and applies only after "yes".
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request
from eli_kg.language import Parser
from eli_kg.language.closest import with_attention
from eli_kg.language.slots import LANDMARK_SLOTS
from eli_kg.learning.knowledge import ME
from eli_kg.taught.compile import load_cover
from eli_kg.learning.knowledge import Knowledge
from eli_kg.taught.rule import Condition, RuleKind, rule_from_request
from eli_kg.taught.store import RuleStore, sentence_of
from eli_kg.taught.words import rule_words, verb_words, what_words
from eli_kg.vocab import PATIENT_NS

CONFLICT_QUESTION = "rule_conflict"  # eli:pendingQuestion while a conflict is asked about


def speaker(services: Services) -> URIRef:
    """Who says the rules: the patient the robot serves ("me")."""
    return URIRef(PATIENT_NS + services.patient)


class TaughtRuleHandler(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        if ctx.request.rule == "forget":
            return forget_rule(services, ctx)
        store = RuleStore(services.memory)
        rule = rule_from_request(ctx.request, _sentence(services, ctx))
        owner = ctx.request.noun_phrase.owner
        if owner:  # "never touch Anna's cup": the rule is about what belongs to that person
            person = Knowledge(services.memory, services.patient).person_iri(owner, ctx.at)
            rule = replace(rule, condition=Condition(rule.condition.pairs + (("owner", str(person)),)),
                           noun=said_noun(turn.parser, rule.sentence), owner_label=ME if owner == ME else owner)
        rule = replace(rule, at=ctx.at.toPython(),
                       protects=speaker(services) if rule.kind is not RuleKind.PROPERTY else None)
        earlier = store.rules()
        cover = load_cover()
        replies = services.replies
        lifted = [r for r in earlier if rule.kind is RuleKind.PERMIT and r.kind is RuleKind.FORBID
                  and r.condition.same_as(rule.condition) and cover.related(r.action or "", rule.action or "")]
        if lifted:  # "you may give me the aspirin again": the prohibition goes
            for old in lifted:
                if old.iri is not None:
                    store.remove(old.iri)
            said = f"{verb_words(replies, rule.action)} {what_words(replies, rule)}"
            return TurnOutcome(say=(replies.say("rule_lifted", rule=said),), decision=DecisionCode.FORGET_RULE,
                               change=_keep(ctx))
        against = [r for r in earlier if rule.disagrees(r, cover)]
        if against:
            old = max(against, key=lambda r: r.order)
            store.add(replace(rule, awaiting=True), speaker(services), ctx.utterance)
            return TurnOutcome(say=(replies.say("rule_conflict", rule=rule_words(replies, old)),),
                               decision=DecisionCode.ASK_RULE_CONFLICT,
                               change=StateChange(ask=CONFLICT_QUESTION, ask_utterance=ctx.utterance))
        store.add(rule, speaker(services), ctx.utterance)
        return TurnOutcome(say=(replies.say("learned_rule"),), decision=DecisionCode.LEARN_RULE, change=_keep(ctx))


def answer_conflict(services: Services, ctx: TurnContext) -> TurnOutcome:
    """'yes': the new rule applies (an exception where it is narrower, in place of the old one
    where it is about just the same things); anything else: it is dropped."""
    store = RuleStore(services.memory)
    utterance = ctx.state.pending_utterance
    waiting = [r for r in store.taught_by(utterance) if r.awaiting and r.iri is not None] if utterance else []
    replies = services.replies
    if ctx.request.answer != "yes":
        for rule in waiting:
            if rule.iri is not None:
                store.remove(rule.iri)
        return TurnOutcome(say=(replies.say("rule_kept_old"),), decision=DecisionCode.DECLINED)
    cover = load_cover()
    for rule in waiting:
        against = [r for r in store.rules() if rule.disagrees(r, cover)]
        for old in against:
            if old.condition.same_as(rule.condition) and old.iri is not None:
                store.remove(old.iri)  # about just the same things: the new rule replaces it
        narrower = [r for r in against if not r.condition.same_as(rule.condition)]
        if rule.iri is not None:
            store.confirm(rule.iri, max(narrower, key=lambda r: r.order).iri if narrower else None)
    return TurnOutcome(say=(replies.say("rule_kept_new"),), decision=DecisionCode.LEARN_RULE)


def forget_rule(services: Services, ctx: TurnContext) -> TurnOutcome:
    """'forget that rule': the rule that last decided something, else the one taught last."""
    store = RuleStore(services.memory)
    rule = store.last_fired() or max(store.rules(), key=lambda r: r.order, default=None)
    replies = services.replies
    if rule is None or rule.iri is None:
        return TurnOutcome(say=(replies.say("no_rule"),), decision=DecisionCode.FORGET_RULE, change=_keep(ctx))
    store.remove(rule.iri)
    return TurnOutcome(say=(replies.say("forgot_rule", rule=rule_words(replies, rule)),),
                       decision=DecisionCode.FORGET_RULE, change=_keep(ctx))


def said_noun(parser: Parser | None, sentence: str) -> str | None:
    """The noun the rule's noun phrase was said with ("cup", "things"), from the sentence parsed
    again (the slots keep only its shape)."""
    if parser is None or not sentence:
        return None
    result = parser.parse(sentence)
    if not result.ok:
        result = parser.parse(with_attention(parser, sentence))
    stack = [result.tree] if result.ok and result.tree is not None else []
    while stack:
        node = stack.pop()
        if node.label == "obj":
            return " ".join(node.words)
        if node.label not in LANDMARK_SLOTS:
            stack.extend(reversed(node.children))
    return None


def _sentence(services: Services, ctx: TurnContext) -> str:
    return sentence_of(services.memory, ctx.utterance)


def _keep(ctx: TurnContext) -> StateChange:
    return StateChange(keep_pending=ctx.state.pending is not None)
