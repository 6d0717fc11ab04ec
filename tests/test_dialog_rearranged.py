"""The Fig. 14 dialog on a rearranged table: the answers follow the scene, not a script."""

from __future__ import annotations

from pathlib import Path

import pytest

from eli_kg.clock import FixedClock
from eli_kg.dialog.script import parse_script
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.paths import TRANSCRIPTS_DIR
from eli_kg.supervisor.local import open_supervisor

SCENE = Path(__file__).parent / "data" / "scenes" / "fig14_rearranged.toml"


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rearranged")
    text = (TRANSCRIPTS_DIR / "fig14.txt").read_text().replace("@scene fig14\n", f"@scene {SCENE}\n")
    text = text.replace("@point white_box", "@point blue_block")
    with Memory.open(str(folder / "memory")) as memory:
        session = Session.open("fig14_one", memory, FixedClock(), open_supervisor(None, folder))
        try:
            return list(session.run_script(parse_script(text)))
        finally:
            session.close()


def grasped(record):
    return [a.truth for a in record.actions if a.routine == "GrabCycle" and a.status == "done"]


def test_the_object_on_the_left_is_now_the_white_box(records):
    assert records[2].say == "It's white."
    assert grasped(records[3]) == ["white_box"]


def test_pointing_picks_the_blue_block_wherever_it_is(records):
    assert grasped(records[4]) == ["blue_block"]


def test_the_two_white_things_still_need_a_choice(records):
    suggested = records[5].actions[0].truth
    assert records[5].say == "Do you mean this one?" and suggested in {"white_box", "white_bottle"}
    assert grasped(records[6]) == [({"white_box", "white_bottle"} - {suggested}).pop()]


def test_the_lettuce_is_still_too_big(records):
    assert records[7].say == "Sorry, that's too big for me."
