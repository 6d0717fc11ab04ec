"""Questions about a table of seven objects, end to end in simulation (issue 20, item 4).

Yes/no questions with the reason, "what do you see?", "which ...?" answered by pointing
(the physics says at what), plural answers, and counting with graded size words: "big"
counts the clearly big ones, while "the big white object" is still the biggest white one.
"""

from __future__ import annotations

import pytest

from conftest import chat_session
from eli_kg.paths import PROJECT_ROOT

SCENE = str(PROJECT_ROOT / "tests" / "data" / "scenes" / "questions_table.toml")


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    with chat_session(SCENE, "memory:", tmp_path_factory.mktemp("lifelog")) as opened:
        yield opened


@pytest.fixture(scope="module")
def named(session):
    """The Tylenol bottle is named first, as a person would show it."""
    session.point_at("tylenol")
    assert session.say("Eli, this is Tylenol.").say == "Okay. That is Tylenol."
    return session


def pointed_at(record) -> list[str | None]:
    return [a.truth for a in record.actions if a.routine == "Point" and a.status == "done"]


def test_what_do_you_see_lists_every_object_learned_names_first(named):
    record = named.say("Eli, what do you see?")
    assert record.say == ("I see seven things: the Tylenol, a red box, a blue box, a yellow can, a white bottle, "
                          "a big white box and a big green ball.")
    assert record.actions == ()


def test_what_is_on_the_table_is_the_same_question(named):
    assert named.say("Eli, what is on the table?").say == named.say("Eli, what do you see?").say


def test_what_red_things_do_you_see_lists_only_those(named):
    assert named.say("Eli, what red things do you see?").say == "I see one red thing: a red box."


@pytest.mark.parametrize(("question", "answer"), [
    ("Eli, is there a red thing?", "Yes."),
    ("Eli, is there a violet thing?", "No, I don't see a violet thing."),
    ("Eli, are there two white things?", "No, I see three white things."),
    ("Eli, are there three white things?", "Yes."),
    ("Eli, do you see the Tylenol?", "Yes."),
    ("Eli, is the Tylenol on the table?", "Yes."),
])
def test_yes_no_about_the_table(named, question, answer):
    assert named.say(question).say == answer


def test_counting_big_things_counts_the_clearly_big_ones(named):
    assert named.say("Eli, how many big things do you see?").say == "I see two."
    assert named.say("Eli, how many big white things do you see?").say == "I see one."
    assert named.say("Eli, how many small things do you see?").say == "I don't see any small things."


def test_a_unique_big_object_is_still_the_biggest_one(named):
    record = named.say("Eli, grab the big white object.")
    assert record.say == "Sorry, that's too big for me."  # the white box, not the white bottle


def test_plural_answers_name_every_colour_and_object(named):
    assert named.say("Eli, what color are the big ones?").say == "They're white and green."
    assert named.say("Eli, what color are the white things?").say == "They're white and white with a little red."
    assert named.say("Eli, what are the big ones?").say == "They're a big white box and a big green ball."


def test_which_is_the_biggest_points_at_it_and_names_it(named):
    record = named.say("Eli, which object is the biggest?")
    assert record.say == "This one: the white box."
    assert pointed_at(record) == ["white_box"]
    assert named.say("Eli, is it big?").say == "Yes."  # "it" is what was pointed at


def test_which_one_is_the_tylenol_points_at_the_tylenol(named):
    record = named.say("Eli, which one is the Tylenol?")
    assert record.say == "This one: the Tylenol."
    assert pointed_at(record) == ["tylenol"]
    assert named.say("Eli, is it red?").say == "No, it's white with a little red."


def test_which_of_several_names_them_all_without_pointing(named):
    record = named.say("Eli, which one is white?")
    assert record.say == "There are three: the Tylenol, a white bottle and a big white box."
    assert record.actions == ()


def test_yes_no_about_one_object_says_what_it_is_instead(named):
    assert named.say("Eli, is the blue thing big?").say == "No, it's about as big as most things here."
    assert named.say("Eli, is the green thing small?").say == "No, it's big."
    assert named.say("Eli, is the yellow thing yellow?").say == "Yes."


@pytest.mark.parametrize(("question", "answer"), [
    ("Eli, is the red thing a box?", "Yes."),
    ("Eli, is the yellow thing a box?", "No, it's a can."),
    ("Eli, is the green thing a bottle?", "No, it's a ball."),
    ("Eli, is the blue thing round?", "No, it's a box."),
    ("Eli, is the blue thing a ball?", "No, it's a box."),
    ("Eli, is the Tylenol a box?", "No, it's a bottle."),
])
def test_a_shape_question_says_the_shape_seen_instead(named, question, answer):
    assert named.say(question).say == answer


def test_is_it_a_box_is_about_what_was_pointed_at(named):
    assert pointed_at(named.say("Eli, which object is the biggest?")) == ["white_box"]
    assert named.say("Eli, is it a box?").say == "Yes."
    assert pointed_at(named.say("Eli, which one is the Tylenol?")) == ["tylenol"]
    assert named.say("Eli, is it a box?").say == "No, it's a bottle."
    assert named.say("Eli, is it blue?").say == "No, it's white with a little red."


def test_a_yes_no_about_an_unclear_object_asks_which(named):
    assert named.say("Eli, is the white thing big?").say == "I'm confused. Which of the 3 things do you mean?"


def test_a_question_about_an_item_not_on_the_table_says_no(tmp_path):
    with chat_session(SCENE, "memory:", tmp_path) as fresh:
        fresh.point_at("tylenol")
        fresh.say("Eli, this is Tylenol.")
        fresh.robot.remove_object("tylenol")
        assert fresh.say("Eli, is the Tylenol on the table?").say == "No, I don't see any Tylenol."
        assert fresh.say("Eli, is there any Rolaids?").say == "I don't know what Rolaids looks like."
