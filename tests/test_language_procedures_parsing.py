"""Sequences and definitions parse into their steps in order (issue 22), for any mix of
commands, "and" groups, "then" joins and repeats (hypothesis), and the slots of one step
never mix with another's."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.interpret import RequestKind, request_from_slots
from eli_kg.language import Grammar, Parser

PARSER = Parser(Grammar.load())
COMMANDS = [("point at it", "hand_indicate"), ("extend your hand", "hand_extend"),
            ("retract your hand", "hand_retract"), ("grab the red thing", "hand_grab"),
            ("give it to me", "hand_give"), ("go home", "hand_home"), ("point at the blue block", "hand_indicate")]
THEN = [" and then ", ", then ", " then ", " and after that ", ", after that "]
REPEATS = {"": 1, " once": 1, " twice": 2, " two times": 2, " three times": 3, " four times": 4}


@st.composite
def groups(draw):
    """Groups of one or two commands joined by "and", each perhaps repeated."""
    count = draw(st.integers(1, 4))
    drawn = []
    for _ in range(count):
        commands = draw(st.lists(st.sampled_from(COMMANDS), min_size=1, max_size=2))
        repeat = draw(st.sampled_from(sorted(REPEATS)))
        drawn.append((commands, repeat))
    return drawn


def said(drawn, joins) -> tuple[str, list[str]]:
    parts, expected = [], []
    for (commands, repeat), join in zip(drawn, joins):
        parts.append(join + " and ".join(text for text, _ in commands) + repeat)
        expected += [command for _, command in commands] * REPEATS[repeat]
    return "".join(parts), expected


@settings(max_examples=150, deadline=None)
@given(groups(), st.lists(st.sampled_from(THEN), min_size=4, max_size=4))
def test_a_sequence_gives_its_steps_in_order_with_groups_repeated(drawn, joins):
    text, expected = said(drawn, [""] + joins)
    if len(expected) < 2 and all(repeat == "" for _, repeat in drawn):
        return  # one plain command is not a sequence
    result = PARSER.parse(f"Eli, {text}.")
    assert result.ok, (text, result.error)
    request = request_from_slots(result.meaning)
    assert request.kind is RequestKind.SEQUENCE
    assert [step.request.command for step in request.steps] == expected


@settings(max_examples=100, deadline=None)
@given(groups(), st.lists(st.sampled_from(THEN), min_size=4, max_size=4),
       st.sampled_from(["to {verb} something, ", "when you {verb} something, ", "{verb} is: "]),
       st.sampled_from(["zorp", "knock on", "wiggle"]))
def test_a_definition_gives_the_verb_and_its_steps(drawn, joins, opening, verb):
    text, expected = said(drawn, [""] + joins)
    result = PARSER.parse(f"Eli, {opening.format(verb=verb)}{text}.")
    assert result.ok, (text, result.error)
    request = request_from_slots(result.meaning)
    assert request.kind is RequestKind.DEFINE
    assert request.verb == verb
    assert [step.request.command for step in request.steps] == expected


def test_each_step_keeps_its_own_object():
    result = PARSER.parse("Eli, grab the red thing and then point at the blue block and then give it to me.")
    steps = request_from_slots(result.meaning).steps
    assert [(s.request.noun_phrase.color, s.request.noun_phrase.pronoun) for s in steps] == \
        [("red", False), ("blue", False), (None, True)]
    assert [s.text for s in steps] == ["grab the red thing", "point at the blue block", "give it to me"]


def test_each_and_all_keep_the_set_and_its_order_apart_from_the_step():
    steps = request_from_slots(PARSER.parse("Eli, point at all the white things from right to left.").meaning).steps
    assert len(steps) == 1 and steps[0].over is not None
    assert (steps[0].over.color, steps[0].order, steps[0].request.noun_phrase.pronoun) == ("white", "right_to_left", True)


def test_a_repeat_without_end_is_marked():
    assert request_from_slots(PARSER.parse("Eli, to wave, extend your hand forever.").meaning).unbounded
