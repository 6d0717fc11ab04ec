"""Issue 20 end to end in simulation on a table of seven (data/scenes/spatial7.toml):
relations, nested landmarks, comparisons, graded and ranked sizes and shape nouns, with
the physics' truth of what the arm pointed at and the robot's words."""

from __future__ import annotations

import pytest

from conftest import chat_session, moved, places, session_on


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    with chat_session("spatial7", "memory:", tmp_path_factory.mktemp("lifelog")) as opened:
        yield opened


def pointed_at(record) -> list[str | None]:
    """What the arm actually pointed at (the physics), for pointing that was carried out;
    nothing else on the table may have moved."""
    done = [a for a in record.actions if a.routine in ("TablePoint", "Point") and a.status == "done"]
    assert all(not a.disturbed for a in record.actions)
    return [a.truth for a in done]


@pytest.mark.parametrize(("line", "meant"), [
    ("Eli, point at the bottle next to the blue block.", "white_bottle"),
    ("Eli, point at the can between the two white things.", "yellow_can"),
    ("Eli, point at the block behind the cup next to the green ball.", "red_block"),
    ("Eli, point at the thing left of the white bottle.", "blue_block"),
    ("Eli, point at the tallest bottle.", "white_bottle"),
    ("Eli, point at the reddest thing.", "red_block"),
    ("Eli, point at the white box.", "white_box"),
    ("Eli, point at the white bottle.", "white_bottle"),
    ("Eli, point at the big white object.", "white_box"),  # the paper's ranking in a unique reference
    ("Eli, point at the bottle closest to me.", "yellow_can"),
    ("Eli, point at the thing closest to you.", "red_block"),
    ("Eli, point at the one on the far right.", "red_block"),
])
def test_a_referring_expression_picks_the_object_the_person_means(session, line, meant):
    record = session.say(line)
    assert record.say == "" and pointed_at(record) == [meant], (record.say, record.decision)


@pytest.mark.parametrize(("line", "reply"), [
    ("Eli, what is next to the white box?", "The yellow bottle and the orange bottle are next to the white box."),
    ("Eli, what is behind the orange cup?", "The red box is behind the orange bottle."),
    ("Eli, what is left of the blue block?", "Nothing is left of the blue box."),
    ("Eli, is the blue block next to the white bottle?", "Yes."),
    ("Eli, is the red block next to the blue block?", "No, it's right of the blue box."),
    ("Eli, is the white box between the yellow can and the orange cup?", "Yes."),
    ("Eli, is the blue block between the yellow can and the orange cup?", "No, it isn't between them."),
    ("Eli, is the red block taller than the green thing?", "No, it's shorter than the green ball."),
    ("Eli, is the blue block next to the bottle?",
     "Which bottle do you mean, the white bottle, the yellow bottle or the orange bottle?"),
    ("Eli, is the blue block next to the cup?",  # asked back in the person's word, the meaning the same
     "Which cup do you mean, the white bottle, the yellow bottle or the orange bottle?"),
    ("Eli, how many big things do you see?", "I see two."),  # graded: the white box and the orange cup
    ("Eli, how many bottles do you see?", "I see three."),
    ("Eli, how many bottles are next to the white box?", "I see two."),
    ("Eli, how many balls do you see?", "I see one."),
    ("Eli, what color is the ball?", "It's green."),
    ("Eli, point at the bottle next to the black thing.", "I don't see a black thing."),
    ("Eli, point at the ball behind the blue block.", "I don't see a ball behind the blue box."),
    ("Eli, what is closest to me?", "The green ball is closest to you."),
    ("Eli, what is between the two white things?", "The yellow bottle is between the white bottle and the white box."),
])
def test_a_question_about_where_things_are_gets_its_answer(session, line, reply):
    record = session.say(line)
    assert record.say == reply
    assert record.actions == ()


def test_it_in_a_comparison_is_the_object_talked_about(session):
    assert pointed_at(session.say("Eli, point at the white bottle.")) == ["white_bottle"]
    assert session.say("Eli, is it taller than the green thing?").say == "Yes."


def test_which_of_two_is_bigger_is_pointed_at_and_named(session):
    record = session.say("Eli, which is bigger, the yellow one or the blue one?")
    assert record.say == "The yellow bottle is bigger."
    assert pointed_at(record) == ["yellow_can"]


def test_a_yes_no_question_about_an_unclear_subject_is_answered_once_it_is_clear(session):
    asked = session.say("Eli, is the white thing next to the yellow can?")
    assert asked.say == "Do you mean this one?"
    assert pointed_at(asked)[0] in {"white_bottle", "white_box"}
    assert session.say("Yes.").say == "Yes."  # both white things stand by the can


@pytest.fixture
def nested():
    """Two cups, each with a block behind it; only one cup is next to the lettuce (tests/data/scenes/nested7.toml)."""
    yield from session_on("nested7")


def test_a_nested_landmark_with_a_learned_name_says_which_block_to_grab(nested):
    """Issue 20 item 1: "the block behind the cup next to the lettuce", the lettuce a name taught
    by talk: the grab is of the red block behind the orange cup (by the physics), nothing else moved."""
    assert nested.say("Eli, the green thing is called lettuce.").say == "Okay. This is lettuce."
    before = places(nested)
    unclear = nested.say("Eli, grab the block behind the cup.")  # without the lettuce: a block behind either cup
    assert (unclear.say, unclear.actions) == \
        ("Which cup do you mean, the yellow bottle, the white bottle or the orange bottle?", ())  # the person's noun
    assert nested.say("no").say == "Okay, never mind."
    grabbed = nested.say("Eli, grab the block behind the cup next to the lettuce.")
    assert [(a.routine, a.status, a.truth) for a in grabbed.actions] == [("GrabCycle", "done", "red_block")], \
        (grabbed.say, grabbed.decision)
    assert all(not a.disturbed for a in grabbed.actions)
    assert [oid for oid in moved(before, places(nested)) if oid != "red_block"] == []
    assert nested.say("Eli, what color is it?").say == "It's red."


def test_a_learned_name_is_a_landmark_in_questions_and_references(tmp_path):
    """Issue 20's "what is next to the Tylenol?": the landmark a name taught by talk, said back by
    its name; the physics says what the arm pointed at."""
    with chat_session("spatial7", "memory:", tmp_path / "lifelog") as named:
        assert named.say("Eli, the white box is called Tylenol.").say == "Okay. This is Tylenol."
        assert named.say("Eli, what is next to the Tylenol?").say == \
            "The yellow bottle and the orange bottle are next to the Tylenol."
        assert named.say("Eli, is the Tylenol next to the orange cup?").say == "Yes."
        assert named.say("Eli, is the red block next to the Tylenol?").say == "No, it's right of the Tylenol."
        assert pointed_at(named.say("Eli, point at the thing behind the orange cup.")) == ["red_block"]
        assert named.say("Eli, is it left of the Tylenol?").say == "No, it's right of the Tylenol."
