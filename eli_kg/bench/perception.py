"""`eli bench perception`: one 640x480 frame to object records, ms per frame on one core.

Frames are rendered once per scene (1, 5 and 20 objects on a grid, colours and shapes
cycling) by the simulated camera; only `perceive` is timed, with OpenCV on one thread.
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import TYPE_CHECKING

import cv2
import numpy as np

from perception.pipeline import perceive

if TYPE_CHECKING:  # actuation (pybullet) is imported where scenes are built
    from actuation.scene import Scene

OBJECT_COUNTS = (1, 5, 20)
GRID_PITCH = 0.085  # metres between object centres
_COLORS = ("blue", "red", "green", "yellow", "orange", "violet", "white", "black", "gray")
_SHAPES = ("cylinder", "box", "cylinder", "box")


def grid_scene(count: int, name: str | None = None) -> Scene:
    """A scene of `count` objects in rows of five around the table centre, all in view."""
    from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec

    objects = []
    for i in range(count):
        row, col = divmod(i, 5)
        x = (col - 2) * GRID_PITCH
        y = (1.5 - row) * GRID_PITCH
        shape = _SHAPES[i % len(_SHAPES)]
        size = (0.045, 0.045, 0.08) if shape == "cylinder" else (0.05, 0.04, 0.06)
        cap = COLOR_WORDS["white"] if shape == "cylinder" and i % 3 == 0 else None
        objects.append(SceneObjectSpec(id=f"object_{i}", shape=shape, size=size,
                                       color=COLOR_WORDS[_COLORS[i % len(_COLORS)]],
                                       at=(x, y), cap=cap, yaw=0.25 * i))
    return Scene(name=name or f"grid_{count}", objects=tuple(objects))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--frames", type=int, default=200, help="timed frames per scene (default 200)")


def run(args: argparse.Namespace) -> int:
    from eli_kg.look_cli import camera_homography
    from actuation.world import World

    if args.frames < 1:
        print("eli bench perception: --frames must be at least 1")
        return 2
    cv2.setNumThreads(1)
    print(f"perception: {args.frames} frames per scene, 640x480, one OpenCV thread; target 5 ms median")
    for count in OBJECT_COUNTS:
        with World(grid_scene(count)) as world:
            frame = world.render()
            homography = camera_homography(world.camera)
        found = len(perceive(frame.rgb, homography).objects)
        times, cpu = [], []
        for _ in range(args.frames):
            start, start_cpu = time.perf_counter(), time.thread_time()
            perceive(frame.rgb, homography)
            times.append((time.perf_counter() - start) * 1000.0)
            cpu.append((time.thread_time() - start_cpu) * 1000.0)
        p90 = float(np.percentile(times, 90))
        print(f"  {count:2d} objects ({found} found): median {statistics.median(times):.2f} ms, "
              f"p90 {p90:.2f} ms (CPU median {statistics.median(cpu):.2f} ms)")
    return 0
