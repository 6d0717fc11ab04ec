"""Answering questions about the whole table (issue 20): yes/no, lists, "which", plurals.

The rules decide (rules/questions.lp over reference.lp's candidates): whether something
fits and how many, which objects a list or a "which" is about, and whether the one object
a yes/no question is about has the property asked for; this module says it.
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome, Services, TurnContext
from eli_kg.dialog.describe import SHAPE_PHRASES, noun_phrase_words, object_words, shape_noun
from eli_kg.dialog.handover import run_routine
from eli_kg.dialog.listing import colors_of, list_objects
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import NounPhrase
from eli_kg.reasoning.decide import Decision, DecisionKind
from eli_kg.clingo_runner import term
from eli_kg.reasoning.facts import FactBase


NO_SIZE_REPLIES = {"big": "no_size_big", "small": "no_size_small", "medium": "no_size_medium"}  # "is it big?" - "No, ..."

def unknown_name(services: Services, np: NounPhrase) -> TurnOutcome | None:
    """'Is there any Rolaids?' before Rolaids was shown: the robot cannot know."""
    name = np.name or np.dictated
    if name and not any(m.name.lower() == name.lower() for m in services.nouns.models()):
        return TurnOutcome(say=(services.replies.say("no_model", name=name),), decision=DecisionCode.ANSWER_UNKNOWN)
    return None


def plural_words(np: NounPhrase, count: int = 2) -> str:
    """What was asked about, as many as `count`: 'white things', 'big red thing', 'Advil'."""
    if np.name or np.dictated:
        return np.name or np.dictated or ""
    return " ".join(w for w in (np.size, np.color, "things" if count != 1 else "thing") if w)


def answer_exists(services: Services, ctx: TurnContext, decision: Decision) -> TurnOutcome:
    """'Is there a red thing?' -> 'Yes.'; 'Are there two white things?' -> 'No, I see three white things.'"""
    replies, np = services.replies, ctx.request.noun_phrase
    focus = decision.candidates[0] if len(decision.candidates) == 1 else None
    if decision.kind is DecisionKind.YES:
        return TurnOutcome(say=(replies.say("yes"),), decision=DecisionCode.ANSWER_YES, change=StateChange(focus=focus))
    seen = decision.count or 0
    if seen == 0:
        return TurnOutcome(say=(replies.say("no_none_seen", description=noun_phrase_words(replies, np)),), decision=DecisionCode.ANSWER_NO)
    return TurnOutcome(say=(replies.say("no_count", count=replies.number(seen), what=plural_words(np, seen)),),
                   decision=DecisionCode.ANSWER_NO, change=StateChange(focus=focus))


def answer_list(services: Services, ctx: TurnContext, decision: Decision) -> TurnOutcome:
    """'What do you see?', 'what color are the big ones?', 'what are the white things?'."""
    replies, request = services.replies, ctx.request
    views = [ctx.scene.objects[iri] for iri in decision.candidates if iri in ctx.scene.objects]
    focus = views[0].iri if len(views) == 1 else None
    if not views:
        if not ctx.scene.objects:
            return TurnOutcome(say=(replies.say("nothing_on_table"),), decision=DecisionCode.ANSWER_NONE)
        return TurnOutcome(say=(replies.say("count_none", what=plural_words(request.noun_phrase)),), decision=DecisionCode.ANSWER_NONE)
    if request.query == "what_colors":
        colors = colors_of(views)
        say = replies.say("color_is", color=colors[0]) if len(views) == 1 else \
            replies.say("they_are", words=replies.listed(tuple(colors)))
        return TurnOutcome(say=(say,), decision=DecisionCode.ANSWER, change=StateChange(focus=focus))
    objects = list_objects(replies, views, decision.sizes)
    if request.query == "what_are":
        say = replies.say("name_is", name=objects) if len(views) == 1 else replies.say("they_are", words=objects)
    elif request.noun_phrase.is_empty:
        say = replies.say("see_one_thing", objects=objects) if len(views) == 1 else \
            replies.say("see_things", count=replies.number(len(views)), objects=objects)
    else:
        say = replies.say("see_what", count=replies.number(len(views)), what=plural_words(request.noun_phrase, len(views)),
                          objects=objects)
    return TurnOutcome(say=(say,), decision=DecisionCode.ANSWER, change=StateChange(focus=focus))


def answer_which(services: Services, ctx: TurnContext, decision: Decision) -> TurnOutcome:
    """'Which object is the biggest?' -> points: 'This one: the green thing.'; several are named."""
    replies = services.replies
    views = [ctx.scene.objects[iri] for iri in decision.candidates if iri in ctx.scene.objects]
    if not views:
        if not ctx.scene.objects:
            return TurnOutcome(say=(replies.say("nothing_on_table"),), decision=DecisionCode.ANSWER_NONE)
        return TurnOutcome(say=(replies.say("none_seen", description=noun_phrase_words(replies, ctx.request.noun_phrase)),),
                       decision=DecisionCode.ANSWER_NONE)
    if len(views) == 1:
        target = views[0].iri
        pointing = run_routine(services, ctx, "Point", target).action
        return TurnOutcome(say=(replies.say("which_this", what=object_words(replies, views[0])),), actions=(pointing,),
                       decision=DecisionCode.ANSWER, change=StateChange(focus=target))
    return TurnOutcome(say=(replies.say("which_several", count=replies.number(len(views)),
                                    objects=list_objects(replies, views, decision.sizes)),), decision=DecisionCode.ANSWER)


def check_facts(services: Services, ctx: TurnContext, target: URIRef) -> FactBase:
    """The table's facts with the one object a yes/no question is about, and what it asks."""
    facts = services.facts.build(None, ("check",))
    constant = next(c for c, iri in facts.objects.items() if iri == target)
    asked = (f"about({constant}).", f"want(check,{term(ctx.request.check or '')}).")
    return replace(facts, atoms=facts.atoms + asked)


def answer_check(services: Services, ctx: TurnContext, target: URIRef) -> TurnOutcome:
    """'Is it big?' -> 'Yes.' / 'No, it's small.'; 'is it red?' -> 'No, it's white with a little red.';
    'is it a box?' -> 'No, it's a bottle.'"""
    replies = services.replies
    decision = services.reasoner.decide(check_facts(services, ctx, target))
    focus = StateChange(focus=target)
    if decision.kind is DecisionKind.YES:
        return TurnOutcome(say=(replies.say("yes"),), decision=DecisionCode.ANSWER_YES, change=focus)
    if decision.reason == "color":
        color = ctx.scene.objects[target].detected.colors.description
        return TurnOutcome(say=(replies.say("no_color", color=color),), decision=DecisionCode.ANSWER_NO, change=focus)
    if decision.reason in ("big", "small", "medium"):
        return TurnOutcome(say=(replies.say(NO_SIZE_REPLIES.get(decision.reason or "", "no_size_medium")),), decision=DecisionCode.ANSWER_NO, change=focus)
    if decision.reason in SHAPE_PHRASES:  # the shape the rules found instead; a round one is named as seen
        view = ctx.scene.objects[target]
        shape = shape_noun(replies, view) if decision.reason == "round" else replies.phrase(SHAPE_PHRASES[decision.reason])
        return TurnOutcome(say=(replies.say("no_shape", shape=shape),), decision=DecisionCode.ANSWER_NO, change=focus)
    if decision.reason == "shape":
        return TurnOutcome(say=(replies.say("no_shape_unknown"),), decision=DecisionCode.ANSWER_NO, change=focus)
    return TurnOutcome(say=(replies.say("dont_know"),), decision=DecisionCode.ANSWER_UNKNOWN, change=focus)
