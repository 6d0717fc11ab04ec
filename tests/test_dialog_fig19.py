"""Fig. 19 end to end in simulation: the supervisor vetoes, substitutes, and watches doses."""

from __future__ import annotations

import pytest

from conftest import replay_transcript
from eli_kg.supervisor.lifelog import read_lifelog

PREAMBLE = 1  # the transcript first teaches Tylenol, as before the video


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    lifelog = tmp_path_factory.mktemp("lifelog")
    return replay_transcript("fig19", lifelog)[PREAMBLE:], lifelog


def test_naming_by_pointing_and_by_position(run):
    records, _ = run
    assert records[0].say == "Okay. That is aspirin."
    assert records[1].say == "Okay. This is Tums."
    assert [(a.routine, a.truth) for a in records[1].actions] == [("Point", "tums")]


def test_aspirin_is_vetoed_for_this_patient(run):
    records, _ = run
    assert records[2].say == "But that will hurt your stomach."
    assert records[2].actions == ()


def test_tylenol_is_handed_over_and_the_dose_is_in_the_lifelog(run):
    records, lifelog = run
    assert records[3].say == "Here you go Thanks."
    assert [(a.routine, a.truth, a.status) for a in records[3].actions] == [("HandOff", "tylenol", "done")]
    first = read_lifelog(lifelog).events[0]
    assert first.drug == "Tylenol"


def test_rolaids_are_unknown_and_another_antacid_is_offered(run):
    records, _ = run
    assert records[4].say == "I don't know what Rolaids looks like. Do you want another antacid, Tums?"


def test_a_second_tylenol_too_soon_is_vetoed(run):
    records, _ = run
    assert records[5].say == "You just had Tylenol."
    assert records[5].actions == ()


def test_after_four_hours_tylenol_is_allowed_again(run):
    records, lifelog = run
    assert records[6].say == "Here you go Thanks."
    assert len(read_lifelog(lifelog).events) == 2
