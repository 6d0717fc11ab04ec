"""Why and why not, from the decision records (issue 21 item 4): after an act, a clarification,
a refusal, a supervisor veto and a taught prohibition, with a restart in the middle, answered
in plain words; and how the robot knows what something is."""

from __future__ import annotations

from tests.conftest import chat_session


def test_why_after_an_act_a_question_a_refusal_a_veto_and_a_taught_prohibition(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, why?").say == "I haven't done anything yet that I could explain."
        assert session.say("Eli, the object on the left is called aspirin.").decision == "learn:noun"
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        assert session.say("Eli, how do you know it's Tylenol?").say == \
            "It looks like the Tylenol you showed me today at 9 am."
        pointed = session.say("Eli, point at the yellow thing.")
        assert pointed.decision == "act" and [a.status for a in pointed.actions] == ["done"]
        assert session.say("Eli, why did you do that?").say == \
            "Because you asked for a yellow thing, and the yellow bottle is the one that fits."
        assert session.say("Eli, grab the white thing.").decision == "suggest"
        assert session.say("Eli, why did you ask?").say == \
            "Because two things fit a white thing, so I pointed at one to ask."
        assert session.say("no").decision == "declined"  # the question still waited after "why?"
        assert session.say("Eli, grab the green thing.").decision == "none"
        assert session.say("Eli, why not?").say == "Because I don't see a green thing."
        vetoed = session.say("Eli, give me the aspirin.")
        assert vetoed.decision == "veto:intolerant" and vetoed.actions == ()
        assert session.say("Eli, why not?").say == "Because the supervisor said aspirin would hurt your stomach."
        assert session.say("Eli, never point at the Tylenol.").decision == "learn:rule"
        assert session.say("Eli, point at the Tylenol.").decision == "refuse:taught"
    with chat_session("fig19", store, lifelog_dir) as session:  # a restart: the records are in memory
        assert session.say("Eli, why not?").say == "Because you told me never to point at the Tylenol."
        given = session.say("Eli, give me the Tylenol.")
        assert [a.status for a in given.actions] == ["done"]
        assert session.say("Eli, why did you do that?").say == \
            "Because you asked for the Tylenol, and the supervisor said it's fine."
