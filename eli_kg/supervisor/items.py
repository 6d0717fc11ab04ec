"""What an item proposed for a hand-over is, as far as the supervisor can tell.

A name the taxonomy or the formulary knows is that drug. Otherwise what the person told
the robot counts (the robot sends it as a class IRI, `Proposal.item_kind`): a class of
the taxonomy, the taxonomy's root ("a medicine", of no known class), or not a medication
at all. A name nobody has said anything about is unknown, and unknown is never safe.
"""

from __future__ import annotations

from dataclasses import dataclass

from eli_kg.supervisor.knowledge import ROOT_CLASS, DrugEntry, DrugTaxonomy
from eli_kg.vocab import DRUG_NS, ELI

NOT_MEDICATION = str(ELI.NotMedication)
UNCLASSIFIED_MEDICATION = DRUG_NS + ROOT_CLASS


@dataclass(frozen=True)
class ItemIdentity:
    """The drug an item is (None when it is none), or why that cannot be said."""

    entry: DrugEntry | None
    unknown: bool = False  # named, but nobody said what it is: ask the person first
    unclassified: bool = False  # a medicine of no class the taxonomy knows: no known safe dose


def identify(taxonomy: DrugTaxonomy, name: str | None, kind: str | None) -> ItemIdentity:
    """The item's identity from its name first, then from the kind the person told."""
    entry = taxonomy.lookup(name)
    if entry is not None:
        return ItemIdentity(entry)
    if name is None or kind == NOT_MEDICATION:
        return ItemIdentity(None)  # an unnamed object, or one the person said is no medicine
    told = taxonomy.by_iri(kind) if kind else None
    if told is None:
        return ItemIdentity(None, unknown=True)
    as_told = DrugEntry(name, told.iri, told.classes, told.most_specific, told.group)
    return ItemIdentity(as_told, unclassified=told.iri == UNCLASSIFIED_MEDICATION)
