"""Placing (issue 20): "put it down", "put the red block next to the blue one", "move the cup to
the left", "move it closer to me", "put it back".

The rules pick the object (as for "grab": unique, graspable, reachable) and, in
`rules/placing.lp`, the spots that are free, reachable and in the relation asked for; the
planner rehearses the whole move to each (best first) before the arm moves. No spot: the
robot says so and does not move. The object is set down on the table, never released to
the person, so it is no hand-over (no dose), but it is vetted as words like any command.
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import URIRef

from actuation.body import ArmLimits, Target
from eli_kg.clingo_runner import RulesError
from eli_kg.decisions import DecisionCode, coded
from eli_kg.dialog import acting, spatial
from eli_kg.dialog.blocked import blocked_outcome
from eli_kg.dialog.context import TurnOutcome, Services
from eli_kg.dialog.describe import noun_phrase_words, object_words
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog import handover
from eli_kg.dialog.handover import RoutineRun, run_routine
from eli_kg.dialog.placing import (RELATIONS_TO_LANDMARK, Footprint, LastMove, PlacementAsk, PlacingConfig,
                                   choose_spots, footprint, last_move, object_at, others_of, remember_move)
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import PLACE_COMMAND, NounPhrase, Request, landmark_iri
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.reasoning.facts import MEANT_LINKS
from eli_kg.scene_bridge import TRACK_RADIUS

MOVE_ROUTINE = "TableMove"  # the routine when data/commands.toml names none for hand_place


# each placement the grammar has (PLACE slot values) and the phrase that says where
SPOT_PHRASES = {"next_to": "spot_next_to", "left_of": "spot_left_of", "right_of": "spot_right_of",
                "in_front_of": "spot_in_front_of", "behind": "spot_behind", "left": "spot_left",
                "right": "spot_right", "nearer": "spot_nearer", "further": "spot_further"}

class Place(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        # holding something, the arm would park with it to look: set it down by the last look
        return not (request.placement == "down" and services.robot.holding is not None)

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        spec = services.commands.commands.get(PLACE_COMMAND)
        return spec.needs if spec else ("unique",)

    def handle(self, turn: Turn) -> TurnOutcome:
        placement = turn.ctx.request.placement
        if placement == "down":
            return _put_down(turn)
        if placement == "back":
            return _put_back(turn)
        return referent.resolve(turn, self, turn.ctx.utterance)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        """Set the object the rules picked down in the relation asked for."""
        ctx, replies = turn.ctx, turn.services.replies
        relation = ctx.request.placement or ""
        if relation in ("down", "back"):
            return self.handle(turn)
        view = ctx.scene.objects[target]
        moved = footprint(view)
        if moved is None:
            return TurnOutcome(say=(replies.say("cant_do"),), decision=DecisionCode.UNSUPPORTED, change=StateChange(focus=target))
        iris, others = others_of(ctx.scene, target)
        landmark: int | None = None
        what = object_words(replies, view)
        if relation in RELATIONS_TO_LANDMARK:
            found = _landmark(turn, target)
            if isinstance(found, TurnOutcome):
                return found
            if found == target or found not in iris:
                return TurnOutcome(say=(replies.say("beside_itself"),), decision=DecisionCode.REFUSE_ITSELF,
                               change=StateChange(focus=target))
            landmark, what = iris.index(found), object_words(replies, ctx.scene.objects[found])
        where = replies.phrase(SPOT_PHRASES[relation], what=what)
        return _place(turn, target, PlacementAsk(relation, moved, tuple(others), landmark), where)


def _landmark(turn: Turn, target: URIRef) -> URIRef | TurnOutcome:
    """The object a relation is about ("the blue one"), resolved by the same rules as any
    reference. When it may be several objects (other than the one moved) the robot does not
    guess: it asks which ("Which white thing do you mean, the box or the bottle?"), holds the
    question open, and the answer (eli:meantLandmark) is the landmark when the request is run again."""
    services, ctx = turn.services, turn.ctx
    facts = services.facts.build(landmark_iri(ctx.utterance), ("unique",))
    meant = services.facts.meant_landmarks(ctx.utterance).get(MEANT_LINKS[0])
    if meant is not None and meant in facts.objects.values():
        return meant
    decision = services.reasoner.decide(facts)
    if decision.kind in (DecisionKind.ACT, DecisionKind.CONFIRM_NAME) and decision.target is not None:
        return decision.target
    np = ctx.request.landmark or NounPhrase()
    if decision.kind in (DecisionKind.CONFUSED, DecisionKind.SUGGEST):
        # not the object moved ("the red block next to the red thing"), in the order landmarks are asked about
        found = sorted((o for o in decision.candidates if o != target), key=lambda o: spatial.constant_of(facts.objects, o))
        if len(found) == 1:
            return found[0]
        if found:
            return spatial.ask_which(services, ctx, np, found, 0, ctx.utterance)
    description = noun_phrase_words(services.replies, np) if ctx.request.landmark is not None \
        else services.replies.phrase("np_that")
    return TurnOutcome(say=(services.replies.say("none_seen", description=description),), decision=DecisionCode.NONE_LANDMARK)


def _put_down(turn: Turn) -> TurnOutcome:
    """The held object, set down on the free spot nearest to where it was taken from."""
    services, ctx = turn.services, turn.ctx
    replies = services.replies
    held = services.robot.holding
    if held is None:
        return TurnOutcome(say=(replies.say("not_holding"),), decision=DecisionCode.REFUSE_NOT_HELD)
    _iris, others = others_of(ctx.scene, ctx.scene.object_seen_as(held.id))  # where it was taken from is free
    moved = Footprint(held.x, held.y, (held.length ** 2 + held.width ** 2) ** 0.5 / 2)
    spots = _spots(turn.services, PlacementAsk("down", moved, tuple(others)))
    if isinstance(spots, TurnOutcome):
        return spots
    if not spots:
        return TurnOutcome(say=(replies.say("no_spot", where=replies.phrase("spot_down")),), decision=DecisionCode.REFUSE_NO_SPOT)
    limits = ArmLimits()
    runs: list[RoutineRun] = []
    for x, y in spots:
        place = Target(x, y, limits.radial_angle(x, y), held.width, held.height, shape=replace(held, x=x, y=y))
        runs.append(run_routine(services, ctx, "TableDeposit", None, place=place))
        if runs[-1].action.reason != "blocked":
            break
    return _said(turn, None, runs, LastMove((held.x, held.y), (x, y)))


def _put_back(turn: Turn) -> TurnOutcome:
    """The object the robot last moved, back to where it stood before."""
    services, ctx = turn.services, turn.ctx
    replies = services.replies
    move = last_move(services.memory)
    if move is None:
        return TurnOutcome(say=(replies.say("nothing_moved"),), decision=DecisionCode.REFUSE_NOTHING_MOVED)
    moved_iri = object_at(ctx.scene, move.moved_to, TRACK_RADIUS)
    moved = footprint(ctx.scene.objects[moved_iri]) if moved_iri is not None else None
    if moved_iri is None or moved is None:
        return TurnOutcome(say=(replies.say("moved_gone"),), decision=DecisionCode.REFUSE_MOVED_GONE)
    _iris, others = others_of(ctx.scene, moved_iri)
    where = replies.phrase("spot_back", what=object_words(replies, ctx.scene.objects[moved_iri]))
    return _place(turn, moved_iri, PlacementAsk("back", moved, tuple(others), back_to=move.moved_from), where)


def _spots(services: Services, ask: PlacementAsk) -> tuple[tuple[float, float], ...] | TurnOutcome:
    try:
        return choose_spots(ask, PlacingConfig.load())
    except (RulesError, ValueError) as err:  # a broken rules or config file never moves anything
        return TurnOutcome(say=(services.replies.say("rules_broken", problem=err),), decision=DecisionCode.REFUSE_RULES)


def _place(turn: Turn, target: URIRef, ask: PlacementAsk, where: str) -> TurnOutcome:
    """Vet, then try the rules' spots best first until the planner finds one safe."""
    services, ctx = turn.services, turn.ctx
    replies = services.replies
    spots = _spots(services, ask)
    if isinstance(spots, TurnOutcome):
        return spots
    if not spots:
        return TurnOutcome(say=(replies.say("no_spot", where=where),), decision=DecisionCode.REFUSE_NO_SPOT,
                       change=StateChange(focus=target))
    item = acting.item_name(ctx, ctx.request.noun_phrase)
    view = ctx.scene.objects[target]
    verdict = handover.vet(services, acting.proposal(services, ctx, PLACE_COMMAND,
                                                   view.model.name if view.model else item, target))
    if verdict.kind == "veto":
        return TurnOutcome(say=(acting.veto_words(services, verdict),), decision=coded("veto", verdict.reason),
                       change=StateChange(focus=target))
    spec = services.commands.commands.get(PLACE_COMMAND)
    routine = spec.routine if spec is not None else MOVE_ROUTINE
    runs: list[RoutineRun] = []
    for spot in spots:
        runs.append(run_routine(services, ctx, routine, target, destination=spot))
        if runs[-1].action.reason != "blocked":
            break
    return _said(turn, target, runs, LastMove((ask.moved.x, ask.moved.y), spot))


def _said(turn: Turn, target: URIRef | None, runs: list[RoutineRun], move: LastMove) -> TurnOutcome:
    """What the person hears after the tries: done, what was in the way, or what went wrong."""
    services, ctx = turn.services, turn.ctx
    last = runs[-1]
    tried = tuple(r.action for r in runs[:-1])
    if last.action.reason == "blocked":
        return blocked_outcome(services, ctx, last, target, tried)
    actions = tried + (last.action,)
    if last.action.status == "done":
        remember_move(services.memory, move)
        said = (services.replies.say("placed"),) + acting.bump_words(services, ctx, last.action)
        # look again, so that "it" is the object where it stands now (it is a new sighting there)
        there = object_at(turn.look(), move.moved_to, TRACK_RADIUS)
        return TurnOutcome(say=said, actions=actions, decision=DecisionCode.ACT, change=StateChange(focus=there or target))
    return TurnOutcome(say=acting.action_words(services, ctx, last), actions=actions, decision=DecisionCode.ACT,
                   change=StateChange(focus=target))
