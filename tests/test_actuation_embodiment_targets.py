"""What the arm is told about an object comes from perception: where, and from which side."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from actuation.body import ArmLimits
from conftest import detected
from eli_kg.embodiment import target_from_detection

LIMITS = ArmLimits()


def shaped(elongation: float, fill: float, face_angle: float | None = None, approach_angle: float = 0.0):
    d = detected(0, 300, (0.1, 0.0), {"blue": 1.0})
    features = replace(d.features, elongation=elongation, fill=fill)
    return replace(d, features=features, face_angle=face_angle, approach_angle=approach_angle)


def off_radial(angle: float) -> float:
    radial = LIMITS.radial_angle(0.1, 0.0)
    return abs(math.atan2(math.sin(angle - radial), math.cos(angle - radial)))


def test_a_round_object_is_approached_straight_out_from_the_arm():
    target = target_from_detection(shaped(elongation=1.05, fill=0.78, approach_angle=0.4), LIMITS)
    assert off_radial(target.approach_angle) == pytest.approx(0.0, abs=1e-9)
    assert (target.x, target.y) == (0.1, 0.0)


@pytest.mark.parametrize("face", [0.0, 0.3, -0.6, 1.2, 2.9])
def test_a_box_is_approached_square_on_to_its_face_nearest_the_arm(face):
    approach = target_from_detection(shaped(elongation=1.1, fill=0.97, face_angle=face), LIMITS).approach_angle
    quarter_turns = (approach - face) / (math.pi / 2)
    assert quarter_turns == pytest.approx(round(quarter_turns), abs=1e-9)  # along a face normal
    assert off_radial(approach) <= math.pi / 4 + 1e-9  # the face that looks at the arm


def test_an_elongated_object_is_approached_along_its_axis_the_way_away_from_the_arm():
    radial = LIMITS.radial_angle(0.1, 0.0)
    axis = radial + math.pi + 0.2  # perception's axis may point either way
    approach = target_from_detection(shaped(elongation=2.0, fill=0.8, approach_angle=axis), LIMITS).approach_angle
    assert off_radial(approach) == pytest.approx(0.2, abs=1e-9)


def test_no_table_position_means_no_target():
    assert target_from_detection(replace(detected(0, 300, (0.1, 0.0), {"blue": 1.0}), table_xy=None)) is None
