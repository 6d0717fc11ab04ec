"""Every utterance of the paper's figures parses to the slots the dialog manager expects."""

from __future__ import annotations

import pytest

from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser
from eli_kg.paths import TRANSCRIPTS_DIR

GRAMMAR = Grammar.load()
EMPTY = Parser(GRAMMAR, Lexicon())
TAUGHT = EMPTY.with_lexicon(
    Lexicon()
    .with_word(LearnedWord("aspirin", "NAME"))
    .with_word(LearnedWord("Advil", "NAME"))
    .with_word(LearnedWord("offering", "NAME"))
    .with_word(LearnedWord("poke", "ACT-1"))
    .with_word(LearnedWord("wave", "ACT-0"))
)

# (utterance, slots with nothing learned yet, slots once aspirin/Advil/offering/poke/wave are known)
COMMANDS = [
    # Fig. 10
    ("Eli, please grab the blue bottle now.", {"CMD": "hand_grab", "COLOR": "blue"}, None),
    ("Quickly pick up a dark blue thing, robot", {"CMD": "hand_grab", "COLOR": "blue"}, None),
    # Fig. 14
    ("Eli, grab it.", {"CMD": "hand_grab", "PRON": "it"}, None),
    ("Eli, what color is the object on the left?", {"QUERY": "what_color", "POSITION": "left"}, None),
    ("Eli, grab that object.", {"CMD": "hand_grab", "POINT": "that"}, None),
    ("Eli, grab the white thing.", {"CMD": "hand_grab", "COLOR": "white"}, None),
    ("Eli, grab the green thing.", {"CMD": "hand_grab", "COLOR": "green"}, None),
    # Fig. 16
    ("Eli, what is the object on the left?", {"QUERY": "what_is", "POSITION": "left"}, None),
    ("Eli, that is aspirin.", {"POINT": "that", "FACT": "is", "DICT": "aspirin"},
     {"POINT": "that", "FACT": "is", "NAME": "aspirin"}),
    ("Eli, this object is Advil.", {"POINT": "this", "FACT": "is", "DICT": "Advil"},
     {"POINT": "this", "FACT": "is", "NAME": "Advil"}),
    ("Eli, how many Advil do you see?", {"QUERY": "how_many", "DICT": "Advil"}, {"QUERY": "how_many", "NAME": "Advil"}),
    ("Eli, give me the Tylenol.", {"CMD": "hand_give", "NAME": "Tylenol"}, None),
    ("Eli, where is the aspirin?", {"QUERY": "where", "DICT": "aspirin"}, {"QUERY": "where", "NAME": "aspirin"}),
    ("Eli, what is this object?", {"QUERY": "what_is", "POINT": "this"}, None),
    ("This object is aspirin, Eli", {"POINT": "this", "FACT": "is", "DICT": "aspirin"},
     {"POINT": "this", "FACT": "is", "NAME": "aspirin"}),
    # Fig. 19
    ("Eli, this object is aspirin.", {"POINT": "this", "FACT": "is", "DICT": "aspirin"},
     {"POINT": "this", "FACT": "is", "NAME": "aspirin"}),
    ("Eli, the object on the right is called Tums.", {"POSITION": "right", "FACT": "is_called", "DICT": "Tums"}, None),
    ("Eli, the object on the right is named Tums.", {"POSITION": "right", "FACT": "is_named", "DICT": "Tums"}, None),
    ("Eli, give me some aspirin.", {"CMD": "hand_give", "DICT": "aspirin"}, {"CMD": "hand_give", "NAME": "aspirin"}),
    ("Eli, give me some Tylenol instead.", {"CMD": "hand_give", "NAME": "Tylenol"}, None),
    ("Eli, give me some Rolaids.", {"CMD": "hand_give", "DICT": "Rolaids"}, None),
    ("Eli, just give me some Tylenol.", {"CMD": "hand_give", "NAME": "Tylenol"}, None),
    # Fig. 20
    ("Eli, poke the thing in the middle.", {"VERB": "poke", "POSITION": "middle"},
     {"ACT-1": "poke", "POSITION": "middle"}),
    ("Eli, point at it.", {"CMD": "hand_indicate", "PRON": "it"}, None),
    ("Eli, extend your hand.", {"CMD": "hand_extend"}, None),
    ("Eli, retract your hand.", {"CMD": "hand_retract"}, None),
    ("Eli, that is how you poke something.", {"FINISH": "that_is_how_you", "VERB": "poke", "ARG": "something"},
     {"FINISH": "that_is_how_you", "ACT-1": "poke", "ARG": "something"}),
    ("Eli, that's how you poke something.", {"FINISH": "that_is_how_you", "VERB": "poke", "ARG": "something"},
     {"FINISH": "that_is_how_you", "ACT-1": "poke", "ARG": "something"}),
    ("Eli, poke the red object.", {"VERB": "poke", "COLOR": "red"}, {"ACT-1": "poke", "COLOR": "red"}),
    ("Eli, poke the object on the left.", {"VERB": "poke", "POSITION": "left"}, {"ACT-1": "poke", "POSITION": "left"}),
    ("Eli, poke the Tylenol.", {"VERB": "poke", "NAME": "Tylenol"}, {"ACT-1": "poke", "NAME": "Tylenol"}),
    # Fig. 11 and section 2.4
    ("Eli, let me show you how to do something", {"NEW-ACT": "teach"}, None),
    ("Eli, let me show you how to nudge something.", {"NEW-ACT": "teach", "VERB": "nudge", "ARG": "something"}, None),
    ("That is how you nudge something, Eli", {"FINISH": "that_is_how_you", "VERB": "nudge", "ARG": "something"}, None),
    ("Eli, let me show you how to wave.", {"NEW-ACT": "teach", "VERB": "wave"}, {"NEW-ACT": "teach", "ACT-0": "wave"}),
    ("Eli, that's how you wave.", {"FINISH": "that_is_how_you", "VERB": "wave"},
     {"FINISH": "that_is_how_you", "ACT-0": "wave"}),
    ("Eli, wave.", {"VERB": "wave"}, {"ACT-0": "wave"}),
    # the rest of the contract
    ("Eli, stop.", {"CMD": "stop"}, None),
    ("Eli, go home.", {"CMD": "hand_home"}, None),
    ("Eli, grab the big white object.", {"CMD": "hand_grab", "SIZE": "big", "COLOR": "white"}, None),
    ("Eli, grab the red one.", {"CMD": "hand_grab", "COLOR": "red"}, None),
    ("Eli, grab this.", {"CMD": "hand_grab", "POINT": "this"}, None),
    ("Eli, what color is it?", {"QUERY": "what_color", "PRON": "it"}, None),
    ("Eli, how many red things do you see?", {"QUERY": "how_many", "COLOR": "red"}, None),
    ("Eli, offering means aspirin.", None, {"CORRECT": "means", "NAME": "offering", "DICT": "aspirin"}),
    ("Eli, I meant aspirin, not offering.", None, {"CORRECT": "means", "DICT": "aspirin", "NAME": "offering"}),
    ("Eli, grab the other one.", {"CMD": "hand_grab", "REF": "other"}, None),
    ("Robot, grab the small thing on the right.", {"CMD": "hand_grab", "SIZE": "small", "POSITION": "right"}, None),
]


@pytest.mark.parametrize(("text", "before", "after"), COMMANDS, ids=[c[0] for c in COMMANDS])
def test_each_figure_utterance_gives_the_slots_it_implies(text, before, after):
    if before is not None:
        result = EMPTY.parse(text)
        assert result.ok, result.error
        assert dict(result.slots) == before
    learned = TAUGHT.parse(text)
    assert learned.ok, learned.error
    assert dict(learned.slots) == (after if after is not None else before)


ANSWERS = [
    ("No, the other one.", {"ANSWER": "no", "REF": "other"}),
    ("Yes.", {"ANSWER": "yes"}),
    ("Yes please.", {"ANSWER": "yes"}),
    ("No.", {"ANSWER": "no"}),
    ("This one.", {"ANSWER": "this_one"}),
    ("The other one.", {"REF": "other"}),
    ("Yes, Eli.", {"ANSWER": "yes"}),
]


@pytest.mark.parametrize(("text", "slots"), ANSWERS, ids=[a[0] for a in ANSWERS])
def test_an_answer_to_a_pending_question_needs_no_attention_word(text, slots):
    result = EMPTY.parse(text, expecting_answer=True)
    assert result.ok, result.error
    assert dict(result.slots) == slots


def test_a_known_name_is_carried_in_its_canonical_spelling():
    assert dict(TAUGHT.parse("Eli, give me the ADVIL").slots) == {"CMD": "hand_give", "NAME": "Advil"}
    assert dict(EMPTY.parse("eli give me the tylenol").slots) == {"CMD": "hand_give", "NAME": "Tylenol"}


def test_a_misheard_form_stands_for_the_corrected_name():
    corrected = EMPTY.with_lexicon(Lexicon().with_word(LearnedWord("aspirin", "NAME", hidden=("offering",))))
    assert dict(corrected.parse("Pick up the offering, Eli").slots) == {"CMD": "hand_grab", "NAME": "aspirin"}


def transcript_lines() -> list[tuple[str, str]]:
    """(file, utterance) for every utterance line of the shipped figure transcripts."""
    lines = []
    for path in sorted(TRANSCRIPTS_DIR.glob("*.txt")):
        for raw in path.read_text(encoding="utf-8").splitlines():
            text = raw.strip()
            if text and not text.startswith(("#", "@")):
                lines.append((path.name, text))
    return lines


LINES = transcript_lines()


@pytest.mark.parametrize(("name", "text"), LINES, ids=[f"{n}:{t}" for n, t in LINES])
def test_every_utterance_of_the_shipped_transcripts_parses(name, text):
    result = TAUGHT.with_lexicon(TAUGHT.lexicon.with_word(LearnedWord("Tums", "NAME"))).parse(text, expecting_answer=True)
    assert result.ok, f"{name}: {text!r}: {result.error}"
    assert result.slots


def test_the_transcripts_of_all_four_figures_are_checked():
    assert {"fig14.txt", "fig16.txt", "fig19.txt", "fig20.txt"} <= {name for name, _text in LINES}
