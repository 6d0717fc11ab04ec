"""Told facts as clingo facts for the reference rules (rules/knowledge.lp).

  owner_iri(O,P). the same, P the person's IRI as a string (what a taught rule's condition names)
  owns(O,P).      object O belongs to P (`me` for the patient, else the person's name): told of
                  its learned word, its visual model, or its known look (the nearest within the
                  same difference a visual model matches by)
  is_a(O,N).      the item O looks like is of a kind called N ("pain reliever"), by what it was
                  told to be or its brand in the drug taxonomy, and every kind above
  requires(N,C).  the name N is only for objects of dominant colour C ("Tums has to be yellow")
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from rdflib import URIRef
from rdflib.term import Identifier

from eli_kg.clingo_runner import clingo_string
from eli_kg.learning.knowledge import Knowledge, Told
from eli_kg.memory import Memory, as_iri
from eli_kg.memory.query_files import read_query
from perception.config import MAX_NAME_DIFFERENCE
from perception.models import nearest_model
from perception.types import VisualFeatures

_SCENE = read_query(__file__, "knowledge_scene")
_KIND_LABELS = read_query(__file__, "kind_labels")
TermFn = Callable[[str], str]  # facts.py's term makers: a constant or a quoted string


@dataclass(frozen=True)
class SeenThing:
    """An object seen now and what told facts may be about: its model, its word, its known look."""

    obj: URIRef
    things: tuple[URIRef, ...]
    name: str | None


def seen_things(memory: Memory, knowledge: Knowledge) -> list[SeenThing]:
    looks = knowledge.looks()
    by_look = {str(look): [features] for look, features in looks}
    seen = []
    for row in memory.query(_SCENE).rows:
        things: list[URIRef] = []
        for key in ("model", "word"):
            if row.get(key) is not None:
                things.append(as_iri(row[key]))
        if by_look:
            features = VisualFeatures.from_vector([float(v) for v in str(row["vector"]).split()])
            match = nearest_model(features, by_look, MAX_NAME_DIFFERENCE)
            if match is not None:
                things.append(URIRef(match.name))
        seen.append(SeenThing(as_iri(row["object"]), tuple(things),
                              str(row["name"]) if row.get("name") is not None else None))
    return seen


def told_about(seen: SeenThing, told: Mapping[URIRef, Told]) -> Told:
    """Everything told about one seen object, through any of its things."""
    parts = [told[t] for t in seen.things if t in told]
    return Told(tuple(dict.fromkeys(o for p in parts for o in p.owners)),
                tuple(dict.fromkeys(u for p in parts for u in p.purposes)),
                tuple(dict.fromkeys(c for p in parts for c in p.colors)),
                tuple(dict.fromkeys(i for p in parts for i in p.owner_iris)))


def knowledge_atoms(memory: Memory, ids: Mapping[Identifier, str], term: TermFn, name_term: TermFn,
                    patient: str = "patient") -> list[str]:
    knowledge = Knowledge(memory, patient)
    told = knowledge.told()
    kinds: dict[URIRef, set[str]] = {}
    for row in memory.query(_KIND_LABELS).rows:
        kinds.setdefault(as_iri(row["word"]), set()).add(str(row["kindLabel"]))
    atoms: list[str] = []
    if not told and not kinds:  # nothing told and no kinds: no atoms, so the scene need not be read again
        return atoms
    for seen in seen_things(memory, knowledge):
        o = ids.get(seen.obj)
        if o is None:
            continue
        about = told_about(seen, told)
        atoms += [f"owns({o},{term(owner)})." for owner in about.owners if owner]
        atoms += [f"owner_iri({o},{clingo_string(str(iri))})." for iri in about.owner_iris]  # rules/taught.lp
        for thing in seen.things:
            atoms += [f"is_a({o},{name_term(label)})." for label in sorted(kinds.get(thing, ()))]
        if seen.name is not None:
            atoms += [f"requires({name_term(seen.name)},{term(color)})." for color in about.colors]
    return atoms

