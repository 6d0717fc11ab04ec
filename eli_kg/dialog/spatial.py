"""Saying where things are: landmarks as the person hears them, relation words, lists.

Shared by the handlers of "what is next to the Tylenol?" (related), "is the blue block
next to the cup?" (verify) and "which is bigger, the red one or the blue one?" (which).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome, Services, TurnContext
from eli_kg.dialog.describe import OPPOSITE_PHRASES, RELATION_PHRASES, kind_words, noun_phrase_words, object_words
from eli_kg.interpret import NounPhrase
from eli_kg.reasoning.decide import Decision


def relation_words(services: Services, relation: str) -> str:
    """'next to', 'left of' ... (phrases rel_<relation>)."""
    return services.replies.phrase(RELATION_PHRASES[relation])


def landmark_words(services: Services, ctx: TurnContext, np: NounPhrase, found: Sequence[URIRef]) -> str:
    """The landmark as the person would say it back: the object's words if it is one, else
    the noun phrase's ('a white thing'); two for a plural landmark ('the two white things')."""
    if len(found) == 1:
        return object_words(services.replies, ctx.scene.objects.get(found[0]))
    if len(found) == 2:
        return services.replies.listed(tuple(object_words(services.replies, ctx.scene.objects.get(o)) for o in found))
    return noun_phrase_words(services.replies, np)


def listing(services: Services, ctx: TurnContext, objects: Sequence[URIRef]) -> str:
    """'the blue block', 'the blue block and the white box', 'the A, the B and the C'."""
    return services.replies.listed(tuple(object_words(services.replies, ctx.scene.objects.get(o)) for o in objects))


def sentence(text: str) -> str:
    return text[:1].upper() + text[1:]


def unclear_landmark(services: Services, ctx: TurnContext, decision: Decision,
                     plural_ok: bool = False) -> TurnOutcome | None:
    """Why the landmarks cannot be used, if they cannot: one not seen, or one that may be several
    objects (two are fine for "between the two white things" when `plural_ok`)."""
    for np, found in zip(ctx.request.noun_phrase.landmarks, decision.grounds):
        if not found:
            return TurnOutcome(say=(services.replies.say("none_seen", description=noun_phrase_words(services.replies, np)),),
                               decision=DecisionCode.NONE)
        if len(found) > 1 and not (plural_ok and len(found) == 2 and len(decision.grounds) == 1):
            return TurnOutcome(say=(services.replies.say("landmark_unclear", what=kind_words(services.replies, np)),),
                           decision=DecisionCode.CONFUSED_LANDMARK)
    return None


def constant_of(objects: Mapping[str, URIRef], target: URIRef) -> str:
    """The clingo constant a scene object has in this turn's facts."""
    return next(const for const, iri in objects.items() if iri == target)
