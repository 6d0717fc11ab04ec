"""The scene bridge: each perception cycle replaces the scene graph with what was seen.

Objects keep their IRI from one cycle to the next when they are still where they were
(within TRACK_RADIUS on the table and of the same dominant colour), so "it" survives a
fresh look at an unchanged table; anything new gets a new IRI. Each object also carries
its visual-model match (the nearest stored model within the maximum difference).
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, XSD

from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.backend import Triple
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import ELI, GESTURE_IRI, PERCEPT_IRI, SCENE_OBJECT_NS
from perception.config import MAX_NAME_DIFFERENCE
from perception.gesture import nearest_object
from perception.models import model_distance, nearest_model
from perception.types import COLOR_CLASSES, Click, DetectedObject, Percept, VisualFeatures

OBSTACLE_PREFIX = "seen:"  # obstacle ids are this and the object's index in the percept
TRACK_RADIUS = 0.03  # metres an object may seem to move between looks and stay itself

_PREVIOUS = read_query(__file__, "scene_positions")


@dataclass(frozen=True)
class ModelEntry:
    """A stored visual model: its IRI, the name it carries, and its features."""

    model: URIRef
    name: str
    features: VisualFeatures


@dataclass(frozen=True)
class SceneObjectView:
    """One object as this cycle wrote it: its IRI, what perception saw, and its model match."""

    iri: URIRef
    detected: DetectedObject
    model: ModelEntry | None
    distance: float | None  # to that model


@dataclass(frozen=True)
class SceneSnapshot:
    """The objects of the current scene graph, by IRI, for the dialog manager."""

    objects: Mapping[URIRef, SceneObjectView]
    pointed: URIRef | None = None
    rearranged: bool = False  # objects appeared or vanished since the previous look

    def object_seen_as(self, obstacle_id: str | None) -> URIRef | None:
        """The scene object an obstacle id of the arm's planner stands for (see
        `eli_kg.embodiment.obstacle_id`): the blocking or bumped object of an action."""
        for iri, view in self.objects.items():
            if obstacle_id is not None and obstacle_id == f"{OBSTACLE_PREFIX}{view.detected.index}":
                return iri
        return None

    def object_clicked(self, click: Click) -> URIRef | None:
        """The scene object a pointing gesture's click chose: the one whose outline is
        nearest the click (the one place where a click becomes an object)."""
        views = list(self.objects.values())
        chosen = nearest_object(click, [view.detected for view in views])
        return next((view.iri for view in views if view.detected is chosen), None)


def color_iri(name: str) -> URIRef:
    return ELI[name]


def match_models(features: VisualFeatures, models: Sequence[ModelEntry]) -> tuple[ModelEntry | None, float | None]:
    """The nearest model (by its name's closest view) within the maximum difference."""
    by_name: dict[str, list[VisualFeatures]] = {}
    for entry in models:
        by_name.setdefault(entry.name, []).append(entry.features)
    match = nearest_model(features, by_name, MAX_NAME_DIFFERENCE)
    if match is None:
        return None, None
    best = min((e for e in models if e.name == match.name), key=lambda e: model_distance(features, e.features))
    return best, match.distance


class SceneBridge:
    """Writes perception results into the scene graph (replacing it) and reads them back."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def publish(self, percept: Percept, models: Sequence[ModelEntry], at: Literal) -> SceneSnapshot:
        previous = [
            (as_iri(row["object"]), float(row["x"]), float(row["y"]), str(row["dominant"]))
            for row in self.memory.query(_PREVIOUS).rows
        ]
        claimed: set[URIRef] = set()
        triples: list[Triple] = [(PERCEPT_IRI, RDF.type, ELI.Percept), (PERCEPT_IRI, PROV.generatedAtTime, at)]
        views: dict[URIRef, SceneObjectView] = {}
        for detected in percept.objects:
            iri = self._track(detected, previous, claimed)
            claimed.add(iri)
            model, distance = match_models(detected.features, models)
            views[iri] = SceneObjectView(iri, detected, model, distance)
            triples += object_triples(iri, detected, model, distance)
        self.memory.replace_graph(GraphName.SCENE, triples)
        before = {iri for iri, *_ in previous}
        return SceneSnapshot(views, rearranged=bool(previous) and before != set(views))

    def _track(self, detected: DetectedObject, previous: list[tuple[URIRef, float, float, str]],
               claimed: set[URIRef]) -> URIRef:
        if detected.table_xy is not None:
            x, y = detected.table_xy
            dominant = str(color_iri(detected.colors.dominant))
            near = [(math.hypot(px - x, py - y), iri) for iri, px, py, dom in previous
                    if iri not in claimed and dom == dominant]
            near = [entry for entry in near if entry[0] <= TRACK_RADIUS]
            if near:
                return min(near)[1]
        return URIRef(SCENE_OBJECT_NS + uuid.uuid4().hex[:12])

    def point(self, target: URIRef | None, click: Click | None) -> None:
        """Record (or clear) the user's pointing gesture for the next utterance."""
        self.memory.remove(GraphName.SCENE, (GESTURE_IRI, None, None))
        if target is None or click is None:
            return
        self.memory.add(GraphName.SCENE, [
            (GESTURE_IRI, RDF.type, ELI.Gesture),
            (GESTURE_IRI, ELI.pointedAt, target),
            (GESTURE_IRI, ELI.inTransferZone, Literal(click.in_transfer_zone)),
            (GESTURE_IRI, ELI.imageX, Literal(float(click.x))),
            (GESTURE_IRI, ELI.imageY, Literal(float(click.y))),
        ])


def object_triples(iri: URIRef, d: DetectedObject, model: ModelEntry | None, distance: float | None) -> list[Triple]:
    """One detected object as scene-graph triples (vocabulary in ontology/eli.ttl)."""
    triples: list[Triple] = [
        (iri, RDF.type, ELI.SceneObject),
        (iri, ELI.observedIn, PERCEPT_IRI),
        (iri, ELI.pixelCount, Literal(int(d.pixels))),
        (iri, ELI.imageX, Literal(float(d.centroid_px[0]))),
        (iri, ELI.imageY, Literal(float(d.centroid_px[1]))),
        (iri, ELI.baseImageX, Literal(float(d.base_px[0]))),
        (iri, ELI.baseImageY, Literal(float(d.base_px[1]))),
        (iri, ELI.bboxMinX, Literal(int(d.bbox.x0))),
        (iri, ELI.bboxMinY, Literal(int(d.bbox.y0))),
        (iri, ELI.bboxMaxX, Literal(int(d.bbox.x1))),
        (iri, ELI.bboxMaxY, Literal(int(d.bbox.y1))),
        (iri, ELI.axisAngle, Literal(float(d.axis_angle))),
        (iri, ELI.dominantColor, color_iri(d.colors.dominant)),
        (iri, ELI.colorDescription, Literal(d.colors.description)),
        (iri, ELI.featureVector, Literal(" ".join(f"{v:.6g}" for v in d.features.vector))),
    ]
    if d.table_xy is not None:
        triples += [(iri, ELI.tableX, Literal(float(d.table_xy[0]))), (iri, ELI.tableY, Literal(float(d.table_xy[1])))]
    if d.approach_angle is not None:
        triples.append((iri, ELI.approachAngle, Literal(float(d.approach_angle))))
    if d.width_m is not None:
        triples.append((iri, ELI.widthMetres, Literal(float(d.width_m))))
    if d.height_m is not None:
        triples.append((iri, ELI.heightMetres, Literal(float(d.height_m))))
    if d.solid is not None:
        s = d.solid
        triples += [(iri, ELI.solidShape, Literal(s.shape)), (iri, ELI.footprintX, Literal(float(s.centre[0]))),
                    (iri, ELI.footprintY, Literal(float(s.centre[1]))), (iri, ELI.footprintLength, Literal(float(s.length))),
                    (iri, ELI.footprintWidth, Literal(float(s.width))), (iri, ELI.footprintAngle, Literal(float(s.angle)))]
    for name, fraction in zip(COLOR_CLASSES, d.colors.fractions):
        if fraction > 0:
            share = URIRef(f"{iri}/share/{name}")  # not a blank node: an unchanged share is an unchanged triple
            triples += [(iri, ELI.colorShare, share), (share, ELI.color, color_iri(name)),
                        (share, ELI.fraction, Literal(float(fraction), datatype=XSD.double))]
    if model is not None and distance is not None:
        triples += [(iri, ELI.looksLike, model.model), (iri, ELI.modelDistance, Literal(float(distance)))]
    return triples
