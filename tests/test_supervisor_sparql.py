"""`eli sparql --lifelog DIR` answers questions about the doses the supervisor recorded."""

from datetime import datetime, timezone

from eli_kg import cli
from eli_kg.supervisor.knowledge import patient_iri
from eli_kg.supervisor.lifelog import LIFELOG_FILE, DoseEvent, Lifelog, new_event_iri

LAST_DOSE = """PREFIX eli: <https://w3id.org/eli-kg/ns#>
PREFIX prov: <http://www.w3.org/ns/prov#>
SELECT ?drug ?t WHERE { ?e a eli:DoseEvent ; eli:drug ?drug ; prov:atTime ?t } ORDER BY DESC(?t) LIMIT 1"""


def test_eli_sparql_reads_the_lifelog_and_reports_a_torn_line(tmp_path, capsys):
    log = Lifelog(tmp_path)
    for hour, drug in ((9, "Tylenol"), (11, "Tums")):
        log.append(DoseEvent(new_event_iri(), patient_iri("patient"), drug, "https://w3id.org/eli-kg/drugs#Antacid",
                             datetime(2026, 1, 1, hour, tzinfo=timezone.utc), "eli"))
    log.close()
    with open(tmp_path / LIFELOG_FILE, "ab") as f:
        f.write(b"<torn")
    assert cli.main(["sparql", "--lifelog", str(tmp_path), "--format", "csv", LAST_DOSE]) == 0
    captured = capsys.readouterr()
    assert "Tums" in captured.out and "Tylenol" not in captured.out
    assert "skipped a torn" in captured.err


def test_eli_sparql_refuses_to_update_the_lifelog(tmp_path, capsys):
    update = "INSERT DATA { <urn:a> <urn:b> <urn:c> }"
    assert cli.main(["sparql", "--lifelog", str(tmp_path), update]) == 2
    assert "append-only" in capsys.readouterr().err
