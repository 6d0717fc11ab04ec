"""Randomized cluttered tables for `eli bench arm`, and the commands said about them.

Every object is within the arm's reach (its whole footprint within 0.25 m of the table
centre), has a body colour of its own among the 9 colour words (so "the red object"
means one thing), stands 2 cm or more from every other, and stays out of the transfer
zone. Shapes: boxes, cylinders and bottles (a cylinder with a cap in a colour no body
has), some of them tall.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from actuation.body import ArmLimits
from actuation.constants import GRASPABLE_MAX_HEIGHT, REACH_RADIUS
from actuation.hand import TRANSFER
from actuation.pose import angle_difference
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from eli_kg.paths import DATA_DIR

COMMANDS_FILE = DATA_DIR / "bench" / "arm_commands.toml"
MIN_GAP = 0.02  # metres between the footprints of any two objects
WIDTH_RANGE = (0.03, 0.06)  # metres across; all fit the gripper
HEIGHT_RANGE = {"box": (0.04, 0.12), "cylinder": (0.05, 0.12), "bottle": (0.08, 0.14)}
TALL_BOTTLE_RANGE = (0.15, GRASPABLE_MAX_HEIGHT - 0.01)  # tall, still graspable
TALL_BOTTLE_SHARE = 0.4
MASS_RANGE = (0.05, 0.15)  # kilograms
PLACEMENT_TRIES = 200  # places tried per object before the whole table is drawn again
# The corridor the paper's level grasp sweeps (the first `eli bench arm`'s scenes kept it clear):
HAND_HALF_WIDTH = 0.11  # metres: the Panda hand's half width across its approach, plus margin
ARM_SWEEP_SPREAD = 0.5  # the corridor widens by this many metres per metre back towards the base


@dataclass(frozen=True)
class CommandKind:
    """One kind of command: the utterance template and the command category it must parse to."""

    name: str
    say: str
    command: str

    def utterance(self, color: str) -> str:
        return self.say.format(color=color)


@dataclass(frozen=True)
class ClutterCommand:
    """One command of the benchmark: the table, the object meant, and what is said."""

    scene: Scene
    kind: CommandKind
    target_id: str
    color: str

    @property
    def utterance(self) -> str:
        return self.kind.utterance(self.color)


class CommandFileError(ValueError):
    """A malformed commands file; the message names the file and the entry."""


def load_kinds(path: Path = COMMANDS_FILE) -> dict[str, CommandKind]:
    """The command kinds of the benchmark, by name."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as err:
        raise CommandFileError(f"{path}: {err}") from err
    kinds: dict[str, CommandKind] = {}
    for name, entry in data.get("kind", {}).items():
        if not isinstance(entry, dict) or not isinstance(entry.get("say"), str) or "{color}" not in entry["say"] \
                or not isinstance(entry.get("command"), str):
            raise CommandFileError(f"{path}: [kind.{name}] needs say = \"... {{color}} ...\" and command = \"...\"")
        kinds[name] = CommandKind(name, entry["say"], entry["command"])
    return kinds


def footprint_radius(spec: SceneObjectSpec) -> float:
    """Radius of a circle around the object's footprint (a box's half diagonal)."""
    if spec.shape == "box":
        return math.hypot(spec.size[0], spec.size[1]) / 2
    return spec.size[0] / 2


def _shape_and_size(rng: np.random.Generator) -> tuple[str, tuple[float, float, float], bool]:
    kind = str(rng.choice(["box", "cylinder", "bottle"]))
    width = float(rng.uniform(*WIDTH_RANGE))
    low, high = HEIGHT_RANGE[kind]
    if kind == "bottle" and rng.uniform() < TALL_BOTTLE_SHARE:
        low, high = TALL_BOTTLE_RANGE
    height = float(rng.uniform(low, high))
    if kind == "box":
        return "box", (width, float(rng.uniform(*WIDTH_RANGE)), height), False
    return "cylinder", (width, width, height), kind == "bottle"


def _place(rng: np.random.Generator, radius: float, placed: list[SceneObjectSpec]) -> tuple[float, float] | None:
    """A table point for a footprint of `radius`: within reach, clear of the others and the zone."""
    for _ in range(PLACEMENT_TRIES):
        r = (REACH_RADIUS - radius) * math.sqrt(float(rng.uniform()))
        theta = float(rng.uniform(0.0, 2 * math.pi))
        x, y = r * math.cos(theta), r * math.sin(theta)
        if math.hypot(x - TRANSFER.x, y - TRANSFER.y) < TRANSFER.radius + radius + MIN_GAP:
            continue
        if all(math.hypot(x - o.at[0], y - o.at[1]) >= radius + footprint_radius(o) + MIN_GAP for o in placed):
            return x, y
    return None


def clutter_scene(rng: np.random.Generator, count: int, name: str) -> Scene:
    """`count` objects (at most 9: one per colour word) at random, following the rules above."""
    if not 1 <= count <= len(COLOR_WORDS):
        raise ValueError(f"a cluttered table holds 1 to {len(COLOR_WORDS)} objects (one per colour word), not {count}")
    words = list(COLOR_WORDS)
    while True:
        colors = [words[i] for i in rng.permutation(len(words))]
        bodies, spare = colors[:count], colors[count:]
        placed: list[SceneObjectSpec] = []
        for color in bodies:
            shape, size, capped = _shape_and_size(rng)
            cap = COLOR_WORDS[str(rng.choice(spare))] if capped and spare else None
            label = "bottle" if cap is not None else shape
            spec = SceneObjectSpec(id=f"{color}_{label}", shape=shape, size=size, color=COLOR_WORDS[color],
                                   at=(0.0, 0.0), cap=cap, yaw=float(rng.uniform(-math.pi, math.pi)),
                                   mass=float(rng.uniform(*MASS_RANGE)))
            at = _place(rng, footprint_radius(spec), placed)
            if at is None:
                break
            placed.append(SceneObjectSpec(spec.id, spec.shape, spec.size, spec.color, at, spec.cap, spec.yaw, spec.mass))
        if len(placed) == count:
            return Scene(name=name, objects=tuple(placed))


def color_word(spec: SceneObjectSpec) -> str:
    """The colour word of an object's body."""
    return next(word for word, rgb in COLOR_WORDS.items() if rgb == spec.color)


def clutter_commands(rng: np.random.Generator, count: int, kinds: list[CommandKind], how_many: int) -> list[ClutterCommand]:
    """`how_many` commands, the kinds taken in turn, each on a fresh table with a random target."""
    commands = []
    for index in range(how_many):
        scene = clutter_scene(rng, count, f"clutter{count}_{index}")
        target = scene.objects[int(rng.integers(len(scene.objects)))]
        commands.append(ClutterCommand(scene, kinds[index % len(kinds)], target.id, color_word(target)))
    return commands


def _approach_angle(spec: SceneObjectSpec, limits: ArmLimits) -> float:
    """The paper's approach: the robot's ray, or the box face nearest to it."""
    radial = limits.radial_angle(*spec.at)
    if spec.shape != "box":
        return radial
    k = min(range(4), key=lambda i: abs(angle_difference(spec.yaw + i * math.pi / 2, radial)))
    return spec.yaw + k * math.pi / 2


def in_the_way(target: SceneObjectSpec, other: SceneObjectSpec, limits: ArmLimits = ArmLimits()) -> bool:
    """Would the hand and arm, approaching `target` the paper's way, sweep through `other`?
    The corridor runs from just past the target back to the robot's base: as wide as the
    hand at the target, widening towards the base where the forearm and elbow swing low."""
    angle = _approach_angle(target, limits)
    dx, dy = other.at[0] - target.at[0], other.at[1] - target.at[1]
    behind = -(dx * math.cos(angle) + dy * math.sin(angle))  # towards the robot
    lateral = abs(-dx * math.sin(angle) + dy * math.cos(angle))
    radius = footprint_radius(other)
    reach_back = limits.distance_from_base(*target.at)
    half_width = HAND_HALF_WIDTH + radius + ARM_SWEEP_SPREAD * max(0.0, behind)
    return lateral < half_width and -0.05 - radius < behind < reach_back + radius


def clear_approach(scene: Scene, target_id: str) -> bool:
    """Nothing else stands in the target's approach corridor (the issue's "clear-approach grasps")."""
    target = next(o for o in scene.objects if o.id == target_id)
    return not any(in_the_way(target, o) for o in scene.objects if o.id != target_id)
