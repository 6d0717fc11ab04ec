"""Dialog state in the dialog graph: focus, the pending question, the last suggestion.

Nothing about the conversation lives in Python between turns: a new process on the same
memory carries on where the last one stopped.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rdflib import Literal, URIRef
from rdflib.term import Identifier
from rdflib.namespace import RDF

from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.backend import Triple
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import DIALOG_STATE_IRI, ELI

FOCUS_KEPT = 8  # how many recently mentioned objects the dialog graph remembers

_READ = read_query(__file__, "dialog_state")
_FOCUS = read_query(__file__, "focus_order")


@dataclass(frozen=True)
class DialogState:
    """What the conversation has established so far."""

    focus: tuple[URIRef, ...] = ()  # most recent first
    next_focus_order: int = 1
    pending: str | None = None  # "suggest" | "which" | "offer" | "heard" | "confirm_name" ...: the robot asked something
    pending_utterance: URIRef | None = None  # the request the question is about
    suggested: URIRef | None = None
    asked_about: tuple[URIRef, ...] = ()
    offered_item: str | None = None  # a counter-proposal waiting for "yes"
    asked_item: str | None = None  # the item asked about ("Is Excedrin a medicine?")
    open_procedure: URIRef | None = None  # a verb being taught


@dataclass(frozen=True)
class StateChange:
    """How one turn changes the dialog state; applied in the turn's transaction."""

    focus: URIRef | None = None
    ask: str | None = None  # a new pending question kind, or None to clear it
    ask_utterance: URIRef | None = None
    suggested: URIRef | None = None
    asked_about: tuple[URIRef, ...] = ()
    offered_item: str | None = None
    asked_item: str | None = None
    keep_pending: bool = False  # leave the pending question as it is
    open_procedure: URIRef | None = None
    close_procedure: bool = False
    extra: tuple[Triple, ...] = field(default_factory=tuple)


def read_state(memory: Memory) -> DialogState:
    values: dict[str, list[Identifier]] = {}
    for row in memory.query(_READ, {"state": DIALOG_STATE_IRI}).rows:
        values.setdefault(str(row["p"]), []).append(row["o"])

    def one(prop: URIRef) -> Identifier | None:
        found = values.get(str(prop))
        return found[0] if found else None

    def one_iri(prop: URIRef) -> URIRef | None:
        found = one(prop)
        return as_iri(found) if found is not None else None

    focus_rows = memory.query(_FOCUS).rows
    focus = tuple(as_iri(row["object"]) for row in focus_rows)
    next_order = (int(focus_rows[0]["order"]) + 1) if focus_rows else 1
    pending = one(ELI.pendingQuestion)
    offered = one(ELI.offeredItem)
    asked_item = one(ELI.askedItem)
    return DialogState(
        focus=focus,
        next_focus_order=next_order,
        pending=str(pending) if pending is not None else None,
        pending_utterance=one_iri(ELI.pendingUtterance),
        suggested=one_iri(ELI.suggested),
        asked_about=tuple(as_iri(v) for v in values.get(str(ELI.askedAbout), ())),
        offered_item=str(offered) if offered is not None else None,
        asked_item=str(asked_item) if asked_item is not None else None,
        open_procedure=one_iri(ELI.openProcedure),
    )


def apply_change(memory: Memory, state: DialogState, change: StateChange) -> None:
    """Write one turn's change of dialog state (call inside the turn's transaction)."""
    dialog = GraphName.DIALOG
    memory.add(dialog, [(DIALOG_STATE_IRI, RDF.type, ELI.DialogState)])
    if change.focus is not None:
        memory.remove(dialog, (change.focus, ELI.focusOrder, None))
        memory.add(dialog, [(change.focus, ELI.focusOrder, Literal(state.next_focus_order))])
        for old in [f for f in state.focus if f != change.focus][FOCUS_KEPT - 1:]:
            memory.remove(dialog, (old, ELI.focusOrder, None))
    if not change.keep_pending:
        for prop in (ELI.pendingQuestion, ELI.pendingUtterance, ELI.suggested, ELI.askedAbout, ELI.offeredItem, ELI.askedItem):
            memory.remove(dialog, (DIALOG_STATE_IRI, prop, None))
        if change.ask is not None:
            memory.add(dialog, [(DIALOG_STATE_IRI, ELI.pendingQuestion, Literal(change.ask))])
            if change.ask_utterance is not None:
                memory.add(dialog, [(DIALOG_STATE_IRI, ELI.pendingUtterance, change.ask_utterance)])
            if change.suggested is not None:
                memory.add(dialog, [(DIALOG_STATE_IRI, ELI.suggested, change.suggested)])
            memory.add(dialog, [(DIALOG_STATE_IRI, ELI.askedAbout, obj) for obj in change.asked_about])
            if change.offered_item is not None:
                memory.add(dialog, [(DIALOG_STATE_IRI, ELI.offeredItem, Literal(change.offered_item))])
            if change.asked_item is not None:
                memory.add(dialog, [(DIALOG_STATE_IRI, ELI.askedItem, Literal(change.asked_item))])
    if change.open_procedure is not None:
        memory.remove(dialog, (DIALOG_STATE_IRI, ELI.openProcedure, None))
        memory.add(dialog, [(DIALOG_STATE_IRI, ELI.openProcedure, change.open_procedure)])
    if change.close_procedure:
        memory.remove(dialog, (DIALOG_STATE_IRI, ELI.openProcedure, None))
    if change.extra:
        memory.add(dialog, list(change.extra))


def forget_conversation(memory: Memory) -> None:
    """A new conversation (or a rearranged table): no focus, no pending question.

    Learned words, models, procedures and an unfinished lesson stay.
    """
    dialog = GraphName.DIALOG
    memory.remove(dialog, (None, ELI.focusOrder, None))
    for prop in (ELI.pendingQuestion, ELI.pendingUtterance, ELI.suggested, ELI.askedAbout, ELI.offeredItem, ELI.askedItem):
        memory.remove(dialog, (DIALOG_STATE_IRI, prop, None))
