"""Every physical constant of the simulated body, with its unit, in one place.

The paper's inches are converted here once; everything else in `actuation/` is SI
(metres, radians, seconds, newtons, kilograms).
"""

from __future__ import annotations

import math

INCH = 0.0254  # metres

# The paper's manipulation geometry (section 2.5).
VIA_DISTANCE = 3.5 * INCH  # via point in front of the base point, along the approach
GRASP_HEIGHT = 1.5 * INCH  # fixed grasp height above the table surface
EXTEND_STEP = 3.0 * INCH  # one ExtendHand(1.0) along the hand's direction
POINT_CLEARANCE = 0.08  # Point hovers this far above the object's top

# Physics and control.
PHYSICS_HZ = 240.0
PHYSICS_DT = 1.0 / PHYSICS_HZ  # seconds per physics step
STEPS_PER_TICK = 4  # physics steps per control tick (60 Hz control)
TICK_DT = PHYSICS_DT * STEPS_PER_TICK
GRAVITY = 9.81  # m/s^2
SOLVER_ITERATIONS = 50  # constraint solver iterations per physics step

# The table: its top surface is the plane z = 0 of the table frame.
TABLE_SIZE = (1.00, 0.80)  # metres along x (user's right) and y (towards the robot)
TABLE_THICKNESS = 0.04
TABLE_COLOR = (0.80, 0.62, 0.40)  # tan, a light wood: not white, gray or green
FLOOR_COLOR = (0.22, 0.20, 0.24)  # a dark floor around the table (never white)
FLOOR_DEPTH = 0.75  # metres below the table top
REACH_RADIUS = 0.25  # every point this close to the table centre is reachable

# The Franka Panda, at the far edge of the table, facing the user.
ROBOT_BASE = (0.0, 0.60, 0.0)  # metres, table frame
ROBOT_MIN_REACH = 0.22  # metres from the base axis, for the grasp point
ROBOT_MAX_REACH = 0.86
MAX_APPROACH_OFF_RADIAL = math.radians(60.0)  # approach angle vs base-to-object ray
GRIPPER_MAX_OPENING = 0.08  # metres, both fingers fully open
GRIPPER_MARGIN = 0.012  # a grasped object must be this much narrower than the opening
GRASPABLE_MAX_WIDTH = GRIPPER_MAX_OPENING - GRIPPER_MARGIN
GRASPABLE_MAX_HEIGHT = 0.20  # metres; taller objects topple when lifted from the side
ARM_JOINT_FORCE = 240.0  # newtons (metres) per joint motor
FINGER_FORCE_LIMIT = 40.0  # newtons per finger motor
HAND_SPEED = 0.25  # m/s, the bound on straight-line hand moves
ROTATION_SPEED = 1.5  # rad/s, the bound on reorienting the hand while moving
ARRIVAL_TOLERANCE = 0.006  # metres: a move is done when the hand is this close
ARRIVAL_LOOSE_TOLERANCE = 0.015  # metres: accepted once the move has had its time
ARRIVAL_TIMEOUT = 1.0  # seconds past the planned duration before a move gives up
HOME_JOINTS = (0.0, -1.6, 0.0, -2.9, 0.0, 1.6, 0.785)  # rest pose, folded up above the base

# CloseHand (section 2.5): close slowly until the force passes a threshold, then widen.
CLOSE_SPEED = 0.04  # m/s of gripper width while closing
WIDEN_SPEED = 0.004  # m/s of gripper width while widening
CONTACT_FORCE = 6.0  # newtons per finger: contact detected
RELAX_FORCE = 4.5  # newtons: widening stops when the force drops below this
HOLD_FORCE = 15.0  # newtons per finger while holding
OPEN_SPEED = 0.10  # m/s of gripper width while opening
# Where ExtendHand first reaches to when the arm is folded at rest: over the table's far
# half, hand level and pointing at the user, so "extend your hand" reaches out to them.
READY_POSE = (0.0, 0.15, 0.15)  # metres, table frame; the hand points along -y
AT_REST_RADIUS = 0.25  # metres from the base axis: a hand this close (and high) is folded at rest
CARRY_HEIGHT = 0.17  # metres: the hand's height when carrying an object over others
LIFT_HEIGHT = 0.08  # metres that TableLift raises an object

# Objects and their surfaces.
OBJECT_FRICTION = 1.0
OBJECT_SPINNING_FRICTION = 0.003
OBJECT_ROLLING_FRICTION = 0.0005
FINGER_FRICTION = 1.2
SPHERE_ROLLING_FRICTION = 0.2  # a head of lettuce sits where it is put
DEFAULT_MASS = 0.1  # kilograms
CAP_DIAMETER_FRACTION = 0.6
CAP_HEIGHT_FRACTION = 0.2

# The overhead camera (Fig. 4 style): nearly straight down, the user at the image bottom.
IMAGE_WIDTH = 640
IMAGE_HEIGHT = 480
CAMERA_EYE = (0.0, -0.06, 1.05)  # metres above the table, slightly towards the user
CAMERA_TARGET = (0.0, 0.0, 0.0)
CAMERA_UP = (0.0, 1.0, 0.0)  # image up is away from the user
CAMERA_FOV_DEG = 45.0  # vertical field of view
CAMERA_NEAR = 0.05
CAMERA_FAR = 3.0

# The simulated user's hand and the transfer zone on the user's side.
HAND_SIZE = (0.22, 0.08, 0.035)  # metres: length along its pointing direction, width, thickness
HAND_COLOR = (0.93, 0.72, 0.58)  # skin
HAND_ENTRY = (-0.80, -0.65)  # just off the lower-left corner of the image
HAND_PARK = (-2.0, -2.0, 0.10)  # far out of view while the user is not reaching
HAND_MIN_Z = 0.03  # metres: lowest the hand ever is (above the table top)
HAND_SPEED_USER = 0.30  # m/s
HAND_HOVER = 0.03  # metres the hand stays above whatever is below it
HAND_GRIP_FORCE = 4.0  # newtons: the user holds an object gently (the robot's fingers can centre it)
HAND_PAUSE = 1.0  # seconds the hand rests at its target
POINT_STANDOFF = 0.035  # metres between the fingertip and the pointed object's centre
TRANSFER_ZONE = (-0.16, -0.14)  # table point, lower-left quarter of the image
TRANSFER_ZONE_RADIUS = 0.06
TRANSFER_AWAY = (-0.40, -0.30)  # where the user takes the object to

# Routine geometry and timing.
TRANSIT_RISE = 0.06  # metres above the via point where transit (joint-space) moves end
APPROACH_PITCH = 0.0  # the hand points along the table surface (section 2.5)
POINT_PITCH = 1.0  # radians below level: hovering over an object, the fingers point down at it
APPROACH_SPEED = 0.08  # m/s for the last segment to a grasp, lifting and setting down
HOLD_SQUEEZE = 0.005  # metres the gripper is commanded inside the contact width while holding (pressing 8 N or more)
GRASP_CHECK_WIDTH = 0.005  # metres: a closed gripper narrower than this holds nothing
GRAB_HOLD_TIME = 0.5  # seconds GrabCycle holds the object up before setting it back
DEPOSIT_CLEARANCE = 0.004  # metres above the grasp height when setting an object down
USER_WAIT_TIMEOUT = 30.0  # seconds HandOff waits for the user's hand
ROUTINE_TIMEOUT = 60.0  # seconds of simulated time any one routine may take
GRIPPER_TIMEOUT = 3.0  # seconds for the gripper to open or close
