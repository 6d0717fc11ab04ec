"""Acting on objects: resolve the referent, ask when unsure, vet, run routines, record steps.

The decision comes from the clingo rules (act, suggest, confused, none, refuse); this
module turns it into words, arm motion and a change of dialog state.
"""

from __future__ import annotations

from dataclasses import dataclass

from rdflib import URIRef

from eli_kg.dialog.blocked import blocked_outcome
from eli_kg.commands import CommandSpec
from eli_kg.decisions import DecisionCode, coded
from eli_kg.dialog.describe import RELATION_PHRASES, noun_phrase_words, object_words
from eli_kg.dialog.handover import DOSE_NOT_RECORDED, RoutineRun, releases_to_person, run_routine, vet, visible_items
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.state import StateChange
from eli_kg.embodiment import ActionRecord
from eli_kg.interpret import NounPhrase
from eli_kg.learning.procedures import Procedure, Step
from eli_kg.learning.versions import PROCTERMS
from eli_kg.memory import GraphName
from eli_kg.reasoning.decide import Decision, DecisionKind
from eli_kg.replies import Replies
from eli_kg.supervisor.protocol import Proposal, Verdict
from eli_kg.taught.because import Because
from eli_kg.vocab import DIALOG_STATE_IRI
from eli_kg.dialog.taught_caution import ask_caution
from eli_kg.dialog.taught_refusal import guarded_refusal, refused_by_taught_rule, taught_refusal
from eli_kg.dialog.verb_resume import resumable, steps_done

MAX_CALL_DEPTH = 8  # learned verbs calling learned verbs; deeper is refused
CONFIRM_NAME_QUESTION = "confirm_name"  # the pending question "Is this the Tums?" (a fleet's views differ)


def unresolved(services: Services, ctx: TurnContext, decision: Decision, pending_utterance: URIRef) -> TurnOutcome:
    """Say why nothing was done yet: ask which, suggest one, refuse, or report none."""
    replies = services.replies
    if decision.kind is DecisionKind.CONFUSED:
        return TurnOutcome(say=(replies.say("confused", count=decision.count),), decision=DecisionCode.CONFUSED,
                       change=StateChange(ask="which", ask_utterance=pending_utterance,
                                          asked_about=decision.candidates))
    if decision.kind is DecisionKind.SUGGEST and decision.target is not None:
        pointing = run_routine(services, ctx, services.commands.pointing.routine, decision.target).action
        return TurnOutcome(say=(replies.say("suggest"),), actions=(pointing,), decision=DecisionCode.SUGGEST,
                       change=StateChange(ask="suggest", ask_utterance=pending_utterance,
                                          suggested=decision.target, asked_about=decision.candidates))
    if decision.kind is DecisionKind.CONFIRM_NAME and decision.target is not None:
        name = item_name(ctx, ctx.request.noun_phrase) or ""
        pointing = run_routine(services, ctx, services.commands.pointing.routine, decision.target).action
        return TurnOutcome(say=(replies.say("confirm_name", name=name),), actions=(pointing,),
                           decision=DecisionCode.CONFIRM_NAME,
                           change=StateChange(ask=CONFIRM_NAME_QUESTION, ask_utterance=pending_utterance,
                                              suggested=decision.target, asked_about=decision.candidates))
    if decision.kind is DecisionKind.CAUTION:  # "usually don't ...": asked first
        return ask_caution(services, ctx, decision, pending_utterance)
    if decision.kind is DecisionKind.REFUSE:
        if decision.reason == "taught":  # a prohibition taught by talk (rules/taught.lp)
            return taught_refusal(services, ctx, decision)
        code = coded("refuse", decision.reason)  # the arm's limits, from rules/decide.lp
        return TurnOutcome(say=(replies.say(replies.reply_of(code, "out_of_reach")),), decision=code,
                       change=StateChange(focus=decision.target))
    if not ctx.scene.objects:
        return TurnOutcome(say=(replies.say("nothing_on_table"),), decision=DecisionCode.NONE)
    np = ctx.request.noun_phrase
    # "the bottle next to the purple thing": say which part was not seen
    unseen = next((landmark for landmark, found in zip(np.landmarks, decision.grounds) if not found), np)
    description = noun_phrase_words(replies, unseen)
    if unseen is np and np.relation and decision.grounds and all(len(found) == 1 for found in decision.grounds):
        where = " and ".join(object_words(replies, ctx.scene.objects.get(found[0])) for found in decision.grounds)
        description = f"{description} {replies.phrase(RELATION_PHRASES[np.relation])} {where}"
    return TurnOutcome(say=(replies.say("none_seen", description=description),), decision=DecisionCode.NONE)


def item_name(ctx: TurnContext, np: NounPhrase) -> str | None:
    return np.name or np.dictated


def proposal(services: Services, ctx: TurnContext, action: str, item: str | None, target: URIRef | None) -> Proposal:
    """A request as words (a command's name and "Rolaids"), for vetting before anything is looked for."""
    visible = visible_items(ctx)
    has_model = item is not None and any(m.name.lower() == item.lower() for m in services.nouns.models())
    on_table = item is not None and item.lower() in {name.lower() for name in visible}
    return Proposal(robot=services.robot_id, action=action, item=item, item_has_model=has_model,
                    item_on_table=on_table, visible_items=tuple(visible), time=services.clock.now(),
                    patient=services.patient)


def veto_words(services: Services, verdict: Verdict) -> str:
    """The reply of the veto's decision code (replies.toml); veto_other for a reason it does not list."""
    replies = services.replies
    drug = verdict.drug or replies.phrase("drug_unnamed")
    return replies.say(replies.reply_of(coded("veto", verdict.reason), "veto_other"), drug=drug, name=drug)


def refused_hand_over(services: Services, ctx: TurnContext, run: RoutineRun, target: URIRef | None,
                      done: tuple[ActionRecord, ...] = ()) -> TurnOutcome:
    """Words for a hand-over the supervisor did not approve: the arm has not moved for it, so
    the turn's actions are only those `done` before it (steps of a learned verb)."""
    verdict = run.verdict
    assert verdict is not None
    actions = done
    if verdict.kind == "unavailable":
        return TurnOutcome(say=(services.replies.say("cant_check"),), actions=actions,
                           decision=DecisionCode.UNAVAILABLE,
                       change=StateChange(focus=target))
    name = run.item.name if run.item is not None else None
    if verdict.reason == "unidentified" and name:
        return TurnOutcome(say=(services.replies.say("ask_is_medicine", name=name),), actions=actions,
                       decision=DecisionCode.ASK_IS_MEDICINE,
                       change=StateChange(focus=target, ask="is_medicine", ask_utterance=ctx.utterance, asked_item=name))
    return TurnOutcome(say=(veto_words(services, verdict),), actions=actions, decision=coded("veto", verdict.reason),
                   change=StateChange(focus=target), because=Because(verdict=verdict))


def bump_words(services: Services, ctx: TurnContext, action: ActionRecord) -> tuple[str, ...]:
    """'I bumped the white bottle.' for each perceived object the arm touched or moved."""
    seen = [ctx.scene.object_seen_as(b) for b in action.bumped]
    return tuple(services.replies.say("bumped", what=object_words(services.replies, ctx.scene.objects.get(iri)))
                 for iri in seen if iri is not None)


DROPPED_WHERE = {"in_place": "dropped_in_place", "put_back": "dropped_put_back", "moved": "dropped_moved",
                 "toppled": "dropped_toppled", "unseen": "dropped_unseen"}  # a dropped object's whereabouts (embodiment.Whereabouts) as a reply


def dropped_where(services: Services, action: ActionRecord) -> tuple[str, ...]:
    """Where a dropped object went, as the robot saw it after the drop ("It fell over on the table.")."""
    where = action.whereabouts
    if action.reason not in ("dropped", "not_put_back") or where is None:
        return ()
    return (services.replies.say(DROPPED_WHERE[where.kind], centimetres=round(100 * where.distance)),)


def action_words(services: Services, ctx: TurnContext, run: RoutineRun) -> tuple[str, ...]:
    """What to say after a routine ran: thanks after a hand-over, the reason after a failure,
    and whatever the arm bumped on the way (no failure, and no bump, is silent)."""
    replies, action = services.replies, run.action
    item = run.item.name if run.item is not None and run.item.name else None
    bumps = bump_words(services, ctx, action)
    if action.status == "done":
        done = (replies.say("here_you_go"), replies.say("thanks")) if releases_to_person(action.routine) else ()
        return done + bumps
    if action.status == "refused":
        return (replies.say(action.reason if action.reason in ("too_big", "out_of_reach") else "cant_do"),)
    if action.reason == DOSE_NOT_RECORDED:
        return (replies.say("dose_not_recorded", name=item or replies.phrase("item_unnamed")),)
    if action.reason == "bumped" and bumps:
        return bumps
    if action.reason == "wrong_object":
        return (replies.say("wrong_object"),) + bumps
    target = ctx.scene.objects.get(URIRef(action.target)) if action.target else None
    what = replies.phrase("object_named", name=item) if item else object_words(replies, target)
    if action.reason == "not_put_back":
        return (replies.say("not_put_back", what=what),) + dropped_where(services, action) + bumps
    if action.reason in ("no_hand", "dropped", "not_given_back"):
        said = (replies.say({"no_hand": "no_hand", "dropped": "dropped", "not_given_back": "not_given_back"}[action.reason],
                            what=what),)
        return said + dropped_where(services, action) + bumps
    if action.status == "failed":
        return (failure_words(replies, action.reason, what),) + bumps
    return bumps


# a failure reason (the routine's code) as the reply that says it in plain words
FAILED_BECAUSE = {"missed": "failed_missed", "gripper_stuck": "failed_gripper_stuck",
                  "gripper_blocked": "failed_gripper_blocked", "blocked": "failed_blocked",
                  "timeout": "failed_timeout", "bumped": "failed_bumped"}


def failure_words(replies: Replies, reason: str | None, what: str) -> str:
    """What went wrong, in plain words, from the action's failure reason ("Sorry, I couldn't
    get a grip on the red box."); a reason with no words of its own gets the plain sorry."""
    key = FAILED_BECAUSE.get(reason or "")
    return replies.say(key, what=what) if key is not None else replies.say("failed")


def perform_command(services: Services, ctx: TurnContext, spec: CommandSpec, target: URIRef | None) -> TurnOutcome:
    """Run one command's routine, vetted first: a hand-over as that act, anything else as words."""
    if not spec.releases_to_person:
        item = _target_name(ctx, target) or item_name(ctx, ctx.request.noun_phrase)
        verdict = vet(services, proposal(services, ctx, spec.name, item, target))
        if verdict.kind == "veto":
            return TurnOutcome(say=(veto_words(services, verdict),), decision=coded("veto", verdict.reason),
                           change=StateChange(focus=target), because=Because(verdict=verdict))
    run = run_routine(services, ctx, spec.routine, target, spec.numbers)
    if refused_by_taught_rule(run.action):
        return guarded_refusal(services, ctx, run.action, target)
    if run.vetoed:
        return refused_hand_over(services, ctx, run, target)
    if run.action.reason == "blocked":
        return blocked_outcome(services, ctx, run, target)
    step = Step(spec.routine, spec.numbers, binds_argument=False)
    outcome = TurnOutcome(say=action_words(services, ctx, run), actions=(run.action,), decision=DecisionCode.ACT,
                      change=StateChange(focus=target), because=Because(verdict=run.verdict) if run.verdict else None)
    return record_step(services, ctx, outcome, step, target)


@dataclass(frozen=True)
class ProcedureRun:
    """A learned verb's routines as run, and the run that stopped it early, if one did."""

    actions: tuple[ActionRecord, ...]
    stopped_by: RoutineRun | None = None
    said: tuple[str, ...] = ()  # the words of steps that say something ("say done")
    passed: int = 0  # steps (routines and words, called verbs' own counted in) gone by before the stop


def run_procedure(services: Services, ctx: TurnContext, procedure: Procedure, target: URIRef | None,
                  depth: int = 0, skip: int = 0) -> ProcedureRun:
    """Run a learned verb's steps in order; steps bound to the argument get `target`; the
    first `skip` steps (counted into called verbs) are passed over: they ran before a question.

    Each step goes through `run_routine`, so a step that hands an object over is vetted as
    that act; a refusal, veto or failure stops the rest.
    """
    if depth >= MAX_CALL_DEPTH:
        too_deep = ActionRecord(routine=procedure.verb or "procedure", target=None, truth=None, status="refused",
                                reason="too_deep")
        return ProcedureRun((too_deep,), RoutineRun(too_deep))
    actions: list[ActionRecord] = []
    said: list[str] = []
    passed = 0
    for step in procedure.steps:
        step_target = target if step.binds_argument else None
        if step.calls is not None:
            inner = run_procedure(services, ctx, services.procedures.read(step.calls), step_target, depth + 1,
                                  max(skip - passed, 0))
            actions += inner.actions
            said += inner.said
            passed += inner.passed
            if inner.stopped_by is not None:
                return ProcedureRun(tuple(actions), inner.stopped_by, tuple(said), passed)
            continue
        if passed < skip:
            passed += 1
            continue
        if step.routine is not None:
            run = run_routine(services, ctx, step.routine, step_target, step.numbers)
            actions.append(run.action)
            if run.vetoed or run.action.status in ("stopped", "failed") or refused_by_taught_rule(run.action):
                return ProcedureRun(tuple(actions), run, tuple(said), passed)
        elif step.says is not None:
            said.append(said_words(services, step.says))
        passed += 1
    return ProcedureRun(tuple(actions), said=tuple(said), passed=passed)


def said_words(services: Services, words: str) -> str:
    """A step's words as a sentence: "done" -> "Done."."""
    return services.replies.say("said", words=words[:1].upper() + words[1:])


def perform_learned(services: Services, ctx: TurnContext, procedure: Procedure, target: URIRef | None) -> TurnOutcome:
    item = _target_name(ctx, target) or item_name(ctx, ctx.request.noun_phrase)
    verdict = vet(services, proposal(services, ctx, procedure.verb or "procedure", item, target))
    if verdict.kind == "veto":
        return TurnOutcome(say=(veto_words(services, verdict),), decision=coded("veto", verdict.reason),
                       change=StateChange(focus=target), because=Because(verdict=verdict))
    lost = services.procedures.missing_call(procedure)
    if lost is not None:  # a called verb is gone: say so, never a verb that silently does nothing
        key, verb = ("lost_verb", lost.callee) if lost.callee else ("lost_step", lost.caller)
        return TurnOutcome(say=(services.replies.say(key, verb=verb),), decision=DecisionCode.REFUSE_LOST_VERB)
    ran = run_procedure(services, ctx, procedure, target, skip=steps_done(services, ctx.utterance))
    stop = ran.stopped_by
    # a stop that asks (a graded rule, is it a medicine, shall I move it) goes on from that step once answered
    if stop is not None and refused_by_taught_rule(stop.action):
        return resumable(guarded_refusal(services, ctx, stop.action, target, ran.actions[:-1]), ctx.utterance,
                         ran.passed)
    if stop is not None and stop.vetoed:
        return resumable(refused_hand_over(services, ctx, stop, target, ran.actions[:-1]), ctx.utterance, ran.passed)
    if stop is not None and stop.action.reason == "blocked":
        return resumable(blocked_outcome(services, ctx, stop, target, ran.actions[:-1]), ctx.utterance, ran.passed)
    if stop is not None:
        say = ran.said + action_words(services, ctx, stop)
    else:  # done: a verb that handed something over says so, as "give me" does; and any bump
        handed = any(releases_to_person(a.routine) for a in ran.actions)
        thanks = (services.replies.say("here_you_go"), services.replies.say("thanks")) if handed else ()
        say = thanks + ran.said + tuple(w for a in ran.actions for w in bump_words(services, ctx, a)) + \
            tuple(w for a in ran.actions if a.status == "refused" for w in _refused_words(services, ctx, a))
    step = Step(None, (), binds_argument=False, calls=procedure.iri)
    return record_step(services, ctx, TurnOutcome(say=say, actions=ran.actions, decision=DecisionCode.ACT,
                                              change=StateChange(focus=target)), step, target)


def _refused_words(services: Services, ctx: TurnContext, action: ActionRecord) -> tuple[str, ...]:
    """Why a step of a learned verb was not done, though the steps after it were: never in
    silence ("The white bottle is in the way.", "Sorry, that's too big for me.")."""
    if action.reason == "blocked":
        return blocked_outcome(services, ctx, RoutineRun(action), None).say[:1]  # who is in the way, no offer
    return action_words(services, ctx, RoutineRun(action))


def record_step(services: Services, ctx: TurnContext, outcome: TurnOutcome, step: Step, target: URIRef | None) -> TurnOutcome:
    """While a verb is being taught, each command that ran becomes one of its steps."""
    draft_iri = ctx.state.open_procedure
    if draft_iri is None or not outcome.actions or outcome.actions[-1].status != "done":
        return outcome
    draft = services.procedures.read(draft_iri)
    binds = target is not None and (draft.argument is None or draft.argument == target)
    if binds and target is not None and draft.argument is None:
        services.procedures.set_argument(draft_iri, target)
    services.procedures.add_step(draft_iri, Step(step.routine, step.numbers, binds, step.calls))
    memory = services.memory  # which utterance showed it: "no, ... instead" right after replaces it
    memory.remove(GraphName.DIALOG, (DIALOG_STATE_IRI, PROCTERMS.lastShown, None))
    memory.add(GraphName.DIALOG, [(DIALOG_STATE_IRI, PROCTERMS.lastShown, ctx.utterance)])
    return outcome


def _target_name(ctx: TurnContext, target: URIRef | None) -> str | None:
    if target is None:
        return None
    view = ctx.scene.objects.get(target)
    return view.model.name if view is not None and view.model is not None else None
