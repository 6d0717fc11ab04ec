"""`eli bench arm`: GrabCycle on every object of randomized scenes, judged by the physics.

A grasp succeeds when the object was lifted 5 cm or more while both fingers held it,
and was set back upright within 2 cm of where it stood. Prints the success rate and
the median time per grasp in simulated and wall seconds.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from dataclasses import dataclass

import numpy as np

from actuation.body import ArmLimits, Target
from actuation.constants import GRASPABLE_MAX_WIDTH, REACH_RADIUS
from actuation.routines import run_routine
from actuation.pose import angle_difference
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from actuation.truth import target_for
from actuation.world import World

OBJECTS_PER_SCENE = 3
LIFT_NEEDED = 0.05  # metres
SET_BACK_WITHIN = 0.02  # metres
HAND_HALF_WIDTH = 0.11  # metres: the Panda hand's half width across its approach, plus margin
ARM_SWEEP_SPREAD = 0.5  # the corridor widens by this many metres per metre back towards the base


@dataclass(frozen=True)
class GraspTrial:
    """One GrabCycle and what the physics said about it."""

    object_id: str
    success: bool
    reason: str | None
    sim_seconds: float
    wall_seconds: float


def approach_angle(spec: SceneObjectSpec, limits: ArmLimits) -> float:
    """The approach `target_for` will use: the robot's ray, or a box face nearest to it."""
    radial = limits.radial_angle(*spec.at)
    if spec.shape != "box":
        return radial
    k = min(range(4), key=lambda i: abs(angle_difference(spec.yaw + i * math.pi / 2, radial)))
    return spec.yaw + k * math.pi / 2


def _in_the_way(target: SceneObjectSpec, other: SceneObjectSpec, limits: ArmLimits) -> bool:
    """Would the hand and arm, approaching `target`, sweep through `other`? The corridor
    runs from just past the target back to the robot's base: as wide as the hand at the
    target, widening towards the base where the Panda's forearm and elbow swing low."""
    angle = approach_angle(target, limits)
    dx, dy = other.at[0] - target.at[0], other.at[1] - target.at[1]
    behind = -(dx * math.cos(angle) + dy * math.sin(angle))  # towards the robot
    lateral = abs(-dx * math.sin(angle) + dy * math.cos(angle))
    radius = max(other.size[:2]) / 2
    reach_back = limits.distance_from_base(*target.at)
    half_width = HAND_HALF_WIDTH + radius + ARM_SWEEP_SPREAD * max(0.0, behind)
    return lateral < half_width and -0.05 - radius < behind < reach_back + radius


def random_scene(rng: np.random.Generator, index: int, limits: ArmLimits) -> Scene:
    """Three graspable objects at random places, yaws and sizes, each reachable without hitting the others."""
    colors = [name for name in COLOR_WORDS if name != "white"]
    while True:
        objects: list[SceneObjectSpec] = []
        for k in range(OBJECTS_PER_SCENE):
            shape = str(rng.choice(["box", "cylinder"]))
            width = float(rng.uniform(0.03, min(0.06, GRASPABLE_MAX_WIDTH)))
            depth = width if shape == "cylinder" else float(rng.uniform(0.03, 0.06))
            height = float(rng.uniform(0.06, 0.12))
            radius = float(REACH_RADIUS * math.sqrt(rng.uniform(0.0, 1.0)))
            theta = float(rng.uniform(0.0, 2 * math.pi))
            objects.append(
                SceneObjectSpec(
                    id=f"s{index}_o{k}",
                    shape=shape,
                    size=(width, depth, height),
                    color=COLOR_WORDS[str(rng.choice(colors))],
                    at=(radius * math.cos(theta), radius * math.sin(theta)),
                    yaw=float(rng.uniform(-math.pi, math.pi)),
                    mass=float(rng.uniform(0.05, 0.15)),
                )
            )
        if all(not _in_the_way(a, b, limits) for a in objects for b in objects if a is not b):
            return Scene(name=f"random_{index}", objects=tuple(objects))


def perceived_target(world: World, object_id: str) -> Target | None:
    """The target as the robot would see it: perception's nearest detection to the object."""
    from actuation.calibration import default_homography
    from eli_kg.embodiment import target_from_detection
    from perception.pipeline import perceive

    run_routine("GoHome", world.arm.body())  # out of the camera's way
    percept = perceive(world.render().rgb, default_homography().array)
    pose = world.pose(object_id)
    seen = [d for d in percept.objects if d.table_xy is not None]
    if not seen:
        return None
    nearest = min(seen, key=lambda d: math.hypot(d.table_xy[0] - pose.x, d.table_xy[1] - pose.y))
    return target_from_detection(nearest)


def grab_and_judge(world: World, object_id: str, perceived: bool = False) -> GraspTrial:
    """Run GrabCycle on one object and read the outcome from the physics."""
    body = world.arm.body()
    target = perceived_target(world, object_id) if perceived else target_for(world, object_id)
    start = world.pose(object_id)
    seen = {"lifted_and_held": False}

    def watch() -> bool:
        if world.lifted(object_id, LIFT_NEEDED) and world.object_in_gripper() == object_id:
            seen["lifted_and_held"] = True
        return False

    wall = time.perf_counter()
    result = run_routine("GrabCycle", body, target, should_stop=watch)
    wall = time.perf_counter() - wall
    end = world.pose(object_id)
    back = math.hypot(end.x - start.x, end.y - start.y) <= SET_BACK_WITHIN and world.upright(object_id)
    success = result.ok and seen["lifted_and_held"] and back
    reason = result.reason if not result.ok else (None if success else ("not_lifted" if not seen["lifted_and_held"] else "not_set_back"))
    return GraspTrial(object_id, success, reason, result.sim_seconds, wall)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--trials", type=int, default=200, help="number of grasps (3 per randomized scene; default 200)")
    parser.add_argument("--seed", type=int, default=1, help="random seed for the scenes (default 1)")
    parser.add_argument("--perceived", action="store_true",
                        help="aim at what perception sees (camera, homography) instead of the true poses")


def run(args: argparse.Namespace) -> int:
    if args.trials <= 0:
        print("eli bench arm: --trials must be a positive number")
        return 2
    rng = np.random.default_rng(args.seed)
    limits = ArmLimits()
    trials: list[GraspTrial] = []
    index = 0
    while len(trials) < args.trials:
        with World(random_scene(rng, index, limits)) as world:
            for object_id in world.object_ids:
                if len(trials) < args.trials:
                    trials.append(grab_and_judge(world, object_id, args.perceived))
        index += 1
    successes = sum(t.success for t in trials)
    aim = "perceived targets" if args.perceived else "true targets"
    print(f"grasps: {len(trials)} in {index} randomized scenes (seed {args.seed}, {aim})")
    print(f"success rate: {successes}/{len(trials)} = {100.0 * successes / len(trials):.1f}%")
    print(f"median time per grasp: {statistics.median(t.sim_seconds for t in trials):.2f} s simulated, "
          f"{statistics.median(t.wall_seconds for t in trials):.2f} s wall")
    failures: dict[str, int] = {}
    for t in trials:
        if not t.success:
            failures[t.reason or "unknown"] = failures.get(t.reason or "unknown", 0) + 1
    if failures:
        print("failures: " + ", ".join(f"{reason} x{count}" for reason, count in sorted(failures.items())))
    return 0
