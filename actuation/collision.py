"""The collision checker: the robot's own kinematic copy of the arm among the obstacles it
perceives, in a pybullet client of its own (DIRECT, never stepped).

`clearance(joints, width)` puts the copy at those joints and asks pybullet for the
closest points between its links and every obstacle (and the table, for the links that
meet it in the physics), up to a sensing range: the smallest gap and whose it is.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as p

from .camera import CameraSpec
from .constants import TABLE_SIZE, TABLE_THICKNESS
from .kinematics import PandaModel, load_panda
from .obstacles import TABLE_ID, Obstacle

SENSE_RANGE = 0.06  # metres: gaps wider than this all count as this
TABLE_LINKS = (9, 10)  # the fingers: the physics lets the rest of the arm pass the table top (world.py)
HELD_SHRINK = 0.004  # metres: the held object's model is this much smaller (it touches the fingers)


@dataclass(frozen=True)
class Clearance:
    """The smallest gap between the arm (or what it holds) and an obstacle, metres."""

    distance: float
    obstacle: str | None  # the obstacle's id, TABLE_ID, or None when nothing is within range
    link: int | None = None  # the arm link nearest to it (-2: the held object)


FREE = Clearance(SENSE_RANGE, None)


class CollisionChecker:
    """A kinematic Panda, the table and the perceived obstacles in one DIRECT client."""

    def __init__(self) -> None:
        self.client_id: int = p.connect(p.DIRECT)
        self.panda = PandaModel(self.client_id, load_panda(self.client_id))
        half = [TABLE_SIZE[0] / 2, TABLE_SIZE[1] / 2, TABLE_THICKNESS / 2]
        table_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client_id)
        self.table_id = p.createMultiBody(0, table_shape, -1, [0, 0, -TABLE_THICKNESS / 2], physicsClientId=self.client_id)
        self._bodies: dict[str, int] = {}
        self._obstacles: dict[str, Obstacle] = {}
        self._held: int | None = None
        self._held_offset: tuple[tuple[float, ...], tuple[float, ...]] | None = None
        self._closed = False

    # --- the model ---------------------------------------------------------------------
    def set_obstacles(self, obstacles: Sequence[Obstacle]) -> None:
        """Replace the obstacle model (only bodies that changed are rebuilt)."""
        wanted = {o.id: o for o in obstacles}
        for oid in list(self._bodies):
            if self._obstacles.get(oid) != wanted.get(oid):
                p.removeBody(self._bodies.pop(oid), physicsClientId=self.client_id)
                del self._obstacles[oid]
        for oid, obstacle in wanted.items():
            if oid not in self._bodies:
                self._bodies[oid] = self._solid_body(obstacle, 0.0)
                self._obstacles[oid] = obstacle

    @property
    def obstacles(self) -> tuple[Obstacle, ...]:
        return tuple(self._obstacles.values())

    def _solid_body(self, o: Obstacle, shrink: float) -> int:
        c = self.client_id
        height = max(o.height - 2 * shrink, 0.004)
        if o.shape == "cylinder":
            shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=max(o.length / 2 - shrink, 0.002), height=height,
                                           physicsClientId=c)
        else:
            half = [max(o.length / 2 - shrink, 0.002), max(o.width / 2 - shrink, 0.002), height / 2]
            shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        orientation = p.getQuaternionFromEuler((0.0, 0.0, o.angle))
        return int(p.createMultiBody(0, shape, -1, [o.x, o.y, o.height / 2], orientation, physicsClientId=c))

    def hold(self, solid: Obstacle | None, joints: tuple[float, ...] | None = None, bottom: float = 0.0) -> None:
        """The arm, at `joints`, now holds `solid` rigidly, as it stands with its bottom
        `bottom` metres above the table; None lets go."""
        c = self.client_id
        if self._held is not None:
            p.removeBody(self._held, physicsClientId=c)
            self._held = None
            self._held_offset = None
        if solid is None or joints is None:
            return
        self._held = self._solid_body(solid, HELD_SHRINK)
        pos, quat = p.getBasePositionAndOrientation(self._held, physicsClientId=c)
        pos = (pos[0], pos[1], pos[2] + bottom)
        self.panda.set_joints(joints)
        tip_pos, tip_quat = self.panda.tip()
        inv_pos, inv_quat = p.invertTransform(tip_pos, tip_quat)
        self._held_offset = p.multiplyTransforms(inv_pos, inv_quat, pos, quat)

    # --- queries -----------------------------------------------------------------------
    def clearance(self, joints: tuple[float, ...], width: float, ignore: frozenset[str] = frozenset()) -> Clearance:
        """The smallest gap from the arm at `joints` with the gripper `width` open (and what
        it holds) to any obstacle not in `ignore`, capped at SENSE_RANGE."""
        c = self.client_id
        robot = self.panda.body_id
        self.panda.set_joints(joints, width)
        best = FREE
        for oid, body in self._bodies.items():
            if oid in ignore:
                continue
            for point in p.getClosestPoints(robot, body, SENSE_RANGE, physicsClientId=c):
                if point[8] < best.distance:
                    best = Clearance(point[8], oid, point[3])
        if TABLE_ID not in ignore:
            for link in TABLE_LINKS:
                for point in p.getClosestPoints(robot, self.table_id, SENSE_RANGE, linkIndexA=link, physicsClientId=c):
                    if point[8] < best.distance:
                        best = Clearance(point[8], TABLE_ID, link)
        if self._held is not None and self._held_offset is not None:
            tip_pos, tip_quat = self.panda.tip()
            pos, quat = p.multiplyTransforms(tip_pos, tip_quat, *self._held_offset)
            p.resetBasePositionAndOrientation(self._held, pos, quat, physicsClientId=c)
            # not against the table: setting down and lifting is where it meets the table
            for oid, body in ((o, b) for o, b in self._bodies.items() if o not in ignore):
                for point in p.getClosestPoints(self._held, body, SENSE_RANGE, physicsClientId=c):
                    if point[8] < best.distance:
                        best = Clearance(point[8], oid, -2)
        return best

    def arm_mask(self, joints: tuple[float, ...], width: float, camera: CameraSpec) -> np.ndarray:
        """Where the arm at `joints` covers the camera's image (HxW bool): the robot's own
        model drawn from the camera's place, so a glance can leave those pixels unjudged."""
        self.panda.set_joints(joints, width)
        _w, _h, _rgb, _depth, seg = p.getCameraImage(
            camera.width, camera.height, viewMatrix=camera.view_matrix, projectionMatrix=camera.projection_matrix,
            renderer=p.ER_TINY_RENDERER, physicsClientId=self.client_id)
        ids = np.asarray(seg, dtype=np.int64).reshape(camera.height, camera.width)
        mask: np.ndarray = (ids >= 0) & ((ids & ((1 << 24) - 1)) == self.panda.body_id)
        return mask

    def close(self) -> None:
        if not self._closed:
            p.disconnect(physicsClientId=self.client_id)
            self._closed = True
