"""Corrections, forgetting and undoing by talk (issue 21): each changes memory for good (a
restart keeps it), says what it changed, and is itself a lesson "that's wrong" takes back.
Judged by the physics (what the arm grabbed) and by the replies."""

from __future__ import annotations

from pathlib import Path

from tests.test_knowledge_facts import grabbed, robot


def named(eli) -> None:
    eli.point_at("tums")
    assert eli.say("Eli, this is Tums.").say == "Okay. That is Tums."


def test_renaming_the_model_just_used_and_taking_it_back(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named(eli)
        assert grabbed(eli.say("Eli, grab the Tums.")) == ["tums"]
        renamed = eli.say("Eli, no, that is the fish oil.")
        assert (renamed.decision, renamed.say) == ("learn:rename", "Okay. That's fish oil, not Tums.")
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab the fish oil.")) == ["tums"]
        assert grabbed(eli.say("Eli, grab the Tums.")) == []
        undone = eli.say("Eli, that's wrong.")
        assert undone.say == 'Okay, I took that back: "Okay. That\'s fish oil, not Tums."'
        assert grabbed(eli.say("Eli, grab the Tums.")) == ["tums"]


def test_not_that_view_then_undo(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named(eli)
        eli.say("Eli, grab the Tums.")
        assert eli.say("Eli, no, that's not the Tums.").decision == "learn:not_view"
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab the Tums.")) == []
        assert eli.say("Eli, that's wrong.").decision == "undone"
        assert grabbed(eli.say("Eli, grab the Tums.")) == ["tums"]


def test_a_condition_on_a_name_survives_a_restart(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named(eli)
        assert eli.say("Eli, Tums has to be blue.").say == "Okay. Tums has to be blue."
    with robot(store, lifelog) as eli:
        assert grabbed(eli.say("Eli, grab the Tums.")) == []  # the yellow bottle is not blue
        assert eli.say("Eli, Tums has to be yellow.").decision == "learn:condition"
        assert grabbed(eli.say("Eli, grab the Tums.")) == ["tums"]


def test_forgetting_a_look_and_undoing_a_naming(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named(eli)
        assert eli.say("Eli, forget what Tums looks like.").say == "Okay. I forgot what Tums looks like."
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, grab the Tums.").say == "I don't know what Tums looks like."
        eli.say("Eli, that's wrong.")  # the forgetting taken back
        assert grabbed(eli.say("Eli, grab the Tums.")) == ["tums"]
        eli.say("Eli, that's wrong.")  # and then the naming itself
        assert grabbed(eli.say("Eli, grab the Tums.")) == []
        assert eli.say("Eli, that's wrong.").say == "I haven't learned anything to take back."


def test_forgetting_and_undoing_a_taught_verb(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    lesson = ["Eli, poke the green cup.", "Eli, point at it.", "Eli, that is how you poke something."]
    with robot(store, lifelog) as eli:
        assert [eli.say(line).decision for line in lesson][-1] == "learn:verb"
        assert eli.say("Eli, forget how to poke.").say == "Okay. I forgot how to poke."
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, poke the blue cup.").decision == "learn:open"  # an unknown verb again
        eli.say("Eli, that is how you poke something.")  # no steps: nothing learned
    with robot(store, lifelog) as eli:
        assert eli.say("Eli, that's wrong.").decision == "undone"  # the forgetting is taken back
        poked = eli.say("Eli, poke the blue cup.")
        assert [a.truth for a in poked.actions] == ["blue_cup"]
        assert eli.say("Eli, that's wrong.").decision == "undone"  # and the lesson itself
        assert eli.say("Eli, poke the blue cup.").decision == "learn:open"


def test_the_lesson_record_keeps_what_a_correction_replaced(tmp_path):
    store, lifelog = tmp_path / "memory", tmp_path / "lifelog"
    with robot(store, lifelog) as eli:
        named(eli)
        eli.say("Eli, grab the Tums.")
        eli.say("Eli, no, that is the fish oil.")
    with robot(Path(store), lifelog) as eli:
        rows = eli.agent.services.memory.query(
            "SELECT ?kind ?removed WHERE { GRAPH eligraph:lexicon { ?l a eli:Lesson ; eli:lessonKind ?kind ; "
            "prov:wasGeneratedBy ?u ; eli:removed/eli:triples ?removed } }").rows
    assert [str(r["kind"]) for r in rows] == ["learn:rename"]
    assert "namesWord" in str(rows[0]["removed"])
