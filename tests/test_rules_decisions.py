"""The dialog rules in rules/: every kind of decision, from hand-made facts."""

from pathlib import Path

import pytest
from rdflib import URIRef

from eli_kg.reasoning import DecisionKind, Reasoner, RuleBook, RulesError
from eli_kg.reasoning.facts import FactBase
from eli_kg.reasoning.rulebook import DIALOG_RULES

# The Fig. 14 table: a blue block on the left, two white objects, a big green lettuce.
TABLE = """
object(o1). object(o2). object(o3). object(o4).
image_x(o1,100). image_x(o2,300). image_x(o3,400). image_x(o4,550).
dominant(o1,blue). dominant(o2,white). dominant(o3,white). dominant(o4,green).
share(o1,blue,90). share(o2,white,95). share(o3,white,80). share(o3,red,15). share(o4,green,99).
pixels(o1,900). pixels(o2,800). pixels(o3,700). pixels(o4,5000).
width_mm(o1,50). width_mm(o2,50). width_mm(o3,50). width_mm(o4,160).
distance_mm(o1,500). distance_mm(o2,500). distance_mm(o3,500). distance_mm(o4,500).
limit(grip_mm,68). limit(reach_mm,800).
""".strip().split("\n")
GRAB = ["needs(unique).", "needs(grasp).", "needs(reach)."]


@pytest.fixture(scope="module")
def reasoner():
    return Reasoner(RuleBook())


def decide(reasoner, *atoms, table=TABLE):
    objects = {f"o{i}": URIRef(f"urn:o{i}") for i in range(1, 5)}
    return reasoner.decide(FactBase(tuple(table) + tuple(GRAB) + atoms, objects))


def test_it_with_several_objects_and_nothing_mentioned_is_confusing(reasoner):
    d = decide(reasoner, "want(pronoun).")
    assert (d.kind, d.count) == (DecisionKind.CONFUSED, 4)


def test_it_with_one_object_on_the_table_is_that_object(reasoner):
    d = decide(reasoner, "want(pronoun).", table=["object(o1).", "image_x(o1,10).", "pixels(o1,9).",
                                                  "dominant(o1,blue).", "width_mm(o1,50)."])
    assert (d.kind, d.target) == (DecisionKind.ACT, URIRef("urn:o1"))


def test_it_is_the_most_recently_mentioned_object(reasoner):
    d = decide(reasoner, "want(pronoun).", "focus(o2,3).", "focus(o1,7).")
    assert (d.kind, d.target) == (DecisionKind.ACT, URIRef("urn:o1"))


def test_the_object_on_the_left_is_the_leftmost(reasoner):
    d = decide(reasoner, "want(position,left).")
    assert d.target == URIRef("urn:o1")


def test_the_middle_is_closest_to_the_average_of_leftmost_and_rightmost(reasoner):
    # leftmost 100, rightmost 550: the average 325 is nearest o2 at 300
    assert decide(reasoner, "want(position,middle).").target == URIRef("urn:o2")


def test_position_is_relative_to_the_colour_asked_for(reasoner):
    # the white things are o2 (x=300) and o3 (x=400): the right white one is o3
    d = decide(reasoner, "want(color,white).", "want(position,right).")
    assert d.target == URIRef("urn:o3")


def test_two_white_things_give_a_suggestion_of_one(reasoner):
    d = decide(reasoner, "want(color,white).")
    assert d.kind is DecisionKind.SUGGEST
    assert set(d.candidates) == {URIRef("urn:o2"), URIRef("urn:o3")}


def test_the_other_one_after_a_suggestion_is_the_remaining_candidate(reasoner):
    d = decide(reasoner, "want(other).", "suggested(o2).", "asked_about(o2).", "asked_about(o3).")
    assert (d.kind, d.target) == (DecisionKind.ACT, URIRef("urn:o3"))


def test_the_pointed_object_is_this_object(reasoner):
    d = decide(reasoner, "want(pointing).", "pointed(o3).")
    assert d.target == URIRef("urn:o3")


def test_big_white_object_is_the_biggest_white_one(reasoner):
    d = decide(reasoner, "want(color,white).", "want(size,big).")
    assert d.target == URIRef("urn:o2")


def test_a_minor_colour_selects_when_nothing_is_dominant_in_it(reasoner):
    # nothing is mostly red, but o3 is white with a little red
    assert decide(reasoner, "want(color,red).").target == URIRef("urn:o3")


def test_the_lettuce_is_too_big_to_grasp(reasoner):
    d = decide(reasoner, "want(color,green).")
    assert (d.kind, d.reason) == (DecisionKind.REFUSE, "too_big")


def test_pointing_at_the_lettuce_is_fine(reasoner):
    objects = {f"o{i}": URIRef(f"urn:o{i}") for i in range(1, 5)}
    d = reasoner.decide(FactBase(tuple(TABLE) + ("needs(unique).", "needs(reach).", "want(color,green)."), objects))
    assert d.kind is DecisionKind.ACT


def test_out_of_reach_is_refused(reasoner):
    d = decide(reasoner, "want(color,blue).", "distance_mm(o1,900).")
    assert (d.kind, d.reason) == (DecisionKind.REFUSE, "out_of_reach")


def test_no_such_thing_is_none(reasoner):
    assert decide(reasoner, "want(color,violet).").kind is DecisionKind.NONE


def test_names_select_by_visual_model(reasoner):
    d = decide(reasoner, 'want(name,"advil").', 'looks_like(o2,"advil").', 'looks_like(o3,"advil").')
    assert d.kind is DecisionKind.SUGGEST


def test_counting(reasoner):
    objects = {f"o{i}": URIRef(f"urn:o{i}") for i in range(1, 5)}
    d = reasoner.decide(FactBase(tuple(TABLE) + ("needs(count).", "want(color,white)."), objects))
    assert (d.kind, d.count) == (DecisionKind.COUNT, 2)


def test_an_answer_to_which_picks_among_the_ones_asked_about(reasoner):
    d = decide(reasoner, "want(within_question).", "asked_about(o2).", "asked_about(o3).", "want(position,left).")
    assert d.target == URIRef("urn:o2")


def test_a_broken_rules_file_is_reported_with_file_and_line_and_the_old_rules_stay(tmp_path: Path):
    for name in DIALOG_RULES:
        (tmp_path / name).write_text((Path("rules") / name).read_text())
    book = RuleBook(tmp_path)
    good = book.program
    (tmp_path / "decide.lp").write_text("decision(act,O) :- candidate(O)\n\nthis is not clingo.\n")
    errors = book.reload()
    assert len(errors) == 1
    assert errors[0].path == tmp_path / "decide.lp" and errors[0].line == 3
    assert "decide.lp:3" in str(errors[0])
    assert book.program == good


def test_a_broken_rules_file_at_start_is_refused(tmp_path: Path):
    (tmp_path / "reference.lp").write_text("object(.\n")
    (tmp_path / "decide.lp").write_text("")
    with pytest.raises(RulesError) as err:
        RuleBook(tmp_path)
    assert err.value.line == 1
