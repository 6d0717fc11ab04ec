"""Hand-eye calibration from a sheet of letter paper (Fig. 12)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from actuation.camera import CameraSpec
from actuation.scene import load_scene
from actuation.world import World
from eli_kg.calibration import calibrate, calibrate_in_simulation, default_homography
from eli_kg.paths import SCENES_DIR
from perception.calibration import CalibrationError, Homography, mean_error


@pytest.fixture(scope="module")
def homography() -> Homography:
    return calibrate_in_simulation()


def test_calibration_error_over_the_table_is_under_5_mm(homography: Homography) -> None:
    assert mean_error(homography, CameraSpec().project) < 0.005


def test_an_image_point_maps_to_the_table_point_under_it(homography: Homography) -> None:
    camera = CameraSpec()
    for x, y in [(-0.2, 0.1), (0.15, -0.2), (0.0, 0.0)]:
        u, v = homography.image_to_table(*camera.project((x, y, 0.0)))
        assert abs(u - x) < 0.005 and abs(v - y) < 0.005
        column, row = homography.table_to_image(x, y)
        assert (column, row) == pytest.approx(camera.project((x, y, 0.0)), abs=3.0)


def test_a_homography_survives_saving_and_loading(homography: Homography, tmp_path: Path) -> None:
    path = tmp_path / "h.json"
    homography.save(path)
    assert np.allclose(Homography.load(path).array, homography.array)


def test_a_broken_homography_file_is_named_in_the_error(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{"image_to_table": [[1, 2], [3, 4]]}')
    with pytest.raises(CalibrationError, match="bad.json"):
        Homography.load(path)


def test_default_homography_is_computed_once_and_cached(tmp_path: Path) -> None:
    first = default_homography(tmp_path)
    assert (tmp_path / "homography.json").is_file()
    assert np.allclose(default_homography(tmp_path).array, first.array)


def test_a_scene_without_the_sheet_cannot_calibrate() -> None:
    with World(load_scene("fig14", SCENES_DIR)) as world:
        with pytest.raises(CalibrationError):
            calibrate(world.render(), load_scene("fig14", SCENES_DIR), world.camera)
