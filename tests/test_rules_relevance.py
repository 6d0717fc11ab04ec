"""Leaving out the rules that cannot fire (eli_kg/reasoning/relevance.py) changes no decision:
every solve of a dialog on a table of seven - relations, nested landmarks, comparisons, grades,
counts, yes/no questions, a taught rule, placing's landmark - gives the same shown atoms with
the live rules as with the whole program, and the live program is smaller when the request
asks for no relation."""

from __future__ import annotations

import pytest

from eli_kg.clingo_runner import solve
from eli_kg.reasoning import Reasoner, RuleBook
from eli_kg.reasoning.relevance import Relevance, fact_signatures

from conftest import chat_session

LINES = (
    "Eli, point at the bottle next to the blue block.",
    "Eli, point at the can between the two white things.",
    "Eli, point at the block behind the cup next to the green ball.",
    "Eli, point at the tallest bottle.",
    "Eli, point at the big white object.",
    "Eli, point at the one on the far right.",
    "Eli, what is next to the white box?",
    "Eli, is the red block taller than the green thing?",
    "Eli, which is bigger, the yellow one or the blue one?",
    "Eli, how many big things do you see?",
    "Eli, is there a red thing?",
    "Eli, what do you see?",
    "Eli, what color are the big ones?",
    "Eli, never touch the red block.",
    "Eli, grab the red block.",
    "Eli, put the white bottle next to the white thing.",
    "Eli, what color is the object on the left?",
)


def test_the_live_rules_decide_as_the_whole_program_does(tmp_path, monkeypatch):
    solved: list[tuple[int, int]] = []
    live_solve = Reasoner.solve

    def both(self: Reasoner, facts: str):
        whole = solve(self.rules.texts, facts, self.constants)
        live = live_solve(self, facts)
        assert sorted(map(str, live.shown)) == sorted(map(str, whole.shown)), facts
        solved.append((sum(len(p.parsed[0] or ()) for p in self.relevance.live(self.rules.texts, facts)),
                       sum(len(p.parsed[0] or ()) for p in self.rules.texts)))
        return live

    monkeypatch.setattr(Reasoner, "solve", both)
    with chat_session("spatial7", "memory:", tmp_path / "lifelog") as session:
        for line in LINES:
            session.say(line)
    assert len(solved) >= len(LINES)
    assert min(live for live, _whole in solved) < min(whole for _live, whole in solved) * 3 // 4


@pytest.mark.parametrize(("facts", "signature"), [
    ("want(color,red).", ("want", "color")),
    ("ground(1,o3).", ("ground", "1")),
    ("looks_like(o1,\"st. john's wort\").", ("looks_like", "o1")),
    ("name_kind(\"aspirin\",pain).", ("name_kind", None)),
    ("grading.", ("grading", None)),
])
def test_fact_signatures_read_name_and_first_constant(facts, signature):
    assert signature in fact_signatures(facts)


def test_a_program_it_cannot_read_is_kept_whole():
    from pathlib import Path

    from eli_kg.clingo_runner import RuleText

    choice = RuleText(Path("choice.lp"), "{ pick(X) } :- item(X). item(1). never(X) :- absent(X).")
    assert Relevance().live([choice], "item(2).") == (choice,)
    plain = RuleText(Path("plain.lp"), "never(X) :- absent(X). seen(X) :- item(X).")
    (kept,) = Relevance().live([plain], "item(2).")
    assert [str(s) for s in kept.parsed[0] or ()][1:] == ["seen(X) :- item(X)."]  # after #program base.
    assert str(solve([kept], "item(2).").shown) == str(solve([plain], "item(2).").shown)
