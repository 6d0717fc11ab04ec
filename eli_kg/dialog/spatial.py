"""Saying where things are: landmarks as the person hears them, relation words, lists.

Shared by the handlers of "what is next to the Tylenol?" (related), "is the blue block
next to the cup?" (verify) and "which is bigger, the red one or the blue one?" (which).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome, Services, TurnContext
from eli_kg.dialog.describe import OPPOSITE_PHRASES, RELATION_PHRASES, kind_words, noun_phrase_words, object_words, shape_noun
from eli_kg.dialog.state import StateChange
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


LANDMARK_QUESTIONS = ("landmark", "landmark2")  # pending "Which white thing do you mean?" about landmark 1 or 2


def unclear_landmark(services: Services, ctx: TurnContext, decision: Decision,
                     plural_ok: bool = False) -> TurnOutcome | None:
    """Why the landmarks cannot be used, if they cannot: one not seen, or one that may be several
    objects (two are fine for "between the two white things" when `plural_ok`), asked which."""
    for np, found in zip(ctx.request.noun_phrase.landmarks, decision.grounds):
        if not found:
            return TurnOutcome(say=(services.replies.say("none_seen", description=noun_phrase_words(services.replies, np)),),
                               decision=DecisionCode.NONE)
    return ask_landmark(services, ctx, decision, ctx.utterance, plural_ok)


def ask_landmark(services: Services, ctx: TurnContext, decision: Decision, pending_utterance: URIRef,
                 plural_ok: bool = False) -> TurnOutcome | None:
    """"Which white thing do you mean, the box or the bottle?" when a landmark may be several
    objects; held open, so that the answer says which and the request is carried out
    (handlers/landmark_answer.py). None when every landmark is one object (or, with
    `plural_ok`, the one landmark of "between the two white things" is two)."""
    grounds = decision.grounds
    for index, (np, found) in enumerate(zip(ctx.request.noun_phrase.landmarks, grounds)):
        if len(found) < 2 or (plural_ok and len(found) == 2 and len(grounds) == 1):
            continue
        return ask_which(services, ctx, np, found, index, pending_utterance)
    return None


def ask_which(services: Services, ctx: TurnContext, np: NounPhrase, found: Sequence[URIRef], index: int,
              pending_utterance: URIRef) -> TurnOutcome:
    """"Which white thing do you mean, the box or the bottle?" about the `index`-th landmark (0, 1),
    which may be any of `found`; held open for the answer (eli:meantLandmark, eli:meantLandmark2)."""
    what = kind_words(services.replies, np, as_said=True)  # "Which cup ..." when the person said cup
    choices = choice_words(services, ctx, found)
    said = services.replies.say("landmark_which", what=what, choices=choices) if choices else \
        services.replies.say("landmark_unclear", what=what)
    return TurnOutcome(say=(said,), decision=DecisionCode.CONFUSED_LANDMARK,
                       change=StateChange(ask=LANDMARK_QUESTIONS[index], ask_utterance=pending_utterance,
                                          asked_about=tuple(found)))


def choice_words(services: Services, ctx: TurnContext, objects: Sequence[URIRef]) -> str | None:
    """'the box or the bottle' (the shape nouns, when they tell them apart), else 'the white box or
    the blue box'; None when even that does not."""
    replies = services.replies
    views = [ctx.scene.objects.get(o) for o in objects]
    short = [object_words(replies, v) if v is None or v.model is not None
             else replies.phrase("object_shape", shape=shape_noun(replies, v)) for v in views]
    for words in (short, [object_words(replies, v) for v in views]):
        if len(set(words)) == len(words):
            return replies.phrase("list_either", rest=", ".join(words[:-1]), last=words[-1])
    return None


def constant_of(objects: Mapping[str, URIRef], target: URIRef) -> str:
    """The clingo constant a scene object has in this turn's facts."""
    return next(const for const, iri in objects.items() if iri == target)
