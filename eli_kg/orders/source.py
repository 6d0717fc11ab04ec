"""Which standing order is due: at every clock step and perception cycle (through the initiative
source `standing`, eli_kg/motivation/initiative.py), the active orders and what is on the table
go to rules/standing_orders.lp as facts; each order it finds due is said of the robot's own accord ("I see the Tylenol.", "It's nine o'clock. Time to take
your pills.") and a one-shot order ends (eli:doneAt) when said. At a pointing gesture the orders
that wait for one are due (`due_on_pointing`); the session carries them out (eli_kg/dialog/standing.py)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime, timezone

from rdflib import Literal, URIRef
from rdflib.namespace import RDF, SKOS

from eli_kg.clingo_runner import RuleText, name_term, read_rules, solve
from eli_kg.memory import GraphName, Memory
from eli_kg.orders import store
from eli_kg.orders.store import CLOCK, POINTED, SEES, ConditionCache, StandingOrder
from eli_kg.paths import RULES_DIR
from eli_kg.vocab import ELI, ELI_NS

ORDER_RULES = RULES_DIR / "standing_orders.lp"
_SHAPES = {"box": "box", "cylinder": "round"}  # a solid's footprint -> the shape word's value
_EPOCH = datetime(1970, 1, 1, tzinfo=timezone.utc)


def load_program() -> RuleText:
    return read_rules(ORDER_RULES)  # read when orders wait (a small file; edits apply at the next cycle)


def epoch_minute(at: datetime) -> int:
    return int((at - _EPOCH).total_seconds() // 60)


def order_facts(orders: list[StandingOrder], now: datetime) -> list[str]:
    lines = [f"now({epoch_minute(now)})."]
    for number, order in enumerate(orders):
        if order.condition == SEES and order.watched is not None:
            lines.append(f"sees_order({number}).")
        elif order.condition == CLOCK and order.due is not None:
            lines.append(f"clock_order({number},{epoch_minute(order.due)}).")
        elif order.condition == POINTED:
            lines.append(f"point_order({number}).")
        w = order.watched  # what a "sees" order looks for, or what a pointing order's gesture must pick out
        if w is not None and order.condition in (SEES, POINTED):
            lines += [f"want({number},{attribute},{name_term(value)})." for attribute, value in
                      (("name", w.name), ("color", w.color), ("shape", w.shape)) if value is not None]
    return lines


def table_facts(memory: Memory, pointed: URIRef | None = None) -> list[str]:
    """What is on the table now, from the scene graph: each object's colour, shape and learned
    name; with `pointed`, which of them the gesture picked out."""
    scene, models, lexicon = (memory.graph(g) for g in (GraphName.SCENE, GraphName.MODELS, GraphName.LEXICON))
    lines: list[str] = []
    for number, node in enumerate(sorted(scene.subjects(RDF.type, ELI.SceneObject), key=str)):
        lines.append(f"object({number}).")
        if pointed is not None and node == pointed:
            lines.append(f"pointed({number}).")
        color = scene.value(node, ELI.dominantColor)
        if color is not None and str(color).startswith(ELI_NS):
            lines.append(f"has({number},color,{name_term(str(color)[len(ELI_NS):])}).")
        solid = scene.value(node, ELI.solidShape)
        if solid is not None and str(solid) in _SHAPES:
            lines.append(f"has({number},shape,{name_term(_SHAPES[str(solid)])}).")
        model = scene.value(node, ELI.looksLike)
        word = models.value(model, ELI.namesWord) if model is not None else None
        name = lexicon.value(word, SKOS.prefLabel) if word is not None else None
        if isinstance(name, Literal):
            lines.append(f"has({number},name,{name_term(str(name))}).")
    return lines


def due_orders(orders: list[StandingOrder], memory: Memory, now: datetime, program: RuleText,
               pointed: URIRef | None = None) -> list[StandingOrder]:
    """The orders the rules find due now; with `pointed`, at a gesture that picked out that object."""
    facts = order_facts(orders, now)
    if any(order.condition == SEES for order in orders) or pointed is not None:
        table = table_facts(memory, pointed)
        # an object the scene graph does not hold still satisfies the orders about any object
        facts += table if pointed is None or any(line.startswith("pointed(") for line in table) else \
            table + ["pointed(gesture)."]
    shown = solve([program], "\n".join(facts)).shown
    numbers = sorted({s.arguments[0].number for s in shown if s.name == "due"})
    return [orders[n] for n in numbers]


@dataclass(frozen=True)
class DueOrder:
    """An order to carry out now: the reply key and its fields (the session says it as a notice)."""

    order: URIRef
    reply: str
    fields: Mapping[str, str]


def due_now(memory: Memory, now: datetime, cache: ConditionCache | None = None) -> DueOrder | None:
    """The oldest order due now (one a cycle: the session says at most one thing); a one-shot
    order ends as it is found due, so it is said once. `cache`: the session's read of the orders."""
    # an order waiting for a gesture is never due at a cycle: its want/3 facts are left unground
    read = cache.conditions(memory) if cache is not None else store.conditions(memory)
    orders = [o for o in read if o.condition != POINTED]
    due = due_orders(orders, memory, now, load_program()) if orders else []
    if not due:
        return None  # nothing waits, or nothing holds yet
    order = next(o for o in store.active(memory) if o.iri == due[0].iri)  # read whole: what to say
    if order.condition == SEES and order.watched is not None:
        found = DueOrder(order.iri, "order_seen", {"what": order.watched.words})
    else:
        found = DueOrder(order.iri, "order_reminder", {"hour": order.hour or "", "task": order.task or ""})
    if order.one_shot:
        with memory.transaction():
            store.end(memory, order.iri, now)
    return found


def due_on_pointing(memory: Memory, now: datetime, target: URIRef) -> list[StandingOrder]:
    """The orders that wait for a pointing gesture, at one that picked out `target`: those about
    any object and those whose description it fits, oldest first, read whole (each is carried
    out on that object); a one-shot order ends here. The others wait for a gesture that fits."""
    waiting = [o for o in store.conditions(memory) if o.condition == POINTED]
    due = {o.iri for o in due_orders(waiting, memory, now, load_program(), pointed=target)} if waiting else set()
    found = [o for o in store.active(memory) if o.iri in due]
    ended = [o for o in found if o.one_shot]
    if ended:
        with memory.transaction():
            for order in ended:
                store.end(memory, order.iri, now)
    return found
