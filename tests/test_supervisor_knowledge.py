"""The drug taxonomy maps the names people use to drug classes; bad files are named."""

import pytest
from rdflib import RDF

from eli_kg.memory.ontology import ontology_files, parse_ontology_file
from eli_kg.paths import ONTOLOGY_DIR
from eli_kg.supervisor.knowledge import DrugTaxonomy, Knowledge, KnowledgeError, load_patients
from eli_kg.vocab import ELI


@pytest.fixture(scope="module")
def taxonomy():
    return DrugTaxonomy.load()


@pytest.mark.parametrize("name,klass", [
    ("Tylenol", "Paracetamol"), ("panadol", "Paracetamol"), ("acetaminophen", "Paracetamol"),
    ("Advil", "Ibuprofen"), ("MOTRIN", "Ibuprofen"), ("Bayer", "Aspirin"), ("aspirin", "Aspirin"),
    ("Aleve", "Naproxen"), ("Tums", "Antacid"), ("Rolaids", "Antacid"), ("maalox", "Antacid"),
])
def test_brand_and_generic_names_belong_to_their_drug_class(taxonomy, name, klass):
    entry = taxonomy.lookup(name)
    assert entry is not None and entry.most_specific == klass and "Drug" in entry.classes


def test_aspirin_is_an_nsaid_and_an_analgesic_but_paracetamol_is_no_nsaid(taxonomy):
    assert {"NSAID", "Analgesic"} <= taxonomy.lookup("aspirin").classes
    assert "NSAID" not in taxonomy.lookup("Tylenol").classes


def test_things_that_are_not_drugs_are_unknown(taxonomy):
    assert taxonomy.lookup("blue block") is None
    assert taxonomy.lookup("") is None and taxonomy.lookup(None) is None


def test_class_labels_are_the_words_used_in_replies(taxonomy):
    assert taxonomy.label("Antacid") == "antacid"
    assert taxonomy.label("NSAID") == "NSAID"


def test_the_sample_patient_cannot_take_nsaids_and_waits_four_hours_between_paracetamol():
    record = Knowledge.load().patient("patient")
    assert record.intolerances == frozenset({"NSAID"})
    assert {i.drug_class: i.seconds for i in record.intervals}["Paracetamol"] == 4 * 3600


def test_a_malformed_taxonomy_is_reported_with_its_file(tmp_path):
    bad = tmp_path / "drugs.owl"
    bad.write_text("<rdf:RDF this is not xml")
    with pytest.raises(KnowledgeError, match=str(bad)):
        DrugTaxonomy.load(bad)


def test_a_malformed_patient_file_is_reported_with_its_file_and_line(tmp_path):
    bad = tmp_path / "patient.ttl"
    bad.write_text("@prefix eli: <https://w3id.org/eli-kg/ns#> .\n\neli:x eli:y .\n")
    with pytest.raises(KnowledgeError) as err:
        load_patients(bad)
    assert str(bad) in str(err.value) and "line 3" in str(err.value)


def test_the_robots_ontology_folder_holds_no_patient_record():
    robot_sees = [t for path in ontology_files(ONTOLOGY_DIR) for t in parse_ontology_file(path)]
    assert robot_sees and not [t for t in robot_sees if t[1] == RDF.type and t[2] == ELI.Patient]
    assert not [t for t in robot_sees if t[1] in (ELI.intolerantOf, ELI.doseInterval)]
