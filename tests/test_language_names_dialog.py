"""Names as said, end to end in simulation: taught whole, found again by the arm (physics as
judge), one word however the accents were typed, and a name too long refused."""

from __future__ import annotations

import pytest

from conftest import chat_session
from eli_kg.memory import GraphName


@pytest.fixture
def session(tmp_path):
    with chat_session("fig20", "memory:", tmp_path) as s:
        yield s


def test_a_name_of_several_words_is_taught_whole_and_found_again(session):
    taught = session.say("Eli, the object on the right is called Pepto Bismol.")
    assert taught.say == "Okay. This is Pepto Bismol."
    found = session.say("Eli, where is the Pepto Bismol?")
    assert found.slots.get("NAME") == "Pepto Bismol"
    assert [(a.routine, a.truth) for a in found.actions] == [("Point", "tylenol")]
    given = session.say("Eli, give me the Pepto Bismol.")
    assert [(a.routine, a.truth, a.status) for a in given.actions] == [("HandOff", "tylenol", "done")]


def test_a_name_typed_with_a_combining_accent_is_the_same_word_as_precomposed(session):
    assert session.say("Eli, the object on the left is called E\u0301clair.").say == "Okay. This is \u00c9clair."
    for typed in ("\u00c9clair", "\u00c9CLAIR"):
        record = session.say(f"Eli, point at the {typed}.")
        assert record.slots.get("NAME") == "\u00c9clair"
        assert [a.truth for a in record.actions] == ["blue_block"]
    labels = session.memory.query("SELECT ?l WHERE { GRAPH eligraph:lexicon { ?w skos:prefLabel ?l } }").rows
    assert [str(row["l"]) for row in labels] == ["\u00c9clair"]


def test_a_name_too_long_is_refused_and_memory_keeps_what_it_knew(session):
    long_name = "Extraordinary Superfluous Marvellous Pharmaceutical Tablets Everlasting"
    assert len(long_name) > 60
    before = (session.memory.count(GraphName.LEXICON), session.memory.count(GraphName.MODELS))
    record = session.say(f"Eli, the object on the left is called {long_name}.")
    assert record.say == "That name is too long for me; please use a shorter one."
    assert record.actions == ()
    assert (session.memory.count(GraphName.LEXICON), session.memory.count(GraphName.MODELS)) == before
