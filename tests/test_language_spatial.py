"""Relations, grades and shape nouns parse to slots that keep each noun phrase apart
(LANDMARK-COLOR is the landmark's colour), and the grown grammar leaves every sentence of
the paper's figures with the frame it had."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eli_kg.interpret import NounPhrase, RequestKind, request_from_slots, with_nouns
from eli_kg.language import Grammar, LearnedWord, Lexicon, Parser
from test_language_paper_figures import COMMANDS

GRAMMAR = Grammar.load()
EMPTY = Parser(GRAMMAR, Lexicon())

SENTENCES = [
    ("Eli, grab the bottle next to the blue block.",
     {"CMD": "hand_grab", "SHAPE": "round", "RELATION": "next_to", "LANDMARK": "np", "LANDMARK-COLOR": "blue",
      "LANDMARK-SHAPE": "box"}),
    ("Eli, grab the can between the two white things.",
     {"CMD": "hand_grab", "SHAPE": "round", "RELATION": "between", "LANDMARK": "np", "LANDMARK-COLOR": "white"}),
    ("Eli, grab the block behind the cup next to the lettuce.",
     {"CMD": "hand_grab", "SHAPE": "box", "RELATION": "behind", "LANDMARK": "np", "LANDMARK-SHAPE": "round",
      "LANDMARK-RELATION": "next_to", "LANDMARK-LANDMARK": "np", "LANDMARK-LANDMARK-DICT": "lettuce"}),
    ("Eli, what is next to the Tylenol?",
     {"RELATED": "what_is", "RELATION": "next_to", "LANDMARK": "np", "LANDMARK-NAME": "Tylenol"}),
    ("Eli, what is left of the red block?",
     {"RELATED": "what_is", "RELATION": "left_of", "LANDMARK": "np", "LANDMARK-COLOR": "red", "LANDMARK-SHAPE": "box"}),
    ("Eli, is the blue block next to the cup?",
     {"VERIFY": "is", "COLOR": "blue", "SHAPE": "box", "RELATION": "next_to", "LANDMARK": "np",
      "LANDMARK-SHAPE": "round"}),
    ("Eli, is it taller than the green thing?",
     {"VERIFY": "is", "PRON": "it", "COMPARE": "taller", "LANDMARK": "np", "LANDMARK-COLOR": "green"}),
    ("Eli, which is bigger, the red one or the blue one?",
     {"COMPARE": "bigger", "LANDMARK": "np", "LANDMARK-COLOR": "red", "LANDMARK2": "np", "LANDMARK2-COLOR": "blue"}),
    ("Eli, grab the reddest thing.", {"CMD": "hand_grab", "MOST": "most_red"}),
    ("Eli, grab the tallest bottle.", {"CMD": "hand_grab", "HEIGHT": "tall", "SHAPE": "round"}),
    ("Eli, how many big things do you see?", {"QUERY": "how_many", "SIZE": "big"}),
    ("Eli, point at the one on the far left.", {"CMD": "hand_indicate", "POSITION": "far_left"}),
    ("Eli, grab the far right bottle.", {"CMD": "hand_grab", "POSITION": "far_right", "SHAPE": "round"}),
    ("Eli, point at the leftmost bottle.", {"CMD": "hand_indicate", "POSITION": "left", "SHAPE": "round"}),
    ("Eli, grab the bottle closest to me.", {"CMD": "hand_grab", "SHAPE": "round", "CLOSEST": "me"}),
    ("Eli, grab the white box.", {"CMD": "hand_grab", "COLOR": "white", "SHAPE": "box"}),
    ("Eli, grab the white bottle.", {"CMD": "hand_grab", "COLOR": "white", "SHAPE": "round"}),
    ("Eli, grab the green ball in front of the cup.",
     {"CMD": "hand_grab", "COLOR": "green", "SHAPE": "ball", "RELATION": "in_front_of", "LANDMARK": "np",
      "LANDMARK-SHAPE": "round"}),
]


@pytest.mark.parametrize(("text", "slots"), SENTENCES, ids=[s[0] for s in SENTENCES])
def test_a_relation_comparison_or_shape_gives_its_slots(text, slots):
    result = EMPTY.parse(text)
    assert result.ok, result.error
    assert result.meaning == slots


def test_a_shape_noun_is_meant_but_the_papers_frame_leaves_it_out():
    """Fig. 10: "grab the blue bottle" is {CMD=hand_grab, COLOR=blue}, as "a dark blue thing"
    is; what interpretation reads also says the bottle is round, so "the white box" and "the
    white bottle" pick different objects."""
    bottle = EMPTY.parse("Eli, please grab the blue bottle now.")
    thing = EMPTY.parse("Quickly pick up a dark blue thing, robot")
    assert dict(bottle.slots) == dict(thing.slots) == {"CMD": "hand_grab", "COLOR": "blue"}
    assert bottle.meaning == {"CMD": "hand_grab", "COLOR": "blue", "SHAPE": "round"}
    assert thing.meaning == {"CMD": "hand_grab", "COLOR": "blue"}


def test_a_nested_landmark_becomes_a_noun_phrase_inside_the_landmark():
    request = request_from_slots(EMPTY.parse("Eli, grab the block behind the cup next to the lettuce.").meaning)
    lettuce = NounPhrase(dictated="lettuce")
    cup = NounPhrase(shape="round", relation="next_to", landmarks=(lettuce,))
    assert request.kind is RequestKind.COMMAND
    assert request.noun_phrase == NounPhrase(shape="box", relation="behind", landmarks=(cup,))


def test_a_yes_no_question_asks_about_the_relation_not_with_it():
    request = request_from_slots(EMPTY.parse("Eli, is the blue block next to the cup?").meaning)
    assert request.kind is RequestKind.VERIFY and request.relation == "next_to"
    assert request.noun_phrase == NounPhrase(color="blue", shape="box", landmarks=(NounPhrase(shape="round"),))


def test_the_shape_noun_said_is_kept_beside_the_shape_meant():
    """"the block behind the cup": the meaning is a box behind something round; the words said
    are kept apart (ParseResult.nouns), so a question back says "cup", not "bottle"."""
    result = EMPTY.parse("Eli, grab the block behind the cup next to the lettuce.")
    assert result.nouns == {"SHAPE": "block", "LANDMARK-SHAPE": "cup"}
    request = with_nouns(request_from_slots(result.meaning), result.nouns)
    assert request.noun_phrase.noun == "block" and request.noun_phrase.landmarks[0].noun == "cup"
    assert request.noun_phrase.landmarks[0].shape == "round"
    assert EMPTY.parse("Eli, grab the blue thing.").nouns == {}


COLORS = ["red", "blue", "green", "white", "yellow"]
SHAPES = {"block": "box", "box": "box", "bottle": "round", "can": "round", "cup": "round", "ball": "ball",
          "thing": None, "object": None}
RELATIONS = {"next to": "next_to", "beside": "next_to", "left of": "left_of", "to the right of": "right_of",
             "in front of": "in_front_of", "behind": "behind"}


def noun(color: str | None, word: str) -> str:
    return " ".join(w for w in ("the", color, word) if w)


def frame(prefix: str, color: str | None, word: str) -> dict[str, str]:
    slots = {f"{prefix}COLOR": color, f"{prefix}SHAPE": SHAPES[word]}
    return {k: v for k, v in slots.items() if v}


@settings(max_examples=150, deadline=None)
@given(st.sampled_from([None, *COLORS]), st.sampled_from(sorted(SHAPES)), st.sampled_from(sorted(RELATIONS)),
       st.sampled_from([None, *COLORS]), st.sampled_from(sorted(SHAPES)))
def test_each_noun_phrase_of_a_relation_keeps_its_own_colour_and_shape(color, word, relation, color2, word2):
    text = f"Eli, grab {noun(color, word)} {relation} {noun(color2, word2)}."
    result = EMPTY.parse(text)
    assert result.ok, (text, result.error)
    expected = {"CMD": "hand_grab", **frame("", color, word), "RELATION": RELATIONS[relation], "LANDMARK": "np",
                **frame("LANDMARK-", color2, word2)}
    assert result.meaning == expected, text


NAME_WORDS = st.text(alphabet="bdfgklmnprstvz", min_size=3, max_size=8).map(lambda w: w.capitalize() + "ex")
FIGURES = [(text, before) for text, before, after in COMMANDS if before is not None and after is None]


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(FIGURES), st.lists(NAME_WORDS, max_size=40, unique=True),
       st.sampled_from(["lower", "upper", "same"]), st.sampled_from(["", "!", "?", "..."]))
def test_the_grown_grammar_parses_each_figure_sentence_to_the_papers_frame(figure, names, case, ending):
    """Whatever names were learned, however it is cased and punctuated, a figure's sentence
    keeps the frame the paper gives it."""
    text, slots = figure
    lexicon = Lexicon()
    for name in names:
        lexicon = lexicon.with_word(LearnedWord(name, "NAME"))
    said = {"lower": text.lower(), "upper": text.upper(), "same": text}[case].rstrip(".!?") + ending
    result = EMPTY.with_lexicon(lexicon).parse(said)
    assert result.ok, (said, result.error)
    # dictated words are carried as said, so only their case may differ
    assert {k: v.casefold() for k, v in result.slots.items()} == {k: v.casefold() for k, v in slots.items()}


@pytest.mark.parametrize(("text", "noun_phrase"), [
    ("the box", NounPhrase(shape="box")),
    ("the one on the left", NounPhrase(position="left")),
    ("the white bottle", NounPhrase(color="white", shape="round")),
    ("Eli, the one on the far right.", NounPhrase(position="far_right")),
])
def test_an_answer_that_says_which_is_a_noun_phrase(text, noun_phrase):
    """'Which white thing do you mean, the box or the bottle?' - 'the box'."""
    request = request_from_slots(EMPTY.parse(text, expecting_answer=True).meaning)
    assert request.kind is RequestKind.ANSWER and request.noun_phrase == noun_phrase


@pytest.mark.parametrize("text", ["this one", "that", "yes", "No, the other one."])
def test_the_papers_answers_keep_their_slots(text):
    """An article starts the new answers, so "this one" still answers "Do you mean this one?"."""
    assert "ANSWER" in EMPTY.parse(text, expecting_answer=True).slots
