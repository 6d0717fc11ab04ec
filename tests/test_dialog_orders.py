"""Standing orders by talk (issue 22 item 3): told when something is seen, reminded at a time of
day, the orders listed and cancelled; every order survives a restart (a new session on the same
memory folder), and the rules (rules/standing_orders.lp) decide which order is due."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import pytest
from hypothesis import given, strategies as st
from rdflib import Graph, URIRef
from rdflib.namespace import OWL, RDF

from eli_kg.clock import FixedClock
from eli_kg.dialog.handlers.orders import from_robot, next_time_of
from eli_kg.memory import GraphName, Memory
from eli_kg.orders import store
from eli_kg.orders.source import load_program
from eli_kg.orders.terms import ORDER
from eli_kg.clingo_runner import solve
from eli_kg.paths import ONTOLOGY_DIR

from scripted import run_in_folder, said


@pytest.fixture
def folder_and_clock(tmp_path):
    return tmp_path, FixedClock(start=datetime(2026, 1, 5, 7, 0).astimezone().astimezone(timezone.utc))


def test_told_when_the_tylenol_comes_back_after_a_restart(folder_and_clock):
    folder, clock = folder_and_clock
    first = run_in_folder(folder, clock, "fig19", "Eli, the object in the middle is called Tylenol.\n@remove tylenol\n"
                 "Eli, if you see the Tylenol, tell me.\n@clock +1m\n")
    assert first[-1].say == "Okay, I'll tell you when I see the Tylenol." and first[-1].decision == "order:set"
    # restart on the table with the Tylenol on it: said of its own accord, once
    again = run_in_folder(folder, clock, "fig19", "@clock +1m\n@clock +1m\nEli, what are you waiting for?\n")
    assert said(again) == [(None, "I see the Tylenol."), ("Eli, what are you waiting for?", "I'm not waiting for anything.")]
    assert again[0].decision == "order:due"


def test_told_when_a_red_block_is_put_on_the_table(folder_and_clock):
    folder, clock = folder_and_clock
    records = run_in_folder(folder, clock, "fig14", "Eli, when you see the red block, tell me.\n@clock +1m\n@scene fig20\n"
                   "@clock +1m\n")
    assert said(records) == [("Eli, when you see the red block, tell me.", "Okay, I'll tell you when I see the red box."),
                              (None, "I see the red box.")]


def test_a_reminder_at_nine_is_said_once_and_survives_a_restart(folder_and_clock):
    folder, clock = folder_and_clock
    set_it = run_in_folder(folder, clock, "fig14", "Eli, when the clock says nine, remind me to take my pills.\n@clock 08:30\n")
    assert said(set_it) == [("Eli, when the clock says nine, remind me to take my pills.",
                              "Okay, when the clock says nine, I'll remind you to take your pills.")]
    later = run_in_folder(folder, clock, "fig14", "@clock 09:00\n@clock +1m\n@clock 09:00\n")
    assert said(later) == [(None, "It's nine o'clock. Time to take your pills.")]


def test_what_it_waits_for_and_forgetting_the_last_order_then_all(folder_and_clock):
    folder, clock = folder_and_clock
    run_in_folder(folder, clock, "fig14", "Eli, if you see the Tylenol, tell me.\nEli, when you see the red block, tell me.\n"
         "Eli, when the clock says nine, remind me to take my pills.\n")
    replies = [r.say for r in run_in_folder(folder, clock, "fig14", "Eli, what are you waiting for?\nEli, forget that order.\n"
                                "Eli, what are you waiting for?\n")]
    assert replies == ["I'm waiting to see the Tylenol, to see the red box and to remind you at nine o'clock to take "
                    "your pills.",
                    "Okay, I won't wait to remind you at nine o'clock to take your pills any more.",
                    "I'm waiting to see the Tylenol and to see the red box."]
    replies = [r.say for r in run_in_folder(folder, clock, "fig20", "Eli, stop waiting.\n@clock 09:00\n@clock +1m\n"
                                "Eli, what are you waiting for?\nEli, forget that order.\n")]
    assert replies == ["Okay, I've stopped waiting.", "I'm not waiting for anything.", "I'm not waiting for anything."]


def test_an_order_is_rdf_with_who_set_it_when_and_until_when(folder_and_clock):
    folder, clock = folder_and_clock
    run_in_folder(folder, clock, "fig14", "Eli, when the clock says nine, remind me to take my pills.\n")
    with Memory.open(str(folder / "memory")) as memory:
        [order] = store.active(memory)
        graph = memory.graph(GraphName.MOTIVATION)
        assert (order.condition, order.action, order.task, order.hour) == ("clock", "remind", "take your pills", "nine")
        assert order.due is not None and order.due.hour == 9 and order.due > order.set_at
        assert str(graph.value(order.iri, ORDER.activeUntil)) == "done" and order.utterance is not None
        assert str(graph.value(order.iri, ORDER.orderedBy)).endswith("/patient")


def _due(facts: str) -> list[int]:
    return sorted(s.arguments[0].number for s in solve([load_program()], facts).shown if s.name == "due")


def test_the_rules_want_every_attribute_the_order_names():
    table = 'object(1). has(1,color,"red"). has(1,shape,"box"). object(2). has(2,name,"tylenol").'
    orders = 'sees_order(7). want(7,color,"red"). want(7,shape,"round"). sees_order(8). want(8,name,"tylenol").' \
             'sees_order(9). want(9,color,"red"). want(9,shape,"box").'
    clock = 'now(100). clock_order(3,100). clock_order(4,101).'
    assert _due(table + orders + clock) == [3, 8, 9]


def test_the_ontology_file_and_the_closed_namespace_agree():
    graph = Graph().parse(ONTOLOGY_DIR / "standing_orders.ttl", format="turtle")
    defined = {str(s) for s in graph.subjects(RDF.type, None) if isinstance(s, URIRef) and s != URIRef(str(OWL))}
    assert defined == {str(getattr(ORDER, name)) for name in ORDER.__annotations__}
    assert all(graph.value(URIRef(term), URIRef("http://www.w3.org/2000/01/rdf-schema#comment")) for term in defined)


@given(st.integers(1, 12), st.datetimes(min_value=datetime(2026, 1, 1), max_value=datetime(2027, 1, 1)))
def test_the_next_time_the_clock_says_an_hour(hour, after):
    at = next_time_of(hour, after)
    assert at > after and at - after <= timedelta(hours=12) and at.hour % 12 == hour % 12 and at.minute == 0


def test_the_persons_words_are_said_back_from_the_robots_side():
    assert from_robot("take my pills") == "take your pills" and from_robot("call Anna") == "call Anna"


def test_a_reminder_holds_after_stop_offering_things(folder_and_clock):
    folder, clock = folder_and_clock
    records = run_in_folder(folder, clock, "fig14", "Eli, stop offering things.\n"
                   "Eli, when the clock says nine, remind me to take my pills.\n@clock 09:00\n")
    assert records[-1].utterance is None and records[-1].say == "It's nine o'clock. Time to take your pills."
