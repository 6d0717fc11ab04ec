"""A question one step of a learned verb asks (a graded rule's caution, "is Zorvex a medicine?")
is answered, and the verb goes on from that step: the steps done before it are not done again."""

from __future__ import annotations

from tests.conftest import chat_session


def routines(record) -> list[tuple[str, str | None]]:
    """The routines the arm ran this turn (done), with the scene-file id of what each was about."""
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


def test_yes_to_a_caution_in_a_learned_verb_goes_on_from_that_step(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Tums.").decision == "learn:noun"
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        session.say("Eli, let me show you how to serve something.")
        assert routines(session.say("Eli, point at the Tylenol.")) == [("TablePoint", "tylenol")]
        assert routines(session.say("Eli, give me the Tylenol.")) == [("HandOff", "tylenol")]
        assert session.say("Eli, that is how you serve something.").decision == "learn:verb"
        assert session.say("Eli, usually don't give me the Tums.").decision == "learn:rule"
    with chat_session("fig19", store, lifelog_dir) as session:  # a restart: verb and rule in memory
        asked = session.say("Eli, serve the Tums.")
        assert asked.say == "You told me usually not to give you the Tums. Shall I do it anyway?"
        assert routines(asked) == [("TablePoint", "tums")]  # the first step ran, the hand-over waits
        went_on = session.say("yes")
        assert routines(went_on) == [("HandOff", "tums")]  # not pointed at again
        assert went_on.decision == "act"
        again = session.say("Eli, serve the Tums.")  # a new request: from its first step
        assert again.decision == "ask:rule_caution" and routines(again) == [("TablePoint", "tums")]


def test_no_to_is_it_a_medicine_in_a_learned_verb_hands_it_over_without_pointing_again(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object on the right is called Zorvex.").decision == "learn:noun"
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        session.say("Eli, let me show you how to serve something.")
        session.say("Eli, point at the Tylenol.")
        session.say("Eli, give me the Tylenol.")
        assert session.say("Eli, that is how you serve something.").decision == "learn:verb"
    with chat_session("fig19", store, lifelog_dir) as session:  # a restart: the verb is in memory
        asked = session.say("Eli, serve the Zorvex.")
        assert asked.say == "Is Zorvex a medicine?" and routines(asked) == [("TablePoint", "tums")]
        went_on = session.say("no")
        assert went_on.say == "Okay. Zorvex is not a medicine. Here you go Thanks."
        assert routines(went_on) == [("HandOff", "tums")]
