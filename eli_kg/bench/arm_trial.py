"""One command of `eli bench arm`, said to a whole session and judged by the physics.

The utterance goes the full way (parse, look, resolve, vet, plan, routine), exactly as
in `eli chat`; what happened is read from the simulator: the turn record's `truth`,
object poses before and after (collateral: another object moved over 1 cm or toppled),
and for a hand-off the simulated user's count of objects received. What was said is
judged too: a failure or a disturbed object the reply does not tell is a silent failure,
and a refusal for an obstacle must name it.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from dataclasses import replace

from actuation.constants import CAP_DIAMETER_FRACTION, CAP_HEIGHT_FRACTION
from actuation.obstacles import Obstacle
from actuation.routines import Surroundings, run_routine
from actuation.truth import target_for
from actuation.world import ObjectPose, World
from eli_kg.bench.clutter_scenes import ClutterCommand, clear_approach, color_word
from eli_kg.calibration import default_homography
from eli_kg.commands import CommandSpec
from eli_kg.dialog.session import Session
from eli_kg.dialog.state import forget_conversation
from eli_kg.embodiment import ActionRecord, SimRobot

MOVED = 0.01  # metres: another object moved farther than this was disturbed
PUT_BACK_WITHIN = 0.02  # metres: a handed-over object must come back this close to where it stood
ON_TABLE = 0.005  # metres: an object whose lowest point is this low stands on the table

OUTCOMES = ("success", "refused", "wrong_object", "failed", "no_action")


@dataclass(frozen=True)
class CommandResult:
    """What one command came to: `outcome` is one of OUTCOMES."""

    kind: str
    outcome: str
    said: str
    collateral: tuple[str, ...]  # scene ids of other objects moved over 1 cm or toppled
    planning_seconds: float  # wall time from the utterance to the arm's first control tick (or the reply)
    reason: str | None = None  # the routine's or decision's reason, if any
    oracle_could: bool | None = None  # for refusals: could the planner on the true geometry do it?
    target_id: str = ""
    index: int = 0  # the command's place in its level (to find it again with the same seed)
    silent: bool = False  # a failure, or a disturbed object, that the reply does not tell
    names_obstacle: bool | None = None  # for "blocked" refusals: does the reply name an object in the way?
    clear_approach: bool = False  # nothing stands in the paper's approach corridor
    planning_cpu_seconds: float = 0.0  # the same span in this process's CPU time (fair on a loaded machine)


def _poses(world: World) -> dict[str, ObjectPose]:
    return {object_id: world.pose(object_id) for object_id in world.object_ids}


def _disturbed(world: World, before: dict[str, ObjectPose], target_id: str) -> tuple[str, ...]:
    moved = []
    for object_id, start in before.items():
        if object_id == target_id:
            continue
        end = world.pose(object_id)
        if math.hypot(end.x - start.x, end.y - start.y) > MOVED or not world.upright(object_id):
            moved.append(object_id)
    return tuple(moved)


def _back_in_place(world: World, start: ObjectPose, target_id: str) -> bool:
    end = world.pose(target_id)
    return (math.hypot(end.x - start.x, end.y - start.y) <= PUT_BACK_WITHIN and world.upright(target_id)
            and end.bottom <= ON_TABLE and world.object_in_gripper() != target_id)


def judge(actions: tuple[ActionRecord, ...], decision: str, spec: CommandSpec, target_id: str,
          world: World, start: ObjectPose, handoffs_before: int) -> tuple[str, str | None]:
    """The outcome of one command from its actions and the physics, with a reason."""
    main = next((a for a in actions if a.routine == spec.routine), None)
    if main is not None and main.truth == target_id and main.status == "done":
        if spec.routine == "GrabCycle":  # set back where it stood, upright (a slip is no success)
            return ("success", None) if _back_in_place(world, start, target_id) else ("failed", "not_set_back")
        if spec.routine != "HandOff":
            return "success", None
        if world.hand.handoffs_done > handoffs_before and _back_in_place(world, start, target_id):
            return "success", None
        return "failed", "not_received_or_not_put_back"
    refused = next((a for a in actions if a.status == "refused"), None)
    if decision.startswith("refuse") or refused is not None:
        return "refused", refused.reason if refused is not None else decision.partition(":")[2] or None
    if any(a.truth not in (None, target_id) and a.status == "done" for a in actions):
        return "wrong_object", None
    failed = next((a for a in actions if a.status in ("failed", "stopped")), None) or main
    if failed is not None:
        return "failed", failed.reason or ("no_truth" if failed.truth is None else None)
    return "no_action", decision


def silent_failure(command: ClutterCommand, outcome: str, actions: tuple[ActionRecord, ...], spec: CommandSpec,
                   said: str, collateral: tuple[str, ...]) -> bool:
    """The physics shows something the reply does not tell: a failure said as nothing, or
    as done, or another object moved or toppled without its colour being said."""
    main = next((a for a in actions if a.routine == spec.routine), None)
    if outcome != "success" and (not said.strip() or (main is not None and main.status == "done")):
        return True
    words = said.lower()
    by_id = {o.id: o for o in command.scene.objects}
    return any(color_word(by_id[c]) not in words for c in collateral)


def names_an_obstacle(command: ClutterCommand, said: str) -> bool:
    """The reply says what is in the way: an object on the table other than the target."""
    words = said.lower()
    return "in the way" in words and any(color_word(o) in words for o in command.scene.objects
                                         if o.id != command.target_id)


def set_table(session: Session, command: ClutterCommand) -> None:
    """Clear the table for the next command: arm home first, then the new objects."""
    run_routine("GoHome", session.robot.world.arm.body())
    session.set_scene(command.scene)
    forget_conversation(session.memory)  # each command stands alone: no focus, no pending question


def run_command(session: Session, command: ClutterCommand, spec: CommandSpec, index: int = 0) -> CommandResult:
    """Say one command on its table and judge what the robot did."""
    set_table(session, command)
    world = session.robot.world
    before = _poses(world)
    handoffs = world.hand.handoffs_done
    first_tick: list[tuple[float, float]] = []
    session.robot.on_tick = lambda: first_tick.append((time.perf_counter(), time.process_time())) \
        if not first_tick else None
    started, started_cpu = time.perf_counter(), time.process_time()
    record = session.say(command.utterance)
    ended = (time.perf_counter(), time.process_time())
    session.robot.on_tick = None
    outcome, reason = judge(record.actions, record.decision, spec, command.target_id, world,
                            before[command.target_id], handoffs)
    oracle = oracle_attempt(command, spec) if outcome == "refused" else None
    collateral = _disturbed(world, before, command.target_id)
    blocked = outcome == "refused" and reason == "blocked"
    return CommandResult(kind=command.kind.name, outcome=outcome, said=record.say, collateral=collateral,
                         planning_seconds=(first_tick[0] if first_tick else ended)[0] - started,
                         planning_cpu_seconds=(first_tick[0] if first_tick else ended)[1] - started_cpu,
                         reason=reason, oracle_could=oracle, target_id=command.target_id, index=index,
                         silent=silent_failure(command, outcome, record.actions, spec, record.say, collateral),
                         names_obstacle=names_an_obstacle(command, record.say) if blocked else None,
                         clear_approach=clear_approach(command.scene, command.target_id))


def true_obstacles(world: World) -> tuple[Obstacle, ...]:
    """Every object as the obstacle a perfect perception would make of it (a bottle's cap too)."""
    found = []
    for object_id in world.object_ids:
        spec, pose = world.spec(object_id), world.pose(object_id)
        length, width = max(spec.size[:2]), min(spec.size[:2])
        angle = pose.yaw if spec.size[0] >= spec.size[1] else pose.yaw + math.pi / 2
        capped = spec.cap is not None and spec.shape != "sphere"
        cap = CAP_DIAMETER_FRACTION * width if capped else None
        shoulder = spec.size[2] * (1.0 - CAP_HEIGHT_FRACTION) if capped else None
        found.append(Obstacle(object_id, spec.shape, pose.x, pose.y, length, width, angle, spec.height, cap, shoulder))
    return tuple(found)


class OracleRobot(SimRobot):
    """The same robot with perfect senses: its planner sees the true geometry, and the
    user's hand at the zone is known from the simulator (benchmarks only)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.world.arm.set_click_source(self.world.hand.consume_zone_arrival)
        self._body = replace(self._body, wait_user_click_in_zone=self.world.hand.consume_zone_arrival)

    def _surroundings(self) -> Surroundings:
        return Surroundings(self._planner, true_obstacles(self.world))


def oracle_attempt(command: ClutterCommand, spec: CommandSpec) -> bool:
    """Could it have been done? The same planner and routine on a fresh copy of the table,
    fed the true geometry (every object's true solid, the target's too: `OracleRobot`),
    succeeding by the same judge and disturbing nothing."""
    robot = OracleRobot(World(command.scene), default_homography())
    try:
        world = robot.world
        before = _poses(world)
        handoffs = world.hand.handoffs_done
        solid = next(o for o in true_obstacles(world) if o.id == command.target_id)
        target = replace(target_for(world, command.target_id), shape=solid)
        action = robot.run(spec.routine, target, spec.numbers, may_release=lambda: True)
        outcome, _reason = judge((action,), "act", spec, command.target_id, world, before[command.target_id], handoffs)
        return outcome == "success" and not _disturbed(world, before, command.target_id)
    finally:
        robot.close()
