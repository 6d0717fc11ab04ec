"""Where to set an object down (issue 20): the spots `rules/placing.lp` finds free, reachable and
in the relation asked for, best first; and the robot's last move, kept for "put it back".

Geometry stays in the rules; this module only says what perception saw (footprints, in
table millimetres of the person's frame) and reads the thresholds from data/placing.toml.
The planner then rehearses the motion to each spot before the arm moves.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path

from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from actuation.body import ArmLimits
from actuation.hand import TRANSFER
from eli_kg.clingo_runner import read_rules, solve
from eli_kg.memory import GraphName, Memory
from eli_kg.memory.query_files import read_query
from eli_kg.paths import DATA_DIR, RULES_DIR
from eli_kg.scene_bridge import SceneObjectView, SceneSnapshot
from eli_kg.vocab import DIALOG_STATE_IRI, ELI

PLACING_RULES = RULES_DIR / "placing.lp"
PLACING_CONFIG = DATA_DIR / "placing.toml"
RELATIONS_TO_LANDMARK = frozenset({"next_to", "left_of", "right_of", "in_front_of", "behind"})
LAST_MOVE_IRI = URIRef(f"{DIALOG_STATE_IRI}/last-move")  # one node, rewritten by each move
_LAST_MOVE = read_query(__file__, "last_move")


@dataclass(frozen=True)
class PlacingConfig:
    """The thresholds of data/placing.toml (millimetres), as the rules' #const values."""

    grid_mm: int
    room_mm: int
    back_room_mm: int
    table_mm: int
    near_gap_mm: int
    align_mm: int
    shift_mm: int
    shift_min_mm: int
    back_mm: int
    back_grid_mm: int
    tries: int
    tries_apart_mm: int

    @classmethod
    def load(cls, path: Path = PLACING_CONFIG) -> "PlacingConfig":
        """Read the thresholds; a missing or non-integer one is a ValueError naming the file."""
        try:
            table = tomllib.loads(path.read_text(encoding="utf-8")).get("placing", {})
        except (OSError, tomllib.TOMLDecodeError) as err:
            raise ValueError(f"{path}: {err}") from None
        values = {}
        for field in fields(cls):
            value = table.get(field.name)
            if not isinstance(value, int) or isinstance(value, bool) or value <= 0:
                raise ValueError(f"{path}: [placing] {field.name} must be a positive whole number, not {value!r}")
            values[field.name] = value
        return cls(**values)

    def constants(self, limits: ArmLimits) -> dict[str, int]:
        mine = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("grid_mm", "back_grid_mm", "tries", "tries_apart_mm")}
        return {**mine, "reach_min_mm": round(limits.min_reach * 1000), "reach_max_mm": round(limits.max_reach * 1000)}


@dataclass(frozen=True)
class Footprint:
    """Where an object stands and how much table it covers: centre (metres) and the radius
    of the circle around its perceived footprint."""

    x: float
    y: float
    radius: float


@dataclass(frozen=True)
class PlacementAsk:
    """One placing question for the rules: what to set down, relative to what."""

    relation: str  # a want/1 of rules/placing.lp: down, back, left, ..., next_to, left_of, ...
    moved: Footprint
    others: tuple[Footprint, ...]  # every other object on the table
    landmark: int | None = None  # index into `others` of the object a relation is about
    back_to: tuple[float, float] | None = None  # "put it back": where it stood


def footprint(view: SceneObjectView) -> Footprint | None:
    """An object's footprint from depth (its solid), or from its outline's width without depth."""
    d = view.detected
    if d.solid is not None:
        return Footprint(d.solid.centre[0], d.solid.centre[1], math.hypot(d.solid.length, d.solid.width) / 2)
    if d.table_xy is not None and d.width_m is not None:
        return Footprint(d.table_xy[0], d.table_xy[1], d.width_m / 2)
    return None


def others_of(scene: SceneSnapshot, moved: URIRef | None) -> tuple[list[URIRef], list[Footprint]]:
    """Every object on the table but the moved one, with its footprint, in the same order."""
    iris, prints = [], []
    for iri, view in scene.objects.items():
        found = footprint(view)
        if iri != moved and found is not None:
            iris.append(iri)
            prints.append(found)
    return iris, prints


def _mm(value: float) -> int:
    return round(value * 1000)


def placement_facts(ask: PlacementAsk, config: PlacingConfig, limits: ArmLimits) -> str:
    """The rules' facts: the grid of candidate spots, the footprints, the relation wanted."""
    atoms = [f"want({ask.relation}).", f"moved({_mm(ask.moved.radius)}).", f"from({_mm(ask.moved.x)},{_mm(ask.moved.y)}).",
             f"base({_mm(limits.base[0])},{_mm(limits.base[1])}).",
             f"zone({_mm(TRANSFER.x)},{_mm(TRANSFER.y)},{_mm(TRANSFER.radius)})."]
    for index, other in enumerate(ask.others):
        atoms.append(f"other(o{index},{_mm(other.x)},{_mm(other.y)},{_mm(other.radius)}).")
    if ask.landmark is not None:
        atoms.append(f"landmark(o{ask.landmark}).")
    if ask.back_to is not None:
        atoms.append(f"back_to({_mm(ask.back_to[0])},{_mm(ask.back_to[1])}).")
    steps = config.table_mm // config.grid_mm
    spots = [(i * config.grid_mm, j * config.grid_mm) for i in range(-steps, steps + 1) for j in range(-steps, steps + 1)
             if (i * i + j * j) * config.grid_mm ** 2 <= config.table_mm ** 2]
    if ask.back_to is not None:  # a finer grid around where it stood, wherever that was
        near = config.back_mm // config.back_grid_mm
        bx, by = _mm(ask.back_to[0]), _mm(ask.back_to[1])
        spots += [(bx + i * config.back_grid_mm, by + j * config.back_grid_mm)
                  for i in range(-near, near + 1) for j in range(-near, near + 1) if abs(i) + abs(j) <= near]
    atoms += [f"spot({index},{x},{y})." for index, (x, y) in enumerate(spots)]
    return " ".join(atoms)


def choose_spots(ask: PlacementAsk, config: PlacingConfig, limits: ArmLimits = ArmLimits()) -> tuple[tuple[float, float], ...]:
    """The spots to try, in metres: the rules' best first, then the next best at least
    `tries_apart_mm` from those before (a spot beside a refused one would be refused too).
    Empty when no spot is free, reachable and in the relation. RulesError if the file is broken."""
    solution = solve([read_rules(PLACING_RULES)], placement_facts(ask, config, limits), config.constants(limits))
    best = [(s.arguments[0].number, s.arguments[1].number) for s in solution.shown if s.name == "best"]
    ranked = sorted(((s.arguments[2].number, s.arguments[0].number, s.arguments[1].number)
                     for s in solution.shown if s.name == "place"))
    chosen: list[tuple[int, int]] = best[:1]
    for _cost, x, y in ranked:
        if len(chosen) >= config.tries:
            break
        if all(math.hypot(x - cx, y - cy) >= config.tries_apart_mm for cx, cy in chosen):
            chosen.append((x, y))
    return tuple((x / 1000, y / 1000) for x, y in chosen)


# --- the last move, for "put it back" --------------------------------------------------------
@dataclass(frozen=True)
class LastMove:
    """Where the robot last took an object from, and where it set it down (table metres)."""

    moved_from: tuple[float, float]
    moved_to: tuple[float, float]


def last_move(memory: Memory) -> LastMove | None:
    rows = memory.query(_LAST_MOVE, {"state": DIALOG_STATE_IRI}).rows
    if not rows:
        return None
    row = rows[0]
    return LastMove((float(row["fromX"]), float(row["fromY"])), (float(row["toX"]), float(row["toY"])))


def remember_move(memory: Memory, move: LastMove) -> None:
    """Keep only this move (call inside the turn's transaction)."""
    dialog = GraphName.DIALOG
    node = LAST_MOVE_IRI
    memory.remove(dialog, (node, None, None))
    memory.remove(dialog, (DIALOG_STATE_IRI, ELI.lastMove, None))
    memory.add(dialog, [(DIALOG_STATE_IRI, ELI.lastMove, node),
                        (node, ELI.movedFromX, Literal(move.moved_from[0], datatype=XSD.double)),
                        (node, ELI.movedFromY, Literal(move.moved_from[1], datatype=XSD.double)),
                        (node, ELI.movedToX, Literal(move.moved_to[0], datatype=XSD.double)),
                        (node, ELI.movedToY, Literal(move.moved_to[1], datatype=XSD.double))])


def object_at(scene: SceneSnapshot, place: tuple[float, float], within: float) -> URIRef | None:
    """The object standing nearest a table place, if one is within `within` metres of it."""
    near = [(math.hypot(f.x - place[0], f.y - place[1]), iri) for iri, view in scene.objects.items()
            if (f := footprint(view)) is not None]
    near = [entry for entry in near if entry[0] <= within]
    return min(near)[1] if near else None
