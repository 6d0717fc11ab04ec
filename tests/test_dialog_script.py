"""Script files: utterances, @ user actions and comments; bad lines are named by line."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from eli_kg.dialog.script import ActionKind, ScriptError, UserAction, Utterance, parse_action, parse_script


def test_a_script_keeps_utterances_and_actions_in_order_and_drops_comments():
    lines = parse_script("# a comment\n@scene fig14\n\nEli, grab it.\n@point white_box\n@move blue_block 0.1 -0.05\n"
                         "@remove lettuce\n@clock +4h\n@say hello.wav\n")
    items = [line.item for line in lines]
    assert items == [
        UserAction(ActionKind.SCENE, path="fig14"), Utterance("Eli, grab it."),
        UserAction(ActionKind.POINT, object_id="white_box"),
        UserAction(ActionKind.MOVE, object_id="blue_block", x=0.1, y=-0.05),
        UserAction(ActionKind.REMOVE, object_id="lettuce"),
        UserAction(ActionKind.CLOCK, seconds=4 * 3600.0), UserAction(ActionKind.SAY, path="hello.wav"),
    ]
    assert [line.number for line in lines] == [2, 4, 5, 6, 7, 8, 9]


@pytest.mark.parametrize("line, message", [
    ("@fly away", "unknown action @fly"),
    ("@point", "@point takes 1 argument(s), got 0"),
    ("@move blue 1", "@move takes 3 to 4 argument(s), got 2"),
    ("@move blue north south", "@move needs numbers"),
    ("@clock tomorrow", "not a clock step"),
])
def test_a_bad_action_line_is_refused_with_its_line_number(line, message):
    with pytest.raises(ScriptError) as err:
        parse_script(f"Eli, grab it.\n{line}\n", "demo.txt")
    assert err.value.line == 2 and message in str(err.value) and str(err.value).startswith("demo.txt:2:")


@given(st.text())
def test_any_text_either_parses_or_is_refused_with_a_script_error(text):
    try:
        lines = parse_script(text)
    except ScriptError as err:
        assert err.line >= 1
    else:
        assert all(line.number >= 1 for line in lines)


@given(st.sampled_from(["white_box", "blue_block", "a"]), st.floats(-1, 1), st.floats(-1, 1))
def test_move_round_trips_its_numbers(object_id, x, y):
    action = parse_action(f"@move {object_id} {x!r} {y!r}")
    assert (action.object_id, action.x, action.y) == (object_id, x, y)
