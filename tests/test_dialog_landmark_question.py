"""Issue 20: a landmark that may be several objects is asked about and the question held open
("Which white thing do you mean, the box or the bottle?"); the answer - "the box", "the one on
the left", pointing - says which, and the request is then carried out. And "the one on the far
left" / "far right" as the extreme object. In simulation on a table of seven
(tests/data/scenes/landmarks7.toml); the physics says what the arm grabbed or pointed at."""

from __future__ import annotations

import math

import pytest

from conftest import moved, places, session_on

ASKED = "Which white thing do you mean, the box or the bottle?"
NEAR_GAP = 0.06  # data/placing.toml near_gap_mm: "next to" leaves at most this between them
SLACK = 0.01  # what setting down may add to where the spot was (metres)


@pytest.fixture
def table():
    yield from session_on("landmarks7")


@pytest.fixture
def white_apart():
    """Seven, the two white things far apart (tests/data/scenes/placing_white7.toml)."""
    yield from session_on("placing_white7")


@pytest.fixture(scope="module")
def still_table():
    """One session for questions and pointing, which leave everything where it is."""
    yield from session_on("landmarks7")


def touched(record, routines: tuple[str, ...]) -> list[str | None]:
    """What the arm actually acted on (the physics), for routines that were carried out; nothing
    else on the table may have moved."""
    assert all(not a.disturbed for a in record.actions)
    return [a.truth for a in record.actions if a.routine in routines and a.status == "done"]


@pytest.mark.parametrize(("answer", "pointing", "grabbed"), [
    ("the box", None, "green_bottle"),
    ("the one on the left", None, "green_bottle"),
    ("this one", "white_bottle", "blue_bottle"),
])
def test_the_answer_says_which_landmark_and_the_command_runs(table, answer, pointing, grabbed):
    asked = table.say("Eli, grab the bottle next to the white thing.")
    assert (asked.say, asked.decision, asked.actions) == (ASKED, "confused:landmark", ())
    if pointing:
        table.point_at(pointing)
    done = table.say(answer)
    assert touched(done, ("GrabCycle",)) == [grabbed], (done.say, done.decision)
    assert done.decision == "act"


def test_an_answer_that_fits_both_is_asked_again_and_no_never_minds(still_table):
    assert still_table.say("Eli, point at the bottle next to the white thing.").say == ASKED
    again = still_table.say("the white one")
    assert again.say.startswith("Sorry, which one?") and again.actions == ()
    done = still_table.say("the bottle")  # still held open
    assert touched(done, ("TablePoint", "Point")) == ["blue_bottle"]
    assert still_table.say("Eli, point at the bottle next to the white thing.").say == ASKED
    assert still_table.say("no").say == "Okay, never mind."
    assert still_table.say("Eli, the box.").say == "I didn't ask anything."


def test_a_question_with_an_unclear_landmark_is_answered_once_it_is_said(still_table):
    asked = still_table.say("Eli, what is next to the white thing?")
    assert asked.say == ASKED
    assert still_table.say("the bottle").say == "The blue bottle is next to the white bottle."
    assert still_table.say("Eli, is the green bottle next to the white thing?").say == ASKED
    assert still_table.say("the box").say == "Yes."


@pytest.mark.parametrize(("line", "meant"), [
    ("Eli, point at the thing on the far left.", "violet_block"),
    ("Eli, point at the one on the far left.", "violet_block"),
    ("Eli, point at the far left bottle.", "green_bottle"),
    ("Eli, point at the bottle on the far right.", "blue_bottle"),
    ("Eli, point at the one on the far right.", "red_block"),
    ("Eli, point at the white thing on the far left.", "white_box"),
])
def test_far_left_and_far_right_are_the_extreme_ones(still_table, line, meant):
    record = still_table.say(line)
    assert record.say == "" and touched(record, ("TablePoint", "Point")) == [meant], (record.say, record.decision)


def test_a_far_left_thing_that_is_not_there_is_said_back(still_table):
    assert still_table.say("Eli, point at the black thing on the far left.").say == \
        "I don't see a black thing on the far left."


@pytest.mark.parametrize(("answer", "beside", "other"), [
    ("the box", "white_box", "white_bottle"),
    ("the bottle", "white_bottle", "white_box"),
])
def test_placing_next_to_an_unclear_landmark_asks_which_and_places_after_the_answer(white_apart, answer, beside, other):
    """"Put it next to the white thing" with a white box and a white bottle on the table: asked
    which, nothing moves until the answer; then the red block stands next to the one said, judged
    by the physics (nearer it than the other white thing, within "next to"'s gap), and nothing
    else has moved."""
    table = white_apart
    assert touched(table.say("Eli, point at the red block."), ("TablePoint", "Point")) == ["red_block"]
    before = places(table)
    asked = table.say("Eli, put it next to the white thing.")
    assert (asked.say, asked.decision, asked.actions) == (ASKED, "confused:landmark", ())
    assert moved(before, places(table)) == []
    done = table.say(answer)
    assert (done.say, done.decision) == ("Okay.", "act")
    assert [(a.routine, a.status, a.truth) for a in done.actions] == [("TableMove", "done", "red_block")]
    after = places(table)
    assert moved(before, after) == ["red_block"]  # nothing else moved
    assert after["red_block"][2]  # standing
    world = table.robot.world

    def gap(oid: str) -> float:
        half = max(world.spec(oid).size[:2]) / 2 + max(world.spec("red_block").size[:2]) / 2
        return math.hypot(after["red_block"][0] - after[oid][0], after["red_block"][1] - after[oid][1]) - half

    assert 0.0 < gap(beside) <= NEAR_GAP + SLACK and gap(beside) < gap(other), (gap(beside), gap(other))
    assert table.say("Eli, what color is it?").say == "It's red."  # "it" is the block where it stands now
    assert table.say("Eli, the box.").say == "I didn't ask anything."  # the question was answered
