"""The planner: before a routine moves the arm, rehearse it against the obstacle model
for each candidate grasp (or pointing side) and keep the one with the most clearance.

Candidates are screened first by their end pose alone (one IK solve and one clearance
query each), then rehearsed whole in that order (`rehearsal.py`): every straight move
sampled each centimetre, every joint-space transit interpolated as the arm will. A
candidate whose whole motion keeps `margin` from every obstacle is safe; one keeping
`enough` is taken at once; otherwise the safest is. With none safe the routine is
refused, naming the obstacle that blocked the candidates most often.

Why no sampling planner (OMPL, pybullet-planning): on a tabletop the routines' straight
segments, rising vertically before every joint-space transit, found a safe plan in
every reachable clutter case measured (README, "Clutter"); a sampled path would also
be no longer the paper's routines, which learned verbs call by name.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from .body import ArmLimits, Body, Grasp, Target
from typing import TYPE_CHECKING

from .collision import CollisionChecker
from .constants import GRASP_HEIGHT, GRIPPER_MAX_OPENING, POINT_CLEARANCE, POINT_PITCH, VIA_DISTANCE
from .grasps import across, expected_grip, grasp_candidates, tallest
from .kinematics import IK_REST_JOINTS
from .obstacles import TABLE_ID, Obstacle
from .pose import angle_difference
from .rehearsal import Rehearsal
from .rise_past import rise_heights, rising
from .routine import Routine, Status

PLAN_MARGIN = 0.005  # metres every part of the arm (and what it holds) keeps from every obstacle (transits: more)
ENOUGH_CLEARANCE = 0.02  # metres: a candidate this clear is taken without trying the others
# (the paper's level grasp keeps about 2.5 cm between fingertips and table: in a clear scene it is taken)
SCREEN_ERROR = 0.02  # metres: an end pose the quick IK misses by more is not rehearsed
MAX_REHEARSAL_TICKS = 6000
MAX_REHEARSALS = 4  # screened candidates rehearsed after the paper's own, clearest first (bounds planning time)
POINT_YAWS = (0.6, -0.6, 1.2, -1.2)  # radians off the arm's ray for pointing from another side
# Higher hovers over the target (metres above the paper's hover, and the hand's pitch): above
# tall neighbours the hand and wrist keep clear where the paper's pose would touch them.
POINT_HOVERS = ((0.0, math.pi / 2), (0.06, math.pi / 2), (0.06, POINT_PITCH), (0.12, math.pi / 2),
                (0.12, POINT_PITCH), (0.18, math.pi / 2))
POINTING = ("Point", "TablePoint")
MAX_POINT_REHEARSALS = 9  # pointing rehearsals are quick (no gripper): most sides and hovers are tried

if TYPE_CHECKING:
    from .arm import Arm

RoutineFactory = Callable[[Body, Target | None], Routine]


@dataclass(frozen=True)
class PlanResult:
    """The planner's answer: the target to run with (its grasp chosen), or why not."""

    target: Target | None
    safe: bool
    clearance: float  # metres, the chosen plan's least clearance (or the best failed one's)
    blocking: str | None  # the obstacle in the way when not safe (an obstacle id or "table")
    reason: str | None  # "blocked" | "out_of_reach" when not safe
    rehearsed: int
    seconds: float  # wall-clock planning time (for benchmarks, never for meaning)
    rise: float | None = None  # a height the hand rises to first, to pass above a neighbour (rise_past.py)


@dataclass(frozen=True)
class _Trial:
    target: Target | None
    ok: bool
    clearance: float
    blocking: str | None
    unreachable: bool


class Planner:
    """Plans routines for one arm: its collision checker and how to read its state."""

    def __init__(self, checker: CollisionChecker, state: Callable[[], tuple[tuple[float, ...], float]],
                 margin: float = PLAN_MARGIN, enough: float = ENOUGH_CLEARANCE) -> None:
        self.checker = checker
        self.state = state  # the real arm's joints and gripper width now
        self.margin = margin
        self.enough = enough
        # the target as last planned safely, with its chosen grasp: how the arm is taking
        # the object it now runs with (the zone wait draws the held object from it)
        self.chosen: Target | None = None

    def close(self) -> None:
        self.checker.close()

    def plan(self, name: str, make: RoutineFactory, target: Target | None, limits: ArmLimits,
             obstacles: Sequence[Obstacle], grasps: bool, held: Obstacle | None = None,
             attending: str | None = None, held_grasp_z: float = GRASP_HEIGHT, *,
             from_above: bool = False, level_approach: bool = False, points: bool = False,
             reach: float | None = None) -> PlanResult:
        """Rehearse routine `name` (built by `make`) for each candidate and choose one.
        `grasps`, `from_above`, `level_approach` and `points` are its spec's (RoutineSpec):
        which other candidates to try after the paper's own. `reach`: a move of the hand
        along its pointing by that many metres, which may rise first past a neighbour."""
        start = time.perf_counter()
        self.checker.set_obstacles(obstacles)
        ignore = _ignored(target, obstacles, held, attending)
        first, *others = self._candidates(target, limits, obstacles, ignore, grasps=grasps, from_above=from_above,
                                          level_approach=level_approach, points=points)
        trials = [self._rehearse(make, first, limits, ignore, held, held_grasp_z, grasps)]  # the paper's own, first
        if not (trials[0].ok and trials[0].clearance >= self.enough):
            for candidate in self._screened(others, ignore)[:MAX_POINT_REHEARSALS if name in POINTING else MAX_REHEARSALS]:
                trial = self._rehearse(make, candidate, limits, ignore, held, held_grasp_z, grasps)
                trials.append(trial)
                if trial.ok and trial.clearance >= self.enough:
                    break
        safe = [t for t in trials if t.ok]
        if not safe and target is None and reach is not None:
            risen = self._risen(make, trials[0].blocking, obstacles, attending, reach, limits, ignore, held,
                                 held_grasp_z)
            if risen is not None:
                z, trial = risen
                return PlanResult(None, True, trial.clearance, None, None, len(trials) + 1,
                                  time.perf_counter() - start, rise=z)
        seconds = time.perf_counter() - start
        if safe:
            best = max(safe, key=lambda t: t.clearance)  # first among equals: the preferred
            self.chosen = best.target
            return PlanResult(best.target, True, best.clearance, None, None, len(trials), seconds)
        blockers = Counter(t.blocking for t in trials if t.blocking is not None and not t.unreachable)
        if not blockers:
            return PlanResult(None, False, 0.0, None, "out_of_reach", len(trials), seconds)
        blocking = max(blockers, key=lambda b: (blockers[b], b != TABLE_ID))
        least = max((t.clearance for t in trials if t.blocking == blocking), default=0.0)
        return PlanResult(None, False, least, blocking, "blocked", len(trials), seconds)

    # --- candidates ----------------------------------------------------------------------
    def _candidates(self, target: Target | None, limits: ArmLimits, obstacles: Sequence[Obstacle],
                    ignore: frozenset[str], *, grasps: bool, from_above: bool,
                    level_approach: bool, points: bool) -> list[Target | None]:
        if target is None:
            return [None]
        found: list[Target | None] = [target]  # the paper's own grasp or pointing first
        if from_above:  # pointing down from above: other yaws of the hand
            radial = limits.radial_angle(target.x, target.y)
            hovers = [replace(target, grasp=g) for g in _hovers(target, radial, 0.0) if g.z > target_top(target)
                      + POINT_CLEARANCE or g.pitch != POINT_PITCH]
            sides = [replace(target, approach_angle=radial + off) for off in POINT_YAWS]
            found += hovers[:2] + sides[:2] + hovers[2:] + sides[2:]
        elif grasps:
            found += [replace(target, grasp=g) for g in grasp_candidates(target, obstacles, limits, ignore)]
        elif level_approach:
            found += [replace(target, grasp=g) for g in _level_transits(target, obstacles, limits, ignore)]
            if points:  # pointing at it from above when the level pointing is blocked
                radial = limits.radial_angle(target.x, target.y)
                found += [replace(target, grasp=g) for g in _hovers(target, radial, VIA_DISTANCE)]
        return found

    def _screened(self, candidates: list[Target | None], ignore: frozenset[str]) -> list[Target | None]:
        """Candidates whose end pose is reachable, clearest first (ties keep their order)."""
        scored: list[tuple[float, int, Target | None]] = []
        panda = self.checker.panda
        for index, candidate in enumerate(candidates):
            if candidate is None or candidate.grasp is None:
                scored.append((-self.enough, index, candidate))  # no grasp to screen (pointing sides)
                continue
            g = candidate.grasp
            pose = g.pose(candidate.x, candidate.y)
            joints = panda.inverse_kinematics(pose, IK_REST_JOINTS, rounds=2)
            if panda.ik_error(pose) > SCREEN_ERROR:
                continue
            found = self.checker.clearance(joints, g.opening, ignore)
            if found.distance < self.margin:
                continue
            scored.append((-min(found.distance, self.enough), index, candidate))
        return [c for _, _, c in sorted(scored, key=lambda s: (s[0], s[1]))]

    def _risen(self, make: RoutineFactory, blocking: str | None, obstacles: Sequence[Obstacle],
               attending: str | None, reach: float, limits: ArmLimits,
               ignore: frozenset[str], held: Obstacle | None, held_grasp_z: float) -> tuple[float, _Trial] | None:
        """The lowest rise above the neighbour that blocked the straight move, if one is safe."""
        here = self.checker.panda.hand_pose(self.state()[0])
        for z in rise_heights(blocking, obstacles, here, reach, attending):
            trial = self._rehearse(rising(make, z), None, limits, ignore, held, held_grasp_z, False)
            if trial.ok:
                return z, trial
        return None

    def _rehearse(self, make: RoutineFactory, candidate: Target | None, limits: ArmLimits, ignore: frozenset[str],
                  held: Obstacle | None, held_grasp_z: float, grasps: bool) -> _Trial:
        joints, width = self.state()
        grasp_z = held_grasp_z if held is not None else (
            candidate.grasp.z if candidate is not None and candidate.grasp is not None else GRASP_HEIGHT)
        # only a grasping routine closes on its target; otherwise the fingers close on what is held, or nothing
        grip = expected_grip(candidate) if candidate is not None and grasps else None
        # the target itself is an obstacle for joint-space transits (unless held: it travels with the hand)
        target_id = candidate.shape.id if candidate is not None and candidate.shape is not None else None
        transit = ignore - {target_id} if target_id is not None and (held is None or held.id != target_id) else ignore
        rehearsal = Rehearsal(self.checker, joints, width, limits, ignore, held, grip, grasp_z, self.margin, transit)
        grasped = (candidate.shape or _solid_of(candidate)) if candidate is not None and grasps else held
        body = rehearsal.body(grasped)
        routine = make(body, candidate)
        status = Status.RUNNING
        for _ in range(MAX_REHEARSAL_TICKS):
            status = routine.update()
            if status is not Status.RUNNING:
                break
            body.tick()
        self.checker.hold(None)
        record = rehearsal.record
        ok = status is Status.SUCCESS and record.clearance.distance >= self.margin
        return _Trial(candidate, ok, record.clearance.distance, record.clearance.obstacle, record.unreachable)


def planner_for(arm: "Arm") -> Planner:
    """A planner for one simulated arm, with a collision checker of its own (close it)."""
    return Planner(CollisionChecker(), lambda: (arm.joint_positions(), arm.gripper_width()))


def _ignored(target: Target | None, obstacles: Sequence[Obstacle], held: Obstacle | None,
             attending: str | None) -> frozenset[str]:
    """Obstacles the arm may touch: the target itself (or what it stands on the target's
    place), what the hand holds, and the object the hand is already at (a poke)."""
    ids = {held.id} if held is not None else set()
    if target is None and attending is not None:
        ids.add(attending)  # only a step without an object of its own goes on with the last one
    if target is not None:
        if target.shape is not None:
            ids.add(target.shape.id)
        ids.update(o.id for o in obstacles if o.contains(target.x, target.y, 0.0, margin=0.01))
    return frozenset(ids)


def _solid_of(target: Target) -> Obstacle:
    """A target without a perceived solid, as a cylinder of its width and height."""
    height = target.height if target.height is not None else 0.1
    return Obstacle("target", "cylinder", target.x, target.y, target.width, target.width, 0.0, height)


def _level_transits(target: Target, obstacles: Sequence[Obstacle], limits: ArmLimits,
                    ignore: frozenset[str]) -> list[Grasp]:
    """The paper's level pose at the via point, reached by a high transit, along the
    approach angle and along other yaws in the allowed range."""
    top = tallest(obstacles, ignore)
    result = []
    for off in (0.0, 0.5, -0.5, 1.0, -1.0):
        yaw = target.approach_angle + off
        radial = limits.radial_angle(target.x, target.y)
        if abs(angle_difference(yaw, radial)) > limits.max_approach_off_radial:
            continue
        width = across(target.shape, target.width, yaw + math.pi / 2)
        result.append(Grasp("level", yaw, 0.0, GRASP_HEIGHT, GRIPPER_MAX_OPENING, width,
                            transit_z=min(0.34, max(top + 0.10, GRASP_HEIGHT + 0.06)), carry_z=max(0.17, top + 0.075)))
    return result


def target_top(target: Target) -> float:
    return target.height if target.height is not None else 0.12


def _hovers(target: Target, radial: float, back: float) -> list[Grasp]:
    """Pointing at the target from above along the arm's ray (`POINT_HOVERS`); the hand at
    each hover height, its grasp point `back` metres further along its pointing (a
    TablePoint's via point lies that far back from the grasp point)."""
    found = []
    for extra, pitch in POINT_HOVERS:
        hover = target_top(target) + POINT_CLEARANCE + extra
        found.append(Grasp("hover", radial, pitch, hover - back * math.sin(pitch), 0.0, 0.0, hover, hover))
    return found
