"""What the robot sees of a simulated table, for arm tests: targets and obstacles from
perception (depth included), as the agent gets them, keyed by the scene-file id (the
test's ground truth) of the object each detection lies on."""

from __future__ import annotations

import math
from dataclasses import dataclass

from actuation.body import Target
from actuation.obstacles import Obstacle
from actuation.planner import Planner
from actuation.routines import Surroundings, run_routine
from actuation.world import World
from eli_kg.calibration import default_homography
from eli_kg.embodiment import obstacles_of, target_from_detection
from perception.config import PerceptionConfig
from perception.pipeline import perceive


@dataclass(frozen=True)
class Seen:
    targets: dict[str, Target]
    obstacles: tuple[Obstacle, ...]

    def around(self, planner: Planner, **kwargs) -> Surroundings:
        return Surroundings(planner, self.obstacles, **kwargs)


def look(world: World) -> Seen:
    """Park the arm, take a picture, and perceive it."""
    run_routine("GoHome", world.arm.body())
    frame = world.render()
    percept = perceive(frame.rgb, default_homography().array, frame.depth, PerceptionConfig(focal_px=world.camera.focal_px))
    targets = {}
    for d in percept.objects:
        truth = world.object_at(*d.table_xy)
        if truth is None:  # a tall object's base point may miss its footprint: the nearest
            truth = min(world.object_ids, key=lambda o: math.dist(world.positions()[o][:2], d.table_xy))
        targets[truth] = target_from_detection(d)
    return Seen(targets, obstacles_of(percept))
