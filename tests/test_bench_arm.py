"""`eli bench arm`: its cluttered tables keep their rules, its commands parse to the
intended command, and a tiny run prints every field of the report."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actuation.constants import GRASPABLE_MAX_HEIGHT, GRASPABLE_MAX_WIDTH, REACH_RADIUS
from actuation.hand import TRANSFER
from actuation.scene import COLOR_WORDS, Scene, SceneObjectSpec
from eli_kg.bench.arm_trial import oracle_attempt
from eli_kg.bench.clutter_scenes import (
    MIN_GAP,
    ClutterCommand,
    clutter_commands,
    clutter_scene,
    color_word,
    footprint_radius,
    load_kinds,
)
from eli_kg.cli import main
from eli_kg.commands import CommandTable
from eli_kg.language import Grammar, Lexicon, Parser


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), count=st.integers(1, len(COLOR_WORDS)))
def test_a_cluttered_table_keeps_its_rules(seed: int, count: int) -> None:
    scene = clutter_scene(np.random.default_rng(seed), count, "t")
    objects = scene.objects
    assert len(objects) == count
    bodies = [color_word(o) for o in objects]
    assert len(set(bodies)) == count  # "the red object" means one thing
    for o in objects:
        r = footprint_radius(o)
        assert math.hypot(*o.at) + r <= REACH_RADIUS + 1e-9
        assert math.hypot(o.at[0] - TRANSFER.x, o.at[1] - TRANSFER.y) >= TRANSFER.radius + r
        assert min(o.size[:2]) <= GRASPABLE_MAX_WIDTH and o.height <= GRASPABLE_MAX_HEIGHT
        assert o.cap is None or o.cap not in [COLOR_WORDS[c] for c in bodies]
    for i, a in enumerate(objects):
        for b in objects[i + 1:]:
            gap = math.hypot(a.at[0] - b.at[0], a.at[1] - b.at[1]) - footprint_radius(a) - footprint_radius(b)
            assert gap >= MIN_GAP - 1e-9


def test_the_tables_have_boxes_cylinders_and_capped_bottles_some_tall() -> None:
    rng = np.random.default_rng(3)
    objects = [o for _ in range(30) for o in clutter_scene(rng, 5, "t").objects]
    assert {o.shape for o in objects} == {"box", "cylinder"}
    bottles = [o for o in objects if o.cap is not None]
    assert bottles and any(o.height >= 0.15 for o in bottles)


def test_the_same_seed_gives_the_same_commands() -> None:
    kinds = list(load_kinds().values())
    first = clutter_commands(np.random.default_rng([1, 5]), 5, kinds, 4)
    again = clutter_commands(np.random.default_rng([1, 5]), 5, kinds, 4)
    assert first == again
    assert [c.kind.name for c in first] == ["grab", "give", "point", "grab"]


@pytest.mark.parametrize("kind", sorted(load_kinds()))
def test_every_command_kind_parses_to_its_command_for_every_colour(kind: str) -> None:
    spec = load_kinds()[kind]
    parser = Parser(Grammar.load(), Lexicon())
    assert spec.command in CommandTable.load().commands
    for color in COLOR_WORDS:
        result = parser.parse(spec.utterance(color))
        assert result.ok, spec.utterance(color)
        assert result.slots.get("CMD") == spec.command and result.slots.get("COLOR") == color


def test_the_oracle_can_grab_a_lone_box_and_cannot_grab_one_too_tall() -> None:
    kinds = load_kinds()
    grab = CommandTable.load().commands[kinds["grab"].command]
    lone = Scene("lone", (SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.08), COLOR_WORDS["red"], (0.05, 0.05)),))
    assert oracle_attempt(ClutterCommand(lone, kinds["grab"], "red_box", "red"), grab)
    tall = Scene("tall", (SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.26), COLOR_WORDS["red"], (0.05, 0.05)),))
    assert not oracle_attempt(ClutterCommand(tall, kinds["grab"], "red_box", "red"), grab)


def test_a_tiny_run_reports_every_field_per_level_and_kind_and_its_saved_results_again(capsys, tmp_path) -> None:
    saved = tmp_path / "results.jsonl"
    assert main(["bench", "arm", "--objects", "3", "--commands", "3", "--seed", "2", "--save", str(saved)]) == 0
    out = capsys.readouterr().out
    assert "objects 3" in out
    for kind in ("grab", "give", "point"):
        line = next(line for line in out.splitlines() if line.strip().startswith(kind))
        assert "1 commands: success" in line and "collateral" in line
    for field in ("refused", "the oracle could do", "wrong object", "failed", "no action",
                  "planning time median", "CPU time median", "silent failures", "naming the obstacle",
                  "clear-approach success", "of what the oracle can do"):
        assert out.count(field) == 3, field
    assert out.count("p90") == 6  # wall and CPU time
    assert len(saved.read_text().splitlines()) == 3  # one line per command, written as it was judged
    assert main(["bench", "arm", "--report", str(saved)]) == 0
    again = capsys.readouterr().out
    # the report first says what the saved files cover ("objects 3: 3 commands; seed 2: ..."), then the same table
    assert again.split("objects 3\n", 1)[1] == out.split("objects 3\n", 1)[1].split("wall time")[0]


def test_a_malformed_saved_result_is_named_by_file_and_line(capsys, tmp_path) -> None:
    saved = tmp_path / "results.jsonl"
    saved.write_text('{"objects": 3, "kind": "grab"}\n')
    assert main(["bench", "arm", "--report", str(saved)]) == 2
    assert f"{saved}:1: not a saved" in capsys.readouterr().out


def test_bad_options_get_a_clear_message(capsys) -> None:
    assert main(["bench", "arm", "--kinds", "juggle"]) == 2
    assert "unknown kind(s) juggle" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["bench", "arm", "--objects", "3,10"])
    assert "one object per colour word" in capsys.readouterr().err


def test_what_the_reply_leaves_untold_is_a_silent_failure() -> None:
    from eli_kg.bench.arm_trial import names_an_obstacle, silent_failure
    from eli_kg.embodiment import ActionRecord

    kinds = load_kinds()
    grab = CommandTable.load().commands[kinds["grab"].command]
    scene = Scene("two", (SceneObjectSpec("red_box", "box", (0.04, 0.04, 0.08), COLOR_WORDS["red"], (0.05, 0.05)),
                          SceneObjectSpec("white_box", "box", (0.04, 0.04, 0.08), COLOR_WORDS["white"], (0.12, 0.05))))
    command = ClutterCommand(scene, kinds["grab"], "red_box", "red")
    done = (ActionRecord(grab.routine, None, "red_box", "done"),)
    failed = (ActionRecord(grab.routine, None, None, "failed", reason="missed"),)
    assert not silent_failure(command, "success", done, grab, "", ())
    assert silent_failure(command, "failed", done, grab, "", ())  # it slipped, and the robot thinks it is done
    assert not silent_failure(command, "failed", failed, grab, "Sorry, I couldn't do that.", ())
    assert silent_failure(command, "success", done, grab, "", ("white_box",))  # the white box moved, unsaid
    assert not silent_failure(command, "success", done, grab, "I bumped the white box.", ("white_box",))
    assert names_an_obstacle(command, "The white box is in the way.")
    assert not names_an_obstacle(command, "Sorry, I couldn't do that.")


def _saved_lines(count: int, seed: int, kinds: list[str], how_many: int) -> list[str]:
    """Results as `--save` writes them, for the commands a run of that level and seed makes."""
    import dataclasses
    import json

    from eli_kg.bench.arm_trial import CommandResult

    known = load_kinds()
    commands = clutter_commands(np.random.default_rng([seed, count]), count, [known[k] for k in kinds], how_many)
    return [json.dumps({"objects": count, "seed": seed, **dataclasses.asdict(CommandResult(
        kind=c.kind.name, outcome="success", said="Okay.", collateral=(), planning_seconds=0.1,
        target_id=c.target_id, index=i))}) for i, c in enumerate(commands)]


def test_a_run_again_with_the_same_save_file_skips_what_is_saved(capsys, tmp_path) -> None:
    saved = tmp_path / "results.jsonl"
    saved.write_text("\n".join(_saved_lines(3, 2, ["grab"], 4)) + "\n")
    assert main(["bench", "arm", "--objects", "3", "--kinds", "grab", "--commands", "4", "--seed", "2",
                 "--save", str(saved)]) == 0  # nothing left to run: no robot is started
    out = capsys.readouterr().out
    assert "4 commands already saved" in out and "grab   4 commands: success 4/4" in out
    assert len(saved.read_text().splitlines()) == 4


def test_saved_results_of_other_kinds_are_not_taken_for_this_run(capsys, tmp_path) -> None:
    saved = tmp_path / "results.jsonl"
    saved.write_text("\n".join(_saved_lines(3, 2, ["grab", "give"], 2)) + "\n")
    assert main(["bench", "arm", "--objects", "3", "--kinds", "point", "--commands", "2", "--seed", "2",
                 "--save", str(saved)]) == 2
    assert "save to another file" in capsys.readouterr().out
    assert len(saved.read_text().splitlines()) == 2  # unchanged


def test_the_report_merges_parts_counts_each_command_once_and_says_what_it_covers(capsys, tmp_path) -> None:
    first, second = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    lines = _saved_lines(7, 1, ["grab"], 3)
    first.write_text("\n".join(lines[:2]) + "\n")
    second.write_text("\n".join(lines[1:] + _saved_lines(7, 2, ["grab"], 2)) + "\n" + lines[0][:20])  # cut off
    assert main(["bench", "arm", "--report", str(first), str(second)]) == 0
    out = capsys.readouterr().out
    assert "1 saved twice, counted once" in out
    assert "objects 7: 5 commands; seed 1: 3 commands (#0-#2); seed 2: 2 commands (#0-#1)" in out
    assert "grab   5 commands: success 5/5" in out


def test_a_seed_range_is_checked(capsys) -> None:
    with pytest.raises(SystemExit):
        main(["bench", "arm", "--seed", "5-2"])
    assert "no range of seeds" in capsys.readouterr().err
