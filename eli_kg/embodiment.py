"""The simulated robot as the agent uses it: camera -> perception, routines -> arm, truth.

Joins actuation (the pybullet world, arm and user hand) with perception (objects and
gestures from the camera image). The robot only ever knows what perception tells it;
`truth` in each action record is read from the physics, for tests and turn records.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import cv2
import numpy as np
from rdflib import URIRef

from actuation.body import ArmLimits, Grasp, MoveStatus, Target
from actuation.constants import APPROACH_SPEED, GRASP_CHECK_WIDTH, GRASP_HEIGHT, PHYSICS_DT
from actuation.hand import TRANSFER
from actuation.obstacles import Obstacle
from actuation.planner import planner_for
from actuation.pose import angle_difference, wrap_angle
from actuation.routines import GRIP_LOST_FORCE, ROUTINES, RoutineOutcome, RoutineResult, Surroundings, run_routine
from actuation.scene import Scene
from actuation.camera import CameraFrame
from actuation.world import World
from eli_kg.reasoning.facts import RuleLimits
from eli_kg.scene_bridge import OBSTACLE_PREFIX
from eli_kg.zone_wait import ZoneWait, solid_pixels
from perception.calibration import Homography
from perception.changes import found_again, scene_changes
from perception.config import PerceptionConfig
from perception.gesture import GestureTracker, find_motion, motion_mask
from perception.pipeline import perceive
from perception.table_depth import fit_table_plane
from perception.types import BBox, Click, DepthTableModel, DetectedObject, Percept

ROUND_ELONGATION = 1.3  # below this length-to-width ratio a blob counts as round
BOX_FILL = 0.88  # a blob filling this much of its enclosing rectangle is a box (a disc fills pi/4)
FRAME_PERIOD = 0.1  # simulated seconds between camera frames while watching a gesture
POINT_TIMEOUT = 12.0  # simulated seconds the hand may take to point and leave
PARK_RISE = 0.25  # metres: how high the hand rises before going home when the direct way looks blocked
DISTURBED_DISTANCE = 0.01  # metres another object may move before it counts as disturbed
ZONE_CLICK_GROWTH = 1.2  # the zone as seen for clicks: a little wider than where objects are offered
SETS_BACK = ("GrabCycle", "HandOff")  # routines that end with the object set back where it stood
PUT_BACK_AFTER = ("no_hand",)  # failures after which the object was set back all the same (HandOff)
PUT_BACK_WITHIN = 0.02  # metres: set back farther than this from its place, it is taken back again
HIGHEST_OFFER = 0.30  # metres: the hand-off's offer is held at most this high (above tall neighbours)
POINT_RAY = 0.30  # metres along the hand's direction searched for what it points at
# The object in the hand or taken from its place is drawn this much wider and taller than
# it was perceived (it hangs a little off centre or tilted in the fingers).
OWN_SOLID_SLACK = 0.015
# A footprint reaching this far into the transfer zone makes a look's view of it no view of
# the empty zone (a hand held there is seen as a large solid reaching well in); objects
# standing at its edge are part of the still scene and may be in the view.
ZONE_EDGE = 0.02
STILL_VIEW_TIMEOUT = 5.0  # simulated seconds a glance waits for the view to hold still (a person's hand leaving)


def keep_hold() -> bool:
    """The release gate's answer when nobody approved a release: keep the object."""
    return False


def target_from_detection(d: DetectedObject, limits: ArmLimits = ArmLimits()) -> Target | None:
    """What the arm needs of an object, from what perception saw (never ground truth).

    A box is approached square on to the face nearest the arm's ray; an elongated blob
    along its axis, whichever way points away from the arm's base; round objects radially,
    straight out from the arm's base.
    """
    if d.table_xy is None:
        return None
    # the footprint's centre from depth, where known: the base point is a guess from the outline
    x, y = d.solid.centre if d.solid is not None else d.table_xy
    radial = limits.radial_angle(x, y)
    approach = radial
    boxy = d.features.fill >= BOX_FILL  # fills its enclosing rectangle: a box seen from above
    if boxy and d.face_angle is not None:
        # square on to the face nearest the arm's ray, so the fingers close across two faces
        approach = min((d.face_angle + k * math.pi / 2 for k in range(4)), key=lambda a: abs(angle_difference(a, radial)))
    elif d.approach_angle is not None and d.features.elongation >= ROUND_ELONGATION:
        best = min((d.approach_angle, d.approach_angle + math.pi), key=lambda a: abs(angle_difference(a, radial)))
        if abs(angle_difference(best, radial)) <= limits.max_approach_off_radial:
            approach = best
    return Target(x=x, y=y, approach_angle=wrap_angle(approach), width=d.width_m or 0.0, height=d.height_m,
                  shape=obstacle_of(d))


def obstacle_id(d: DetectedObject) -> str:
    """The id an object carries in the arm's obstacle model (`SceneSnapshot.object_seen_as`)."""
    return f"{OBSTACLE_PREFIX}{d.index}"


def obstacle_of(d: DetectedObject) -> Obstacle | None:
    """One perceived object as an obstacle (its solid from depth), or None without depth."""
    s = d.solid
    if s is None:
        return None
    return Obstacle(obstacle_id(d), s.shape, s.centre[0], s.centre[1], s.length, s.width, s.angle, s.height,
                    s.top_width, s.shoulder)


def obstacles_of(percept: Percept) -> tuple[Obstacle, ...]:
    """Every perceived object with a solid, as the planner's obstacles."""
    return tuple(o for o in (obstacle_of(d) for d in percept.objects) if o is not None)


@dataclass(frozen=True)
class ActionRecord:
    """One routine the arm ran; `truth` is the scene-file id the physics says it dealt with."""

    routine: str
    target: str | None  # the robot's belief: its scene-object IRI, or None
    truth: str | None  # ground truth from the simulator, never from the robot's belief
    status: str = "done"  # done | refused | stopped | failed
    numbers: tuple[float, ...] = ()
    reason: str | None = None  # why it was refused or failed (a routine's reason code)
    disturbed: tuple[str, ...] = ()  # scene-file ids of other objects moved > 1 cm or toppled (physics)
    blocking: str | None = None  # refused "blocked": the perceived object in the way (an obstacle id, or "table")
    bumped: tuple[str, ...] = ()  # perceived objects the arm touched or that moved (obstacle ids; the robot's own view)
    whereabouts: Whereabouts | None = None  # "dropped": where the robot then sees the object (perception)


@dataclass(frozen=True)
class Whereabouts:
    """Where a dropped object is, as the robot sees it after parking the arm: `kind` is
    "in_place" (standing where it stood), "put_back" (it stood elsewhere, and the robot
    took it back to its place), "moved" (standing elsewhere, `distance` metres from its
    place: taking it back failed), "toppled" (lying on the table) or "unseen" (not on the
    table in view)."""

    kind: str
    distance: float = 0.0


@dataclass
class TruthProbe:
    """What the physics says the arm dealt with during one routine."""

    grasped: str | None = None
    touched: str | None = None


@dataclass
class SimRobot:
    """One simulated tabletop robot: a World, a homography, a gesture tracker."""

    world: World
    homography: Homography
    config: PerceptionConfig = field(default_factory=PerceptionConfig)
    needs_look: bool = True
    # Called on every control tick of a routine: `eli bench arm` times planning up to the
    # first one (everything a turn does before the arm moves).
    on_tick: Callable[[], None] | None = None

    def __post_init__(self) -> None:
        zone = self._zone_box()
        self.config = replace(self.config, transfer_zone=zone, focal_px=self.world.camera.focal_px)
        self._arm_body = self.world.arm.body()
        self.limits = RuleLimits.of(self._arm_body.limits)
        self._probe = TruthProbe()
        self._planner = planner_for(self.world.arm)
        self._percept: Percept | None = None
        self._held: Obstacle | None = None  # what the hand holds, as perceived before it was taken
        self._held_grasp_z = GRASP_HEIGHT
        self._held_grasp: Grasp | None = None  # how the held object was taken, to set it down the same way
        self._attending: str | None = None  # the object the hand was last sent to
        self._reported: set[str] = set()  # disturbed objects already reported since the last look
        # Hand-off waits watch the camera for a click in the transfer zone (Fig. 8), never
        # the simulator's own knowledge of its simulated hand: against the empty zone as
        # last seen (a look with nothing in the zone), its own arm and object left out.
        self._zone_reference: np.ndarray | None = None
        self._table_plane: DepthTableModel | None = None  # the table's depth plane, from the last look (arm parked)
        self._handing: Target | None = None  # the object the running routine takes, as perceived
        self._arm_pixels: tuple[tuple[float, ...], np.ndarray] | None = None  # the arm's mask at some joints
        self.zone_wait = ZoneWait(lambda: _rgb8(self.world.render().rgb), self.world.sim_time, self.config,
                                  reference=self._zone_reference_now, own_pixels=self._own_pixels,
                                  offering=self._offering)
        self._body = replace(self._arm_body, tick=self._tick, wait_user_click_in_zone=self.zone_wait)

    # -- seeing ------------------------------------------------------------------
    def look(self) -> Percept | None:
        """A fresh percept if anything may have moved since the last look, else None."""
        if not self.needs_look:
            return None
        self._park()
        frame = self.world.render()
        self.needs_look = False
        # one fit of the table's plane per look, for perception and for the glances after it
        self._table_plane = fit_table_plane(frame.depth, self.config)
        self._percept = perceive(_rgb8(frame.rgb), self.homography.array, frame.depth, self.config,
                                 table_plane=self._table_plane)
        self._reported = set()
        # the view of the zone to compare a hand-off's frames with: only from a look that shows
        # the zone empty (a hand held there now would otherwise never be seen to be there)
        self._zone_reference = _rgb8(frame.rgb).copy() if _zone_empty(self._percept) else None
        return self._percept

    def user_points_at(self, object_id: str) -> Click | None:
        """The simulated user points at an object; perception turns the motion into a click
        (which object it chose is the scene's: `SceneSnapshot.object_clicked`)."""
        self._park()
        tracker = GestureTracker(self.config)
        tracker.snapshot(_rgb8(self.world.render().rgb))
        self.world.hand.start_point(object_id)
        steps = max(1, round(FRAME_PERIOD / PHYSICS_DT))
        click: Click | None = None
        waited = 0.0
        while self.world.hand.busy and waited < POINT_TIMEOUT:
            self.world.step(steps)
            waited += steps * PHYSICS_DT
            seen = tracker.update(_rgb8(self.world.render().rgb))
            if seen is not None and click is None:
                click = seen
        return click

    # -- acting ------------------------------------------------------------------
    def run(self, routine: str, target: Target | None, numbers: tuple[float, ...],
            target_iri: URIRef | None = None, may_release: Callable[[], bool] = keep_hold) -> ActionRecord:
        """Run one routine; `may_release` is asked right before the hand lets go to the person."""
        self._probe = TruthProbe()
        self.zone_wait.reset()
        if routine == "TableDeposit" and target is not None and target.grasp is None and self._held is not None:
            target = replace(target, grasp=self._held_grasp)  # set down elsewhere as it was taken
        before = self._physical_state()
        releases = ROUTINES[routine].releases_to_person if routine in ROUTINES else False
        if releases:
            self.world.hand.start_fetch()
        self._handing, self._planner.chosen = target, None
        result = run_routine(routine, replace(self._body, may_release=may_release), target, numbers,
                             surroundings=self._surroundings())
        if releases:
            self.world.hand.stop_waiting()  # the robot gave up before offering: the user stops waiting
        self._remember(routine, result)
        bumped = list(result.bumped)
        if result.outcome is not RoutineOutcome.REFUSED:
            self.needs_look = True
            bumped += [b for b in self._seen_disturbed(target) if b not in bumped]
        truth = self._truth(routine)
        whereabouts = self._dropped_where(result.planned or target) if result.reason == "dropped" else None
        status, reason = result.outcome.value, result.reason
        if routine in SETS_BACK and (result.ok or result.reason in PUT_BACK_AFTER):
            # set back where it stood? Seen, not assumed: a bottle held off centre was set
            # down 3 cm away after a hand-off, and the robot said only "Here you go"; one
            # put back after a hand that never came fell over, and it said "I put it back"
            where = self._dropped_where(result.planned or target, PUT_BACK_WITHIN)
            if where is not None and where.kind not in ("in_place", "put_back"):
                status, reason, whereabouts = RoutineOutcome.FAILED.value, "not_put_back", where
        return ActionRecord(routine=routine, target=str(target_iri) if target_iri else None,
                            truth=truth, status=status, numbers=tuple(numbers),
                            reason=reason, disturbed=self._disturbed(before, truth),
                            blocking=result.blocking, bumped=tuple(bumped), whereabouts=whereabouts)

    def _dropped_where(self, target: Target | None, within: float = 0.0) -> Whereabouts | None:
        """After a drop (or a set-back): park the arm out of the view and look where the
        object is (as it was last seen, matched in a fresh look); standing farther than
        `within` from its place, it is taken back there. None: it was never seen."""
        shape = target.shape if target is not None else None
        if self._percept is None or shape is None or not shape.id.startswith(OBSTACLE_PREFIX):
            return None
        index = int(shape.id.removeprefix(OBSTACLE_PREFIX))
        self._park()
        frame = self.world.render()
        after = perceive(_rgb8(frame.rgb), self.homography.array, frame.depth, self.config)
        change = found_again(index, self._percept, after)
        if change is None or (change.kind == "moved" and change.distance <= within):
            return Whereabouts("in_place")
        if change.kind == "moved" and change.seen_as is not None and self._put_back(after, index, change.seen_as):
            return Whereabouts("put_back", change.distance)
        kinds = {"moved": "moved", "toppled": "toppled", "gone": "unseen"}
        return Whereabouts(kinds[change.kind], change.distance)

    def _put_back(self, after: Percept, index: int, seen_as: int) -> bool:
        """A dropped object that stands elsewhere, taken back to where it stood (planned
        around what is seen now, like any move); True when it is back."""
        assert self._percept is not None
        place = next(d for d in self._percept.objects if d.index == index).solid
        where = target_from_detection(next(d for d in after.objects if d.index == seen_as))
        if place is None or where is None:
            return False
        self._percept, self._held, self._attending = after, None, None
        result = run_routine("TableMove", self._body, replace(where, place=place.centre), surroundings=self._surroundings())
        self.needs_look = True
        return result.ok

    def _zone_reference_now(self) -> np.ndarray | None:
        """The empty zone's view, when the robot can also draw the object it hands over
        (perceived with depth): else the zone wait snaps its background as it goes."""
        known = self._handing is not None and self._handing.shape is not None
        return self._zone_reference if known else None

    def _offering(self) -> bool:
        """The fingers, by their own feel, squeeze something: the object is held out."""
        return self._arm_body.gripper_width() > GRASP_CHECK_WIDTH and self._arm_body.finger_force() >= GRIP_LOST_FORCE

    def _own_pixels(self) -> np.ndarray:
        """Where the robot itself covers the camera's view now, from its own models: the
        arm at its joints, the object it holds (its perceived solid, where the fingers hold
        it) and the place that object was taken from."""
        joints, width = self.world.arm.joint_positions(), self._arm_body.gripper_width()
        key = tuple(round(j, 3) for j in (*joints, width))
        if self._arm_pixels is None or self._arm_pixels[0] != key:
            self._arm_pixels = (key, self._planner.checker.arm_mask(joints, width, self.world.camera))
        mask = self._arm_pixels[1].copy()
        solid = self._handing.shape if self._handing is not None else None
        if solid is None:
            return mask
        camera, size = self.world.camera, mask.shape
        radius = math.hypot(solid.length, solid.width) / 2 + OWN_SOLID_SLACK
        mask |= solid_pixels(camera.project, size, (solid.x, solid.y), radius, 0.0, solid.height + OWN_SOLID_SLACK)
        if self._offering():
            chosen = self._planner.chosen
            grasp_z = chosen.grasp.z if chosen is not None and chosen.grasp is not None else (
                self._held_grasp_z if self._held is not None else GRASP_HEIGHT)
            hand = self._arm_body.hand_pose()
            bottom = hand.z - grasp_z
            mask |= solid_pixels(camera.project, size, (hand.x, hand.y), radius, bottom - OWN_SOLID_SLACK,
                                 bottom + solid.height + OWN_SOLID_SLACK)
        return mask

    @property
    def holding(self) -> Obstacle | None:
        """What the hand holds now, as it was perceived before it was taken (None: nothing)."""
        return self._held

    def _seen_disturbed(self, target: Target | None) -> list[str]:
        """A glance after the action, the arm where it is: the perceived objects (obstacle
        ids) that moved, fell or vanished since the last look and were not reported yet.
        The arm's own pixels, drawn from the robot's model of itself, are left unjudged."""
        if self._percept is None:
            return []
        frame = self._still_view()
        arm = self._planner.checker.arm_mask(self.world.arm.joint_positions(), self._arm_body.gripper_width(),
                                             self.world.camera)
        arm = cv2.dilate(arm.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
        # the table has not moved: its depth plane as the last look found it, with the arm out of view
        glance = perceive(_rgb8(frame.rgb), self.homography.array, frame.depth, self.config, self._table_plane)
        ignore = {int(i.removeprefix(OBSTACLE_PREFIX)) for i in (target.shape.id if target and target.shape else None,
                                                                 self._attending) if i and i.startswith(OBSTACLE_PREFIX)}
        found = []
        for change in scene_changes(self._percept, glance, arm, ignore):
            oid = f"{OBSTACLE_PREFIX}{change.index}"
            if oid not in self._reported:
                self._reported.add(oid)
                found.append(oid)
        return found

    def _still_view(self) -> CameraFrame:
        """A frame once the view holds still (two frames in a row alike), the arm holding
        where it is: a person's hand on its way out of view after a hand-off hides and
        merges objects, which a glance would take for objects moved or gone."""
        frame = self.world.render()
        cfg, until = self.config, self.world.sim_time() + STILL_VIEW_TIMEOUT
        while self.world.sim_time() < until:
            next_frame = self.world.sim_time() + FRAME_PERIOD
            while self.world.sim_time() < next_frame:
                self._arm_body.tick()
            previous, frame = frame, self.world.render()
            if find_motion(motion_mask(_rgb8(frame.rgb), _rgb8(previous.rgb), cfg.motion_threshold),
                           cfg.motion_min_pixels) is None:
                break
        return frame

    def _surroundings(self) -> Surroundings:
        """The planner's view: the obstacles of the last look, what is held, what the hand is at."""
        obstacles = obstacles_of(self._percept) if self._percept is not None else ()
        return Surroundings(self._planner, obstacles, self._held, self._attending, self._held_grasp_z)

    def _remember(self, routine: str, result: RoutineResult) -> None:
        """Keep track of what the hand holds and which object it is at, for the next step."""
        planned = result.planned
        if planned is not None and planned.shape is not None:
            self._attending = planned.shape.id
        if routine == "TableLift" and result.ok and planned is not None:
            self._held = planned.shape
            self._held_grasp_z = planned.grasp.z if planned.grasp is not None else GRASP_HEIGHT
            self._held_grasp = planned.grasp
        elif routine in ("GrabCycle", "HandOff", "TableDeposit", "TableMove", "OpenHand"):
            self._held = None
        if self._arm_body.gripper_width() <= GRASP_CHECK_WIDTH:
            self._held = None  # closed on nothing

    def _physical_state(self) -> dict[str, tuple[float, float, bool]]:
        """Where every object is and whether it stands (physics: for the record's `disturbed`)."""
        return {oid: (*self.world.positions()[oid][:2], self.world.upright(oid)) for oid in self.world.object_ids}

    def _disturbed(self, before: dict[str, tuple[float, float, bool]], truth: str | None) -> tuple[str, ...]:
        after = self._physical_state()
        return tuple(oid for oid, (x, y, up) in before.items() if oid != truth and oid in after and
                     (math.hypot(after[oid][0] - x, after[oid][1] - y) > DISTURBED_DISTANCE or (up and not after[oid][2])))

    def _truth(self, routine: str) -> str | None:
        if self._probe.grasped is not None:
            return self._probe.grasped
        spec = ROUTINES.get(routine)
        if spec is not None and spec.points:  # aimed at, not touched: the truth is what it points at
            return self._pointed_object()
        return self._probe.touched

    def _pointed_object(self) -> str | None:
        """The object the hand points at: walk its direction until a footprint is hit."""
        pose = self._arm_body.hand_pose()
        dx, dy, _dz = pose.direction
        for i in range(0, 31):
            t = POINT_RAY * i / 30
            found = self.world.object_at(pose.x + dx * t, pose.y + dy * t)
            if found is not None:
                return found
        return None

    def _tick(self) -> None:
        if self.on_tick is not None:
            self.on_tick()
        self._arm_body.tick()
        held = self.world.object_in_gripper()
        if held is not None and self._probe.grasped is None:
            self._probe.grasped = held
        touched = self.world.object_touched_by_hand()
        if touched is not None and self._probe.touched is None:
            self._probe.touched = touched

    def _park(self) -> None:
        """Fold the arm out of the camera's way before looking (checked like any motion;
        should the way home look blocked, straight up first, then home)."""
        if run_routine("GoHome", self._arm_body, surroundings=self._surroundings()).outcome is RoutineOutcome.REFUSED:
            here = self._arm_body.hand_pose()
            up = replace(here, z=max(here.z, PARK_RISE))
            self._arm_body.move_hand_to(up, APPROACH_SPEED)
            while self._arm_body.move_status() is MoveStatus.MOVING:
                self._arm_body.tick()
            run_routine("GoHome", self._arm_body)

    def _zone_box(self) -> BBox:
        """The transfer zone as an image rectangle (x0, y0, x1, y1): where the zone is seen from
        the table up to the highest offer (the camera's own pose, known to the robot), since the
        hand comes to rest at the offered object, above the table."""
        reach = TRANSFER.radius * ZONE_CLICK_GROWTH
        corners = [self.world.camera.project((TRANSFER.x + sx * reach, TRANSFER.y + sy * reach, z))
                   for sx in (-1, 1) for sy in (-1, 1) for z in (0.0, HIGHEST_OFFER)]
        xs, ys = [c[0] for c in corners], [c[1] for c in corners]
        return BBox(math.floor(min(xs)), math.floor(min(ys)), math.ceil(max(xs)) + 1, math.ceil(max(ys)) + 1)

    # -- the user's side of the table --------------------------------------------
    def move_object(self, object_id: str, x: float, y: float, yaw: float | None) -> None:
        self.world.move_object(object_id, x, y, yaw)
        self.needs_look = True

    def remove_object(self, object_id: str) -> None:
        self.world.remove_object(object_id)
        self.needs_look = True

    def set_out(self, scene: Scene) -> None:
        """The user clears the table and sets out another scene's objects."""
        for object_id in list(self.world.object_ids):
            self.remove_object(object_id)
        for spec in scene.objects:
            self.world.add_object(spec)
        self.world.step(24)  # let them settle before anyone looks
        self.needs_look = True

    def close(self) -> None:
        self._planner.close()
        self.world.close()


def _zone_empty(percept: Percept) -> bool:
    """No perceived object stands in the transfer zone (its footprint, from depth where known)."""
    for d in percept.objects:
        if d.solid is not None:
            centre, reach = d.solid.centre, math.hypot(d.solid.length, d.solid.width) / 2
        elif d.table_xy is not None:
            centre, reach = d.table_xy, (d.width_m or 0.0) / 2
        else:
            return False  # somewhere it cannot place: it might be in the zone
        if math.hypot(centre[0] - TRANSFER.x, centre[1] - TRANSFER.y) < TRANSFER.radius + reach - ZONE_EDGE:
            return False
    return True


def _rgb8(rgb: np.ndarray) -> np.ndarray:
    """The camera's RGB as uint8 (the world may hand out floats in 0..1 or 0..255)."""
    if rgb.dtype == np.uint8:
        return rgb
    scale = 255.0 if float(np.nanmax(rgb)) <= 1.0 else 1.0
    rgb8: np.ndarray = np.clip(rgb * scale, 0, 255).astype(np.uint8)
    return rgb8
