"""The paper's four rules (rules/motivation.lp) on their own, and the parts around them:
the pond and the splash recast on the table, the settings file, the registry, the clock."""

from __future__ import annotations

from datetime import datetime

import pytest
from rdflib import Graph, RDF, URIRef
from rdflib.namespace import OWL

from eli_kg.clingo_runner import RulesError, RuleText
from eli_kg.clock import FixedClock, parse_time_of_day
from eli_kg.dialog.script import ScriptError, parse_script
from eli_kg.motivation import initiative
from eli_kg.motivation.rules import conclude, load_program
from eli_kg.motivation.settings import MotivationSettings, MotivationSettingsError, SETTINGS_PATH
from eli_kg.motivation.terms import MOTIVE
from eli_kg.paths import ONTOLOGY_DIR

SETTINGS = MotivationSettings.load()

# The pond is the Tylenol bottle, the rock the aspirin box, the splash the Tums appearing:
# <Tylenol, Tums appears, look> and <Tylenol & aspirin, Tums appears, hand over the aspirin>.
POND = """
triple(walk). needs(walk,"Tylenol"). event(walk,"new_object","Tums"). act(walk,"Point","Tylenol").
interest(walk,800). wanted(walk).
triple(rock). needs(rock,"Tylenol"). needs(rock,"aspirin"). event(rock,"new_object","Tums").
act(rock,"HandOff","aspirin"). interest(rock,800).
now(600).
"""


def _solve(facts: str):
    return conclude(load_program(), facts, SETTINGS)


def test_rule_one_records_only_what_is_interesting():
    facts = 'now(600). happening("request","Tylenol"). happening("bored","Tums"). base_interest("request",600). ' \
            'base_interest("bored",100).'
    assert _solve(facts).record == (("request", "Tylenol"),)


def test_the_pond_latches_the_splash_and_walks_along_its_shore():
    found = _solve(POND + 'on_table("Tylenol").')
    assert found.latch == ("walk",)  # rule 2: the situation predicts the event, still interesting
    assert found.propose == (("walk", "Point", "Tylenol"),)  # rule 3: its situation holds
    # rule 4: the rock's situation is not fulfilled, so its action is not taken, but the rock is of interest
    assert ("rock", "aspirin") in found.interested and all(p[0] != "rock" for p in found.propose)


def test_with_the_rock_at_hand_both_policies_propose():
    found = _solve(POND + 'on_table("Tylenol"). on_table("aspirin").')
    assert sorted(p[0] for p in found.propose) == ["rock", "walk"]
    assert found.interested == ()


def test_a_dull_splash_latches_no_desire():
    found = _solve(POND.replace("interest(walk,800)", "interest(walk,100)") + 'on_table("Tylenol").')
    assert found.latch == () and found.propose == ()


def test_a_habit_is_offered_near_its_time_and_attended_to_when_its_object_is_missing():
    habit = 'triple(t). band(t,540). needs(t,"Tylenol"). event(t,"request","Tylenol"). act(t,"HandOff","Tylenol"). ' \
            'interest(t,600). days(t,3). wanted(t).'
    assert _solve(habit + 'now(532). on_table("Tylenol").').propose == (("t", "HandOff", "Tylenol"),)
    assert _solve(habit + 'now(420). on_table("Tylenol").').latch == ()  # seven o'clock: not near nine
    missing = _solve(habit + "now(525).")
    assert missing.attend == (("t", "Tylenol"),) and missing.propose == ()
    assert _solve(habit + 'now(532). on_table("Tylenol"). pending.').propose == ()  # never interrupts a question
    assert _solve(habit + 'now(532). on_table("Tylenol"). not_again(t).').latch == ()
    assert _solve(habit.replace("days(t,3)", "days(t,2)") + 'now(532). on_table("Tylenol").').latch == ()


def test_a_broken_motivation_program_is_named_with_its_line(tmp_path):
    broken = RuleText(tmp_path / "motivation.lp", "latch(T) :- desire(T)\n")
    with pytest.raises(RulesError, match=r"motivation.lp:\d"):
        conclude(broken, "now(1).", SETTINGS)


def test_a_bad_settings_value_names_the_file_and_line(tmp_path):
    text = SETTINGS_PATH.read_text(encoding="utf-8").replace("min_days = 3", 'min_days = "three"')
    bad = tmp_path / "motivation.toml"
    bad.write_text(text, encoding="utf-8")
    line = next(n for n, row in enumerate(text.splitlines(), 1) if row.startswith("min_days"))
    with pytest.raises(MotivationSettingsError, match=f"motivation.toml:{line}: .*min_days"):
        MotivationSettings.load(bad)


def test_the_ontology_file_and_the_closed_namespace_agree():
    graph = Graph().parse(ONTOLOGY_DIR / "motivation.ttl", format="turtle")
    defined = {str(s) for s in graph.subjects(RDF.type, None) if isinstance(s, URIRef) and s != URIRef(str(OWL))}
    named = {str(getattr(MOTIVE, name)) for name in MOTIVE.__annotations__}
    assert defined == named


def test_a_new_initiative_source_plugs_into_the_registry():
    def standing_order(ctx: initiative.InitiativeContext) -> tuple[initiative.OwnAct, ...]:
        return (initiative.OwnAct("standing", initiative.NOTICE, "own_attend", {"item": "aspirin"}),)

    sources = {**initiative.INITIATIVE_SOURCES, "standing": standing_order}
    assert list(sources) == ["habits", "standing"] and callable(initiative.INITIATIVE_SOURCES["habits"])


@pytest.mark.parametrize("text, expected", [("09:00", (9, 0)), ("8:05", (8, 5)), ("23:59", (23, 59)),
                                            ("24:00", None), ("+4h", None), ("9:5", None)])
def test_a_time_of_day_is_hours_and_minutes(text, expected):
    assert parse_time_of_day(text) == expected


def test_clock_hh_mm_moves_forward_to_the_next_such_time():
    clock = FixedClock(start=datetime(2026, 1, 5, 8, 0).astimezone())
    clock.advance_to_time_of_day(9, 0)
    assert clock.now().astimezone().strftime("%d %H:%M") == "05 09:00"
    clock.advance_to_time_of_day(9, 0)  # it is nine now: the next nine is tomorrow's
    assert clock.now().astimezone().strftime("%d %H:%M") == "06 09:00"
    [line] = parse_script("@clock 07:30")
    assert line.item.time_of_day == (7, 30)
    with pytest.raises(ScriptError, match="not a clock step"):
        parse_script("@clock 7.30")
