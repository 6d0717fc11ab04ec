"""Being told: naming objects (nouns), and opening and closing procedures (verbs).

A verb taught again while other learned verbs call it is asked about first ("wiggle uses
dance. Change dance anyway?"): "yes" gives it the new steps in place, "no" keeps the old.
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import URIRef

from eli_kg.decisions import DecisionCode, coded
from eli_kg.dialog.handover import run_routine
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.language.lexicon import VERB0_CATEGORY, VERB1_CATEGORY, name_key
from eli_kg.learning.nouns import is_number, name_refusal
from eli_kg.learning.versions import Versions
from eli_kg.learning.words import verb_word
from eli_kg.dialog.defining import focus_verb

RETEACH_QUESTION = "reteach"  # the pending question's kind while a re-taught verb waits for "yes"


def refuse_name(services: Services, name: str, reserved: frozenset[str]) -> TurnOutcome | None:
    """Why `name` cannot become a name (a command word, too long), or None if it can."""
    if name_key(name) in reserved:
        return TurnOutcome(say=(services.replies.say("reserved_word", name=name),),
                           decision=DecisionCode.REFUSE_RESERVED)
    if is_number(name):
        return TurnOutcome(say=(services.replies.say("name_number"),), decision=DecisionCode.REFUSE_NAME_NUMBER)
    refusal = name_refusal(name)
    if refusal is not None:
        return TurnOutcome(say=(services.replies.say(refusal),), decision=coded("refuse", refusal))
    return None


def name_object(services: Services, ctx: TurnContext, target: URIRef, reserved: frozenset[str]) -> TurnOutcome:
    """'That is aspirin': learn the word if new and the object's look if new enough."""
    replies = services.replies
    name = ctx.request.asserted_name or ""
    refused = refuse_name(services, name, reserved)
    if refused is not None:
        return refused
    view = ctx.scene.objects[target]
    result = services.nouns.teach_name(name, view.detected.features, ctx.at)
    spelled = result.word.label
    # another robot's view of this name looks different: both are kept, and the person is told
    also = (replies.say("other_robots_view", name=spelled),) if result.others_differ else ()
    gestured = ctx.scene.pointed == target
    if gestured:
        return TurnOutcome(say=(replies.say("named_pointed", name=spelled),) + also, decision=DecisionCode.LEARN_NOUN,
                       change=StateChange(focus=target), lexicon_changed=result.new_word, models_changed=True)
    pointing = run_routine(services, ctx, services.commands.pointing.routine, target).action
    return TurnOutcome(say=(replies.say("named_shown", name=spelled),) + also, actions=(pointing,),
                       decision=DecisionCode.LEARN_NOUN,
                   change=StateChange(focus=target), lexicon_changed=result.new_word, models_changed=True)


def correct_word(services: Services, ctx: TurnContext) -> TurnOutcome:
    """'Offering means aspirin': later look-ups use the right spelling."""
    replies = services.replies
    heard, intended = ctx.request.misheard or "", ctx.request.asserted_name or ""
    refusal = name_refusal(intended)
    if refusal is not None:
        return TurnOutcome(say=(replies.say(refusal),), decision=coded("refuse", refusal))
    word = services.nouns.correct(heard, intended)
    if word is None:
        return TurnOutcome(say=(replies.say("unknown_correction", heard=heard),),
                           decision=DecisionCode.REFUSE_UNKNOWN_WORD)
    return TurnOutcome(say=(replies.say("corrected", heard=heard, name=intended),),
                       decision=DecisionCode.LEARN_SPELLING,
                   lexicon_changed=True, models_changed=True)


def open_procedure(services: Services, ctx: TurnContext, verb: str | None, argument: URIRef | None,
                   arity: int, reply_key: str) -> TurnOutcome:
    """Start recording the steps of a new verb (Fig. 11's NEW-ACT, or an unknown verb)."""
    replies = services.replies
    if ctx.state.open_procedure is not None:
        services.procedures.discard(ctx.state.open_procedure)  # a new lesson replaces an unfinished one
    draft = services.procedures.open_draft(verb, arity, argument, ctx.at)
    say = replies.say(reply_key, verb=verb) if verb else replies.say("teach_open_anon")
    return TurnOutcome(say=(say,),
                       decision=DecisionCode.LEARN_OPEN, change=StateChange(focus=argument, open_procedure=draft))


def finish_procedure(services: Services, ctx: TurnContext, reserved: frozenset[str]) -> TurnOutcome:
    """'That is how you poke something': bind the recorded steps to the verb.

    A verb taught again that other verbs call is only asked about here (see `answer_reteach`).
    """
    replies = services.replies
    verb = ctx.request.verb or ""
    draft_iri = ctx.state.open_procedure
    if draft_iri is None:
        return TurnOutcome(say=(replies.say("not_teaching"),), decision=DecisionCode.REFUSE_NOT_TEACHING)
    if name_key(verb) in reserved:
        return TurnOutcome(say=(replies.say("reserved_word", name=verb),), decision=DecisionCode.REFUSE_RESERVED,
                       change=StateChange(keep_pending=True))
    draft = services.procedures.read(draft_iri)
    if not draft.steps:
        return TurnOutcome(say=(replies.say("empty_procedure"),), decision=DecisionCode.REFUSE_EMPTY)
    existing = services.procedures.by_verb(verb)
    if existing is not None and any(
            step.calls is not None and (step.calls == existing.iri
                                        or services.procedures.calls_procedure(step.calls, existing.iri))
            for step in draft.steps):
        return TurnOutcome(say=(replies.say("self_call", verb=verb),), decision=DecisionCode.REFUSE_SELF_CALL)
    callers = services.procedures.callers(existing.iri) if existing is not None else ()
    if callers:  # they would change too: say so and ask; the draft stays open meanwhile
        key = "reteach_ask" if len(callers) == 1 else "reteach_ask_many"
        return TurnOutcome(say=(replies.say(key, callers=replies.listed(callers), verb=verb),),
                           decision=DecisionCode.ASK_RETEACH,
                       change=StateChange(ask=RETEACH_QUESTION, ask_utterance=ctx.utterance))
    return _bind_verb(services, ctx, verb, draft_iri)


def answer_reteach(services: Services, ctx: TurnContext, yes: bool) -> TurnOutcome:
    """The answer to "wiggle uses dance. Change dance anyway?"; `ctx.request` is the closing phrase."""
    replies = services.replies
    verb = ctx.request.verb or ""
    draft_iri = ctx.state.open_procedure
    if draft_iri is None or not services.procedures.exists(draft_iri):
        return TurnOutcome(say=(replies.say("not_teaching"),), decision=DecisionCode.REFUSE_NOT_TEACHING)
    if not yes:
        services.procedures.discard(draft_iri)
        return TurnOutcome(say=(replies.say("reteach_kept", verb=verb),), decision=DecisionCode.DECLINED,
                       change=StateChange(close_procedure=True))
    existing = services.procedures.by_verb(verb)
    callers = services.procedures.callers(existing.iri) if existing is not None else ()
    outcome = _bind_verb(services, ctx, verb, draft_iri)
    if not callers:
        return outcome
    return replace(outcome, say=(replies.say("reteach_changed", verb=verb, callers=replies.listed(callers)),))


def _bind_verb(services: Services, ctx: TurnContext, verb: str, draft_iri: URIRef) -> TurnOutcome:
    """Give the draft's steps to `verb`: a new procedure, or the old one's, in place."""
    replies = services.replies
    draft = services.procedures.read(draft_iri)
    # "something" in the closing phrase, or a step that used the object, makes it transitive
    arity = 1 if ctx.request.takes_object or any(step.binds_argument for step in draft.steps) else 0
    category = VERB1_CATEGORY if arity else VERB0_CATEGORY
    word = verb_word(services.memory, verb, category, ctx.at)
    existing = services.procedures.by_verb(verb)
    if existing is not None:  # taught again: same IRI, so the verbs that call it do the new way
        Versions(services.procedures).keep(existing, ctx.utterance, ctx.at)  # "undo that change" restores it
        services.procedures.replace_in_place(existing.iri, draft_iri, arity, word.iri)
    else:
        services.procedures.finish(draft_iri, verb, arity, word.iri)
    focus_verb(services, existing.iri if existing is not None else draft_iri)  # what "add: ..." edits
    key = "learned_verb" if arity else "learned_verb0"
    return TurnOutcome(say=(replies.say(key, verb=verb),), decision=DecisionCode.LEARN_VERB,
                   change=StateChange(close_procedure=True), lexicon_changed=True)
