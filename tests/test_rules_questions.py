"""rules/questions.lp from hand-made facts: graded size words, yes/no, lists, "which"."""

from __future__ import annotations

import pytest
from rdflib import URIRef

from eli_kg.reasoning import DecisionKind, Reasoner, RuleBook
from eli_kg.reasoning.facts import FactBase

# Six objects: two clearly big (o5, o6), one clearly small (o1), three in between.
TABLE = (
    "object(o1). object(o2). object(o3). object(o4). object(o5). object(o6).",
    "image_x(o1,100). image_x(o2,200). image_x(o3,300). image_x(o4,400). image_x(o5,500). image_x(o6,600).",
    "dominant(o1,red). dominant(o2,white). dominant(o3,white). dominant(o4,blue). dominant(o5,white). "
    "dominant(o6,green).",
    "pixels(o1,400). pixels(o2,900). pixels(o3,1000). pixels(o4,950). pixels(o5,3000). pixels(o6,2600).",
    "limit(grip_mm,68). limit(reach_mm,800).",
)
OBJECTS = {f"o{i}": URIRef(f"urn:o{i}") for i in range(1, 7)}


@pytest.fixture(scope="module")
def reasoner():
    return Reasoner(RuleBook())


def decide(reasoner, *atoms):
    return reasoner.decide(FactBase(TABLE + atoms, OBJECTS))


def test_counting_big_things_counts_every_clearly_big_one(reasoner):
    d = decide(reasoner, "needs(count).", "want(size,big).")
    assert (d.kind, d.count) == (DecisionKind.COUNT, 2)
    assert set(d.candidates) == {OBJECTS["o5"], OBJECTS["o6"]}


def test_one_big_object_is_the_biggest_as_in_the_paper(reasoner):
    d = decide(reasoner, "needs(unique).", "want(size,big).")
    assert (d.kind, d.target) == (DecisionKind.ACT, OBJECTS["o5"])


def test_graded_size_of_every_object(reasoner):
    d = decide(reasoner, "needs(plural).")
    assert d.sizes == {OBJECTS["o1"]: "small", OBJECTS["o2"]: "medium", OBJECTS["o3"]: "medium",
                       OBJECTS["o4"]: "medium", OBJECTS["o5"]: "big", OBJECTS["o6"]: "big"}


def test_a_graded_size_with_a_colour(reasoner):
    d = decide(reasoner, "needs(plural).", "want(size,big).", "want(color,white).")
    assert d.candidates == (OBJECTS["o5"],)


@pytest.mark.parametrize(("atoms", "kind", "count"), [
    (("want(color,white).",), DecisionKind.YES, None),
    (("want(color,violet).",), DecisionKind.NO, 0),
    (("want(color,white).", "want(number,3)."), DecisionKind.YES, None),
    (("want(color,white).", "want(number,2)."), DecisionKind.NO, 3),
    (("want(size,small).",), DecisionKind.YES, None),
])
def test_is_there(reasoner, atoms, kind, count):
    d = decide(reasoner, "needs(exist).", *atoms)
    assert d.kind is kind
    if count is not None:
        assert d.count == count


@pytest.mark.parametrize(("about", "check", "kind", "reason"), [
    ("o5", "big", DecisionKind.YES, None),
    ("o2", "big", DecisionKind.NO, "medium"),
    ("o1", "big", DecisionKind.NO, "small"),
    ("o6", "small", DecisionKind.NO, "big"),
    ("o6", "green", DecisionKind.YES, None),
    ("o6", "red", DecisionKind.NO, "color"),
])
def test_is_it(reasoner, about, check, kind, reason):
    d = decide(reasoner, "needs(check).", f"about({about}).", f"want(check,{check}).")
    assert (d.kind, d.reason) == (kind, reason)


def test_which_ranks_like_a_reference_to_one(reasoner):
    d = decide(reasoner, "needs(which).", "want(size,big).")
    assert (d.kind, d.candidates) == (DecisionKind.COUNT, (OBJECTS["o5"],))
    several = decide(reasoner, "needs(which).", "want(color,white).")
    assert several.count == 3
