"""data/commands.toml: which routine each command runs, which commands hand an object to the
person, which one is the pointing gesture; checked against the routines' specs."""

from __future__ import annotations

from pathlib import Path

import pytest

from actuation.routines import ROUTINES
from eli_kg.commands import COMMANDS_PATH, CommandsError, CommandTable
from eli_kg.supervisor.protocol import DISPENSING_ACTIONS, HAND_OVER

TABLE = CommandTable.load(routines=ROUTINES)


def test_the_wire_names_of_dispensing_actions_stay_as_they_were():
    assert DISPENSING_ACTIONS == frozenset({"hand_give", HAND_OVER}) and HAND_OVER == "hand_over"
    assert TABLE.giving.name == "hand_give" and TABLE.release_commands == {"hand_give"}


def test_the_pointing_gesture_and_the_hand_over_are_what_their_routines_do():
    assert ROUTINES[TABLE.pointing.routine].points and ROUTINES[TABLE.pointing.routine].from_above
    assert all(ROUTINES[c.routine].releases_to_person == c.releases_to_person for c in TABLE.commands.values())
    assert {name for name, spec in ROUTINES.items() if spec.points} == {"Point", "TablePoint", "GotoVia"}


def _broken(tmp_path: Path, old: str, new: str) -> Path:
    text = COMMANDS_PATH.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "commands.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


@pytest.mark.parametrize(("old", "new", "key", "needle", "says"), [
    ("\npoints = true", "\npointing = true", "command.hand_select.pointing", "pointing = true", "unknown key"),
    ("\npoints = true", '\npoints = "yes"', "command.hand_select.points", 'points = "yes"', "bool"),
    ('routine = "GoHome"', 'routine = "GoHomeNow"', "command.hand_home.routine", 'routine = "GoHomeNow"', "no routine"),
    ('needs = ["unique", "reach"]\npoints', 'needs = ["unique", "near"]\npoints', "command.hand_select.needs",
     '"near"', "should list"),
    ('routine = "HandOff"', 'routine = "GrabCycle"', "command.hand_give.releases_to_person", "[command.hand_give]",
     "GrabCycle says releases_to_person = False"),
])
def test_a_malformed_commands_file_is_named_with_its_line_and_key(tmp_path, old, new, key, needle, says):
    path = _broken(tmp_path, old, new)
    with pytest.raises(CommandsError) as raised:
        CommandTable.load(path, routines=ROUTINES)
    err = raised.value
    lines = path.read_text(encoding="utf-8").splitlines()
    assert err.key == key and says in str(err)
    assert err.line == next(i for i, line in enumerate(lines, 1) if needle in line and not line.startswith("#"))
    assert str(err).startswith(f"{path}:{err.line}: {key}")


def test_a_table_without_a_pointing_gesture_is_refused(tmp_path):
    with pytest.raises(CommandsError, match="exactly one command is the pointing gesture"):
        CommandTable.load(_broken(tmp_path, "\npoints = true\n", "\n"))
