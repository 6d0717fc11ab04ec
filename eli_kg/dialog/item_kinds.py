"""Being told what a named item is: "Excedrin is a kind of aspirin", "yes" to "Is Zorvex a medicine?".

The answer is kept in memory (eli:itemKind on the learned word, through the drug taxonomy
memory holds) and sent with every later hand-over of that item. When it answers the
robot's own question, the request that raised it is then carried out (and vetted again).
"""

from __future__ import annotations

from collections.abc import Callable

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.learning.kinds import MEDICATION, NOT_MEDICATION, ItemKinds

Rerun = Callable[[], TurnOutcome]  # carries out the request the pending question is about


def tell_kind(services: Services, ctx: TurnContext, rerun: Rerun) -> TurnOutcome:
    """'Excedrin is a kind of aspirin' / 'it is a medicine', at any time or as an answer."""
    replies, request = services.replies, ctx.request
    name = request.asserted_name or _name_meant(ctx)
    if not name:
        return TurnOutcome(say=(replies.say("dont_know"),), decision=DecisionCode.NONE)
    kinds = ItemKinds(services.memory)
    if request.medicine is not None:
        kind: URIRef | None = MEDICATION if request.medicine else NOT_MEDICATION
    else:
        kind = kinds.kind_named(request.kind_word or "")
    if kind is None:
        return TurnOutcome(say=(replies.say("unknown_kind", kind=request.kind_word),),
                           decision=DecisionCode.REFUSE_UNKNOWN_KIND,
                       change=_keep(ctx))
    return _learn(services, ctx, name, kind, request.kind_word, rerun)


def answer_is_medicine(services: Services, ctx: TurnContext, rerun: Rerun) -> TurnOutcome:
    """'yes' / 'no' to "Is Zorvex a medicine?"."""
    name = ctx.state.asked_item or ""
    if ctx.request.answer not in ("yes", "no"):  # only a plain yes or no is taken as the answer
        return TurnOutcome(say=(services.replies.say("ask_is_medicine", name=name),),
                           decision=DecisionCode.ASK_IS_MEDICINE,
                       change=StateChange(keep_pending=True))
    kind = MEDICATION if ctx.request.answer == "yes" else NOT_MEDICATION
    return _learn(services, ctx, name, kind, None, rerun)


def _learn(services: Services, ctx: TurnContext, name: str, kind: URIRef, kind_word: str | None,
           rerun: Rerun) -> TurnOutcome:
    replies = services.replies
    word = services.nouns.find_word(name)
    new_word = word is None
    if word is None:
        word = services.nouns.add_name(name, ctx.at)
    ItemKinds(services.memory).tell(word.iri, kind)
    if kind == MEDICATION:
        said = replies.say("kind_medicine", name=word.label)
    elif kind == NOT_MEDICATION:
        said = replies.say("kind_not_medicine", name=word.label)
    else:
        said = replies.say("kind_learned", name=word.label, kind=kind_word)
    state = ctx.state
    if state.pending == "is_medicine" and (state.asked_item or "").casefold() == word.label.casefold():
        done = rerun()  # the hand-over that raised the question, vetted with what was just said
        return TurnOutcome(say=(said,) + done.say, actions=done.actions, decision=done.decision, change=done.change,
                       lexicon_changed=new_word or done.lexicon_changed, models_changed=done.models_changed)
    return TurnOutcome(say=(said,), decision=DecisionCode.LEARN_KIND, lexicon_changed=new_word, change=_keep(ctx))


def _name_meant(ctx: TurnContext) -> str | None:
    """'it' / 'this': the item asked about, else the object pointed at or in focus, by its learned name."""
    if ctx.state.pending == "is_medicine" and ctx.state.asked_item:
        return ctx.state.asked_item
    target = ctx.scene.pointed if ctx.request.noun_phrase.pointing else (ctx.state.focus[0] if ctx.state.focus else None)
    view = ctx.scene.objects.get(target) if target is not None else None
    return view.model.name if view is not None and view.model is not None else None


def _keep(ctx: TurnContext) -> StateChange:
    """A statement that does not answer the pending question leaves it pending."""
    return StateChange(keep_pending=ctx.state.pending is not None)
