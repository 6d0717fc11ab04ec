"""What the supervisor knows: the OWL drug taxonomy and the patients' records (Fig. 18).

The taxonomy is loaded with owlready2 into a fresh World (no global state) and
flattened once into name -> class-membership entries, so vetting never touches OWL.
Patient records (intolerances, minimum dose intervals) come from Turtle via rdflib.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path
from urllib.parse import quote, unquote

import owlready2
import rdflib
from rdflib.namespace import RDF, RDFS, SKOS

from eli_kg.memory.errors import OntologyError
from eli_kg.memory.ontology import parse_ontology_file
from eli_kg.paths import ONTOLOGY_DIR
from eli_kg.vocab import DRUG_NS, ELI, PATIENT_NS
from eli_kg.watch import FileWatch

LOG = logging.getLogger("eli.supervisor")

DRUGS_PATH = ONTOLOGY_DIR / "drugs.owl"
# In a subfolder: the robot's memory loads the top of ontology/, and patient records
# must never reach a robot.
PATIENTS_PATH = ONTOLOGY_DIR / "supervisor" / "patient.ttl"
# The care home's brand names typed by drug class (Turtle), beside the patient records.
FORMULARY_PATH = ONTOLOGY_DIR / "supervisor" / "formulary.ttl"
ROOT_CLASS = "Drug"


class KnowledgeError(ValueError):
    """A knowledge file that cannot be read; the message names the file (and line)."""


def _check_rdf_xml(path: Path) -> None:
    """Parse the file as RDF/XML first (Oxigraph, then expat for the line), so a broken file is
    named by file and line; owlready2 would say neither for some errors, and print a traceback."""
    try:
        parse_ontology_file(Path(path))
    except OntologyError as err:
        raise KnowledgeError(f"{err}") from None


@dataclass(frozen=True)
class DrugEntry:
    """One name the taxonomy knows: a brand (individual) or a kind of drug (class)."""

    name: str
    iri: str
    classes: frozenset[str]
    most_specific: str
    group: str


@dataclass(frozen=True)
class DoseInterval:
    """Minimum time between two doses of any drug in a class, in seconds."""

    drug_class: str
    seconds: int


@dataclass(frozen=True)
class PatientRecord:
    """A patient's restrictions: the classes they cannot take and the dose intervals."""

    name: str
    intolerances: frozenset[str]
    intervals: tuple[DoseInterval, ...]


def patient_iri(name: str) -> str:
    """The IRI of the patient a robot names (names are quoted, never spliced raw)."""
    return PATIENT_NS + quote(name, safe="")


def _local(iri: str) -> str:
    return iri.rsplit("#", 1)[-1]


class DrugTaxonomy:
    """Case-insensitive name lookup over the OWL taxonomy, with class labels for replies."""

    def __init__(self, entries: dict[str, DrugEntry], labels: dict[str, str]) -> None:
        self._by_name = entries
        self._labels = labels
        self._by_iri = {entry.iri: entry for entry in entries.values()}

    @classmethod
    def load(cls, path: Path = DRUGS_PATH) -> DrugTaxonomy:
        """Read an RDF/XML OWL file; KnowledgeError names the file when it is malformed."""
        _check_rdf_xml(path)
        world = owlready2.World()
        try:
            onto = world.get_ontology(Path(path).resolve().as_uri()).load()
        except Exception as err:  # owlready2 raises many kinds; all mean "cannot read"
            raise KnowledgeError(f"{path}: cannot load drug taxonomy: {err}") from err
        root = world[DRUG_NS + ROOT_CLASS]
        if root is None:
            raise KnowledgeError(f"{path}: no class {DRUG_NS}{ROOT_CLASS}")
        labels: dict[str, str] = {}
        entries: dict[str, DrugEntry] = {}

        # owlready2 ships no types: its classes and individuals are Any to mypy
        def classes_of(kinds: list[owlready2.ThingClass]) -> frozenset[str]:
            names: set[str] = set()
            for kind in kinds:
                if isinstance(kind, owlready2.ThingClass):
                    names.update(a.name for a in kind.ancestors() if a is not owlready2.Thing)
            return frozenset(names)

        def add(entity: owlready2.ThingClass | owlready2.Thing, kinds: list[owlready2.ThingClass],
                most_specific: str) -> None:
            classes = classes_of(kinds)
            if ROOT_CLASS not in classes:
                return
            groups = sorted(c.name for c in root.subclasses() if c.name in classes)
            group = groups[0] if groups else most_specific
            main = [str(v) for v in entity.label] or [entity.name]
            synonyms = [str(v) for v in getattr(entity, "altLabel", [])]
            entry = DrugEntry(main[0], entity.iri, classes, most_specific, group)
            for name in main + synonyms:
                entries.setdefault(name.casefold(), entry)

        for klass in onto.classes():
            labels[klass.name] = str(klass.label[0]) if klass.label else klass.name
            add(klass, [klass], klass.name)
        for individual in onto.individuals():
            kinds = [k for k in individual.is_a if isinstance(k, owlready2.ThingClass)]
            add(individual, kinds, kinds[0].name if kinds else ROOT_CLASS)
        return cls(entries, labels)

    def with_brands(self, brands: dict[str, DrugEntry]) -> DrugTaxonomy:
        """This taxonomy and a formulary's brand names; the taxonomy's own names win."""
        return DrugTaxonomy({**brands, **self._by_name}, self._labels)

    def lookup(self, name: str | None) -> DrugEntry | None:
        """The entry a name denotes (case-insensitive), or None when it is no drug."""
        if not name:
            return None
        return self._by_name.get(" ".join(name.split()).casefold())

    def by_iri(self, iri: str) -> DrugEntry | None:
        return self._by_iri.get(iri)

    def label(self, class_name: str) -> str:
        """The class's rdfs:label for replies, e.g. 'antacid'."""
        return self._labels.get(class_name, class_name)


_DURATION = re.compile(r"^P(?:(\d+)D)?(?:T(?:(\d+)H)?(?:(\d+)M)?(?:(\d+(?:\.\d+)?)S)?)?$")


def _seconds(value: rdflib.Literal, path: Path) -> int:
    python = value.toPython()
    if isinstance(python, timedelta):
        return int(python.total_seconds())
    match = _DURATION.match(str(value))
    if not match or str(value) in ("P", "PT"):
        raise KnowledgeError(f"{path}: eli:minInterval {str(value)!r} is not a duration like PT4H")
    days, hours, minutes, secs = (float(g) if g else 0.0 for g in match.groups())
    return int(days * 86400 + hours * 3600 + minutes * 60 + secs)


def _parse_turtle(path: Path, what: str) -> rdflib.Graph:
    """A Turtle file as a graph; KnowledgeError naming the file (and line, from rdflib)."""
    graph = rdflib.Graph()
    try:
        graph.parse(str(path), format="turtle")
    except Exception as err:  # rdflib's parser errors carry the line number in their text
        raise KnowledgeError(f"{path}: cannot parse {what}: {err}") from err
    return graph


def load_patients(path: Path = PATIENTS_PATH) -> dict[str, PatientRecord]:
    """All eli:Patient records in a Turtle file, by name; KnowledgeError names file and line."""
    graph = _parse_turtle(path, "patient records")
    records: dict[str, PatientRecord] = {}
    for subject in graph.subjects(RDF.type, ELI.Patient):
        iri = str(subject)
        if not iri.startswith(PATIENT_NS):
            raise KnowledgeError(f"{path}: patient {iri} must be named under {PATIENT_NS}")
        name = unquote(iri[len(PATIENT_NS):])
        intolerances = frozenset(_local(str(c)) for c in graph.objects(subject, ELI.intolerantOf))
        intervals = []
        for rule in graph.objects(subject, ELI.doseInterval):
            klass = graph.value(rule, ELI.drugClass)
            span = graph.value(rule, ELI.minInterval)
            if klass is None or not isinstance(span, rdflib.Literal):
                raise KnowledgeError(f"{path}: a dose interval of {name} needs eli:drugClass and eli:minInterval")
            intervals.append(DoseInterval(_local(str(klass)), _seconds(span, path)))
        records[name] = PatientRecord(name, intolerances, tuple(sorted(intervals, key=lambda i: i.drug_class)))
    return records


def load_formulary(taxonomy: DrugTaxonomy, path: Path = FORMULARY_PATH) -> dict[str, DrugEntry]:
    """The formulary's brands as entries by case-folded name, each with the classes of every
    drug class it is typed with (a combination product is of several); KnowledgeError names
    the file (and line, from rdflib)."""
    graph = _parse_turtle(path, "the formulary")
    entries: dict[str, DrugEntry] = {}
    for brand in sorted(set(graph.subjects(RDF.type, None)), key=str):
        kinds = sorted(str(k) for k in graph.objects(brand, RDF.type))
        classes: set[str] = set()
        groups: set[str] = set()
        for kind in kinds:
            entry = taxonomy.by_iri(kind) if kind.startswith(DRUG_NS) else None
            if entry is None or entry.iri != kind:
                raise KnowledgeError(f"{path}: {brand} is typed {kind}, which is no class of the drug taxonomy")
            classes |= entry.classes
            groups.add(entry.group)
        label = graph.value(brand, RDFS.label)
        if label is None:
            raise KnowledgeError(f"{path}: {brand} needs an rdfs:label (the name people say)")
        first_kind = kinds[0][len(DRUG_NS):]
        entry = DrugEntry(str(label), str(brand), frozenset(classes), first_kind, sorted(groups)[0])
        for name in [str(label)] + [str(a) for a in graph.objects(brand, SKOS.altLabel)]:
            entries.setdefault(" ".join(name.split()).casefold(), entry)
    return entries


def load_taxonomy(drugs: Path = DRUGS_PATH, formulary: Path = FORMULARY_PATH) -> DrugTaxonomy:
    """The drug taxonomy with the care home's formulary brands added."""
    taxonomy = DrugTaxonomy.load(drugs)
    return taxonomy.with_brands(load_formulary(taxonomy, formulary))


class Knowledge:
    """The supervisor's background knowledge: the taxonomy and every patient's record.

    The drug taxonomy file is watched: an edit is picked up at the next request, and an
    edit that breaks it is logged (file and line) while the last good taxonomy stays."""

    def __init__(self, taxonomy: DrugTaxonomy, patients: dict[str, PatientRecord],
                 drugs_watch: FileWatch | None = None, drugs_path: Path | None = None,
                 formulary_path: Path | None = None) -> None:
        self._taxonomy = taxonomy
        self.patients = patients
        self._drugs_watch = drugs_watch
        self.drugs_path = drugs_path
        self.formulary_path = formulary_path
        self.taxonomy_problem: KnowledgeError | None = None

    @classmethod
    def load(cls, drugs: Path = DRUGS_PATH, patients: Path = PATIENTS_PATH,
             formulary: Path = FORMULARY_PATH) -> Knowledge:
        watch = FileWatch(Path(drugs).parent, Path(drugs).name)  # before loading: no edit slips by
        return cls(load_taxonomy(drugs, formulary), load_patients(patients), watch, Path(drugs), Path(formulary))

    @property
    def taxonomy(self) -> DrugTaxonomy:
        """The taxonomy now: reloaded if the file changed, the last good one if the edit broke it."""
        if self._drugs_watch is not None and self.drugs_path is not None and self._drugs_watch.changed():
            try:
                self._taxonomy = load_taxonomy(self.drugs_path, self.formulary_path or FORMULARY_PATH)
                self.taxonomy_problem = None
            except KnowledgeError as err:
                self.taxonomy_problem = err
                LOG.warning("%s; keeping the previous drug taxonomy", err)
        return self._taxonomy

    def patient(self, name: str) -> PatientRecord | None:
        """A patient's record, or None when there is none on file (medication is then vetoed)."""
        return self.patients.get(name)
