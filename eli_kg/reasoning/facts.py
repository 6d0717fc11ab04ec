"""Memory -> clingo facts for one turn: the scene, the conversation, and the request.

Also the #const values the rules are ground with (rule_constants), taken from the config
that owns each number, so a threshold is set in one place. Everything comes out of memory by the SPARQL files in queries/; values from people
(names) become quoted clingo strings, so no word can become rule text.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from rdflib import Literal, URIRef
from rdflib.term import Identifier

from actuation.body import ArmLimits
from eli_kg.clingo_runner import name_term, term
from eli_kg.memory import Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.reasoning.knowledge_facts import knowledge_atoms
from eli_kg.reasoning.spatial import load_spatial
from eli_kg.taught.facts import TaughtFacts
from eli_kg.learning.taught_vocab import TAUGHT
from eli_kg.learning.knowledge_vocab import KNOW
from eli_kg.vocab import ELI, robot_iri
from perception.config import MINOR_COLOR_SHARE



@dataclass(frozen=True)
class Ground:
    """A landmark's query pattern ("next to the blue block"): its want facts and its own landmarks."""

    wants: tuple[str, ...]
    grounds: tuple["Ground", ...] = ()
    meant: tuple[str, ...] = ()  # the object the person said it is, when asked which (its constant)


@dataclass(frozen=True)
class FactBase:
    """Clingo facts for one turn, and which scene object each constant stands for.
    `scene` is the part about the table and the conversation (what every landmark is
    resolved against); `grounds` the landmarks, resolved before the request (decide.py)."""

    atoms: tuple[str, ...]
    objects: Mapping[str, URIRef]
    scene: tuple[str, ...] = ()
    grounds: tuple[Ground, ...] = ()


def rule_constants() -> dict[str, int]:
    """The #const values the dialog rules are ground with, from the one config that sets each."""
    return {"minor_share": round(MINOR_COLOR_SHARE * 100),  # percent, as share/3 facts are
            **load_spatial().constants()}


@dataclass(frozen=True)
class RuleLimits:
    """The arm's limits as the rules see them: millimetres, distances from the arm's base."""

    grip_mm: int
    reach_mm: int
    base_xy: tuple[float, float]

    @classmethod
    def of(cls, limits: ArmLimits) -> "RuleLimits":
        return cls(round(limits.max_grasp_width * 1000), round(limits.max_reach * 1000), limits.base)


def _local(iri: Identifier) -> str:
    return str(iri).rsplit("#", 1)[-1].rsplit("/", 1)[-1]


class FactBuilder:
    """Reads one turn's facts from memory; object constants are o1, o2, ... per turn."""

    def __init__(self, memory: Memory, limits: RuleLimits):
        self.memory = memory
        self.limits = limits
        self.taught = TaughtFacts(memory)

    def build(self, utterance: URIRef | None, needs: tuple[str, ...],
              extra_request: tuple[str, ...] = ()) -> FactBase:
        atoms: list[str] = [f"limit(grip_mm,{self.limits.grip_mm}).", f"limit(reach_mm,{self.limits.reach_mm}).",
                            f"robot_at({_mm(self.limits.base_xy[0])},{_mm(self.limits.base_xy[1])})."]
        ids: dict[Identifier, str] = {}  # keyed by the answer's terms: scene objects, all IRIs

        def ident(obj: Identifier) -> str:
            if obj not in ids:
                ids[obj] = f"o{len(ids) + 1}"
            return ids[obj]

        named = False
        for row in self.memory.query(read_query(__file__, "scene_objects")).rows:
            o = ident(row["object"])
            atoms += [f"object({o}).", f"pixels({o},{int(row['pixels'])}).",
                      f"image_x({o},{int(float(row['baseX']))}).",
                      f"dominant({o},{term(_local(row['dominant']))})."]
            if row.get("width") is not None:
                atoms.append(f"width_mm({o},{round(float(row['width']) * 1000)}).")
            if row.get("height") is not None:
                atoms.append(f"height_mm({o},{_mm(row['height'])}).")
            if row.get("solid") is not None:
                atoms += [f"solid({o},{term(str(row['solid']))}).",
                          f"footprint_mm({o},{_mm(row['length'])},{_mm(row['breadth'])})."]
            if row.get("tableX") is not None:
                atoms.append(f"at_mm({o},{_mm(row['tableX'])},{_mm(row['tableY'])}).")
                distance = math.hypot(float(row["tableX"]) - self.limits.base_xy[0],
                                      float(row["tableY"]) - self.limits.base_xy[1])
                atoms.append(f"distance_mm({o},{round(distance * 1000)}).")
            if row.get("name") is not None:
                atoms.append(f"looks_like({o},{name_term(str(row['name']))}).")
                named = True
        if named:  # another robot's view of a name this robot knows by its own: ask first
            mine = {"robot": robot_iri(self.memory.robot)}
            for row in self.memory.query(read_query(__file__, "unsure_names"), mine).rows:
                if row["object"] in ids:
                    atoms.append(f"unsure_name({ids[row['object']]}).")
        for row in self.memory.query(read_query(__file__, "scene_colors")).rows:
            if row["object"] in ids:
                percent = round(float(row["fraction"]) * 100)
                atoms.append(f"share({ids[row['object']]},{term(_local(row['color']))},{percent}).")
        for row in self.memory.query(read_query(__file__, "pointing")).rows:
            if row["object"] in ids:
                atoms.append(f"pointed({ids[row['object']]}).")
        for row in self.memory.query(read_query(__file__, "dialog_context")).rows:
            obj = row["object"]
            if obj not in ids:
                continue  # talked about, but no longer on the table
            role = str(row["role"])
            if role == "focus":
                atoms.append(f"focus({ids[obj]},{int(row['order'])}).")
            elif role == "suggested":
                atoms.append(f"suggested({ids[obj]}).")
            elif role == "asked":
                atoms.append(f"asked_about({ids[obj]}).")
        atoms += knowledge_atoms(self.memory, ids, term, name_term)  # owners, kinds, conditions told
        scene = tuple(atoms)
        atoms += [f"needs({need})." for need in needs]
        grounds: tuple[Ground, ...] = ()
        qualities = False
        if utterance is not None:
            pattern = self._pattern(utterance)
            atoms += want_atoms(pattern)
            if any(prop in _LINKS for prop, _ in pattern):  # landmarks only when it has some
                grounds = self.landmarks(utterance, ids)
            qualities = any(prop in _QUALITY_WANTS for prop, _ in pattern)
        atoms += self.taught.atoms(utterance, qualities)  # rules taught by talk (rules/taught.lp)
        atoms += list(extra_request)
        return FactBase(tuple(atoms), {v: as_iri(k) for k, v in ids.items()}, scene, grounds)

    def request_atoms(self, utterance: URIRef) -> list[str]:
        """The utterance's query pattern (its `eli:asks` node) as want/1,2 facts."""
        return want_atoms(self._pattern(utterance))

    def _pattern(self, utterance: URIRef) -> list[tuple[object, object]]:
        rows = self.memory.query(read_query(__file__, "request_pattern"), {"utterance": utterance}).rows
        return [(row["property"], row["value"]) for row in rows]

    def meant_landmarks(self, utterance: URIRef) -> dict[URIRef, URIRef]:
        """The objects the person said the utterance's landmarks are, when asked which, by
        link (MEANT_LINKS: eli:meantLandmark, eli:meantLandmark2)."""
        rows = self.memory.query(read_query(__file__, "landmark_meant"), {"utterance": utterance}).rows
        return {as_iri(row["link"]): as_iri(row["object"]) for row in rows}

    def landmarks(self, utterance: URIRef, ids: Mapping[Identifier, str] | None = None) -> tuple[Ground, ...]:
        """The utterance's landmarks (eli:landmark, eli:landmark2) and theirs, one level down;
        a landmark the person said which object it is (asked which) is that object, if seen
        (`ids`: the turn's constants of scene objects)."""
        rows = self.memory.query(read_query(__file__, "landmark_patterns"), {"utterance": utterance}).rows
        values: dict[tuple[object, object], list[tuple[object, object]]] = {}
        for row in rows:
            values.setdefault((row["first"], row.get("second")), []).append((row["property"], row["value"]))
        meant: dict[object, str] = {}
        if values and ids:
            for row in self.memory.query(read_query(__file__, "landmark_meant"), {"utterance": utterance}).rows:
                if row["object"] in ids:
                    meant[_MEANT_OF[as_iri(row["link"])]] = ids[row["object"]]

        def ground(first: object, second: object) -> Ground:
            inner = tuple(ground(first, link) for link in _LINKS if second is None and (first, link) in values)
            said = (meant[first],) if second is None and first in meant else ()
            return Ground(tuple(want_atoms(values.get((first, second), []))), inner, said)

        return tuple(ground(link, None) for link in _LINKS if (link, None) in values)


_LINKS = (ELI.landmark, ELI.landmark2)
MEANT_LINKS = (ELI.meantLandmark, ELI.meantLandmark2)  # the person's answer to which landmark, per link
_MEANT_OF = dict(zip(MEANT_LINKS, _LINKS))
_WANTS = {ELI.wantShape: "shape", ELI.wantHeight: "height", ELI.wantWidth: "width", ELI.wantMost: "most",
          ELI.wantClosest: "closest", ELI.wantRelation: "relation", ELI.askedRelation: "asked_relation",
          KNOW.wantOwner: "owner", TAUGHT.wantQuality: "quality", TAUGHT.askedQuality: "asked_quality"}
_QUALITY_WANTS = (TAUGHT.wantQuality, TAUGHT.askedQuality)  # the general rules are ground for these


def _mm(metres: object) -> int:
    return round(float(str(metres)) * 1000)


def want_atoms(pattern: Iterable[tuple[object, object]]) -> list[str]:
    """A query pattern's (property, value) pairs as want/1,2 facts."""
    atoms: list[str] = []
    for prop, value in pattern:
        if isinstance(prop, URIRef) and prop in _WANTS:
            atoms.append(f"want({_WANTS[prop]},{term(str(value))}).")
        elif prop == ELI.wantColor:
            atoms.append(f"want(color,{term(str(value))}).")
        elif prop == ELI.wantPosition:
            atoms.append(f"want(position,{term(str(value))}).")
        elif prop == ELI.wantSize:
            atoms.append(f"want(size,{term(str(value))}).")
        elif prop == ELI.wantName:
            atoms.append(f"want(name,{name_term(str(value))}).")
        elif prop == ELI.wantPronoun and _true(value):
            atoms.append("want(pronoun).")
        elif prop == ELI.wantPointing and _true(value):
            atoms.append("want(pointing).")
        elif prop == ELI.wantOther and _true(value):
            atoms.append("want(other).")
        elif prop == ELI.wantSuggestion and _true(value):
            atoms.append("want(yes).")
        elif prop == ELI.wantNumber:
            atoms.append(f"want(number,{int(str(value))}).")
        elif prop == ELI.wantCheck:
            atoms.append(f"want(check,{term(str(value))}).")
    return atoms


def _true(value: object) -> bool:
    return isinstance(value, Literal) and bool(value.toPython())
