"""The homography the robot uses: the calibration scene rendered in the simulated world,
the sheet found by perception (Fig. 12), and the result cached under the user's cache
folder so that it is computed once.
"""

from __future__ import annotations

from pathlib import Path

import platformdirs

from actuation.calibration import CALIBRATION_SCENE, SHEET_ID, sheet_corners_expected, sheet_corners_table
from actuation.camera import CameraFrame, CameraSpec
from actuation.scene import Scene, load_scene
from actuation.world import World
from eli_kg.paths import SCENES_DIR
from perception.calibration import CalibrationError, Homography, homography_from_sheet

CACHE_NAME = "homography.json"


def calibrate(frame: CameraFrame, scene: Scene, camera: CameraSpec) -> Homography:
    """The image-to-table homography from one frame of the calibration scene."""
    try:
        sheet = scene.get(SHEET_ID)
    except KeyError:
        raise CalibrationError(f"scene {scene.name!r} has no {SHEET_ID!r} object") from None
    return homography_from_sheet(frame.rgb, sheet_corners_table(sheet), sheet_corners_expected(sheet, camera))


def calibrate_in_simulation(camera: CameraSpec | None = None) -> Homography:
    """Render the calibration scene and calibrate from it."""
    scene = load_scene(CALIBRATION_SCENE, SCENES_DIR)
    with World(scene, camera=camera) as world:
        world.arm.reset_home()
        return calibrate(world.render(), scene, world.camera)


def default_homography(cache_dir: Path | None = None) -> Homography:
    """The homography for the default camera, computed once and cached as JSON."""
    path = Path(cache_dir or platformdirs.user_cache_dir("eli-kg")) / CACHE_NAME
    if path.is_file():
        try:
            return Homography.load(path)
        except CalibrationError:
            pass
    homography = calibrate_in_simulation()
    homography.save(path)
    return homography
