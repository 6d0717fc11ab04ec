"""The session's read of the standing orders (orders/store.py ConditionCache) is kept between
perception cycles only while nothing this process does could have changed an order."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import pytest
from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from eli_kg.memory import GraphName, Memory
from eli_kg.orders import store
from eli_kg.orders.source import due_now
from eli_kg.orders.terms import ORDER

NOW = datetime(2026, 12, 22, 8, 0, tzinfo=timezone.utc)


@pytest.fixture(params=["folder", "memory:"])
def memory(request: pytest.FixtureRequest, tmp_path):
    with Memory.open(str(tmp_path / "store") if request.param == "folder" else "memory:") as opened:
        yield opened


@pytest.fixture
def reads(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """How often the orders were read from memory."""
    counted: list[int] = []
    read = store.conditions

    def counting(memory: Memory) -> list[store.StandingOrder]:
        counted.append(1)
        return read(memory)

    monkeypatch.setattr(store, "conditions", counting)
    return counted


def reminder(memory: Memory, due: datetime) -> URIRef:
    iri = store.new_iri()
    store.put(memory, store.StandingOrder(iri, store.CLOCK, store.REMIND, NOW, due=due, hour="nine",
                                          task="take your pills"))
    return iri


def test_the_orders_are_read_once_while_only_other_graphs_change(memory: Memory, reads: list[int]) -> None:
    reminder(memory, NOW + timedelta(hours=1))
    cache = store.ConditionCache()
    for minute in range(5):  # perception cycles: the scene graph is rewritten each time
        memory.replace_graph(GraphName.SCENE, [(URIRef(f"urn:x:{minute}"), ORDER.dueHour, Literal("x"))])
        assert due_now(memory, NOW + timedelta(minutes=minute), cache) is None
    assert len(reads) == 1


def test_an_order_set_or_carried_out_is_seen_at_the_next_cycle(memory: Memory, reads: list[int]) -> None:
    cache = store.ConditionCache()
    assert due_now(memory, NOW, cache) is None
    reminder(memory, NOW)
    due = due_now(memory, NOW, cache)
    assert due is not None and due.fields["task"] == "take your pills"
    assert due_now(memory, NOW, cache) is None  # one-shot: ended when said, and the cache knows
    assert len(reads) == 3


def test_an_order_cancelled_by_a_sparql_update_is_not_due(memory: Memory) -> None:
    iri = reminder(memory, NOW)
    cache = store.ConditionCache()
    assert [o.iri for o in cache.conditions(memory)] == [iri]
    memory.update(f"INSERT DATA {{ GRAPH <{memory.iri(GraphName.MOTIVATION)}> "
                  f"{{ <{iri}> <{ORDER.cancelledAt}> \"{NOW.isoformat()}\"^^<{XSD.dateTime}> }} }}")
    assert cache.conditions(memory) == []
    assert due_now(memory, NOW, cache) is None


def test_an_order_whose_setting_was_rolled_back_is_gone_from_the_read(memory: Memory) -> None:
    cache = store.ConditionCache()
    with pytest.raises(RuntimeError), memory.transaction():
        reminder(memory, NOW)
        assert len(cache.conditions(memory)) == 1  # read inside the turn that then fails
        raise RuntimeError("the turn failed")
    assert cache.conditions(memory) == []
