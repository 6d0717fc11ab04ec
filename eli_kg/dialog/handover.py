"""Every release of an object to the person is vetted as that act (DESIGN.md, safety invariants).

`run_routine` is how the dialog runs any routine. A routine that releases an object to the
person (`RoutineSpec.releases_to_person`: HandOff) is first proposed to the supervisor as a
hand-over of that very object (its learned name, and what the person said it is), whatever
command, learned verb or offer led to it. Nothing but an explicit accept starts it: a veto,
an unidentified item or an unreachable supervisor leave the object where it is. The release
itself is gated too: once the person's hand is there, a dose of medication is recorded, and
only a recorded dose lets go; otherwise the arm puts the object back.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from rdflib import URIRef

from actuation.body import Target
from actuation.routines import ROUTINES
from eli_kg.dialog.context import Services, TurnContext
from eli_kg.embodiment import ActionRecord, target_from_detection
from eli_kg.learning.kinds import ItemKinds
from eli_kg.supervisor.protocol import HAND_OVER, Proposal, Verdict
from eli_kg.dialog.taught_guard import TAUGHT_REFUSAL, forbidding_rule

DOSE_NOT_RECORDED = "dose_not_recorded"  # the release gate's failure when the lifelog could not be written


@dataclass(frozen=True)
class Item:
    """What the robot knows of a scene object it may hand over: its learned name and kind."""

    name: str | None
    kind: URIRef | None


@dataclass(frozen=True)
class RoutineRun:
    """One routine run (or refused), with the supervisor's verdict when a hand-over was vetted."""

    action: ActionRecord
    verdict: Verdict | None = None
    item: Item | None = None

    @property
    def vetoed(self) -> bool:
        """The supervisor did not approve this hand-over, so the arm did not move."""
        return self.verdict is not None and not self.verdict.allows


def releases_to_person(routine: str) -> bool:
    spec = ROUTINES.get(routine)
    return spec is not None and spec.releases_to_person


def item_of(services: Services, ctx: TurnContext, target: URIRef | None) -> Item:
    """The object's learned name (its matched visual model) and what the person said it is."""
    view = ctx.scene.objects.get(target) if target is not None else None
    if view is None or view.model is None:
        return Item(None, None)
    return named_item(services, view.model.name)


def named_item(services: Services, name: str) -> Item:
    """A learned name and what the person said it is (the object need not be in sight)."""
    word = services.nouns.find_word(name)
    kind = ItemKinds(services.memory).kind_of(word.iri) if word is not None else None
    return Item(name, kind)


def visible_items(ctx: TurnContext) -> tuple[str, ...]:
    """The learned names of what is on the table now, for the supervisor's substitutions."""
    return tuple(sorted({v.model.name for v in ctx.scene.objects.values() if v.model is not None}))


def hand_over_proposal(services: Services, ctx: TurnContext, item: Item) -> Proposal:
    visible = visible_items(ctx)
    return Proposal(robot=services.robot_id, action=HAND_OVER, item=item.name, item_has_model=item.name is not None,
                    item_on_table=True, visible_items=tuple(visible), time=services.clock.now(),
                    patient=services.patient, item_kind=str(item.kind) if item.kind is not None else None)


def vet(services: Services, proposal: Proposal) -> Verdict:
    if services.vetter is None:
        return Verdict(kind="unavailable", reason="no_supervisor")
    return services.vetter.vet(proposal)


def run_routine(services: Services, ctx: TurnContext, routine: str, target: URIRef | None,
                numbers: tuple[float, ...] = (), place: Target | None = None,
                destination: tuple[float, float] | None = None) -> RoutineRun:
    """Run one routine on a scene object (or none); a hand-over only with the supervisor's yes.
    `place` is where on the table the routine goes instead of the object's own place
    (setting a held object down elsewhere); `destination` is where on the table a routine
    that moves the object sets it down (TableMove)."""
    view = ctx.scene.objects.get(target) if target is not None else None
    arm_target = place or (target_from_detection(view.detected) if view is not None else None)
    if destination is not None and arm_target is not None:
        arm_target = replace(arm_target, place=destination)
    forbidding = forbidding_rule(services, routine, target, ctx.utterance)  # a taught prohibition: the arm does not move
    if forbidding is not None:
        return RoutineRun(ActionRecord(routine=routine, target=str(target) if target else None, truth=None,
                                       status="refused", numbers=numbers, reason=f"{TAUGHT_REFUSAL}:{forbidding.iri}"))
    if not releases_to_person(routine):
        return RoutineRun(services.robot.run(routine, arm_target, numbers, target))
    item = item_of(services, ctx, target)
    verdict = vet(services, hand_over_proposal(services, ctx, item))
    if not verdict.allows:
        refused = ActionRecord(routine=routine, target=str(target) if target else None, truth=None,
                               status="refused", numbers=numbers, reason=f"{verdict.kind}:{verdict.reason}")
        return RoutineRun(refused, verdict, item)
    recorded: list[bool] = []

    def may_release() -> bool:
        """Right before letting go: a medication's dose must be on the lifelog first."""
        if verdict.drug_class is None or item.name is None:
            return True  # the supervisor approved it as no medication
        if not recorded:
            recorded.append(services.vetter is not None and services.vetter.record_dose(
                services.patient, verdict.drug or item.name, services.clock.now(), services.robot_id,
                item_kind=str(item.kind) if item.kind is not None else None))
        return recorded[0]

    action = services.robot.run(routine, arm_target, numbers, target, may_release=may_release)
    if recorded and not recorded[0]:
        action = replace(action, reason=DOSE_NOT_RECORDED)
    return RoutineRun(action, verdict, item)
