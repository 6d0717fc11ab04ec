"""'Is the cup fragile?': what the general rules taught by talk say of one object, with the
rule said back and how sure it is ("Usually: you told me ..."). The answer is clingo's, over
the same compiled rules the decisions use (rules/taught.lp: quality_answer/2); "which things
are fragile?" and "grab the fragile thing" need no code here: the reference rules read the
quality as they read a colour (quality_ok/1)."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.clingo_runner import solve, term
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.taught.because import Because, rule_iri
from eli_kg.taught.store import RuleStore
from eli_kg.taught.words import rule_words

# a graded rule's answer, from its weight down (taught/rule.py GRADE_WEIGHTS)
_GRADED = ((80, "quality_usually"), (60, "quality_often"), (30, "quality_sometimes"), (0, "quality_rarely"))


def answer_quality(services: Services, ctx: TurnContext, target: URIRef) -> TurnOutcome:
    """'Yes. You told me ...', 'Usually: you told me ...', 'No. You told me ...', 'I don't know.'"""
    quality = ctx.request.quality or ""
    facts = services.facts.build(None, ("check",))
    constant = next(c for c, iri in facts.objects.items() if iri == target)
    asked = [f"about({constant}).", f"want(asked_quality,{term(quality)}).",
             *services.facts.taught.atoms_for(set(), qualities=True)]
    shown = solve(services.reasoner.rules.texts, "\n".join([*facts.atoms, *asked]), services.reasoner.constants).shown
    answers = {s.arguments[0].name: s.arguments[1].name for s in shown if s.name == "quality_answer"}
    replies, focus = services.replies, StateChange(focus=target)
    rules = {r.iri: r for r in RuleStore(services.memory).rules()}
    found = [(rules[rule_iri(rid)], said) for rid, said in sorted(answers.items()) if rule_iri(rid) in rules]
    if not found:
        return TurnOutcome(say=(replies.say("dont_know"),), decision=DecisionCode.ANSWER_UNKNOWN, change=focus)
    rule, said = found[0]
    because = Because(target=target, fired=tuple(sorted(answers)),
                      atoms=tuple(f"quality_answer({rid},{a})" for rid, a in sorted(answers.items())))
    words = rule_words(replies, rule)
    if said == "no":
        return TurnOutcome(say=(replies.say("quality_no", rule=words),), decision=DecisionCode.ANSWER_NO,
                           change=focus, because=because)
    if said == "yes" and rule.absolute:
        return TurnOutcome(say=(replies.say("quality_yes", rule=words),), decision=DecisionCode.ANSWER_YES,
                           change=focus, because=because)
    key = next(k for least, k in _GRADED if rule.weight >= least)
    return TurnOutcome(say=(replies.say(key, rule=words),), decision=DecisionCode.ANSWER, change=focus,
                       because=because)
