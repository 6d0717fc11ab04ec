"""Edits to rules/ and grammar/ take effect between turns; a broken edit is named by file
and line, and the robot goes on with the last good version."""

from __future__ import annotations

import shutil
from pathlib import Path

from conftest import detected, percept
from eli_kg.bench.turn import StillRobot
from eli_kg.clock import FixedClock
from eli_kg.dialog.agent import Agent
from eli_kg.commands import CommandTable
from eli_kg.dialog.context import Services
from eli_kg.replies import Replies
from eli_kg.language import Grammar
from eli_kg.learning.nouns import Nouns
from eli_kg.learning.procedures import ProcedureStore
from eli_kg.paths import GRAMMAR_DIR, RULES_DIR
from eli_kg.reasoning import Reasoner, RuleBook
from eli_kg.reasoning.facts import FactBuilder

TABLE = percept(detected(0, 100, (-0.1, 0.0), {"blue": 1.0}), detected(1, 300, (0.1, 0.0), {"white": 1.0}))


def make_agent(memory, rules: Path, grammar: Path) -> Agent:
    robot = StillRobot()
    services = Services(memory=memory, robot=robot, clock=FixedClock(), vetter=None,
                        reasoner=Reasoner(RuleBook(rules)), facts=FactBuilder(memory, robot.limits),
                        replies=Replies.load(), commands=CommandTable.load(), nouns=Nouns(memory),
                        procedures=ProcedureStore(memory))
    looks = iter([TABLE])
    return Agent(services, Grammar.load(grammar), lambda: next(looks, None), grammar_folder=grammar)


def copy(folder: Path, into: Path) -> Path:
    shutil.copytree(folder, into)
    return into


def test_a_broken_rules_edit_is_reported_and_the_old_rules_answer(memory, tmp_path):
    rules = copy(RULES_DIR, tmp_path / "rules")
    agent = make_agent(memory, rules, GRAMMAR_DIR)
    assert agent.turn("Eli, what color is the object on the left?").say == "It's blue."
    (rules / "reference.lp").write_text((rules / "reference.lp").read_text() + "\nposition(O,left) :- base(O)\n")
    record = agent.turn("Eli, what color is the object on the left?")
    assert record.say == "It's blue."
    assert any(str(rules / "reference.lp") in w and "previous rules" in w for w in record.warnings)


def test_a_rules_edit_changes_what_left_means(memory, tmp_path):
    rules = copy(RULES_DIR, tmp_path / "rules")
    agent = make_agent(memory, rules, GRAMMAR_DIR)
    text = (rules / "reference.lp").read_text()
    swapped = text.replace("position(O,left) :- base(O), image_x(O,X), leftmost_x(X).",
                           "position(O,left) :- base(O), image_x(O,X), rightmost_x(X).")
    assert swapped != text
    (rules / "reference.lp").write_text(swapped)
    assert agent.turn("Eli, what color is the object on the left?").say == "It's white."


def test_a_broken_grammar_edit_is_reported_and_the_old_grammar_parses(memory, tmp_path):
    grammar = copy(GRAMMAR_DIR, tmp_path / "grammar")
    agent = make_agent(memory, RULES_DIR, grammar)
    (grammar / "commands.grammar").write_text((grammar / "commands.grammar").read_text() + "\n=[broken\n")
    record = agent.turn("Eli, what color is the object on the left?")
    assert record.say == "It's blue."
    assert any("commands.grammar" in w and "previous grammar" in w for w in record.warnings)


def test_a_grammar_edit_adds_a_synonym_without_a_restart(memory, tmp_path):
    grammar = copy(GRAMMAR_DIR, tmp_path / "grammar")
    agent = make_agent(memory, RULES_DIR, grammar)
    assert agent.turn("Eli, snatch the blue thing.").slots == {"VERB": "snatch", "COLOR": "blue"}  # a verb to learn
    text = (grammar / "commands.grammar").read_text()
    assert "=[hand_grab]\ngrab\n" in text
    (grammar / "commands.grammar").write_text(text.replace("=[hand_grab]\ngrab\n", "=[hand_grab]\ngrab\nsnatch\n"))
    record = agent.turn("Eli, snatch the blue thing.")
    assert record.slots == {"CMD": "hand_grab", "COLOR": "blue"}
