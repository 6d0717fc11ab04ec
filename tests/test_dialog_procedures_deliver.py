"""Issue 22's Deliver sentences as a new user says them, where they went wrong before: a step
shown wrong in a demonstration could not be fixed ("no, extend your hand twice" added to it);
"no, don't grab it, point at it instead" did the grab again (the command not to do was read as
the one to do); a question asked by the last step of a sequence came with "I stopped before ..."
though nothing had stopped; "for each bottle, tell me its color" was not understood; a learned
verb whose step the arm refused (blocked) said nothing of it (the steps after it still run, as
before). Judged by the physics and the replies."""

from __future__ import annotations

import re

import pytest

from conftest import chat_session, moved, places, say_all, session_on


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    folder = tmp_path_factory.mktemp("deliver")
    with chat_session("fig14", str(folder / "memory"), folder) as session:
        shown = say_all(session, [
            "Eli, let me show you how to bow.",
            "Eli, extend your hand.",
            "Eli, no, extend your hand twice.",  # the step shown wrong is replaced
            "Eli, that is how you bow.",
            "Eli, what does bow mean?",
        ])
        return shown, say_all(session, [
            "Eli, grab the blue block.",                                         # 0
            "Eli, no, don't grab it, point at it instead.",                      # 1
            "Eli, point at the blue block and then point at the white thing.",   # 2: which one?
            "Eli, yes.",                                                         # 3
            "Eli, for each white thing, tell me its color.",                    # 4
        ])


def done(record) -> list[tuple[str, str | None]]:
    return [(a.routine, a.truth) for a in record.actions if a.status == "done"]


def test_a_step_shown_wrong_is_replaced_by_the_correction(records):
    shown, _ = records
    assert [routine for routine, _ in done(shown[1])] == ["ExtendHand"]
    assert [routine for routine, _ in done(shown[2])] == ["ExtendHand", "ExtendHand"]
    assert shown[3].decision == "learn:verb"
    assert shown[4].say == "To bow, I extend my hand, then extend my hand."  # twice, not three times


def test_dont_grab_it_point_at_it_instead_points(records):
    _, records = records
    assert done(records[0]) == [("GrabCycle", "blue_block")]
    assert done(records[1]) == [("TablePoint", "blue_block")]  # pointed at, not grabbed again


def test_a_question_of_the_last_step_is_only_asked(records):
    _, records = records
    asked = done(records[2])
    assert asked[0] == ("TablePoint", "blue_block") and [routine for routine, _ in asked[1:]] == ["Point"]
    assert records[2].say == "Do you mean this one?"  # no "I stopped before": nothing stopped
    assert done(records[3]) == [("TablePoint", asked[1][1])]  # "yes": the one it showed


def test_each_can_tell_its_color(records):
    _, records = records
    assert records[4].say == "It's white. It's white."
    assert records[4].decision == "act" and done(records[4]) == []


@pytest.fixture
def hemmed_in():
    """A red box hemmed in by four tall bottles, 12 mm away on every side."""
    yield from session_on("clutter_boxed_in")


def test_a_learned_verb_says_why_the_arm_refused_a_step(hemmed_in):
    assert hemmed_in.say("Eli, to nab something, grab it and then point at it.").decision == "learn:verb"
    before = places(hemmed_in)
    nab = hemmed_in.say("Eli, nab the red thing.")
    assert [(a.routine, a.status, a.reason) for a in nab.actions][0] == ("GrabCycle", "refused", "blocked")
    assert re.fullmatch(r"The (white|green|blue|yellow) bottle is in the way\.", nab.say), nab.say  # said, not silent
    assert moved(before, places(hemmed_in)) == []
