"""Fig. 14 end to end in simulation: pronouns, gestures, suggestions, physical limits.

Every grasp is confirmed by the physics (`truth` is read from the simulator), and the
robot's words are the paper's.
"""

from __future__ import annotations

import pytest

from conftest import replay_transcript


@pytest.fixture(scope="module")
def fig14_records(tmp_path_factory):
    return replay_transcript("fig14", tmp_path_factory.mktemp("lifelog"))


def grasped(record) -> list[str | None]:
    return [a.truth for a in record.actions if a.routine == "GrabCycle" and a.status == "done"]


def test_grab_it_with_one_object_grabs_that_object(fig14_records):
    assert grasped(fig14_records[0]) == ["white_bottle"]


def test_grab_it_with_four_objects_asks_which(fig14_records):
    record = fig14_records[1]
    assert record.say == "I'm confused. Which of the 4 things do you mean?"
    assert record.actions == ()


def test_the_object_on_the_left_is_blue(fig14_records):
    assert fig14_records[2].say == "It's blue."


def test_it_then_means_the_blue_object(fig14_records):
    assert grasped(fig14_records[3]) == ["blue_block"]


def test_that_object_is_the_one_the_user_pointed_at(fig14_records):
    assert grasped(fig14_records[4]) == ["white_box"]


def test_two_white_things_get_a_suggestion_by_pointing(fig14_records):
    record = fig14_records[5]
    assert record.say == "Do you mean this one?"
    assert [a.routine for a in record.actions] == ["Point"]
    assert record.actions[0].truth in {"white_box", "white_bottle"}


def test_the_other_one_is_grabbed_after_no(fig14_records):
    suggested = fig14_records[5].actions[0].truth
    other = ({"white_box", "white_bottle"} - {suggested}).pop()
    assert grasped(fig14_records[6]) == [other]


def test_the_lettuce_is_too_big(fig14_records):
    record = fig14_records[7]
    assert record.say == "Sorry, that's too big for me."
    assert grasped(record) == []
