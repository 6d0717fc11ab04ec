"""Robots of a fleet on one memory server share their motivation triples without a restart:
what robot A learned of a person's habit, robot B (whose session was open all along) offers."""

from __future__ import annotations

from datetime import datetime

from eli_kg.dialog.own_accord import Motivation
from eli_kg.memory import Memory
from eli_kg.motivation import initiative
from eli_kg.motivation.graph import Action, Event

TABLE = frozenset({"Tylenol"})


def _offers(motivation: Motivation, at: datetime) -> list[str]:
    ctx = initiative.InitiativeContext(at, TABLE, False, motivation.graph.memory, motivation.graph,
                                       motivation.settings, motivation.program)
    return [act.item or "" for act in initiative.habits(ctx) if act.kind == initiative.OFFER]


def test_robot_b_offers_what_robot_a_learned_while_both_run(oxigraph):
    with Memory.open(oxigraph.setting, robot="room-a") as memory_a, \
            Memory.open(oxigraph.setting, robot="room-b") as memory_b:
        robot_a, robot_b = Motivation(memory_a), Motivation(memory_b)
        for day in (5, 6, 7):  # the person asks robot A each morning
            robot_a.record_events([(Event("request", "Tylenol"), Action("HandOff", "Tylenol", "hand_give"))],
                                  None, TABLE, datetime(2026, 1, day, 9, 0).astimezone())
        morning = datetime(2026, 1, 8, 8, 52).astimezone()
        assert _offers(robot_b, morning) == []  # B read the graph before A learned anything
        assert robot_b.graph.refresh() is True  # its next own-accord chance reads it again
        assert _offers(robot_b, morning) == ["Tylenol"]
        assert robot_a.graph.refresh() is True  # B latched a desire: A sees it, and nothing else moved
        assert robot_a.graph.refresh() is False


def test_a_robot_alone_never_reads_its_motivation_graph_again(memory):
    motivation = Motivation(memory)
    motivation.record_events([(Event("request", "Tylenol"), Action("HandOff", "Tylenol", "hand_give"))],
                             None, TABLE, datetime(2026, 1, 5, 9, 0).astimezone())
    assert motivation.graph.refresh() is False and len(motivation.graph.triples) == 1
