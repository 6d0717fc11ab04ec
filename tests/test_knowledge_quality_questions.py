"""Qualities taught by general rules, asked about (issue 21 item 2): "is the cup fragile?" is
answered from the rules with the rule and how sure it is, "which things are empty?" points at
what the rules make so, and "grab the empty bottle" picks it; the rules survive a restart."""

from __future__ import annotations

from tests.conftest import chat_session


def done(record) -> list[tuple[str, str | None]]:
    """The routines the arm ran this turn, with the scene-file id of what each was about."""
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


def test_absolute_rules_answer_which_and_pick_after_a_restart(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        untold = session.say("Eli, is the yellow bottle fragile?")
        assert untold.say == "I don't know." and untold.decision == "answer:unknown"
        assert session.say("Eli, which things are empty?").say == "I don't see an empty thing."
        assert session.say("Eli, if something is a cup, it is fragile.").decision == "learn:rule"
        assert session.say("Eli, all the bottles on the right are empty.").decision == "learn:rule"
    with chat_session("fig19", store, lifelog_dir) as session:  # a restart: the rules are in memory
        told = session.say("Eli, is the yellow bottle fragile?")
        assert told.say == "Yes. You told me the round things are fragile." and told.decision == "answer:yes"
        assert session.say("Eli, is the object on the left fragile?").say == "I don't know."  # a box
        assert session.say("Eli, is the yellow bottle empty?").say == \
            "Yes. You told me the round things on the right are empty."
        assert session.say("Eli, is the white bottle empty?").say == "I don't know."  # in the middle
        which = session.say("Eli, which things are empty?")
        assert which.say == "This one: the yellow bottle." and done(which) == [("Point", "tums")]
        assert session.say("Eli, what is fragile?").say == "There are two: a big white bottle and a yellow bottle."
        grabbed = session.say("Eli, grab the empty bottle.")
        assert grabbed.decision == "act" and done(grabbed) == [("GrabCycle", "tums")]
        assert session.say("Eli, why did you do that?").say == \
            "Because you asked for an empty bottle, and the yellow bottle is the one that fits."


def test_graded_and_denying_rules_say_how_sure_and_the_later_rule_wins(tmp_path, lifelog_dir):
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, cups are usually fragile.").decision == "learn:rule"
        assert session.say("Eli, bottles are sometimes heavy.").decision == "learn:rule"
        assert session.say("Eli, is the yellow bottle fragile?").say == \
            "Usually: you told me the round things are usually fragile."
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, is the white bottle heavy?").say == \
            "Sometimes: you told me the round things are sometimes heavy."
        nothing = session.say("Eli, grab the heavy thing.")  # "sometimes" does not make it so
        assert nothing.say == "I don't see a heavy thing." and done(nothing) == []
        assert session.say("Eli, if something is yellow, it is never fragile.").decision == "ask:rule_conflict"
        assert session.say("yes").decision == "learn:rule"
        denied = session.say("Eli, is the yellow bottle fragile?")
        assert denied.say == "No. You told me the yellow things are never fragile." and denied.decision == "answer:no"
        assert session.say("Eli, is the white bottle fragile?").say == \
            "Usually: you told me the round things are usually fragile."
        which = session.say("Eli, which things are fragile?")
        assert which.say == "This one: the white bottle." and done(which) == [("Point", "tylenol")]


def test_a_refusal_says_the_absolute_rule_even_when_a_later_graded_one_also_holds_back(tmp_path, lifelog_dir):
    with chat_session("fig14", str(tmp_path / "memory"), lifelog_dir) as session:
        assert session.say("Eli, don't ever touch the glass things.").decision == "learn:rule"
        assert session.say("Eli, if something is white, it is glass.").decision == "learn:rule"
        assert session.say("Eli, usually don't give me the white bottle.").decision == "learn:rule"
        refused = session.say("Eli, give me the white bottle.")
        assert refused.say == "You told me never to touch the glass things."
        assert refused.decision == "refuse:taught" and done(refused) == []
        assert session.say("Eli, why not?").say == \
            "Because you told me never to touch the glass things, and that the white things are glass."


def test_a_kind_said_by_another_of_its_names_scopes_a_rule(tmp_path, lifelog_dir):
    """'pain reliever' is an alternative label of the analgesics (ontology/drugs.owl): a rule
    about pain relievers covers what was said to be one."""
    store = str(tmp_path / "memory")
    with chat_session("fig19", store, lifelog_dir) as session:
        assert session.say("Eli, the object in the middle is called Tylenol.").decision == "learn:noun"
        assert session.say("Eli, the Tylenol is a pain reliever.").say == "Okay. Tylenol is a kind of pain reliever."
        assert session.say("Eli, never give me a pain reliever.").decision == "learn:rule"
        assert session.say("Eli, if something is a pain reliever, it is hot.").decision == "learn:rule"
    with chat_session("fig19", store, lifelog_dir) as session:
        refused = session.say("Eli, give me the Tylenol.")
        assert refused.say == "You told me never to give you the pain reliever." and done(refused) == []
        assert session.say("Eli, is the Tylenol hot?").say == "Yes. You told me the pain reliever is hot."
