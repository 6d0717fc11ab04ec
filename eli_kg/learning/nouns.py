"""Learned nouns: names in the lexicon and the visual models that let the robot find them.

"NP is called X" adds X to the lexicon under NAME (a label first: a misheard "offering"
works as well as "aspirin") and stores the object's visual model with it; the same name
taught again on a different-looking view adds a model only when the view is far enough
from the old ones (section 3.2). Each model says which robot taught it (prov:wasAttributedTo);
a robot of a fleet that finds an object by another robot's view of a name it knows
differently asks first ("Is this the Tums?"), and a yes confirms that view for it. Names are kept NFC-normalized, as said, and compared
casefolded; one longer than MAX_NAME_CHARS is refused before memory changes.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass

from rdflib import Literal, URIRef
from rdflib.namespace import PROV, RDF, SKOS

from eli_kg.language.lexicon import name_key, normalize_name
from eli_kg.learning.words import WordEntry, add_word, find_word
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.scene_bridge import ModelEntry
from eli_kg.vocab import ELI, MODEL_NS, robot_iri
from perception.config import MIN_NEW_VIEW_DIFFERENCE
from perception.models import is_new_view
from perception.types import VisualFeatures

MAX_NAME_CHARS = 60  # longer is more likely a misheard sentence than a name, and unsayable back

_MODELS = read_query(__file__, "visual_models")
_OWN_MODELS = read_query(__file__, "own_models")


def name_refusal(name: str) -> str | None:
    """The reply key for why `name` cannot be learned, or None if it can."""
    if len(normalize_name(name)) > MAX_NAME_CHARS:
        return "name_too_long"
    return None


def is_number(name: str) -> bool:
    """'this is 5': a number said where a name goes is not a name (issue 21)."""
    return normalize_name(name).replace(" ", "").isdigit()


@dataclass(frozen=True)
class NamingResult:
    """What teaching a name did: a new word? a new model?"""

    word: WordEntry
    new_word: bool
    new_model: bool
    others_differ: bool = False  # other robots taught this name for views unlike this one


class Nouns:
    """The lexicon's names and the models graph, read and written through memory."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def models(self) -> list[ModelEntry]:
        entries = []
        for row in self.memory.query(_MODELS).rows:
            vector = [float(v) for v in str(row["vector"]).split()]
            entries.append(ModelEntry(as_iri(row["model"]), str(row["name"]), VisualFeatures.from_vector(vector)))
        return entries

    def find_word(self, text: str) -> WordEntry | None:
        """The learned word spelled (or misheard as) `text`, casefolded and NFC."""
        return find_word(self.memory, text)

    def add_name(self, label: str, at: Literal) -> WordEntry:
        """A new name word (a taught verb's word comes from learning.words.verb_word)."""
        return add_word(self.memory, label, "NAME", at)

    def teach_name(self, name: str, features: VisualFeatures, at: Literal) -> NamingResult:
        """Learn `name` for a view: the word if new, and a model if the view is new enough."""
        if name_refusal(name) is not None:
            raise ValueError(f"cannot learn the name {name!r}: {name_refusal(name)}")
        word = self.find_word(name)
        new_word = word is None
        if word is None:
            word = self.add_name(name, at)
        views = [m for m in self.models() if name_key(m.name) == name_key(word.label)]
        new_model = is_new_view(features, [m.features for m in views], MIN_NEW_VIEW_DIFFERENCE)
        me = robot_iri(self.memory.robot)
        if new_model:
            model = URIRef(MODEL_NS + uuid.uuid4().hex[:12])
            self.memory.add(GraphName.MODELS, [
                (model, RDF.type, ELI.VisualModel),
                (model, ELI.namesWord, word.iri),
                (model, ELI.featureVector, Literal(" ".join(f"{v:.6g}" for v in features.vector))),
                (model, PROV.generatedAtTime, at),
                (model, PROV.wasAttributedTo, me),
            ])
        others = {m.model for m in views} - self._taught_or_confirmed_by(me)
        return NamingResult(word, new_word, new_model, others_differ=new_model and bool(others))

    def _taught_or_confirmed_by(self, robot: URIRef) -> set[URIRef]:
        rows = self.memory.query(_OWN_MODELS, {"robot": robot}).rows
        return {as_iri(row["model"]) for row in rows}

    def confirm(self, model: URIRef) -> None:
        """This robot's person said an object that looks like `model` is its name: no need to ask again."""
        self.memory.add(GraphName.MODELS, [(model, ELI.confirmedBy, robot_iri(self.memory.robot))])

    def correct(self, heard: str, intended: str) -> WordEntry | None:
        """'offering means aspirin': respell the word, keep the misheard form as a hidden label."""
        word = self.find_word(heard)
        if word is None:
            return None
        self.memory.remove(GraphName.LEXICON, (word.iri, SKOS.prefLabel, None))
        intended = normalize_name(intended)
        self.memory.add(GraphName.LEXICON, [(word.iri, SKOS.prefLabel, Literal(intended)),
                                            (word.iri, SKOS.hiddenLabel, Literal(word.label))])
        return WordEntry(word.iri, intended, word.category)
