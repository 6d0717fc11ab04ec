"""`eli listen --memory`: the names a robot's memory has learned are in the grammar it listens with."""

from rdflib import URIRef

from eli_kg.language import LearnedWord, word_triples
from eli_kg.memory import GraphName, Memory
from eli_kg.speech.listen_cli import _language


def test_a_name_learned_in_memory_is_one_the_recognizer_can_hear(tmp_path):
    folder = tmp_path / "memory"
    memory = Memory.open(str(folder))
    memory.add(GraphName.LEXICON, word_triples(LearnedWord("Gaviscon", "NAME"), URIRef("urn:eli:word:gaviscon")))
    memory.close()

    parser, lexicon, jsgf = _language(str(folder))

    assert "gaviscon" in jsgf.lower()
    assert dict(parser.parse("Eli, give me some Gaviscon.").slots) == {"CMD": "hand_give", "NAME": "Gaviscon"}
    _, _, without = _language(None)
    assert "gaviscon" not in without.lower()
