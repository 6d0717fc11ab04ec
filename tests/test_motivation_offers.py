"""Issue 17's three-day script: the person asks for the Tylenol each morning; on day four the
robot offers it of its own accord, the dose interval holds an offer back, "no thanks, don't
offer that again" stops it, and what it learned survives a restart."""

from __future__ import annotations

from datetime import datetime, timezone

import json
import pytest

from eli_kg.clock import FixedClock
from eli_kg.memory import GraphName, Memory
from eli_kg.motivation.terms import MOTIVE
from eli_kg.supervisor.lifelog import read_lifelog
from eli_kg.vocab import ELI

from scripted import THREE_MORNINGS, run_in_folder


@pytest.fixture(scope="module")
def week(tmp_path_factory):
    """Three mornings of asking, then days 4-7, with restarts between (one memory folder)."""
    folder = tmp_path_factory.mktemp("motivation")
    clock = FixedClock(start=datetime(2026, 1, 5, 6, 0).astimezone().astimezone(timezone.utc))
    days = {"learn": run_in_folder(folder, clock, "fig19", THREE_MORNINGS)}
    # restart: day 4, before nine
    days["day4"] = run_in_folder(folder, clock, "fig19", "@clock 08:52\nEli, why are you asking?\nYes.\n")
    # day 5: a dose at seven, so the usual offer would be too soon
    days["day5"] = run_in_folder(folder, clock, "fig19", "@clock 07:00\nEli, give me some Tylenol.\n@clock 08:52\n@clock 09:05\n")
    # day 6: offered, and refused for good; day 7 after another restart: not offered
    days["day6"] = run_in_folder(folder, clock, "fig19", "@clock 08:52\nNo thanks, don't offer that again.\n")
    days["day7"] = run_in_folder(folder, clock, "fig19", "@clock 08:52\n@clock 09:05\nEli, what do you expect me to want?\n")
    days["lifelog"] = read_lifelog(folder / "lifelog").events
    with Memory.open(str(folder / "memory")) as memory:
        days["triples"] = len(list(memory.graph(GraphName.MOTIVATION).subjects(None, ELI.SEATriple)))
        days["not_again"] = list(memory.graph(GraphName.MOTIVATION).subject_objects(MOTIVE.notAgain))
        days["held_back"] = [str(v) for v in memory.graph(GraphName.MOTIVATION).objects(None, MOTIVE.heldBack)]
    return days


def test_three_mornings_of_asking_bring_no_offer_yet(week):
    said = [(r.utterance, r.decision) for r in week["learn"]]
    assert [d for u, d in said if u is None] == []
    assert [r.say for r in week["learn"][1:]] == ["Here you go Thanks."] * 3


def test_day_four_the_robot_offers_the_tylenol_unprompted_after_a_restart(week):
    offer, why, taken = week["day4"]
    assert offer.utterance is None and offer.decision == "offer"
    assert offer.say == "It's nearly nine. Would you like your Tylenol?"
    assert json.loads(offer.to_json())["utterance"] is None
    assert [(a.routine, a.truth, a.status) for a in taken.actions] == [("HandOff", "tylenol", "done")]
    assert why.say == "You asked for it at about nine on each of the last three days."


def test_the_dose_interval_holds_the_offer_back(week):
    early, *rest = week["day5"]
    assert early.say == "Here you go Thanks."
    assert [r for r in rest if r.utterance is None] == []  # no offer of a dose the supervisor would veto
    assert week["held_back"] == ["veto:too_soon"]
    # three asked for, day four's offer taken, day five's early dose; none after that
    assert [e.drug for e in week["lifelog"]].count("Tylenol") == 5


def test_dont_offer_that_again_stops_the_offer_for_good(week):
    offer, refusal = week["day6"]
    assert offer.decision == "offer"
    assert refusal.say == "Okay, I won't offer that again." and refusal.actions == ()
    assert [r.utterance for r in week["day7"]] == ["Eli, what do you expect me to want?"]
    assert week["day7"][-1].say == "I don't expect anything yet."


def test_the_learned_triples_are_in_memory(week):
    assert week["triples"] >= 2  # the nine o'clock request, and the seven o'clock one
    assert [str(value) for _s, value in week["not_again"]].count("true") == 1


def test_no_motivation_switches_the_extension_off_for_the_session(tmp_path):
    clock = FixedClock(start=datetime(2026, 1, 5, 6, 0).astimezone().astimezone(timezone.utc))
    records = run_in_folder(tmp_path, clock, "fig19", "@clock 09:00\nEli, what do you expect me to want?\n", motivation=False)
    assert [r.say for r in records] == ["My own offers are switched off for this session."]
