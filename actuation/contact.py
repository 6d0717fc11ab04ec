"""Contact judgement: which touches are the ones a routine means (the target, the table
top, what is between the fingers) and which are a bump to stop at.

The sensor (`Body.contacts`) says where the arm or what it holds touches something; the
robot judges by place against what it perceives, never by asking the physics what it is.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from .body import Contact, Target
from .obstacles import Obstacle, nearest_obstacle
from .pose import HandPose, rotation_matrix

FINGER_LINKS = (9, 10)
TABLE_SURFACE = 0.005  # metres: touches lower than this are the table top
PLACE_GROWTH = 0.015  # metres around the target's perceived solid that count as the target
PAD_REACH = (-0.035, 0.015)  # metres along the pointing axis, from the grasp point, of the finger pads
PAD_SLACK = 0.005  # metres beyond the gripper's opening still between the pads
BACK_OFF = 0.03  # metres the hand backs away after a bump


def target_places(target: Target | None, zone: tuple[float, float] | None) -> tuple[Obstacle, ...]:
    """Where touching is touching the target: its solid where it stood, and (hand-offs)
    the same solid in the air over the transfer zone."""
    if target is None:
        return ()
    solid = target.shape or Obstacle("target", "cylinder", target.x, target.y, target.width, target.width, 0.0,
                                     target.height if target.height is not None else 0.12)
    places = [solid]
    if zone is not None:
        places.append(replace(solid, x=zone[0], y=zone[1], height=solid.height + 0.15))
    return tuple(places)


def between_fingers(point: tuple[float, float, float], hand: HandPose, width: float) -> bool:
    """Whether a point lies between the finger pads (the object being grasped)."""
    frame = rotation_matrix(hand.yaw, hand.pitch)
    rel = np.array(point) - np.array(hand.position)
    across, along = float(rel @ frame[:, 1]), float(rel @ frame[:, 2])
    return abs(across) <= width / 2 + PAD_SLACK and PAD_REACH[0] <= along <= PAD_REACH[1]


def unexpected(contacts: Sequence[Contact], hand: HandPose, width: float, places: Sequence[Obstacle],
               others: Sequence[Obstacle] = ()) -> Contact | None:
    """The first contact that is none of the routine's business, or None: not the table
    top, not between the fingers, and nearer another perceived object (or none) than the
    target's places."""
    mine = {place.id for place in places}
    for contact in contacts:
        x, y, z = contact.position
        if z < TABLE_SURFACE:
            continue
        if contact.link in FINGER_LINKS and between_fingers(contact.position, hand, width):
            continue
        if any(place.contains(x, y, z, PLACE_GROWTH) for place in places):
            continue
        # the arm's convex collision shapes touch a little outside the solids: the nearest one is whose it is
        nearest = nearest_obstacle([*places, *(o for o in others if o.id not in mine)], x, y, z)
        if nearest is not None and nearest.id in mine:
            continue
        return contact
    return None


def back_off_pose(here: HandPose, before: HandPose) -> HandPose:
    """Where to back away to after a bump: back along the way the hand came, or up."""
    dx, dy, dz = here.x - before.x, here.y - before.y, here.z - before.z
    norm = math.sqrt(dx * dx + dy * dy + dz * dz)
    if norm < 0.001:
        return HandPose(here.x, here.y, here.z + BACK_OFF, here.yaw, here.pitch)
    k = BACK_OFF / norm
    return HandPose(here.x - k * dx, here.y - k * dy, max(here.z - k * dz, here.z), here.yaw, here.pitch)
