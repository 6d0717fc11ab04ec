"""Standing orders carried out by the session (issue 22 item 3), where the motivation engine
does not carry them: at a pointing gesture ("whenever I point at something, tell me its color",
"wait until I point, then grab it"), and at every clock step and perception cycle of a session
without motivation (`eli chat --no-motivation` turns off the robot's own offers, not the
orders the person gave).

A pointing order is done as if the person had said its request about the object pointed at
("grab it", "what color is it?"): the same handler, rules, clutter checks and supervisor, in a
turn of its own whose record has "utterance": null.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol

from rdflib import URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.state import DialogState
from eli_kg.orders.source import due_now, due_on_pointing
from eli_kg.orders.store import StandingOrder

# POINTED (grammar/orders.grammar) -> the slots of the question it asks about "it"
_ASKS: Mapping[str, Mapping[str, str]] = {"tell_color": {"QUERY": "what_color"}, "tell_name": {"QUERY": "what_is"}}
POINTED_ACTIONS = frozenset(_ASKS) | {"it_command"}


class OwnTurns(Protocol):
    """The agent's turn for a request the robot makes of its own accord (eli_kg/dialog/agent.py)."""

    def own_turn(self, slots: Mapping[str, str], focus: URIRef) -> TurnRecord: ...


def action_slots(pointed: str | None, command: str | None) -> dict[str, str] | None:
    """The slots of the request a pointing order makes about the object pointed at ("it"), or
    None when the order names nothing this code can do."""
    if pointed == "it_command":
        return {"CMD": command, "PRON": "it"} if command else None
    asks = _ASKS.get(pointed or "")
    return {**asks, "PRON": "it"} if asks is not None else None


def pointed_turns(agent: OwnTurns, services: Services, state: DialogState, target: URIRef) -> tuple[TurnRecord, ...]:
    """At a gesture that picked out `target`: every order waiting for one, oldest first, each a
    turn of its own. None while the robot's question waits (the gesture may be its answer)."""
    if state.pending is not None:
        return ()
    orders = due_on_pointing(services.memory, services.clock.now().astimezone(), target)
    return tuple(agent.own_turn(slots, target) for slots in map(_slots_of, orders) if slots is not None)


def _slots_of(order: StandingOrder) -> dict[str, str] | None:
    """The request the order makes about "it"; with later steps, a sequence of them ("grab it
    and give it to me"), each step vetted as if said alone and stopped at the first that fails."""
    first = action_slots(order.pointed_action, order.pointed_command)
    if first is None or not order.then:
        return first
    slots = {"SEQUENCE": order.doing or "", "DO": "", **first}
    for n, step in enumerate(order.then, start=1):
        slots |= {f"STEP{n}-JOIN": "then", f"STEP{n}-DO": step.words, f"STEP{n}-CMD": step.command,
                  f"STEP{n}-PRON": "it"}
    return slots


def standing_turn(services: Services, state: DialogState) -> TurnRecord | None:
    """Without motivation, the orders due at a clock step or perception cycle, said as the
    initiative source `standing` says them (at most one a cycle, never over a waiting question)."""
    if state.pending is not None:
        return None
    due = due_now(services.memory, services.clock.now().astimezone(), services.order_conditions)
    if due is None:
        return None
    return TurnRecord(None, "", {}, services.replies.say(due.reply, **due.fields), (), DecisionCode.ORDER_DUE)
