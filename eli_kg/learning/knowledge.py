"""Facts told by talk (ontology/knowledge.ttl): whose a thing is, who a person is, what a thing
is for, and conditions on a taught name, kept in the lexicon graph every robot shares.

A "thing" a fact is about is what lasts beyond one look at the table: the learned word of a
name ("the Tylenol"), the visual model an object matched, or, for an object with neither, a
known look (eli:KnownLook: its features, matched against later scenes as a model is).
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass, replace

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, RDFS

from eli_kg.learning.knowledge_vocab import KNOW, patient_iri
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import ELI
from perception.types import VisualFeatures

PERSON_NS = "https://w3id.org/eli-kg/person/"
PURPOSE_NS = "https://w3id.org/eli-kg/purpose/"
LOOK_NS = "https://w3id.org/eli-kg/look/"
ME = "me"  # the owner word of "my", "mine"
_KNOWLEDGE = read_query(__file__, "knowledge_of")
_PERSONS = read_query(__file__, "persons")
_LOOKS = read_query(__file__, "known_looks")


@dataclass(frozen=True)
class Person:
    iri: URIRef
    label: str
    kinship: str | None


@dataclass(frozen=True)
class Told:
    """What was told about one thing: owners (person labels, "me" for the patient), purposes, colours required."""

    owners: tuple[str, ...] = ()
    purposes: tuple[str, ...] = ()
    colors: tuple[str, ...] = ()
    owner_iris: tuple[URIRef, ...] = ()  # the same owners as persons (the patient's IRI for "me")


class Knowledge:
    """Reads and writes told facts through memory (the only state)."""

    def __init__(self, memory: Memory, patient: str = "patient"):
        self.memory = memory
        self.me = patient_iri(patient)

    # people
    def persons(self) -> list[Person]:
        return [Person(as_iri(r["person"]), str(r["label"]), str(r["kinship"]) if r.get("kinship") else None)
                for r in self.memory.query(_PERSONS).rows if as_iri(r["person"]) != self.me]

    def person(self, name: str) -> Person | None:
        wanted = name.casefold()
        return next((p for p in self.persons() if p.label.casefold() == wanted), None)

    def person_iri(self, name: str, at: Literal) -> URIRef:
        """The person called `name` ("me": the patient), made a person if new."""
        if name == ME:
            return self.me
        found = self.person(name)
        if found is not None:
            return found.iri
        iri = URIRef(PERSON_NS + uuid.uuid4().hex[:12])
        self.memory.add(GraphName.LEXICON, [(iri, RDF.type, KNOW.Person), (iri, RDFS.label, Literal(name)),
                                            (iri, PROV.generatedAtTime, at)])
        return iri

    def tell_kin(self, name: str, kinship: str, at: Literal) -> URIRef:
        """'Anna is my daughter' (replacing what was said of Anna before)."""
        iri = self.person_iri(name, at)
        self.memory.remove(GraphName.LEXICON, (iri, KNOW.kinship, None))
        self.memory.remove(GraphName.LEXICON, (iri, KNOW.kinOf, None))
        self.memory.add(GraphName.LEXICON, [(iri, KNOW.kinship, Literal(kinship)), (iri, KNOW.kinOf, self.me)])
        return iri

    # things
    def new_look(self, features: VisualFeatures, at: Literal) -> URIRef:
        """A known look for an object with no learned name, so a fact about it outlasts this scene."""
        look = URIRef(LOOK_NS + uuid.uuid4().hex[:12])
        self.memory.add(GraphName.LEXICON, [
            (look, RDF.type, KNOW.KnownLook), (look, PROV.generatedAtTime, at),
            (look, ELI.featureVector, Literal(" ".join(f"{v:.6g}" for v in features.vector)))])
        return look

    def looks(self) -> list[tuple[URIRef, VisualFeatures]]:
        return [(as_iri(r["look"]), VisualFeatures.from_vector([float(v) for v in str(r["vector"]).split()]))
                for r in self.memory.query(_LOOKS).rows]

    def tell_owner(self, thing: URIRef, owner: str, at: Literal) -> None:
        """Whose `thing` is (replacing an earlier owner)."""
        person = self.person_iri(owner, at)
        self.memory.remove(GraphName.LEXICON, (thing, KNOW.belongsTo, None))
        self.memory.add(GraphName.LEXICON, [(thing, KNOW.belongsTo, person)])

    def tell_purpose(self, thing: URIRef, purpose: str, at: Literal) -> None:
        """What `thing` is for (replacing an earlier purpose)."""
        node = URIRef(PURPOSE_NS + uuid.uuid4().hex[:12])
        self.memory.remove(GraphName.LEXICON, (thing, KNOW.usedFor, None))
        self.memory.add(GraphName.LEXICON, [(thing, KNOW.usedFor, node), (node, RDF.type, KNOW.Purpose),
                                            (node, RDFS.label, Literal(purpose))])

    def require_color(self, word: URIRef, color: URIRef) -> None:
        """'Tums has to be yellow': only an object of that colour is called by the word."""
        self.memory.remove(GraphName.LEXICON, (word, KNOW.requiresColor, None))
        self.memory.add(GraphName.LEXICON, [(word, KNOW.requiresColor, color)])

    def told(self) -> dict[URIRef, Told]:
        """Everything told, by thing."""
        found: dict[URIRef, Told] = {}
        for row in self.memory.query(_KNOWLEDGE).rows:
            thing, prop, value = as_iri(row["thing"]), row["property"], row["value"]
            told = found.get(thing, Told())
            if prop == KNOW.belongsTo:
                owner = ME if value == self.me else str(row.get("label") or "")
                told = replace(told, owners=told.owners + (owner,), owner_iris=told.owner_iris + (as_iri(value),))
            elif prop == KNOW.usedFor:
                told = replace(told, purposes=told.purposes + (str(row["label"]),))
            elif prop == KNOW.requiresColor:
                told = replace(told, colors=told.colors + (str(value).rsplit("#", 1)[-1],))
            found[thing] = told
        return found
