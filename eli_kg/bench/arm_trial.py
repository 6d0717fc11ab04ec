"""One command of `eli bench arm`, said to a whole session and judged by the physics.

The utterance goes the full way (parse, look, resolve, vet, plan, routine), exactly as
in `eli chat`; what happened is read from the simulator: the turn record's `truth`,
object poses before and after (collateral: another object moved over 1 cm or toppled),
and for a hand-off the simulated user's count of objects received.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from actuation.routines import run_routine
from actuation.truth import target_for
from actuation.world import ObjectPose, World
from eli_kg.bench.clutter_scenes import ClutterCommand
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
    oracle_could: bool | None = None  # for refusals: did the same routine on the true target succeed?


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


def set_table(session: Session, command: ClutterCommand) -> None:
    """Clear the table for the next command: arm home first, then the new objects."""
    run_routine("GoHome", session.robot.world.arm.body())
    session.set_scene(command.scene)
    forget_conversation(session.memory)  # each command stands alone: no focus, no pending question


def run_command(session: Session, command: ClutterCommand, spec: CommandSpec) -> CommandResult:
    """Say one command on its table and judge what the robot did."""
    set_table(session, command)
    world = session.robot.world
    before = _poses(world)
    handoffs = world.hand.handoffs_done
    first_tick: list[float] = []
    session.robot.on_tick = lambda: first_tick.append(time.perf_counter()) if not first_tick else None
    started = time.perf_counter()
    record = session.say(command.utterance)
    ended = time.perf_counter()
    session.robot.on_tick = None
    outcome, reason = judge(record.actions, record.decision, spec, command.target_id, world,
                            before[command.target_id], handoffs)
    oracle = oracle_attempt(command, spec) if outcome == "refused" else None
    return CommandResult(kind=command.kind.name, outcome=outcome, said=record.say,
                         collateral=_disturbed(world, before, command.target_id),
                         planning_seconds=(first_tick[0] if first_tick else ended) - started,
                         reason=reason, oracle_could=oracle)


def oracle_attempt(command: ClutterCommand, spec: CommandSpec) -> bool:
    """Could it have been done? The same robot and routine on a fresh copy of the table,
    fed the true target (perfect perception: `actuation.truth.target_for`), succeeding by
    the same judge and disturbing nothing. (When a collision-checking planner exists, the
    oracle is that planner fed the true geometry, through the same `SimRobot.run`.)"""
    with World(command.scene) as world:
        robot = SimRobot(world, default_homography())
        before = _poses(world)
        handoffs = world.hand.handoffs_done
        action = robot.run(spec.routine, target_for(world, command.target_id), spec.numbers)
        outcome, _reason = judge((action,), "act", spec, command.target_id, world, before[command.target_id], handoffs)
        return outcome == "success" and not _disturbed(world, before, command.target_id)
