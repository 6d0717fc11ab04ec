"""`eli look`: render a scene with the simulated camera, run perception, draw the result.

The one place that joins actuation (the world and its camera) with perception; the
"id" of each detection is the scene object whose true position is nearest.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np

from eli_kg.paths import SCENES_DIR
from perception.draw import draw_detection
from perception.pipeline import detect
from perception.types import BBox, DetectedObject

if TYPE_CHECKING:  # actuation is imported inside the functions that use it
    from actuation.camera import CameraSpec

_CALIBRATION_CORNERS = ((-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3))  # table metres
MATCH_RADIUS = 0.05  # metres: a detection farther than this from every object gets no id


def camera_homography(camera: CameraSpec) -> np.ndarray:
    """Image-to-table homography (3x3): the calibration (Fig. 12) for the default
    camera, else one made from this camera's own projection of four table points."""
    from actuation.camera import CameraSpec

    if camera == CameraSpec():
        from eli_kg.calibration import default_homography

        return default_homography().array
    project = camera.project
    table = np.array(_CALIBRATION_CORNERS, np.float32)
    image = np.array([project((x, y, 0.0)) for x, y in _CALIBRATION_CORNERS], np.float32)
    return cv2.getPerspectiveTransform(image, table).astype(np.float64)


def transfer_zone_box(camera: CameraSpec, center: tuple[float, float], radius: float) -> BBox:
    """Pixel rectangle around the table's transfer-zone circle, for GestureTracker's config."""
    project = camera.project
    corners = [project((center[0] + dx * radius, center[1] + dy * radius, 0.0)) for dx in (-1, 1) for dy in (-1, 1)]
    xs, ys = [c[0] for c in corners], [c[1] for c in corners]
    return BBox(int(math.floor(min(xs))), int(math.floor(min(ys))), int(math.ceil(max(xs))) + 1, int(math.ceil(max(ys))) + 1)


def match_ids(objects: Sequence[DetectedObject], truth: Mapping[str, tuple[float, ...]],
              radius: float = MATCH_RADIUS) -> list[str | None]:
    """Scene id of the true object nearest each detection's table position (None if none near)."""
    ids: list[str | None] = []
    for obj in objects:
        if obj.table_xy is None or not truth:
            ids.append(None)
            continue
        xy = obj.table_xy
        best = min(truth, key=lambda k: math.dist(truth[k][:2], xy))
        ids.append(best if math.dist(truth[best][:2], xy) <= radius else None)
    return ids


def object_record(obj: DetectedObject, scene_id: str | None) -> dict[str, object]:
    """The JSON line of one detection."""
    return {
        "id": scene_id,
        "color": obj.colors.description,
        "dominant": obj.colors.dominant,
        "table": [round(v, 4) for v in obj.table_xy] if obj.table_xy else None,
        "pixels": obj.pixels,
        "bbox": [obj.bbox.x0, obj.bbox.y0, obj.bbox.x1, obj.bbox.y1],
    }


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scene", required=True, help="scene name in data/scenes (e.g. fig16) or a path to a .toml file")
    parser.add_argument("--out", required=True, type=Path, help="PNG file to write with the detections drawn")
    parser.add_argument("--json", action="store_true", help="also print one JSON line per object found")


def run(args: argparse.Namespace) -> int:
    from actuation.scene import SceneError, load_scene
    from actuation.world import World

    if args.out.suffix.lower() != ".png":
        print(f"eli look: --out must name a .png file, not {str(args.out)!r}", file=sys.stderr)
        return 2
    if not args.out.parent.is_dir():
        print(f"eli look: folder {str(args.out.parent)!r} does not exist", file=sys.stderr)
        return 2
    try:
        scene = load_scene(args.scene, SCENES_DIR)
    except SceneError as err:
        print(f"eli look: {err}", file=sys.stderr)
        return 2
    with World(scene) as world:
        frame = world.render()
        homography = camera_homography(world.camera)
        truth = world.positions()
    found = detect(frame.rgb, homography)
    picture = draw_detection(frame.rgb, found)
    if not cv2.imwrite(str(args.out), cv2.cvtColor(picture, cv2.COLOR_RGB2BGR)):
        print(f"eli look: could not write {str(args.out)!r}", file=sys.stderr)
        return 2
    ids = match_ids(found.percept.objects, truth)
    if args.json:
        for obj, scene_id in zip(found.percept.objects, ids):
            print(json.dumps(object_record(obj, scene_id)))
    else:
        print(f"{len(found.percept.objects)} object(s) in {scene.name}; picture in {args.out}")
    return 0
