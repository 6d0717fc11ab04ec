"""ExtendHand right after a pointing step (issue 22): the knock verb ("point at it and then
extend your hand twice") runs its three steps past the pointed object's neighbours, the
hand rising first where its body would brush one; an object standing in the extend's
path still refuses the extend, named. Judged by the physics and the replies."""

from __future__ import annotations

import pytest

from conftest import chat_session, moved, places, session_on

KNOCK = "Eli, to knock on something, point at it and then extend your hand twice."
KNOCKED = [("TablePoint", (1.0,), "done"), ("ExtendHand", (1.0,), "done"), ("ExtendHand", (1.0,), "done")]


def steps(record) -> list[tuple[str, tuple[float, ...], str]]:
    return [(a.routine, a.numbers, a.status) for a in record.actions]


def knock(session, thing: str):
    assert session.say(KNOCK).say == "Okay. Now I know how to knock on something."
    before = places(session)
    record = session.say(f"Eli, knock on {thing}.")
    return record, moved(before, places(session))


@pytest.mark.parametrize("thing, truth", [("the blue object", "blue_block"), ("the white box", "white_box")])
def test_knocking_in_fig14_points_then_extends_twice_and_moves_no_neighbour(tmp_path, thing, truth):
    with chat_session("fig14", str(tmp_path / "memory"), tmp_path) as session:
        record, shifted = knock(session, thing)
    assert steps(record) == KNOCKED
    assert record.actions[0].truth == truth
    assert set(shifted) <= {truth}  # the knocked object may be nudged; no other moves or falls


def test_knocking_on_the_tylenol_in_fig20_leaves_the_blocks_and_the_bottle_standing(tmp_path):
    with chat_session("fig20", str(tmp_path / "memory"), tmp_path) as session:
        record, shifted = knock(session, "the object on the right")
        standing = session.robot.world.upright("tylenol")
    assert steps(record) == KNOCKED
    assert record.actions[0].truth == "tylenol"
    assert set(shifted) <= {"tylenol"} and standing  # passed above, not hit high up and toppled


@pytest.fixture
def row():
    yield from session_on("knock_row")


def test_knocking_on_the_middle_of_a_row_extends_past_both_neighbours(row):
    record, shifted = knock(row, "the red thing")
    assert steps(record) == KNOCKED
    assert record.actions[0].truth == "red_box"
    assert set(shifted) <= {"red_box"}


@pytest.fixture
def in_path():
    yield from session_on("knock_in_path")


def test_an_object_in_the_extend_path_is_named_and_the_extend_refused(in_path):
    record, shifted = knock(in_path, "the red thing")
    assert record.say == "The blue bottle is in the way."
    assert [(a.routine, a.status) for a in record.actions][:1] == [("TablePoint", "done")]
    assert (record.actions[-1].routine, record.actions[-1].status, record.actions[-1].reason) == (
        "ExtendHand", "refused", "blocked")
    assert "blue_bottle" not in shifted
