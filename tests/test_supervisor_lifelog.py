"""The lifelog keeps every dose on disk, survives torn writes, and reads back as RDF."""

from datetime import datetime, timedelta, timezone

from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.lifelog import LIFELOG_FILE, DoseEvent, Lifelog, load_lifelog, new_event_iri, read_lifelog

T0 = datetime(2026, 1, 1, 9, tzinfo=timezone.utc)


def dose(name="Tylenol", minutes=0, patient="patient"):
    return DoseEvent(iri=new_event_iri(), patient=patient_iri(patient), drug=name,
                     drug_class="https://w3id.org/eli-kg/drugs#Paracetamol",
                     time=T0 + timedelta(minutes=minutes), robot="eli")


def test_appended_doses_are_read_back_in_time_order(tmp_path):
    log = Lifelog(tmp_path)
    second, first = dose(minutes=10), dose("Panadol")
    log.append(second)
    log.append(first)
    log.close()
    reading = read_lifelog(tmp_path)
    assert reading.events == (first, second) and reading.skipped == ()
    assert Lifelog(tmp_path).events == [first, second]


def test_a_torn_last_line_is_skipped_and_reported_and_earlier_doses_survive(tmp_path):
    log = Lifelog(tmp_path)
    kept = dose()
    log.append(kept)
    log.close()
    with open(tmp_path / LIFELOG_FILE, "ab") as f:
        f.write(b'<https://w3id.org/eli-kg/lifelog/dose/x> <https://w3id.org/eli-kg/ns#pati')
    reading = read_lifelog(tmp_path)
    assert reading.events == (kept,)
    assert [s.line for s in reading.skipped] == [7]


def test_an_incomplete_dose_block_is_not_counted_as_a_dose(tmp_path):
    log = Lifelog(tmp_path)
    log.append(dose())
    log.close()
    lines = (tmp_path / LIFELOG_FILE).read_text().splitlines()
    (tmp_path / LIFELOG_FILE).write_text("\n".join(lines[:3]) + "\n")
    reading = read_lifelog(tmp_path)
    assert reading.events == () and len(reading.skipped) == 3


def test_appending_after_a_torn_line_starts_a_clean_block(tmp_path):
    (tmp_path / LIFELOG_FILE).write_bytes(b"<https://w3id.org/eli-kg/lifelog/dose/x> <torn")
    log = Lifelog(tmp_path)
    assert len(log.skipped) == 1
    fresh = dose()
    log.append(fresh)
    log.close()
    assert read_lifelog(tmp_path).events == (fresh,)


def test_the_lifelog_answers_sparql_for_the_last_dose(tmp_path):
    log = Lifelog(tmp_path)
    log.append(dose(minutes=0))
    log.append(dose("Panadol", minutes=30))
    log.append(dose(minutes=5, patient="someone else"))
    log.close()
    rows = list(load_lifelog(tmp_path).query("""
        PREFIX eli: <https://w3id.org/eli-kg/ns#>
        PREFIX prov: <http://www.w3.org/ns/prov#>
        SELECT ?name ?t WHERE {
          ?e a eli:DoseEvent ; eli:patient <https://w3id.org/eli-kg/patient/patient> ;
             eli:drug ?name ; prov:atTime ?t .
        } ORDER BY DESC(?t) LIMIT 1"""))
    assert [(str(r.name), r.t.toPython()) for r in rows] == [("Panadol", T0 + timedelta(minutes=30))]


def test_an_empty_folder_is_an_empty_lifelog(tmp_path):
    assert len(load_lifelog(tmp_path / "none")) == 0


def test_a_dose_line_holding_a_quoted_triple_is_skipped_not_a_crash(tmp_path):
    log = Lifelog(tmp_path)
    log.append(dose())
    log.close()
    lines = (tmp_path / LIFELOG_FILE).read_text().splitlines()
    patient = next(i for i, line in enumerate(lines) if "#patient>" in line)
    subject, predicate = lines[patient].split()[:2]
    lines[patient] = f"{subject} {predicate} <<( <urn:a> <urn:b> <urn:c> )>> ."
    (tmp_path / LIFELOG_FILE).write_text("\n".join(lines) + "\n")
    reading = read_lifelog(tmp_path)
    assert reading.events == () and len(reading.skipped) == len(lines)
