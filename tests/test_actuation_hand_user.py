"""The simulated user's hand: it points from the lower left, and takes and gives back
what the robot offers in the transfer zone."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from actuation.hand import TRANSFER, HandState
from actuation.routines import run_routine
from actuation.scene import load_scene
from actuation.truth import target_for
from actuation.planner import planner_for
from actuation.world import World
from eli_kg.paths import SCENES_DIR
from seen import look


def test_pointing_comes_from_the_lower_left_and_ends_at_the_intended_object() -> None:
    with World(load_scene("fig16", SCENES_DIR)) as world:
        empty = world.render().rgb.astype(int)
        world.hand.start_point("advil_2")
        entry = None
        while not world.hand.pointing:
            world.step(4)
            if entry is None and world.hand.state is HandState.REACHING:
                entry = world.hand.tip()
        tip = world.hand.tip()
        target = world.pose("advil_2")
        assert math.hypot(tip[0] - target.x, tip[1] - target.y) < 0.05
        assert entry is not None and entry[0] < -0.5 and entry[1] < -0.5  # from the lower left
        frame = world.render().rgb.astype(int)
        changed = np.argwhere(np.abs(frame - empty).sum(axis=2) > 60)
        assert len(changed) > 500  # the hand is visible to the overhead camera
        # Its farthest changed pixel from the lower-left corner is near the pointed object.
        corner = np.array([world.camera.height, 0])
        farthest = changed[np.argmax(np.linalg.norm(changed - corner, axis=1))]
        column, row = world.camera.project((target.x, target.y, 0.08))
        assert math.hypot(farthest[1] - column, farthest[0] - row) < 60
        positions = world.positions()
        while world.hand.busy:
            world.step(8)
        for object_id, (x, y, _z) in world.positions().items():
            assert math.hypot(x - positions[object_id][0], y - positions[object_id][1]) < 1e-3  # nothing knocked


def test_hand_off_releases_to_the_hand_and_regrabs_when_it_comes_back() -> None:
    with World(load_scene("fig16", SCENES_DIR)) as world:
        start = world.pose("tylenol")
        world.hand.start_fetch()
        seen: list[HandState] = []
        released_in_zone = {"ok": False}

        def watch() -> bool:
            state = world.hand.state
            if not seen or seen[-1] is not state:
                seen.append(state)
            if state is HandState.PAUSED and seen.count(HandState.CARRYING_AWAY) and world.object_in_gripper() is None:
                pose = world.pose("tylenol")  # the user holds it up, away from the zone
                away = not TRANSFER.contains(pose.x, pose.y) and world.lifted("tylenol", 0.03)
                released_in_zone["ok"] = released_in_zone["ok"] or away
            return False

        planner = planner_for(world.arm)
        view = look(world)  # the robot plans around what it sees (the plain paper way brushes advil_2)
        body = replace(world.arm.body(), may_release=lambda: True)
        result = run_routine("HandOff", body, view.targets["tylenol"], should_stop=watch,
                             surroundings=view.around(planner))
        planner.close()
        assert result.ok, result
        order = [s for s in seen if s in (HandState.WAITING_FOR_RELEASE, HandState.CARRYING_AWAY, HandState.RETURNING, HandState.WAITING_FOR_REGRAB)]
        assert order == [HandState.WAITING_FOR_RELEASE, HandState.CARRYING_AWAY, HandState.RETURNING, HandState.WAITING_FOR_REGRAB]
        assert released_in_zone["ok"]  # the user carried it away, off the table
        assert world.hand.handoffs_done == 1
        end = world.pose("tylenol")
        assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("tylenol")


def test_a_user_who_never_takes_it_gets_the_object_put_back_on_the_table() -> None:
    with World(load_scene("fig19", SCENES_DIR)) as world:
        start = world.pose("tums")
        world.hand.takes_offers = False
        planner = planner_for(world.arm)
        view = look(world)  # the robot plans around what it sees
        world.hand.start_fetch()
        result = run_routine("HandOff", world.arm.body(), view.targets["tums"], surroundings=view.around(planner))
        planner.close()
        assert result.outcome.value == "failed" and result.reason == "no_hand"
        assert world.hand.handoffs_done == 0
        end = world.pose("tums")
        assert world.object_in_gripper() is None and end.bottom < 0.005  # let go, standing on the table
        assert math.hypot(end.x - start.x, end.y - start.y) < 0.02 and world.upright("tums")
