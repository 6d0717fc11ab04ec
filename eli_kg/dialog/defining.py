"""Verbs defined and edited in words (issue 22): "to knock on something, point at it and then
extend your hand twice", "when you poke something, extend your hand twice", "add: say done
at the end", "what does poke mean?", "undo that change".

The steps said become the same `Step`s a demonstration records (Fig. 20): a command's
routine and numbers from data/commands.toml, bound to the verb's object when the command
needs one ("it"); a learned verb as a call of its procedure. What cannot be a step is
refused here, before anything is stored, with the reason: a verb that calls itself, a
repetition without end, a step the arm has no routine for, a fixed object ("say 'it'").
Every edit keeps the verb's previous steps as a PROV-O version (`learning/versions.py`).
"""

from __future__ import annotations

from dataclasses import dataclass

from rdflib import Literal, URIRef

from actuation.routines import ROUTINES
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.interpret import RequestKind, StepRequest
from eli_kg.language.lexicon import VERB0_CATEGORY, VERB1_CATEGORY, LearnedWord, name_key
from eli_kg.learning.procedures import Procedure, Step
from eli_kg.learning.versions import PROCTERMS, Versions
from eli_kg.learning.words import verb_word
from eli_kg.memory import GraphName, as_iri
from eli_kg.vocab import DIALOG_STATE_IRI, ELI

# How each command of data/commands.toml is said as a step ("what does poke mean?"); a command
# not listed is said by its routine's name.
STEP_WORDS = {"hand_grab": "step_hand_grab", "hand_give": "step_hand_give", "hand_indicate": "step_hand_indicate",
              "hand_select": "step_hand_select", "hand_extend": "step_hand_extend",
              "hand_retract": "step_hand_retract", "hand_home": "step_hand_home", "hand_place": "step_hand_place"}
VERB_WORDS_RULE = "verb_word"  # grammar/procedures.grammar: known words that may become verbs ("fetch")


@dataclass(frozen=True)
class SpokenSteps:
    """The steps a definition said, or why they cannot be learned."""

    steps: tuple[Step, ...] = ()
    refusal: TurnOutcome | None = None


def _refuse(services: Services, code: str, key: str, **fields: object) -> SpokenSteps:
    return SpokenSteps(refusal=TurnOutcome(say=(services.replies.say(key, **fields),), decision=code))


def spoken_steps(services: Services, verb: str | None, said: tuple[StepRequest, ...], unbounded: bool,
                 existing: Procedure | None) -> SpokenSteps:
    """The said steps as a procedure's steps; `verb` is the verb being defined and `existing`
    its procedure if it has one (a step may not call it, even through another verb)."""
    if unbounded:
        return _refuse(services, DecisionCode.REFUSE_UNBOUNDED, "unbounded")
    procedures = services.procedures
    steps: list[Step] = []
    for step in said:
        request = step.request
        if step.over is not None:
            return _refuse(services, DecisionCode.REFUSE_STEP, "step_each")
        if request.kind is RequestKind.COMMAND:
            spec = services.commands.commands.get(request.command or "")
            if spec is None or spec.routine not in ROUTINES:
                return _refuse(services, DecisionCode.REFUSE_STEP, "step_cant", step=step.text or "that")
            np = request.noun_phrase
            if spec.needs_object and not (np.pronoun or np.is_empty):
                return _refuse(services, DecisionCode.REFUSE_STEP, "step_object", step=step.text or "that")
            steps.append(Step(spec.routine, spec.numbers, binds_argument=spec.needs_object))
        elif request.kind in (RequestKind.LEARNED_VERB, RequestKind.UNKNOWN_VERB):
            called = request.verb or ""
            if verb and name_key(called) == name_key(verb):
                return _refuse(services, DecisionCode.REFUSE_SELF_CALL, "self_call", verb=verb)
            procedure = procedures.by_verb(called)
            if procedure is None:
                return _refuse(services, DecisionCode.REFUSE_UNKNOWN_STEP, "unknown_step", step=called)
            if existing is not None and (procedure.iri == existing.iri
                                         or procedures.calls_procedure(procedure.iri, existing.iri)):
                return _refuse(services, DecisionCode.REFUSE_SELF_CALL, "self_call", verb=verb)
            steps.append(Step(None, (), binds_argument=procedure.arity > 0, calls=procedure.iri,
                              calls_verb=procedure.verb))
        elif request.kind is RequestKind.SAY and request.words:
            steps.append(Step(None, (), says=request.words))
        else:
            return _refuse(services, DecisionCode.REFUSE_STEP, "step_cant", step=step.text or "that")
    return SpokenSteps(tuple(steps))


def define_verb(services: Services, ctx: TurnContext, reserved: frozenset[str], allowed: frozenset[str]) -> TurnOutcome:
    """'To knock on something, ...': a new verb, or a learned one given new steps (kept as a version)."""
    replies, request = services.replies, ctx.request
    verb = request.verb or ""
    if name_key(verb) in reserved - allowed:
        return TurnOutcome(say=(replies.say("reserved_word", name=verb),), decision=DecisionCode.REFUSE_RESERVED)
    existing = services.procedures.by_verb(verb)
    spoken = spoken_steps(services, verb, request.steps, request.unbounded, existing)
    if spoken.refusal is not None:
        return spoken.refusal
    arity = 1 if request.takes_object or any(s.binds_argument for s in spoken.steps) else 0
    return _store(services, ctx, verb, existing, list(spoken.steps), arity)


def add_steps(services: Services, ctx: TurnContext) -> TurnOutcome:
    """'Add: say done at the end': the verb in focus (or the one named) gets more steps."""
    replies, request = services.replies, ctx.request
    procedure = services.procedures.by_verb(request.verb) if request.verb else verb_in_focus(services)
    if procedure is None or procedure.verb is None:
        key = "dont_know_verb0" if request.verb else "which_verb"
        return TurnOutcome(say=(replies.say(key, verb=request.verb),), decision=DecisionCode.REFUSE_NO_VERB)
    spoken = spoken_steps(services, procedure.verb, request.steps, request.unbounded, procedure)
    if spoken.refusal is not None:
        return spoken.refusal
    steps = list(spoken.steps) + list(procedure.steps) if request.at_start else list(procedure.steps) + list(spoken.steps)
    arity = 1 if procedure.arity or any(s.binds_argument for s in spoken.steps) else 0
    return _store(services, ctx, procedure.verb, procedure, steps, arity)


def _store(services: Services, ctx: TurnContext, verb: str, existing: Procedure | None, steps: list[Step],
           arity: int) -> TurnOutcome:
    replies = services.replies
    category = VERB1_CATEGORY if arity else VERB0_CATEGORY
    word = verb_word(services.memory, verb, category, ctx.at)
    if existing is None:
        procedure = services.procedures.define(verb, arity, steps, word.iri, ctx.at)
        key = "learned_verb" if arity else "learned_verb0"
        say = replies.say(key, verb=verb)
        code = DecisionCode.LEARN_VERB
    else:
        Versions(services.procedures).keep(existing, ctx.utterance, ctx.at)
        procedure = services.procedures.set_steps(existing.iri, steps, arity)
        services.memory.remove(GraphName.PROCEDURES, (existing.iri, ELI.verb, None))
        services.memory.add(GraphName.PROCEDURES, [(existing.iri, ELI.verb, word.iri)])
        say = replies.say("verb_changed", meaning=meaning_words(services, procedure))
        code = DecisionCode.LEARN_EDIT
    focus_verb(services, procedure.iri)
    learned = LearnedWord(word.label, word.category, (), ctx.at.toPython())
    return TurnOutcome(say=(say,), decision=code, lexicon_changed=True, learned_words=(learned,))


def undo_change(services: Services) -> TurnOutcome:
    """'Undo that change': the last edited verb gets its previous steps back."""
    restored = Versions(services.procedures).undo_newest()
    if restored is None:
        return TurnOutcome(say=(services.replies.say("no_change"),), decision=DecisionCode.REFUSE_NO_CHANGE)
    procedure = restored.procedure
    category = VERB1_CATEGORY if procedure.arity else VERB0_CATEGORY
    services.memory.remove(GraphName.PROCEDURES, (procedure.iri, ELI.verb, None))
    word = verb_word(services.memory, procedure.verb or "", category, Literal(services.clock.now()))
    services.memory.add(GraphName.PROCEDURES, [(procedure.iri, ELI.verb, word.iri)])
    focus_verb(services, procedure.iri)
    return TurnOutcome(say=(services.replies.say("change_undone", meaning=meaning_words(services, procedure)),),
                       decision=DecisionCode.LEARN_UNDO, lexicon_changed=True)


def explain(services: Services, verb: str) -> TurnOutcome:
    """'What does poke mean?': the steps in words."""
    procedure = services.procedures.by_verb(verb)
    if procedure is None:
        return TurnOutcome(say=(services.replies.say("dont_know_verb0", verb=verb),), decision=DecisionCode.REFUSE_NO_VERB)
    focus_verb(services, procedure.iri)
    return TurnOutcome(say=(meaning_words(services, procedure),), decision=DecisionCode.ANSWER_MEANING)


def meaning_words(services: Services, procedure: Procedure) -> str:
    """'To poke something, I point at it, then extend my hand.'"""
    replies = services.replies
    said = [step_words(services, step) for step in procedure.steps]
    key = "meaning" if procedure.arity else "meaning0"
    return replies.say(key, verb=procedure.verb, steps=", then ".join(said) if said else replies.say("no_steps"))


def step_words(services: Services, step: Step) -> str:
    """One step as the robot says it: 'point at it', 'extend my hand', 'poke it', 'say "done"'."""
    replies = services.replies
    if step.says is not None:
        return replies.say("step_say", words=step.says)
    if step.calls is not None:
        verb = step.calls_verb or (services.procedures.read(step.calls).verb if services.procedures.exists(step.calls)
                                   else None) or "something"
        return replies.say("step_verb_it" if step.binds_argument else "step_verb", verb=verb)
    for spec in services.commands.commands.values():
        if spec.routine == step.routine and spec.numbers == step.numbers:
            key = STEP_WORDS.get(spec.name)
            if key is not None:
                return replies.say(key)
    return replies.say("step_routine", routine=step.routine or "")


def verb_in_focus(services: Services) -> Procedure | None:
    """The verb last defined, edited or asked about, if it is still known."""
    value = services.memory.graph(GraphName.DIALOG).value(DIALOG_STATE_IRI, PROCTERMS.verbInFocus)
    if value is None:
        return None
    iri = as_iri(value)
    return services.procedures.read(iri) if services.procedures.exists(iri) else None


def focus_verb(services: Services, procedure: URIRef) -> None:
    services.memory.remove(GraphName.DIALOG, (DIALOG_STATE_IRI, PROCTERMS.verbInFocus, None))
    services.memory.add(GraphName.DIALOG, [(DIALOG_STATE_IRI, PROCTERMS.verbInFocus, procedure)])

