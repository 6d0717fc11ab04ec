"""The motivation program kept grounded between perception cycles concludes, at every moment,
what one fresh solve of rules/motivation.lp concludes (and grounds again only when the
triples' facts change)."""

from __future__ import annotations

from datetime import datetime, timedelta

from eli_kg.dialog.own_accord import Motivation
from eli_kg.memory import Memory
from eli_kg.motivation.cycle import CycleSolver
from eli_kg.motivation.graph import Action, Event
from eli_kg.motivation.rules import Moment, conclude, facts, triple_facts
from eli_kg.motivation.timeband import minute_of

HABITS = (("Tylenol", 9, 0), ("Tums", 13, 30), ("aspirin", 23, 50))


def test_the_grounded_program_concludes_what_a_fresh_solve_does():
    with Memory.open("memory:") as memory:
        motivation = Motivation(memory)
        for day in (5, 6, 7):
            for item, hour, minute in HABITS:
                motivation.record_events([(Event("request", item), Action("HandOff", item, "hand_give"))], None,
                                         frozenset({item}), datetime(2026, 1, day, hour, minute).astimezone())
        graph, settings, program = motivation.graph, motivation.settings, motivation.program
        solver = CycleSolver(program, settings)
        tables = (frozenset({"Tylenol", "Tums", "aspirin"}), frozenset({"Tums"}), frozenset())
        start, concluded = datetime(2026, 1, 8, 0, 0).astimezone(), 0
        for step in range(0, 24 * 60, 5):
            at = start + timedelta(minutes=step)
            for n, table in enumerate(tables):
                moment = Moment(at, table, pending=step % 3 == 0 and n == 0)
                fresh = conclude(program, facts(graph, moment, settings), settings)
                kept = solver.conclude(triple_facts(graph, moment, settings),
                                       frozenset(t.situation.minute or 0 for t in graph.triples.values()),
                                       frozenset(name for t in graph.triples.values() for name in t.situation.on_table),
                                       minute_of(at), table, moment.pending)
                assert sorted(kept.latch) == sorted(fresh.latch), at
                assert sorted(kept.propose) == sorted(fresh.propose), at
                assert sorted(kept.attend) == sorted(fresh.attend), at
                concluded += len(fresh.propose) + len(fresh.attend)
        assert concluded > 0  # the day had offers and remarks to agree on
        assert solver.groundings <= 1 + len(HABITS)  # again only when a habit's day turned
