"""Acting on objects: resolve the referent, ask when unsure, vet, run routines, record steps.

The decision comes from the clingo rules (act, suggest, confused, none, refuse); this
module turns it into words, arm motion and a change of dialog state.
"""

from __future__ import annotations

from collections.abc import Sequence

from rdflib import URIRef


from actuation.body import Target
from eli_kg.dialog.commands import CommandSpec
from eli_kg.dialog.context import Outcome, Services, TurnContext
from eli_kg.dialog.record import ActionRecord
from eli_kg.dialog.state import StateChange
from eli_kg.embodiment import target_from_detection
from eli_kg.interpret import NounPhrase
from eli_kg.learning.procedures import Procedure, Step
from eli_kg.reasoning.decide import Decision, DecisionKind
from eli_kg.supervisor.protocol import Proposal, Verdict

MAX_CALL_DEPTH = 8  # learned verbs calling learned verbs; deeper is refused


def target_of(ctx: TurnContext, iri: URIRef) -> Target | None:
    """The arm's target for a scene object, from what perception saw of it."""
    view = ctx.scene.objects.get(iri)
    return target_from_detection(view.detected) if view is not None else None


def resolve(services: Services, ctx: TurnContext, needs: Sequence[str], extra: Sequence[str] = ()) -> Decision:
    facts = services.facts.build(ctx.utterance, tuple(needs), tuple(extra))
    return services.reasoner.decide(facts)


def describe(np: NounPhrase) -> str:
    """A noun phrase said back: "any white thing", "any Tylenol", "that"."""
    if np.name or np.dictated:
        return f"any {np.name or np.dictated}"
    words = [w for w in (np.size, np.color) if w]
    if np.position:
        return " ".join(["a"] + words + ["thing on the", np.position]) if np.position != "middle" \
            else " ".join(["a"] + words + ["thing in the middle"])
    if words:
        return " ".join(["a"] + words + ["thing"])
    return "that"


def unresolved(services: Services, ctx: TurnContext, decision: Decision, pending_utterance: URIRef) -> Outcome:
    """Say why nothing was done yet: ask which, suggest one, refuse, or report none."""
    replies = services.replies
    if decision.kind is DecisionKind.CONFUSED:
        return Outcome(say=(replies.say("confused", count=decision.count),), decision="confused",
                       change=StateChange(ask="which", ask_utterance=pending_utterance,
                                          asked_about=decision.candidates))
    if decision.kind is DecisionKind.SUGGEST and decision.target is not None:
        pointing = services.robot.run("Point", target_of(ctx, decision.target), (), decision.target)
        return Outcome(say=(replies.say("suggest"),), actions=(pointing,), decision="suggest",
                       change=StateChange(ask="suggest", ask_utterance=pending_utterance,
                                          suggested=decision.target, asked_about=decision.candidates))
    if decision.kind is DecisionKind.REFUSE:
        key = "too_big" if decision.reason == "too_big" else "out_of_reach"
        return Outcome(say=(replies.say(key),), decision=f"refuse:{decision.reason}",
                       change=StateChange(focus=decision.target))
    if not ctx.scene.objects:
        return Outcome(say=(replies.say("nothing_on_table"),), decision="none")
    return Outcome(say=(replies.say("none_seen", description=describe(ctx.request.noun_phrase)),), decision="none")


def item_name(ctx: TurnContext, np: NounPhrase) -> str | None:
    return np.name or np.dictated


def proposal(services: Services, ctx: TurnContext, action: str, item: str | None, target: URIRef | None) -> Proposal:
    visible = sorted({v.model.name for v in ctx.scene.objects.values() if v.model is not None})
    has_model = item is not None and any(m.name.lower() == item.lower() for m in services.nouns.models())
    on_table = item is not None and item.lower() in {name.lower() for name in visible}
    return Proposal(robot=services.robot_id, action=action, item=item, item_has_model=has_model,
                    item_on_table=on_table, visible_items=tuple(visible), time=services.clock.now(),
                    patient=services.patient)


def vet(services: Services, proposal_: Proposal) -> Verdict:
    if services.vetter is None:
        return Verdict(kind="unavailable", reason="no_supervisor")
    return services.vetter.vet(proposal_)


def veto_words(services: Services, verdict: Verdict) -> str:
    replies = services.replies
    if verdict.reason == "intolerant":
        return replies.say("veto_intolerant")
    if verdict.reason == "too_soon":
        return replies.say("veto_too_soon", drug=verdict.drug or "that")
    return replies.say("veto_other")


def perform_command(services: Services, ctx: TurnContext, spec: CommandSpec, target: URIRef | None) -> Outcome:
    """Vet one command, run its routine, and (for hand-offs) log the dose and thank."""
    replies = services.replies
    np = ctx.request.noun_phrase
    item = _target_name(ctx, target) or item_name(ctx, np)
    verdict = vet(services, proposal(services, ctx, spec.name, item, target))
    if verdict.kind == "unavailable" and spec.name == "hand_give":
        return Outcome(say=(replies.say("cant_check"),), decision="unavailable", change=StateChange(focus=target))
    if verdict.kind == "veto":
        return Outcome(say=(veto_words(services, verdict),), decision=f"veto:{verdict.reason}",
                       change=StateChange(focus=target))
    action = services.robot.run(spec.routine, target_of(ctx, target) if target else None, spec.numbers, target)
    say: tuple[str, ...] = ()
    if spec.name == "hand_give" and action.status == "done":
        if verdict.drug_class is not None and services.vetter is not None and item is not None:
            services.vetter.record_dose(services.patient, verdict.drug or item, services.clock.now(), services.robot_id)
        say = (replies.say("here_you_go"), replies.say("thanks"))
    elif action.status == "refused":
        say = (replies.say(action.reason if action.reason in ("too_big", "out_of_reach") else "cant_do"),)
    elif action.status == "failed":
        say = (replies.say("failed"),)
    step = Step(spec.routine, spec.numbers, binds_argument=False)
    outcome = Outcome(say=say, actions=(action,), decision="act", change=StateChange(focus=target))
    return record_step(services, ctx, outcome, step, target)


def run_procedure(services: Services, ctx: TurnContext, procedure: Procedure, target: URIRef | None,
                  depth: int = 0) -> tuple[ActionRecord, ...]:
    """Run a learned verb's steps in order; steps bound to the argument get `target`."""
    if depth >= MAX_CALL_DEPTH:
        return (ActionRecord(routine=procedure.verb or "procedure", target=None, truth=None, status="refused",
                             reason="too_deep"),)
    actions: list[ActionRecord] = []
    for step in procedure.steps:
        step_target = target if step.binds_argument else None
        if step.calls is not None:
            actions += run_procedure(services, ctx, services.procedures.read(step.calls), step_target, depth + 1)
        elif step.routine is not None:
            actions.append(services.robot.run(step.routine, target_of(ctx, step_target) if step_target else None,
                                              step.numbers, step_target))
        if actions and actions[-1].status in ("stopped", "failed"):
            break
    return tuple(actions)


def perform_learned(services: Services, ctx: TurnContext, procedure: Procedure, target: URIRef | None) -> Outcome:
    item = _target_name(ctx, target) or item_name(ctx, ctx.request.noun_phrase)
    verdict = vet(services, proposal(services, ctx, procedure.verb or "procedure", item, target))
    if verdict.kind == "veto":
        return Outcome(say=(veto_words(services, verdict),), decision=f"veto:{verdict.reason}",
                       change=StateChange(focus=target))
    actions = run_procedure(services, ctx, procedure, target)
    step = Step(None, (), binds_argument=False, calls=procedure.iri)
    return record_step(services, ctx, Outcome(actions=actions, decision="act", change=StateChange(focus=target)),
                       step, target)


def record_step(services: Services, ctx: TurnContext, outcome: Outcome, step: Step, target: URIRef | None) -> Outcome:
    """While a verb is being taught, each command that ran becomes one of its steps."""
    draft_iri = ctx.state.open_procedure
    if draft_iri is None or not outcome.actions or outcome.actions[-1].status != "done":
        return outcome
    draft = services.procedures.read(draft_iri)
    binds = target is not None and (draft.argument is None or draft.argument == target)
    if binds and draft.argument is None:
        services.procedures.set_argument(draft_iri, target)
    services.procedures.add_step(draft_iri, Step(step.routine, step.numbers, binds, step.calls))
    return outcome


def _target_name(ctx: TurnContext, target: URIRef | None) -> str | None:
    if target is None:
        return None
    view = ctx.scene.objects.get(target)
    return view.model.name if view is not None and view.model is not None else None
