"""The simulated user's hand: a skin-coloured body that reaches in from the lower left
of the image, points at an object or takes and gives back what the robot offers.

It is a kinematic body without collisions (it cannot knock objects over); it carries an
object by a fixed constraint. Each physics step advances its small state machine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING

import pybullet as p

from .constants import (
    HAND_COLOR,
    HAND_ENTRY,
    HAND_GRIP_FORCE,
    HAND_HOVER,
    HAND_MIN_Z,
    HAND_PARK,
    HAND_PAUSE,
    HAND_SIZE,
    HAND_SPEED_USER,
    POINT_STANDOFF,
    TRANSFER_AWAY,
    TRANSFER_ZONE,
    TRANSFER_ZONE_RADIUS,
)

if TYPE_CHECKING:
    from .world import World

REACTION_TIME = 1.5  # seconds an offer is held still before the user reaches for it, as a person would
OPEN_HAND_Z = 0.06  # metres: a hand held open in the zone waits this high above the table
IN_PLACE_REACTION = 0.2  # seconds: a hand already open in the zone closes on what is put into it this soon


@dataclass(frozen=True)
class TransferZone:
    """Where on the table (metres) the robot offers objects to the user."""

    x: float = TRANSFER_ZONE[0]
    y: float = TRANSFER_ZONE[1]
    radius: float = TRANSFER_ZONE_RADIUS

    def contains(self, x: float, y: float) -> bool:
        return math.hypot(x - self.x, y - self.y) <= self.radius


TRANSFER = TransferZone()


class HandState(Enum):
    """What the simulated user's hand is doing."""

    IDLE = "idle"
    """Parked out of view."""
    REACHING = "reaching"
    """Moving in from the lower left towards its target."""
    PAUSED = "paused"
    """Resting at its target (pointing, or presenting/taking an object)."""
    LEAVING = "leaving"
    """Moving back out of view."""
    WAITING_FOR_OFFER = "waiting_for_offer"
    """Out of view, waiting for the robot to hold an object still in the transfer zone."""
    WAITING_FOR_RELEASE = "waiting_for_release"
    """Holding the offered object, waiting for the robot to let go and back off."""
    CARRYING_AWAY = "carrying_away"
    """Taking the object away from the zone."""
    RETURNING = "returning"
    """Bringing the object back to where it was handed over."""
    WAITING_FOR_REGRAB = "waiting_for_regrab"
    """Presenting the object, waiting for the robot to grip it again."""
    HOLDING_OUT = "holding_out"
    """Resting open in the transfer zone, waiting for the robot to bring the object into it."""


class UserHand:
    """A simulated user's hand in one world; `update(dt)` runs once per physics step."""

    def __init__(self, world: World) -> None:
        self.world = world
        c = world.client_id
        half = [HAND_SIZE[0] / 2, HAND_SIZE[1] / 2, HAND_SIZE[2] / 2]
        visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*HAND_COLOR, 1.0], physicsClientId=c)
        collision = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        self.body_id = p.createMultiBody(0, collision, visual, HAND_PARK, physicsClientId=c)
        p.setCollisionFilterGroupMask(self.body_id, -1, 0, 0, physicsClientId=c)
        self.state = HandState.IDLE
        self._tip = (HAND_ENTRY[0], HAND_ENTRY[1], 0.1)
        self._goal = self._tip
        self._heading = math.atan2(TRANSFER_ZONE[1] - HAND_ENTRY[1], TRANSFER_ZONE[0] - HAND_ENTRY[0])
        self._pause_left = 0.0
        self._after_pause = HandState.LEAVING
        self._constraint: int | None = None
        self._carried_body: int | None = None
        self._handover_point = self._tip
        self._grab_on_arrival: int | None = None
        self._zone_arrivals = 0
        self._arrivals_seen = 0
        self.handoffs_done = 0
        self.takes_offers = True  # False: a user who never reaches for what the robot offers
        self.gives_back = True  # False: a user who keeps what they took (holds it away, out of the zone)
        # True: a user who holds their hand open in the zone before the robot gets there, and
        # closes it on what the robot brings into it without moving (the camera sees no arrival)
        self.waits_in_zone = False
        self._offer_still_for = 0.0

    # --- requests ---------------------------------------------------------------------
    def start_point(self, object_id: str, pause: float = HAND_PAUSE) -> None:
        """Reach in, point at the object (fingertip just short of it), pause, and leave."""
        pose = self.world.pose(object_id)
        spec = self.world.spec(object_id)
        heading = math.atan2(pose.y - HAND_ENTRY[1], pose.x - HAND_ENTRY[0])
        tip = (
            pose.x - POINT_STANDOFF * math.cos(heading),
            pose.y - POINT_STANDOFF * math.sin(heading),
            max(HAND_MIN_Z, pose.z + spec.height + HAND_HOVER),
        )
        self._release()
        self._enter(tip, pause, HandState.LEAVING)

    def start_fetch(self) -> None:
        """Wait for the robot to offer an object in the transfer zone, then take it and give it back
        (unless `takes_offers` is False: then the hand stays away)."""
        self._release()
        self._park()
        self.state = HandState.WAITING_FOR_OFFER if self.takes_offers else HandState.IDLE
        self._offer_still_for = 0.0
        if self.takes_offers and self.waits_in_zone:
            heading = math.atan2(TRANSFER_ZONE[1] - HAND_ENTRY[1], TRANSFER_ZONE[0] - HAND_ENTRY[0])
            tip = (TRANSFER_ZONE[0] - 0.01 * math.cos(heading), TRANSFER_ZONE[1] - 0.01 * math.sin(heading), OPEN_HAND_Z)
            self._enter(tip, 0.0, HandState.HOLDING_OUT)

    def stop_waiting(self) -> None:
        """The robot gave up on a hand-off before offering anything: stop watching for an offer."""
        if self.state in (HandState.WAITING_FOR_OFFER, HandState.HOLDING_OUT):
            self._leave()

    @property
    def busy(self) -> bool:
        return self.state is not HandState.IDLE

    @property
    def pointing(self) -> bool:
        """True while resting at its pointing target."""
        return self.state is HandState.PAUSED and self._after_pause is HandState.LEAVING

    def tip(self) -> tuple[float, float, float]:
        """The fingertip (the hand's far end), table frame, metres."""
        return self._tip

    def consume_zone_arrival(self) -> bool:
        """Ground-truth "click": True once for each time the hand has come to rest in the zone."""
        if self._zone_arrivals > self._arrivals_seen:
            self._arrivals_seen += 1
            return True
        return False

    def forget(self, body_id: int) -> None:
        """Drop anything tied to a body that is being removed."""
        if self._carried_body == body_id:
            self._release()
            self._park()
            self.state = HandState.IDLE

    # --- motion -----------------------------------------------------------------------
    def _enter(self, tip: tuple[float, float, float], pause: float, after: HandState) -> None:
        self._heading = math.atan2(tip[1] - HAND_ENTRY[1], tip[0] - HAND_ENTRY[0])
        self._tip = (HAND_ENTRY[0], HAND_ENTRY[1], tip[2])
        self._goal = tip
        self._pause_left = pause
        self._after_pause = after
        self.state = HandState.REACHING
        self._place()

    def _place(self) -> None:
        length = HAND_SIZE[0]
        centre = (
            self._tip[0] - length / 2 * math.cos(self._heading),
            self._tip[1] - length / 2 * math.sin(self._heading),
            self._tip[2],
        )
        quat = p.getQuaternionFromEuler((0.0, 0.0, self._heading))
        p.resetBasePositionAndOrientation(self.body_id, centre, quat, physicsClientId=self.world.client_id)

    def _park(self) -> None:
        p.resetBasePositionAndOrientation(self.body_id, HAND_PARK, (0, 0, 0, 1), physicsClientId=self.world.client_id)

    def _advance(self, dt: float) -> bool:
        """Move the tip towards the goal; True on arrival."""
        step = HAND_SPEED_USER * dt
        delta = [g - t for g, t in zip(self._goal, self._tip)]
        distance = math.sqrt(sum(d * d for d in delta))
        if distance <= step:
            self._tip = self._goal
            self._place()
            return True
        x, y, z = (t + d / distance * step for t, d in zip(self._tip, delta))
        self._tip = (x, y, z)
        self._place()
        return False

    def _grab(self, body: int) -> None:
        """Hold the object rigidly where it is relative to the hand."""
        c = self.world.client_id
        hand_pos, hand_quat = p.getBasePositionAndOrientation(self.body_id, physicsClientId=c)
        obj_pos, obj_quat = p.getBasePositionAndOrientation(body, physicsClientId=c)
        inv_pos, inv_quat = p.invertTransform(hand_pos, hand_quat)
        rel_pos, rel_quat = p.multiplyTransforms(inv_pos, inv_quat, obj_pos, obj_quat)
        self._constraint = p.createConstraint(
            self.body_id, -1, body, -1, p.JOINT_FIXED, [0, 0, 0],
            parentFramePosition=rel_pos, childFramePosition=[0, 0, 0],
            parentFrameOrientation=rel_quat, physicsClientId=c,
        )
        p.changeConstraint(self._constraint, maxForce=HAND_GRIP_FORCE, physicsClientId=c)
        self._carried_body = body

    def _release(self) -> None:
        if self._constraint is not None:
            p.removeConstraint(self._constraint, physicsClientId=self.world.client_id)
        self._constraint = None
        self._carried_body = None

    # --- the state machine ------------------------------------------------------------
    def update(self, dt: float) -> None:
        """One physics step of the hand's behaviour."""
        state = self.state
        if state is HandState.IDLE:
            return
        if state is HandState.REACHING and self._advance(dt):
            self.state = HandState.PAUSED
            if self._grab_on_arrival is not None:
                self._grab(self._grab_on_arrival)
                self._grab_on_arrival = None
                self._zone_arrivals += 1
        elif state is HandState.RETURNING and self._advance(dt):
            self.state = HandState.PAUSED
            self._pause_left = 0.0
            self._after_pause = HandState.WAITING_FOR_REGRAB
            self._zone_arrivals += 1
        elif state is HandState.PAUSED:
            self._pause_left -= dt
            if self._pause_left <= 0:
                self.state = self._after_pause
                if self.state is HandState.LEAVING:
                    self._release()
                    self._goal = (HAND_ENTRY[0], HAND_ENTRY[1], self._tip[2])
        elif state is HandState.LEAVING and self._advance(dt):
            self._park()
            self.state = HandState.IDLE
        elif state is HandState.WAITING_FOR_OFFER:
            self._watch_for_offer(dt)
        elif state is HandState.HOLDING_OUT:
            self._watch_for_offer(dt, in_place=True)
        elif state is HandState.WAITING_FOR_RELEASE:
            held = self.world.object_in_gripper()
            touched = self.world.object_touched_by_hand()
            if self._carried_body is not None and held is None and touched is None:
                self.state = HandState.CARRYING_AWAY
                self._goal = (TRANSFER_AWAY[0], TRANSFER_AWAY[1], self._tip[2])
            elif held is not None and not self._in_zone(held):
                # The robot takes it away again instead of letting go: a person lets go too.
                self._release()
                self.state = HandState.LEAVING
                self._goal = (HAND_ENTRY[0], HAND_ENTRY[1], self._tip[2])
        elif state is HandState.CARRYING_AWAY and self._advance(dt):
            if not self.gives_back:
                self.state = HandState.IDLE  # keeps holding it, away from the zone
                return
            self._pause_left = HAND_PAUSE
            self._after_pause = HandState.RETURNING
            self.state = HandState.PAUSED
            self._goal = self._handover_point
        elif state is HandState.WAITING_FOR_REGRAB:
            carried = self._carried_id()
            if carried is not None and self.world.object_in_gripper() == carried:
                self._release()
                self.handoffs_done += 1
                self._pause_left = 0.3
                self._after_pause = HandState.LEAVING
                self.state = HandState.PAUSED

    def _in_zone(self, object_id: str) -> bool:
        pose = self.world.pose(object_id)
        return TRANSFER.contains(pose.x, pose.y)

    def _carried_id(self) -> str | None:
        for object_id in self.world.object_ids:
            if self.world.body_id(object_id) == self._carried_body:
                return object_id
        return None

    def _leave(self) -> None:
        """Out of view again: at once if parked, else back the way it came."""
        if self.state in (HandState.IDLE, HandState.WAITING_FOR_OFFER):
            self.state = HandState.IDLE
            return
        self._release()
        self.state = HandState.LEAVING
        self._goal = (HAND_ENTRY[0], HAND_ENTRY[1], self._tip[2])

    def _watch_for_offer(self, dt: float, in_place: bool = False) -> None:
        """Take what the robot holds still in the zone: reaching in for it, or (`in_place`,
        the hand already open there) closing on it where it is."""
        held = self.world.object_in_gripper()
        if held is None:
            self._offer_still_for = 0.0
            return
        pose = self.world.pose(held)
        speed = p.getBaseVelocity(self.world.body_id(held), physicsClientId=self.world.client_id)[0]
        if not TRANSFER.contains(pose.x, pose.y) or math.hypot(*speed) > 0.01 or not self.world.lifted(held, 0.02):
            self._offer_still_for = 0.0
            return
        self._offer_still_for += dt
        if self._offer_still_for < (IN_PLACE_REACTION if in_place else REACTION_TIME):
            return
        if in_place:
            self._grab(self.world.body_id(held))
            self._handover_point = self._tip
            self._zone_arrivals += 1
            self.state = HandState.WAITING_FOR_RELEASE
            return
        spec = self.world.spec(held)
        heading = math.atan2(pose.y - HAND_ENTRY[1], pose.x - HAND_ENTRY[0])
        tip = (pose.x - 0.01 * math.cos(heading), pose.y - 0.01 * math.sin(heading), pose.z + spec.height / 2)
        self._handover_point = tip
        self._enter(tip, 0.0, HandState.WAITING_FOR_RELEASE)
        self._grab_on_arrival = self.world.body_id(held)
