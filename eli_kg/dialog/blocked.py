"""When no safe motion reaches the object: say what is in the way, and offer to move it (issue 19).

The arm's planner refuses before moving and names the perceived obstacle; the rules in
`rules/blocked.lp` decide between refusing ("The white bottle is in the way.") and offering
to carry the obstacle off first ("... Shall I move it?"). On "yes" the robot sets it down on
a free spot of the table, looks again, and does what was asked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rdflib import URIRef

from actuation.body import ArmLimits, Target
from actuation.hand import TRANSFER
from actuation.routines import ROUTINES, check
from eli_kg.clingo_runner import RulesError, clingo_string, read_rules, solve
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.describe import object_words
from eli_kg.dialog.handover import RoutineRun, run_routine
from eli_kg.dialog.state import StateChange
from eli_kg.embodiment import ActionRecord
from eli_kg.paths import RULES_DIR
from eli_kg.replies import Replies
from eli_kg.scene_bridge import SceneObjectView

BLOCKED_RULES = RULES_DIR / "blocked.lp"
MOVE_QUESTION = "move_obstacle"
SPOT_STEP = 0.02  # metres between the candidate spots tried for the moved object
SPOT_ROOM = 0.04  # metres kept free around the moved object's footprint
SPOT_REACH = 0.18  # metres from the table centre: well inside the arm's reach (tall things topple at its edge)
CORRIDOR = 0.08  # metres either side of the line from the arm's base to the target kept clear
WELL_OFF_THE_WAY = 0.15  # metres from the arm's way to the target: far enough for its elbow too


@dataclass(frozen=True)
class BlockedDecision:
    kind: str  # "offer_move" | "refuse_blocked"
    obstacle: URIRef | None  # the scene object in the way (None: the table, or not seen)


def decide(services: Services, ctx: TurnContext, blocking: str | None, routine: str) -> BlockedDecision:
    """The rules' choice between refusing and offering to move what is in the way."""
    obstacle = ctx.scene.object_seen_as(blocking)
    view = ctx.scene.objects.get(obstacle) if obstacle is not None else None
    if view is None or view.detected.solid is None:
        return BlockedDecision("refuse_blocked", obstacle)
    solid, limits = view.detected.solid, ArmLimits()
    name = clingo_string(str(obstacle))
    base_distance = limits.distance_from_base(*solid.centre)
    facts = (f"blocked_by({name}). width_mm({name}, {round(solid.width * 1000)}). "
             f"height_mm({name}, {round(solid.height * 1000)}). reach_mm({name}, {round(base_distance * 1000)}).")
    spec = ROUTINES.get(routine)
    facts += " task_grasps." if spec is not None and spec.grasps else ""
    constants = {"grip_mm": round(limits.max_grasp_width * 1000), "lift_mm": round(limits.max_grasp_height * 1000),
                 "reach_mm": round(limits.max_reach * 1000)}
    try:
        solution = solve([read_rules(BLOCKED_RULES)], facts, constants)
    except RulesError:
        return BlockedDecision("refuse_blocked", obstacle)  # a broken rules file never moves anything
    kinds = {str(s.arguments[0]) for s in solution.shown if s.name == "decision"}
    return BlockedDecision("offer_move" if kinds == {"offer_move"} else "refuse_blocked", obstacle)


def blocked_outcome(services: Services, ctx: TurnContext, run: RoutineRun, target: URIRef | None,
                    done: tuple[ActionRecord, ...] = ()) -> TurnOutcome:
    """The planner found no safe way: name the obstacle, and offer to move it when the rules say so."""
    replies = services.replies
    choice = decide(services, ctx, run.action.blocking, run.action.routine)
    if choice.obstacle is None:
        what = replies.phrase("the_table") if run.action.blocking == "table" else object_words(replies, None)
        return TurnOutcome(say=(replies.say("in_the_way", what=what.capitalize()),), actions=done + (run.action,),
                       decision=DecisionCode.REFUSE_BLOCKED, change=StateChange(focus=target))
    what = object_words(replies, ctx.scene.objects.get(choice.obstacle))
    said = replies.say("in_the_way", what=what[0].upper() + what[1:])
    if choice.kind == "offer_move":
        return TurnOutcome(say=(said, replies.say("shall_i_move_it")), actions=done + (run.action,),
                       decision=DecisionCode.ASK_MOVE_OBSTACLE,
                       change=StateChange(focus=target, ask=MOVE_QUESTION, ask_utterance=ctx.utterance,
                                          suggested=choice.obstacle))
    return TurnOutcome(say=(said,), actions=done + (run.action,), decision=DecisionCode.REFUSE_BLOCKED,
                   change=StateChange(focus=target))


def free_spot(ctx: TurnContext, moved: SceneObjectView, keep_clear: list[SceneObjectView]) -> tuple[float, float] | None:
    """A table spot for `moved`: one the arm can set it down on, clear of every other object by
    SPOT_ROOM, outside the transfer zone, and well off the arm's way to the objects in
    `keep_clear` (the farther off that way the better, then the nearer its old place)."""
    solid = moved.detected.solid
    if solid is None:
        return None
    limits = ArmLimits()
    radius = math.hypot(solid.length, solid.width) / 2
    others = [v.detected.solid for iri, v in ctx.scene.objects.items() if iri != moved.iri and v.detected.solid]
    goals = [v.detected.solid.centre for v in keep_clear if v.detected.solid is not None]
    steps = int(SPOT_REACH / SPOT_STEP)
    spots = [(i * SPOT_STEP, j * SPOT_STEP) for i in range(-steps, steps + 1) for j in range(-steps, steps + 1)
             if math.hypot(i * SPOT_STEP, j * SPOT_STEP) <= SPOT_REACH]

    def off_the_way(x: float, y: float) -> float:
        """How far the spot is from the arm's way to the nearest object to keep clear."""
        return min((min(_off_line(limits.base, g, (x, y)), math.hypot(x - g[0], y - g[1])) for g in goals),
                   default=1.0) - radius

    def fits(x: float, y: float) -> bool:
        if math.hypot(x - TRANSFER.x, y - TRANSFER.y) < TRANSFER.radius + radius:
            return False
        if check("TableDeposit", Target(x, y, limits.radial_angle(x, y), solid.width, solid.height), (), limits):
            return False  # the arm could not set it down there
        for other in others:
            room = radius + math.hypot(other.length, other.width) / 2 + SPOT_ROOM
            if math.hypot(x - other.centre[0], y - other.centre[1]) < room:
                return False
        return off_the_way(x, y) > CORRIDOR

    free = [spot for spot in spots if fits(*spot)]
    if not free:
        return None
    far = [spot for spot in free if off_the_way(*spot) >= WELL_OFF_THE_WAY] or \
        sorted(free, key=lambda s: -off_the_way(*s))[:1]
    return min(far, key=lambda s: math.hypot(s[0] - solid.centre[0], s[1] - solid.centre[1]))


def move_out_of_the_way(services: Services, ctx: TurnContext, obstacle: URIRef,
                        keep_clear: list[SceneObjectView]) -> tuple[tuple[ActionRecord, ...], str | None]:
    """Carry the obstacle to a free spot: the routines run, and where it went ('to the left'),
    or None when it could not be moved."""
    view = ctx.scene.objects.get(obstacle)
    spot = free_spot(ctx, view, keep_clear) if view is not None else None
    if view is None or spot is None:
        return (), None
    lifted = run_routine(services, ctx, "TableLift", obstacle)
    if lifted.action.status != "done":
        return (lifted.action,), None
    limits = ArmLimits()
    place = Target(spot[0], spot[1], limits.radial_angle(*spot), view.detected.width_m or 0.0,
                   view.detected.solid.height if view.detected.solid else None)
    put = run_routine(services, ctx, "TableDeposit", obstacle, place=place).action
    old = view.detected.solid.centre if view.detected.solid else spot
    return (lifted.action, put), (_direction(services.replies, old, spot) if put.status == "done" else None)


def _direction(replies: Replies, old: tuple[float, float], new: tuple[float, float]) -> str:
    """Where the moved object went, in the user's frame (x to the user's right, y away)."""
    dx, dy = new[0] - old[0], new[1] - old[1]
    if abs(dx) >= abs(dy):
        return replies.phrase("to_the_right" if dx > 0 else "to_the_left")
    return replies.phrase("further_back" if dy > 0 else "nearer_to_you")


def _off_line(a: tuple[float, float], b: tuple[float, float], p: tuple[float, float]) -> float:
    """Distance of p from the segment a-b."""
    ax, ay = a
    bx, by = b
    px, py = p
    length2 = (bx - ax) ** 2 + (by - ay) ** 2
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / length2))
    return math.hypot(px - (ax + t * (bx - ax)), py - (ay + t * (by - ay)))
