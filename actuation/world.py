"""The pybullet tabletop world: table, Panda arm, scene objects, camera, user hand.

The world owns its own physics client (DIRECT unless a GUI is asked for and a display
exists) and answers ground-truth questions about the objects for tests and records.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import pybullet as p
import pybullet_data

from .arm import Arm
from .camera import CameraFrame, CameraSpec
from .constants import (
    CAP_DIAMETER_FRACTION,
    CAP_HEIGHT_FRACTION,
    FINGER_FRICTION,
    GRAVITY,
    OBJECT_FRICTION,
    OBJECT_ROLLING_FRICTION,
    OBJECT_SPINNING_FRICTION,
    SPHERE_ROLLING_FRICTION,
    PHYSICS_DT,
    SOLVER_ITERATIONS,
    ROBOT_BASE,
    TABLE_COLOR,
    FLOOR_COLOR,
    FLOOR_DEPTH,
    TABLE_SIZE,
    TABLE_THICKNESS,
)
from .hand import UserHand
from .scene import Scene, SceneObjectSpec


@dataclass(frozen=True)
class ObjectPose:
    """Where one scene object is now: centre of its base on the table, and yaw."""

    x: float
    y: float
    z: float
    yaw: float
    bottom: float  # height of its lowest point above the table, metres


class WorldError(ValueError):
    """A request about an object that is not in the world, or would collide."""


def _shape_geometry(client: int, spec: SceneObjectSpec, body_height: float) -> tuple[int, int]:
    rgba = [*spec.color, 1.0]
    if spec.shape == "box":
        half = [spec.size[0] / 2, spec.size[1] / 2, body_height / 2]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=client)
    elif spec.shape == "cylinder":
        radius = spec.size[0] / 2
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=body_height, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=body_height, rgbaColor=rgba, physicsClientId=client)
    else:
        radius = spec.size[0] / 2
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=radius, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=radius, rgbaColor=rgba, physicsClientId=client)
    return col, vis


def _body_height(spec: SceneObjectSpec) -> float:
    """The height of the main body; a cap takes the top part of the stated height."""
    return spec.size[2] * (1.0 - CAP_HEIGHT_FRACTION) if spec.cap is not None and spec.shape != "sphere" else spec.size[2]


def create_object_body(client: int, spec: SceneObjectSpec) -> int:
    """A scene object as a pybullet body (with a cap link if it has one)."""
    body_height = _body_height(spec)
    col, vis = _shape_geometry(client, spec, body_height)
    orientation = p.getQuaternionFromEuler((0.0, 0.0, spec.yaw))
    base_z = body_height / 2 if spec.shape != "sphere" else spec.size[2] / 2
    link_args: dict[str, list[object]] = {}
    if spec.cap is not None and spec.shape != "sphere":
        cap_height = spec.size[2] * CAP_HEIGHT_FRACTION
        cap_radius = CAP_DIAMETER_FRACTION * min(spec.size[0], spec.size[1]) / 2
        cap_col = p.createCollisionShape(p.GEOM_CYLINDER, radius=cap_radius, height=cap_height, physicsClientId=client)
        cap_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=cap_radius, length=cap_height, rgbaColor=[*spec.cap, 1.0], physicsClientId=client)
        link_args = dict(
            linkMasses=[spec.mass * 0.1],
            linkCollisionShapeIndices=[cap_col],
            linkVisualShapeIndices=[cap_vis],
            linkPositions=[[0.0, 0.0, body_height / 2 + cap_height / 2]],
            linkOrientations=[[0.0, 0.0, 0.0, 1.0]],
            linkInertialFramePositions=[[0.0, 0.0, 0.0]],
            linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]],
            linkParentIndices=[0],
            linkJointTypes=[p.JOINT_FIXED],
            linkJointAxis=[[0.0, 0.0, 1.0]],
        )
    body: int = p.createMultiBody(
        baseMass=spec.mass,
        baseCollisionShapeIndex=col,
        baseVisualShapeIndex=vis,
        basePosition=[spec.at[0], spec.at[1], base_z + 0.0005],
        baseOrientation=orientation,
        physicsClientId=client,
        **link_args,
    )
    for link in range(-1, p.getNumJoints(body, physicsClientId=client)):
        p.changeDynamics(
            body,
            link,
            lateralFriction=OBJECT_FRICTION,
            spinningFriction=OBJECT_SPINNING_FRICTION,
            rollingFriction=SPHERE_ROLLING_FRICTION if spec.shape == "sphere" else OBJECT_ROLLING_FRICTION,
            physicsClientId=client,
        )
    return body


def gui_available() -> bool:
    """True when a display exists for pybullet's GUI."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class World:
    """One simulated tabletop: its own pybullet client, bodies, arm, camera and user hand."""

    def __init__(self, scene: Scene, gui: bool = False, camera: CameraSpec | None = None) -> None:
        self.gui = bool(gui and gui_available())
        self.client_id: int = p.connect(p.GUI if self.gui else p.DIRECT)
        self.scene = scene
        self.camera = camera or CameraSpec()
        self._steps = 0
        self._closed = False
        c = self.client_id
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=c)
        p.setGravity(0, 0, -GRAVITY, physicsClientId=c)
        p.setTimeStep(PHYSICS_DT, physicsClientId=c)
        p.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS, physicsClientId=c)
        half = [TABLE_SIZE[0] / 2, TABLE_SIZE[1] / 2, TABLE_THICKNESS / 2]
        table_col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        table_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*TABLE_COLOR, 1.0], physicsClientId=c)
        self.table_id = p.createMultiBody(0, table_col, table_vis, [0, 0, -TABLE_THICKNESS / 2], physicsClientId=c)
        p.changeDynamics(self.table_id, -1, lateralFriction=OBJECT_FRICTION, physicsClientId=c)
        floor_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[3.0, 3.0, 0.01], rgbaColor=[*FLOOR_COLOR, 1.0], physicsClientId=c)
        self.floor_id = p.createMultiBody(0, -1, floor_vis, [0, 0, -FLOOR_DEPTH], physicsClientId=c)
        robot = p.loadURDF(
            "franka_panda/panda.urdf",
            ROBOT_BASE,
            p.getQuaternionFromEuler((0.0, 0.0, -math.pi / 2)),
            useFixedBase=True,
            flags=p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT,
            physicsClientId=c,
        )
        # The Panda's wrist is far thicker than the paper's arm: so that the hand can keep
        # the paper's 1.5 inch grasp height, only the fingers collide with the table top.
        for link in range(-1, 9):
            p.setCollisionFilterPair(robot, self.table_id, link, -1, 0, physicsClientId=c)
        for finger in (9, 10):
            p.changeDynamics(robot, finger, lateralFriction=FINGER_FRICTION, spinningFriction=0.01, physicsClientId=c)
        self.ik_client_id: int = p.connect(p.DIRECT)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.ik_client_id)
        shadow = p.loadURDF(
            "franka_panda/panda.urdf",
            ROBOT_BASE,
            p.getQuaternionFromEuler((0.0, 0.0, -math.pi / 2)),
            useFixedBase=True,
            physicsClientId=self.ik_client_id,
        )
        self.arm = Arm(client_id=c, robot_id=robot, shadow=(self.ik_client_id, shadow), step=self.step, sim_time=self.sim_time)
        self._bodies: dict[str, int] = {}
        self._specs: dict[str, SceneObjectSpec] = {}
        for spec in scene.objects:
            self.add_object(spec)
        self.hand = UserHand(self)
        self.arm.expected_touches.add(self.hand.body_id)
        self.arm.set_click_source(self.hand.consume_zone_arrival)
        self.step(24)  # let objects settle

    # --- time -------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance the physics n steps of 1/240 s, moving the simulated user's hand too."""
        for _ in range(n):
            self.hand.update(PHYSICS_DT)
            p.stepSimulation(physicsClientId=self.client_id)
            self._steps += 1

    def sim_time(self) -> float:
        """Seconds of simulated time since the world was made."""
        return self._steps * PHYSICS_DT

    # --- camera -----------------------------------------------------------------------
    def render(self) -> CameraFrame:
        """One overhead camera frame (640x480 RGB and depth in metres)."""
        return self.camera.render(self.client_id, self.sim_time())

    # --- objects ----------------------------------------------------------------------
    @property
    def object_ids(self) -> tuple[str, ...]:
        return tuple(self._bodies)

    def spec(self, object_id: str) -> SceneObjectSpec:
        self._require(object_id)
        return self._specs[object_id]

    def body_id(self, object_id: str) -> int:
        self._require(object_id)
        return self._bodies[object_id]

    def _require(self, object_id: str) -> None:
        if object_id not in self._bodies:
            known = ", ".join(self._bodies) or "none"
            raise WorldError(f"no object {object_id!r} on the table (objects: {known})")

    def add_object(self, spec: SceneObjectSpec) -> None:
        """Put a new object on the table; its id must be new."""
        if spec.id in self._bodies:
            raise WorldError(f"an object {spec.id!r} is already on the table")
        self._bodies[spec.id] = create_object_body(self.client_id, spec)
        self._specs[spec.id] = spec

    def remove_object(self, object_id: str) -> None:
        """Take an object off the table."""
        self._require(object_id)
        self.hand.forget(self._bodies[object_id])
        p.removeBody(self._bodies.pop(object_id), physicsClientId=self.client_id)
        del self._specs[object_id]

    def move_object(self, object_id: str, x: float, y: float, yaw: float | None = None) -> None:
        """Set an object upright at table point (x, y), keeping its yaw unless given."""
        self._require(object_id)
        if not (math.isfinite(x) and math.isfinite(y)) or abs(x) > TABLE_SIZE[0] / 2 or abs(y) > TABLE_SIZE[1] / 2:
            raise WorldError(f"({x}, {y}) is not on the table (|x| <= {TABLE_SIZE[0] / 2}, |y| <= {TABLE_SIZE[1] / 2})")
        spec = self._specs[object_id]
        body = self._bodies[object_id]
        new_yaw = self.pose(object_id).yaw if yaw is None else yaw
        z = (_body_height(spec) if spec.shape != "sphere" else spec.size[2]) / 2 + 0.0005
        p.resetBasePositionAndOrientation(body, [x, y, z], p.getQuaternionFromEuler((0, 0, new_yaw)), physicsClientId=self.client_id)
        p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client_id)
        self._specs[object_id] = SceneObjectSpec(spec.id, spec.shape, spec.size, spec.color, (x, y), spec.cap, new_yaw, spec.mass)

    # --- ground truth -----------------------------------------------------------------
    def pose(self, object_id: str) -> ObjectPose:
        """Where one object is now (from the physics)."""
        body = self.body_id(object_id)
        spec = self._specs[object_id]
        (x, y, z), quat = p.getBasePositionAndOrientation(body, physicsClientId=self.client_id)
        aabb_min, _ = p.getAABB(body, -1, physicsClientId=self.client_id)
        yaw = p.getEulerFromQuaternion(quat)[2]
        half = (_body_height(spec) if spec.shape != "sphere" else spec.size[2]) / 2
        return ObjectPose(x=x, y=y, z=z - half, yaw=yaw, bottom=max(0.0, aabb_min[2]))

    def positions(self) -> dict[str, tuple[float, float, float]]:
        """Every object's base centre (x, y on the table, z of its base), metres."""
        result = {}
        for object_id in self._bodies:
            pose = self.pose(object_id)
            result[object_id] = (pose.x, pose.y, pose.z)
        return result

    def object_at(self, x: float, y: float) -> str | None:
        """The object whose footprint covers table point (x, y), if any."""
        best: tuple[float, str] | None = None
        for object_id, spec in self._specs.items():
            pose = self.pose(object_id)
            dx, dy = x - pose.x, y - pose.y
            c, s = math.cos(-pose.yaw), math.sin(-pose.yaw)
            lx, ly = c * dx - s * dy, s * dx + c * dy
            if spec.shape == "box":
                inside = abs(lx) <= spec.size[0] / 2 and abs(ly) <= spec.size[1] / 2
            else:
                inside = math.hypot(lx, ly) <= spec.size[0] / 2
            if inside:
                distance = math.hypot(dx, dy)
                if best is None or distance < best[0]:
                    best = (distance, object_id)
        return best[1] if best else None

    def _contacts(self, object_id: str, link: int) -> bool:
        return bool(p.getContactPoints(self.arm.robot_id, self._bodies[object_id], linkIndexA=link, physicsClientId=self.client_id))

    def object_in_gripper(self) -> str | None:
        """The object both fingers are touching, if any."""
        for object_id in self._bodies:
            if self._contacts(object_id, 9) and self._contacts(object_id, 10):
                return object_id
        return None

    def object_touched_by_hand(self) -> str | None:
        """The object the robot's hand or fingers touch now (within 2 mm), if any."""
        for object_id, body in self._bodies.items():
            for link in (7, 8, 9, 10, 11):
                if p.getClosestPoints(self.arm.robot_id, body, 0.002, linkIndexA=link, physicsClientId=self.client_id):
                    return object_id
        return None

    def lifted(self, object_id: str, height: float = 0.05) -> bool:
        """True when the object's lowest point is at least `height` above the table."""
        return self.pose(object_id).bottom >= height

    def upright(self, object_id: str, tolerance: float = 0.2) -> bool:
        """True when the object stands within `tolerance` radians of upright."""
        _pos, quat = p.getBasePositionAndOrientation(self.body_id(object_id), physicsClientId=self.client_id)
        roll, pitch, _yaw = p.getEulerFromQuaternion(quat)
        return bool(abs(roll) <= tolerance and abs(pitch) <= tolerance)

    def close(self) -> None:
        """Disconnect the physics client (safe to call twice)."""
        if not self._closed:
            p.disconnect(physicsClientId=self.client_id)
            p.disconnect(physicsClientId=self.ik_client_id)
            self._closed = True

    def __enter__(self) -> World:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()
