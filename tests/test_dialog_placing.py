"""Placing (issue 20): "put the red block next to the blue one", "move the cup to the right",
"put it back", "put it down", and a placement with no free spot refused with the reason.
Judged by the physics: where the object ended up relative to the reference object in the
person's frame (x to their right, y away from them), that it stands, that nothing else moved."""

from __future__ import annotations

import math

import pytest

from eli_kg.dialog.session import Session
from eli_kg.embodiment import target_from_detection
from eli_kg.supervisor.lifelog import read_lifelog

from conftest import chat_session, moved, places, session_on

NEAR_GAP = 0.06  # data/placing.toml near_gap_mm: "next to" leaves at most this between them
SLACK = 0.01  # what setting down may add to where the spot was (metres)


@pytest.fixture
def table():
    """Seven things with room between them."""
    yield from session_on("placing_table")


@pytest.fixture
def hemmed():
    """A blue block ringed by six bottles and cans, a red block away from them."""
    yield from session_on("placing_hemmed")


def half(session: Session, oid: str) -> float:
    """Half the object's width on the table (physics: the scene file's size)."""
    size = session.robot.world.spec(oid).size
    return max(size[0], size[1]) / 2


def test_next_to_the_blue_one_then_back(table):
    before = places(table)
    done = table.say("Eli, put the red block next to the blue one.")
    assert done.say == "Okay."
    assert [(a.routine, a.status, a.truth) for a in done.actions] == [("TableMove", "done", "red_block")]
    after = places(table)
    assert moved(before, after) == ["red_block"]  # nothing else moved
    rx, ry, standing = after["red_block"]
    bx, by, _ = after["blue_block"]
    assert standing
    gap = math.hypot(rx - bx, ry - by) - half(table, "red_block") - half(table, "blue_block")
    assert 0.0 < gap <= NEAR_GAP + SLACK, gap
    assert abs(ry - by) < abs(rx - bx)  # beside it, to the person's left or right

    back = table.say("Eli, put it back.")
    assert back.say == "Okay."
    returned = places(table)
    assert math.hypot(returned["red_block"][0] - before["red_block"][0],
                      returned["red_block"][1] - before["red_block"][1]) <= 0.02
    assert returned["red_block"][2]
    assert moved(before, returned) == []


def test_to_the_right_and_left_of_another_in_the_persons_frame(table):
    before = places(table)
    right = table.say("Eli, move the yellow cup to the right.")
    assert right.say == "Okay."
    after = places(table)
    assert moved(before, after) == ["yellow_cup"]
    assert after["yellow_cup"][0] - before["yellow_cup"][0] >= 0.05  # to the person's right: larger x
    assert abs(after["yellow_cup"][1] - before["yellow_cup"][1]) <= 0.04 + SLACK
    assert after["yellow_cup"][2]
    assert table.say("Eli, what color is it?").say == "It's yellow."  # "it" is still the cup, where it is now

    left_of = table.say("Eli, put the orange box left of the white bottle.")
    assert left_of.say == "Okay."
    final = places(table)
    assert moved(after, final) == ["orange_box"]
    ox, oy, standing = final["orange_box"]
    wx, wy, _ = final["white_bottle"]
    assert standing
    assert ox + half(table, "orange_box") < wx - half(table, "white_bottle")  # wholly on the person's left
    assert abs(oy - wy) <= 0.04 + SLACK


def test_no_free_spot_is_refused_with_the_reason_and_the_arm_does_not_move(hemmed):
    hemmed.agent.refresh_scene()  # look first: the arm parks for it
    before, arm = places(hemmed), hemmed.robot.world.arm.joint_positions()
    refused = hemmed.say("Eli, put the red block next to the blue one.")
    assert refused.say == "There is no free spot next to the blue box."
    assert refused.decision == "refuse:no_spot"
    assert refused.actions == ()
    assert moved(before, places(hemmed)) == []
    assert max(abs(a - b) for a, b in zip(arm, hemmed.robot.world.arm.joint_positions())) < 1e-3


def test_put_it_down_sets_the_held_object_on_the_table(table):
    scene = table.agent.refresh_scene()
    cup = next(v for v in scene.objects.values() if v.detected.colors.dominant == "yellow")
    lifted = table.robot.run("TableLift", target_from_detection(cup.detected), (), cup.iri)
    assert (lifted.status, lifted.truth) == ("done", "yellow_cup")
    before = places(table)
    done = table.say("Eli, put it down.")
    assert done.say == "Okay."
    assert [(a.routine, a.status) for a in done.actions] == [("TableDeposit", "done")]
    after = places(table)
    world = table.robot.world
    assert world.pose("yellow_cup").bottom < 0.005 and after["yellow_cup"][2]  # on the table, standing
    assert moved(before, after) in ([], ["yellow_cup"])  # only the cup, if anything
    assert [oid for oid in moved(before, after) if oid != "yellow_cup"] == []
    assert table.say("Eli, put it down.").say == "I'm not holding anything."


def test_put_it_back_before_any_move_or_next_to_what_is_not_there_says_so(table):
    before = places(table)
    said = table.say("Eli, put it back.")
    assert (said.say, said.decision, said.actions) == ("I haven't moved anything yet.", "refuse:nothing_moved", ())
    unseen = table.say("Eli, put the red block next to the black one.")
    assert (unseen.say, unseen.decision, unseen.actions) == ("I don't see a black thing.", "none:landmark", ())
    itself = table.say("Eli, put the red block next to the red one.")
    assert (itself.say, itself.decision, itself.actions) == ("I can't put something next to itself.", "refuse:itself", ())
    assert moved(before, places(table)) == []


def test_a_medicine_is_set_down_on_the_table_not_handed_over(tmp_path):
    """Placing is not a hand-over: even the aspirin the person must not take is moved on the
    table, no dose is written, and nothing reaches the person's hand."""
    lifelog = tmp_path / "lifelog"
    with chat_session("fig19", "memory:", lifelog) as session:
        assert session.say("Eli, the object on the left is called aspirin.").say == "Okay. This is aspirin."
        world = session.robot.world
        before, given = places(session), world.hand.handoffs_done
        done = session.say("Eli, move the aspirin closer to me.")
        assert done.say == "Okay."
        after = places(session)
        assert moved(before, after) == ["aspirin"]
        assert after["aspirin"][1] <= before["aspirin"][1] - 0.05 and after["aspirin"][2]  # nearer the person
        assert world.hand.handoffs_done == given
        assert read_lifelog(lifelog).events == ()
        assert session.say("Eli, give me the aspirin.").say == "But that will hurt your stomach."
