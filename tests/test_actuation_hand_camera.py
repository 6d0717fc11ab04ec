"""Hand-offs sensed by the camera (paper section 2.3, Fig. 8): the robot waits for a click
of the user's hand in the transfer zone, seen by background subtraction, never by the
simulator's own knowledge of its simulated hand (that stays the judge here)."""

from __future__ import annotations

import math

import pytest

from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from eli_kg.clock import FixedClock
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor

SCENE = Scene("hand_camera", (
    SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.08), COLOR_WORDS["red"], (0.06, 0.02)),
    SceneObjectSpec("green_bottle", "cylinder", (0.05, 0.05, 0.10), COLOR_WORDS["green"], (0.12, 0.12),
                    cap=COLOR_WORDS["white"]),
))


@pytest.fixture
def session(tmp_path):
    with Memory.open("memory:") as memory:
        opened = Session.open(SCENE, memory, FixedClock(), open_supervisor(None, tmp_path))
        # The robot must never ask the simulator whether the hand is in the zone.
        opened.robot.world.arm.set_click_source(lambda: pytest.fail("the simulator's own hand sensing was used"))
        try:
            yield opened
        finally:
            opened.close()


def test_the_hand_is_seen_in_the_zone_and_the_object_comes_back(session):
    world = session.robot.world
    start = world.pose("green_bottle")
    record = session.say("Eli, give me the green object.")
    assert record.say == "Here you go Thanks."
    assert [(a.routine, a.truth, a.status) for a in record.actions] == [("HandOff", "green_bottle", "done")]
    assert world.hand.handoffs_done == 1  # the simulated user really had it
    assert session.robot.zone_wait.frames_seen > 0
    end = world.pose("green_bottle")
    assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("green_bottle")


def test_a_hand_that_never_comes_fails_with_no_hand_and_the_object_is_put_back(session):
    world = session.robot.world
    world.hand.takes_offers = False
    start = world.pose("green_bottle")
    record = session.say("Eli, give me the green object.")
    assert record.say == "You didn't take it, so I put the green bottle back."
    assert [(a.routine, a.truth, a.status, a.reason) for a in record.actions] == [
        ("HandOff", "green_bottle", "failed", "no_hand")]
    assert world.hand.handoffs_done == 0
    end = world.pose("green_bottle")
    assert world.object_in_gripper() is None and end.bottom < 0.005  # standing on the table, let go
    assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("green_bottle")


def test_a_small_change_in_the_zone_does_not_pin_the_click_before_the_hand_arrives() -> None:
    """The offered object creeping in the fingers changes a few pixels in the zone; the
    hand's click must still wait for the hand itself (the largest changed region)."""
    import numpy as np

    from perception.config import PerceptionConfig
    from perception.gesture import GestureTracker
    from perception.types import BBox

    height, width = 120, 160
    background = np.full((height, width, 3), (190, 140, 90), np.uint8)
    zone = BBox(90, 20, 130, 60)
    config = PerceptionConfig(still_frames=2, transfer_zone=zone)

    def frame(tip: tuple[int, int] | None) -> np.ndarray:
        image = background.copy()
        image[40:48, 112:124] = (200, 30, 30)  # the creep: a sliver of the object's cap, in the zone
        if tip is not None:
            x, y = tip
            image[y:min(height, y + 14), max(0, x - 40):x + 1] = (235, 185, 150)  # the hand from the lower left
        return image

    approach = [None, None, (20, 110), (45, 95), (70, 80), (95, 62), (110, 50), (110, 50), (110, 50)]
    whole, largest = GestureTracker(config), GestureTracker(config, largest_blob=True)
    for tracker in (whole, largest):
        tracker.snapshot(background)
    clicks = {name: [(i, c) for i, c in enumerate(t.update(frame(tip)) for tip in approach) if c is not None]
              for name, t in (("whole", whole), ("largest", largest))}
    assert clicks["whole"][0][0] < 5  # the sliver alone pins the corner in the zone: a click with no hand there
    (at, click), = clicks["largest"]
    assert at >= 7 and click.in_transfer_zone and (click.x, click.y) == (110.0, 50.0)


def _zone_wait_on(tips: list[tuple[int, int] | None]):
    """A ZoneWait fed synthetic frames: a still table, then the hand from the lower left."""
    import numpy as np

    from eli_kg.zone_wait import ZoneWait
    from perception.config import PerceptionConfig
    from perception.types import BBox

    height, width = 240, 320
    background = np.full((height, width, 3), (190, 140, 90), np.uint8)
    frames = iter(tips)
    clock = {"t": 0.0}

    def render() -> np.ndarray:
        image = background.copy()
        tip = next(frames, tips[-1])
        if tip is not None:
            x, y = tip
            image[y:min(height, y + 20), max(0, x - 60):x + 1] = (235, 185, 150)
        return image

    def now() -> float:
        clock["t"] += 0.1
        return clock["t"]

    return ZoneWait(render, now, PerceptionConfig(transfer_zone=BBox(150, 60, 230, 130)))


def test_a_hand_resting_just_short_of_the_zone_under_the_arm_is_a_click() -> None:
    """Partly hidden by the arm, the resting hand's corner can stop a pixel or two outside
    the zone's box, and it never moves again: that is the hand at the zone."""
    wait = _zone_wait_on([None] * 4 + [(100, 180), (125, 160), (145, 140), (147, 134)])
    assert any(wait() for _ in range(40))


def test_a_hand_resting_well_away_from_the_zone_is_no_click() -> None:
    wait = _zone_wait_on([None] * 4 + [(80, 200), (100, 190), (110, 185)])
    assert not any(wait() for _ in range(40))


def test_a_hand_already_held_open_in_the_zone_gets_the_object(session):
    """The person holds their hand open in the zone before the arm gets there and closes it
    on the object without moving: the camera sees no arrival, only a hand that is there
    (compared with the empty zone the robot saw, its own arm and the object left out)."""
    world = session.robot.world
    world.hand.waits_in_zone = True
    world.hand.gives_back = False  # keeps it: where the object ends up shows who has it
    record = session.say("Eli, give me the green object.")
    assert [(a.routine, a.truth, a.status, a.reason) for a in record.actions] == [
        ("HandOff", "green_bottle", "failed", "not_given_back")]
    assert record.say.startswith("I let go of the green bottle")
    assert world.object_in_gripper() is None
    assert world.pose("green_bottle").bottom > 0.02  # in the person's hand, not on the table
    assert session.robot.zone_wait.present_clicks == 1  # seen as already there, not as arriving


def test_a_hand_already_open_in_the_zone_gives_the_object_back_and_it_is_put_back(session):
    world = session.robot.world
    world.hand.waits_in_zone = True
    start = world.pose("green_bottle")
    record = session.say("Eli, give me the green object.")
    assert record.say == "Here you go Thanks."
    assert world.hand.handoffs_done == 1
    end = world.pose("green_bottle")
    assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("green_bottle")


def _zone_wait_against(tips: list[tuple[int, int] | None], offering: bool = True, with_reference: bool = True,
                       held: tuple[int, int, int, int] | None = None):
    """A ZoneWait fed synthetic frames against a reference view of the empty table; `held`
    is a box (x0, y0, x1, y1) the robot's own object covers, in the zone, in every frame."""
    import numpy as np

    from eli_kg.zone_wait import ZoneWait
    from perception.config import PerceptionConfig
    from perception.types import BBox

    height, width = 240, 320
    empty = np.full((height, width, 3), (190, 140, 90), np.uint8)
    frames = iter(tips)
    clock = {"t": 0.0}
    own = np.zeros((height, width), bool)
    if held is not None:
        own[held[1]:held[3], held[0]:held[2]] = True

    def render() -> np.ndarray:
        image = empty.copy()
        if held is not None:
            image[own] = (30, 160, 40)
        tip = next(frames, tips[-1])
        if tip is not None:
            x, y = tip
            image[y:min(height, y + 30), max(0, x - 90):x + 1] = (235, 185, 150)
        return image

    def now() -> float:
        clock["t"] += 0.1
        return clock["t"]

    return ZoneWait(render, now, PerceptionConfig(transfer_zone=BBox(150, 60, 230, 130)),
                    reference=lambda: empty if with_reference else None, own_pixels=lambda: own,
                    offering=lambda: offering)


def test_a_hand_resting_in_the_zone_from_the_first_frame_is_seen_against_the_empty_zone() -> None:
    resting = [(190, 100)] * 3
    wait = _zone_wait_against(resting)
    assert any(wait() for _ in range(20)) and wait.present_clicks == 1
    snapped = _zone_wait_against(resting, with_reference=False)  # a background snapped with the hand in it
    assert not any(snapped() for _ in range(40))


def test_the_robots_own_object_in_the_zone_is_no_hand() -> None:
    wait = _zone_wait_against([None], held=(170, 70, 215, 125))
    assert not any(wait() for _ in range(40))


def test_waiting_for_the_object_back_the_hand_that_took_it_must_leave_and_come_again() -> None:
    stays = _zone_wait_against([(190, 100)], offering=False)
    assert not any(stays() for _ in range(40))
    comes_back = _zone_wait_against([(190, 100)] * 3 + [None] * 5 + [(120, 180), (160, 140), (190, 100)],
                                    offering=False)
    assert any(comes_back() for _ in range(40)) and comes_back.present_clicks == 0
