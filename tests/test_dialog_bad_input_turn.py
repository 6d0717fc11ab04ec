"""A turn that fails part way leaves no trace of itself in memory, not even its utterance."""

from __future__ import annotations

import pytest

from bad_input_support import all_quads
from eli_kg.memory import GraphName
from test_dialog_edits import make_agent
from eli_kg.paths import GRAMMAR_DIR, RULES_DIR


class ArmFault(RuntimeError):
    pass


def test_a_turn_whose_robot_fails_adds_nothing_to_memory(memory):
    agent = make_agent(memory, RULES_DIR, GRAMMAR_DIR)
    assert agent.turn("Eli, what color is the object on the left?").say == "It's blue."
    before, dialog_before = all_quads(memory), set(memory.graph(GraphName.DIALOG))

    def broken_run(*_args, **_kwargs):
        raise ArmFault("the arm's controller stopped answering")

    agent.services.robot.run = broken_run
    with pytest.raises(ArmFault):
        agent.turn("Eli, grab the blue object.")
    assert set(memory.graph(GraphName.DIALOG)) == dialog_before
    assert not any("grab the blue object" in str(o) for o in memory.graph(GraphName.DIALOG).objects())
    assert all_quads(memory) == before
