"""The supervisor's verdicts on the paper's patient (Fig. 19), without any sockets."""

from dataclasses import replace

import pytest

from eli_kg.clock import FixedClock, parse_step
from eli_kg.supervisor.knowledge import Knowledge
from eli_kg.supervisor.lifelog import Lifelog
from eli_kg.supervisor.protocol import DoseRecord, Envelope, Proposal
from eli_kg.supervisor.rules import RULES_PATH, SupervisorRules, RulesError
from eli_kg.supervisor.server import Supervisor

ON_TABLE = ("aspirin", "Tums", "Tylenol")


@pytest.fixture(scope="module")
def knowledge():
    return Knowledge.load()


@pytest.fixture
def supervisor(knowledge, tmp_path):
    sup = Supervisor(knowledge, SupervisorRules(), Lifelog(tmp_path))
    yield sup
    sup.lifelog.close()


def give(item, clock, *, model=True, table=True, visible=ON_TABLE, action="hand_give", patient="patient"):
    return Proposal(robot="eli", action=action, item=item, item_has_model=model, item_on_table=table,
                    visible_items=visible, time=clock.now(), patient=patient)


def test_aspirin_is_vetoed_because_nsaids_hurt_her_stomach(supervisor):
    verdict = supervisor.vet(give("aspirin", FixedClock()))
    assert (verdict.kind, verdict.reason, verdict.drug, verdict.drug_class) == ("veto", "intolerant", "aspirin", "NSAID")


@pytest.mark.parametrize("brand", ["Bayer", "Advil", "motrin", "ALEVE", "ibuprofen"])
def test_every_nsaid_brand_is_vetoed_too(supervisor, brand):
    verdict = supervisor.vet(give(brand, FixedClock()))
    assert (verdict.kind, verdict.reason) == ("veto", "intolerant")


def test_tylenol_is_accepted_and_named_as_a_medication(supervisor):
    verdict = supervisor.vet(give("Tylenol", FixedClock()))
    assert verdict.allows and verdict.drug == "Tylenol"


def test_a_second_tylenol_within_four_hours_is_too_soon_and_allowed_after_the_clock_moves(supervisor):
    clock = FixedClock()
    given_at = clock.now()
    assert supervisor.record(DoseRecord("patient", "Tylenol", given_at, "eli")).recorded
    clock.advance(parse_step("+3h"))
    verdict = supervisor.vet(give("Tylenol", clock))
    assert (verdict.kind, verdict.reason, verdict.drug, verdict.last_dose) == ("veto", "too_soon", "Tylenol", given_at)
    clock.advance(parse_step("+59m"))
    assert supervisor.vet(give("Tylenol", clock)).reason == "too_soon"
    clock.advance(parse_step("+1m"))
    assert supervisor.vet(give("Tylenol", clock)).allows


def test_panadol_counts_as_the_same_drug_as_tylenol(supervisor):
    clock = FixedClock()
    supervisor.record(DoseRecord("patient", "Tylenol", clock.now(), "eli"))
    verdict = supervisor.vet(give("Panadol", clock))
    assert (verdict.reason, verdict.drug) == ("too_soon", "Tylenol")


def test_rolaids_without_a_model_gets_tums_offered_as_another_antacid(supervisor):
    verdict = supervisor.vet(give("Rolaids", FixedClock(), model=False, table=False))
    assert (verdict.kind, verdict.reason, verdict.drug, verdict.drug_class, verdict.alternative) == (
        "counter", "unknown_item", "Rolaids", "antacid", "Tums")


def test_saying_yes_to_tums_hands_tums_over(supervisor):
    clock = FixedClock()
    assert supervisor.vet(give("Rolaids", clock, model=False, table=False)).alternative == "Tums"
    assert supervisor.vet(give("Tums", clock)).allows


def test_a_known_item_missing_from_the_table_is_countered_as_not_on_table(supervisor):
    verdict = supervisor.vet(give("Maalox", FixedClock(), model=True, table=False))
    assert (verdict.kind, verdict.reason, verdict.alternative) == ("counter", "not_on_table", "Tums")


def test_no_alternative_on_the_table_means_a_plain_veto(supervisor):
    verdict = supervisor.vet(give("Rolaids", FixedClock(), model=False, table=False, visible=("Tylenol",)))
    assert (verdict.kind, verdict.reason, verdict.alternative) == ("veto", "unknown_item", None)


def test_an_alternative_the_patient_cannot_take_is_never_offered(supervisor):
    verdict = supervisor.vet(give("Panadol", FixedClock(), model=False, table=False, visible=("aspirin", "Advil")))
    assert verdict.kind == "veto" and verdict.alternative is None


def test_an_alternative_taken_too_recently_is_not_offered(supervisor):
    clock = FixedClock()
    supervisor.record(DoseRecord("patient", "Tums", clock.now(), "eli"))
    verdict = supervisor.vet(give("Rolaids", clock, model=False, table=False))
    assert verdict.kind == "veto"


@pytest.mark.parametrize("action,item", [("hand_grab", "blue block"), ("hand_indicate", None), ("poke", "red cup"),
                                         ("hand_give", None), ("hand_over", None), ("hand_indicate", "aspirin")])
def test_actions_that_dispense_no_medication_are_accepted(supervisor, action, item):
    assert supervisor.vet(give(item, FixedClock(), action=action)).allows


@pytest.mark.parametrize("action", ["hand_give", "hand_over"])
def test_a_named_item_nobody_identified_is_not_handed_over_unasked(supervisor, action):
    verdict = supervisor.vet(give("Zorvex", FixedClock(), action=action))
    assert (verdict.kind, verdict.reason, verdict.drug) == ("veto", "unidentified", "Zorvex")


def test_a_formulary_brand_is_vetted_as_its_classes(supervisor):
    clock = FixedClock()
    assert (supervisor.vet(give("Excedrin", clock)).reason) == "intolerant"  # aspirin, an NSAID
    supervisor.record(DoseRecord("patient", "Tylenol", clock.now(), "eli"))
    assert supervisor.vet(give("Pepto Bismol", clock)).allows  # an antacid: no interval of paracetamol


@pytest.mark.parametrize("kind,expected", [
    ("https://w3id.org/eli-kg/drugs#Aspirin", ("veto", "intolerant")),
    ("https://w3id.org/eli-kg/drugs#Drug", ("veto", "no_known_dose")),
    ("https://w3id.org/eli-kg/ns#NotMedication", ("accept", None)),
    ("https://w3id.org/eli-kg/drugs#Antacid", ("accept", None)),
    ("https://example.org/no-such-class", ("veto", "unidentified")),
])
def test_what_the_person_said_an_item_is_decides_its_vetting(supervisor, kind, expected):
    verdict = supervisor.vet(replace(give("Zorvex", FixedClock(), action="hand_over"), item_kind=kind))
    assert (verdict.kind, verdict.reason) == expected


def test_a_dose_of_an_item_told_to_be_an_antacid_counts_against_the_antacid_interval(supervisor):
    clock = FixedClock()
    antacid = "https://w3id.org/eli-kg/drugs#Antacid"
    assert supervisor.record(DoseRecord("patient", "Zorvex", clock.now(), "eli", item_kind=antacid)).recorded
    assert supervisor.vet(give("Tums", clock)).reason == "too_soon"


def test_a_patient_without_a_record_gets_no_medication(supervisor):
    verdict = supervisor.vet(give("Tylenol", FixedClock(), patient="stranger"))
    assert (verdict.kind, verdict.reason) == ("veto", "unknown_patient")


def test_another_patients_doses_do_not_count_against_her(supervisor):
    clock = FixedClock()
    supervisor.record(DoseRecord("someone else", "Tylenol", clock.now(), "eli"))
    assert supervisor.vet(give("Tylenol", clock)).allows


def test_a_dose_of_something_that_is_no_medication_is_not_recorded(supervisor):
    ack = supervisor.record(DoseRecord("patient", "blue block", FixedClock().now(), "eli"))
    assert not ack.recorded and ack.reason == "not_a_medication"
    assert supervisor.lifelog.events == []


def test_a_broken_rules_file_is_reported_with_its_file_and_line(tmp_path):
    bad = tmp_path / "supervisor.lp"
    bad.write_text(RULES_PATH.read_text() + "\nverdict(accept, none, none) :- \n")
    with pytest.raises(RulesError) as err:
        SupervisorRules(bad)
    assert str(bad) in str(err.value) and ":" + str(len(bad.read_text().splitlines()) + 1) in str(err.value)


def test_rules_that_give_no_verdict_are_refused_when_loaded(tmp_path):
    empty = tmp_path / "supervisor.lp"
    empty.write_text("% nothing decided\n")
    with pytest.raises(RulesError, match=f"{empty}: expected one verdict, the rules gave 0"):
        SupervisorRules(empty)


def test_rules_that_give_no_verdict_for_a_proposal_refuse_instead_of_approving(tmp_path, knowledge):
    narrow = tmp_path / "supervisor.lp"  # a verdict on the test proposal's item only
    narrow.write_text('verdict(veto, too_soon, "Paracetamol") :- item_class("Paracetamol").\n')
    sup = Supervisor(knowledge, SupervisorRules(narrow), Lifelog(tmp_path / "log"))
    with pytest.raises(RulesError):
        sup.vet(give("Tums", FixedClock()))
    envelope = Envelope(message=give("Tums", FixedClock()), request_id="1", token="tok")
    assert sup.answer(envelope, "tok").reason == "internal"
    sup.lifelog.close()


def test_dose_intervals_still_hold_long_after_2038(supervisor):
    clock = FixedClock(start=FixedClock().start.replace(year=2100))
    supervisor.record(DoseRecord("patient", "Tylenol", clock.now(), "eli"))
    clock.advance(parse_step("+1h"))
    assert supervisor.vet(give("Tylenol", clock)).reason == "too_soon"
