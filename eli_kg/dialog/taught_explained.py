"""A decision's grounds added to a handler's outcome, for the turn's decision record."""

from __future__ import annotations

from dataclasses import replace

from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.describe import noun_phrase_words, object_words
from eli_kg.reasoning.decide import Decision
from eli_kg.reasoning.facts import FactBase
from eli_kg.taught.because import Because

_PERCEPT_FACTS = ("dominant(", "looks_like(", "pixels(", "image_x(", "shape(", "height_mm(", "width_mm(")


def asked_words(services: Services, ctx: TurnContext) -> str:
    """What was asked for, said back: 'the Tylenol', 'a white thing on the left'."""
    np = ctx.request.noun_phrase
    if np.name or np.dictated:
        return services.replies.phrase("object_named", name=np.name or np.dictated)
    return noun_phrase_words(services.replies, np)


def explained(services: Services, ctx: TurnContext, decision: Decision, facts: FactBase,
              outcome: TurnOutcome) -> TurnOutcome:
    """The outcome with what the rules decided on: what was asked, the object, the atoms, the
    taught rules that fired; a verdict the handler already noted is kept."""
    replies = services.replies
    target = decision.target
    constant = next((c for c, iri in facts.objects.items() if iri == target), None)
    atom = f"decision({decision.kind.value}" + (f",{constant}" if constant else "") + \
        (f",{decision.count}" if decision.count is not None else "") + ")"
    wants = tuple(a.rstrip(".") for a in facts.atoms if a.startswith("want("))
    matched = tuple(a.rstrip(".") for a in facts.atoms if constant is not None
                    and a.startswith(_PERCEPT_FACTS) and f"({constant}," in a)
    earlier = outcome.because
    because = Because(
        asked=asked_words(services, ctx),
        target=target, seen_as=object_words(replies, ctx.scene.objects.get(target)) if target is not None else None,
        candidates=decision.count if decision.count is not None else len(decision.candidates),
        fired=tuple(sorted({rid for rid, _ in decision.fired} | set(earlier.fired if earlier else ()))),
        atoms=(atom, *wants, *(earlier.atoms if earlier else ())), matched=matched,
        verdict=earlier.verdict if earlier is not None else None)
    return replace(outcome, because=because)
