"""What named items are, as the person said: "Excedrin is a kind of aspirin", "Zorvex is no medicine".

Stored as `eli:itemKind` on the learned word (lexicon graph): a class of the drug taxonomy
(the ontology as memory holds it), the taxonomy's root for a medicine of unknown class, or
eli:NotMedication. The robot sends it to the supervisor with every hand-over of that item.
"""

from __future__ import annotations


from rdflib import Literal, URIRef
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import DRUG_NS, ELI

MEDICATION = URIRef(DRUG_NS + "Drug")  # "it is a medicine", of no class the robot was told
NOT_MEDICATION = ELI.NotMedication
_KIND_BY_WORD = read_query(__file__, "kind_by_word")
_ITEM_KIND = read_query(__file__, "item_kind")


class ItemKinds:
    """Reads and writes what learned names denote, through memory (the only state)."""

    def __init__(self, memory: Memory):
        self.memory = memory

    def kind_of(self, word: URIRef) -> URIRef | None:
        """What the person said this learned word's item is, or None if never said."""
        rows = self.memory.query(_ITEM_KIND, {"word": word}).rows
        return as_iri(rows[0]["kind"]) if rows else None

    def kind_named(self, text: str) -> URIRef | None:
        """The taxonomy class a kind word or brand name stands for ("aspirin", "Tylenol")."""
        rows = self.memory.query(_KIND_BY_WORD, {"wanted": Literal(" ".join(text.split()))}).rows
        kinds: list[URIRef | None] = [as_iri(row["kind"]) for row in rows]
        specific = [k for k in kinds if k != MEDICATION]  # a brand's class, not just "drug"
        return (specific or kinds or [None])[0]

    def tell(self, word: URIRef, kind: URIRef) -> None:
        """Record (replacing any earlier answer) what the item `word` names is."""
        self.memory.remove(GraphName.LEXICON, (word, ELI.itemKind, None))
        self.memory.add(GraphName.LEXICON, [(word, ELI.itemKind, kind)])
