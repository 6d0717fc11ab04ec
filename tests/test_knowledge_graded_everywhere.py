"""A graded prohibition ("usually don't give me the Tums") is asked about wherever the arm would
act on it: a learned verb's step and a sequence's step as well as a plain command; "yes" does it
that once, and the rule holds again the next time, across a restart."""

from __future__ import annotations

import math

from tests.conftest import chat_session


def handed(record) -> list[str]:
    """What the physics says the hand was given this turn (scene-file ids)."""
    return [a.truth for a in record.actions if a.routine == "HandOff" and a.status == "done"]


def test_a_learned_verb_meets_a_graded_rule_asks_and_yes_hands_it_over_once(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Tums.").decision == "learn:noun"
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        session.say("Eli, let me show you how to serve something.")
        assert handed(session.say("Eli, give me the Tylenol.")) == ["tylenol"]
        assert session.say("Eli, that is how you serve something.").decision == "learn:verb"
        assert session.say("Eli, usually don't give me the Tums.").decision == "learn:rule"
    with chat_session("fig19", store, lifelog_dir) as session:
        start = session.robot.world.pose("tums")
        asked = session.say("Eli, serve the Tums.")
        assert asked.say == "You told me usually not to give you the Tums. Shall I do it anyway?"
        assert asked.decision == "ask:rule_caution" and handed(asked) == []
        end = session.robot.world.pose("tums")
        assert math.hypot(end.x - start.x, end.y - start.y) < 0.02  # the arm did not take it
        assert session.say("Eli, why did you ask?").say == "Because you told me usually not to give you the Tums."
        assert session.say("Eli, serve the Tums.").decision == "ask:rule_caution"
        assert handed(session.say("yes")) == ["tums"]


def test_a_sequence_step_meets_a_graded_rule_and_asks(tmp_path, lifelog_dir):
    with chat_session("fig19", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Tums.").decision == "learn:noun"
        assert session.say("Eli, usually don't give me the Tums.").decision == "learn:rule"
        record = session.say("Eli, point at the object on the left and then give me the Tums.")
        assert record.say.startswith("You told me usually not to give you the Tums. Shall I do it anyway?")
        assert handed(record) == []
        assert handed(session.say("yes")) == ["tums"]
