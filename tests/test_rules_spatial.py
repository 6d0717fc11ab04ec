"""rules/relations.lp and rules/measures.lp on hand-made facts: relations in the person's
frame, landmarks resolved first, graded and ranked sizes, shapes; thresholds from
data/spatial.toml."""

from __future__ import annotations

from pathlib import Path

import pytest
from rdflib import URIRef

from eli_kg.reasoning import DecisionKind, Reasoner, RuleBook
from eli_kg.reasoning.facts import FactBase, Ground, rule_constants
from eli_kg.reasoning.spatial import SpatialConfigError, read_spatial

# A row of five along the table, left to right (x mm), all at y = 0 but o5 behind o3:
# o1 blue box, o2 white cylinder tall, o3 yellow cylinder short and wide (a ball's shape, half its box),
# o4 white box big, o5 red box small behind o3.
SCENE = """
object(o1). object(o2). object(o3). object(o4). object(o5).
image_x(o1,100). image_x(o2,200). image_x(o3,300). image_x(o4,400). image_x(o5,310).
dominant(o1,blue). dominant(o2,white). dominant(o3,yellow). dominant(o4,white). dominant(o5,red).
share(o1,blue,100). share(o2,white,100). share(o3,yellow,90). share(o3,red,10). share(o4,white,70). share(o4,red,30).
share(o5,red,100).
pixels(o1,900). pixels(o2,800). pixels(o3,1500). pixels(o4,3000). pixels(o5,400).
at_mm(o1,-200,0). at_mm(o2,-100,0). at_mm(o3,0,0). at_mm(o4,110,0). at_mm(o5,0,150).
solid(o1,box). solid(o2,cylinder). solid(o3,cylinder). solid(o4,box). solid(o5,box).
footprint_mm(o1,45,45). footprint_mm(o2,40,40). footprint_mm(o3,80,80). footprint_mm(o4,80,70). footprint_mm(o5,40,40).
height_mm(o1,45). height_mm(o2,140). height_mm(o3,80). height_mm(o4,90). height_mm(o5,40).
robot_at(0,600). limit(grip_mm,80). limit(reach_mm,900).
""".strip().split("\n")
OBJECTS = {f"o{i}": URIRef(f"urn:o{i}") for i in range(1, 6)}


@pytest.fixture(scope="module")
def reasoner():
    return Reasoner(RuleBook())


def decide(reasoner, *wants, needs="unique", grounds=(), constants=None):
    facts = FactBase(tuple(SCENE) + (f"needs({needs}).",) + wants, OBJECTS, tuple(SCENE), tuple(grounds))
    if constants is not None:
        reasoner = Reasoner(reasoner.rules, {**rule_constants(), **constants})
    return reasoner.decide(facts)


def target(decision) -> str | None:
    return str(decision.target).removeprefix("urn:") if decision.target is not None else None


def test_next_to_is_what_stands_close_to_the_landmark(reasoner):
    blue = Ground(("want(color,blue).",))
    assert target(decide(reasoner, "want(relation,next_to).", grounds=[blue])) == "o2"


def test_left_of_and_behind_are_in_the_persons_frame(reasoner):
    yellow = Ground(("want(color,yellow).",))
    left = decide(reasoner, "want(relation,left_of).", needs="count", grounds=[yellow])
    assert sorted(str(o) for o in left.candidates) == ["urn:o1", "urn:o2"]
    assert target(decide(reasoner, "want(relation,behind).", grounds=[yellow])) == "o5"
    assert decide(reasoner, "want(relation,in_front_of).", grounds=[yellow]).kind is DecisionKind.NONE


def test_between_two_white_things_is_the_one_on_the_line_from_one_to_the_other(reasoner):
    white = Ground(("want(color,white).",))
    assert target(decide(reasoner, "want(relation,between).", grounds=[white])) == "o3"
    assert decide(reasoner, "want(relation,between).", grounds=[white]).grounds == ((OBJECTS["o2"], OBJECTS["o4"]),)


def test_a_nested_landmark_is_resolved_before_its_landmark(reasoner):
    # "the box behind the ball next to the white box": the ball (o3) is next to o4, o5 is behind it
    ball_by_box = Ground(("want(shape,ball).", "want(relation,next_to)."), (Ground(("want(shape,box).", "want(color,white).")),))
    assert target(decide(reasoner, "want(shape,box).", "want(relation,behind).", grounds=[ball_by_box])) == "o5"


def test_shape_nouns_come_from_footprint_and_height(reasoner):
    assert target(decide(reasoner, "want(color,white).", "want(shape,box).")) == "o4"
    assert target(decide(reasoner, "want(color,white).", "want(shape,round).")) == "o2"
    assert target(decide(reasoner, "want(shape,ball).")) == "o3"


def test_big_is_a_ranking_in_a_reference_and_a_grade_when_counting(reasoner):
    assert target(decide(reasoner, "want(size,big).", "want(color,white).")) == "o4"  # the paper's ranking
    counted = decide(reasoner, "want(size,big).", needs="count")
    assert counted.kind is DecisionKind.COUNT and sorted(map(str, counted.candidates)) == ["urn:o3", "urn:o4"]
    assert decide(reasoner, "want(size,small).", needs="count").count == 2  # o1 and o5


def test_superlatives_of_height_colour_and_nearness(reasoner):
    assert target(decide(reasoner, "want(height,tall).")) == "o2"
    assert target(decide(reasoner, "want(most,red).")) == "o5"
    assert target(decide(reasoner, "want(closest,you).")) == "o5"  # the arm is behind the table
    assert target(decide(reasoner, "want(closest,me).", "want(shape,box).", "want(color,white).")) == "o4"


def test_a_yes_no_relation_says_where_the_subject_is_instead(reasoner):
    facts = FactBase(tuple(SCENE), OBJECTS, tuple(SCENE), (Ground(("want(color,yellow).",)),))
    assert reasoner.verdict(facts, ("subject(o5).", "asked(behind).")).yes
    no = reasoner.verdict(facts, ("subject(o1).", "asked(right_of)."))
    assert (no.yes, no.reason) == (False, "left_of")


def test_comparisons_and_about_the_same(reasoner):
    facts = FactBase(tuple(SCENE), OBJECTS, tuple(SCENE), (Ground(("want(color,yellow).",)), Ground(("want(color,blue).",))))
    assert reasoner.verdict(facts, ("subject(o2).", "asked_compare(taller).")).yes
    shorter = reasoner.verdict(facts, ("subject(o5).", "asked_compare(taller)."))
    assert (shorter.yes, shorter.reason, shorter.dimension) == (False, "opposite", "height")
    assert reasoner.verdict(facts, ("asked_compare(bigger).",)).which == OBJECTS["o3"]


def test_the_thresholds_come_from_the_config(reasoner):
    blue = Ground(("want(color,blue).",))
    # o2's footprint is 55 mm from o1's: next to with 90 mm, not with 40 mm
    assert decide(reasoner, "want(relation,next_to).", grounds=[blue], constants={"near_gap_mm": 40}).kind \
        is DecisionKind.NONE


def test_a_bad_spatial_config_names_the_file_and_the_key(tmp_path: Path):
    path = tmp_path / "spatial.toml"
    path.write_text("[relations]\nnear_gap_mm = -3\n")
    with pytest.raises(SpatialConfigError) as err:
        read_spatial(path)
    assert str(path) in str(err.value) and "near_gap_mm" in str(err.value)


def test_far_left_is_the_extreme_one_in_the_persons_frame_not_the_image_column(reasoner):
    """The paper's "left" is the leftmost base point in the image; "far left" the smallest table
    x (the person's frame). Here perspective puts o2's base point left of o1's in the image
    while o1 lies further left on the table."""
    scene = [line for line in SCENE if not line.startswith("image_x")] + \
        ["image_x(o1,150). image_x(o2,140). image_x(o3,300). image_x(o4,400). image_x(o5,310)."]
    facts = FactBase(tuple(scene) + ("needs(unique).", "want(position,far_left)."), OBJECTS, tuple(scene))
    assert target(reasoner.decide(facts)) == "o1"
    paper = FactBase(tuple(scene) + ("needs(unique).", "want(position,left)."), OBJECTS, tuple(scene))
    assert target(reasoner.decide(paper)) == "o2"
    white = FactBase(tuple(scene) + ("needs(unique).", "want(position,far_right).", "want(color,white)."),
                     OBJECTS, tuple(scene))
    assert target(reasoner.decide(white)) == "o4"
