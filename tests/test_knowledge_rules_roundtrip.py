"""Any taught rule round-trips: words -> parse -> RDF -> read back -> clingo text -> the same
decisions as the words mean (a Python reading of the condition over a random table)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st
from rdflib import URIRef

from eli_kg.clingo_runner import solve
from eli_kg.interpret import request_from_slots
from eli_kg.language import Grammar, Parser
from eli_kg.memory import Memory
from eli_kg.reasoning.facts import rule_constants
from eli_kg.reasoning.rulebook import RuleBook
from eli_kg.taught.compile import compile_rules, doing_atoms, load_cover
from eli_kg.taught.rule import rule_from_request
from eli_kg.taught.store import RuleStore

PARSER = Parser(Grammar.load())
RULES = RuleBook().texts
COLOURS = ("red", "blue", "white", "yellow")
NAMES = ("aspirin", "tums", None)
SHAPES = {"box": "boxes", "round": "bottles", None: "things"}
COMMANDS = {"hand_give": "give me", "hand_grab": "grab", "hand_indicate": "point at"}
POSITIONS = (None, "left", "right")


@st.composite
def rules(draw):
    command = draw(st.sampled_from(sorted(COMMANDS)))
    name = draw(st.sampled_from(NAMES))
    colour = None if name else draw(st.sampled_from((None, *COLOURS)))
    shape = None if name else draw(st.sampled_from(sorted(SHAPES, key=str)))
    position = None if name else draw(st.sampled_from(POSITIONS))
    forbid = draw(st.booleans())
    words = " ".join(w for w in ("the", colour, SHAPES[shape] if not name else name,
                                 f"on the {position}" if position else None) if w)
    verb = COMMANDS[command]
    return (f"Eli, never {verb} {words}." if forbid else f"Eli, don't {verb} {words}."), \
        dict(color=colour, name=name, shape=shape, position=position, command=command)


@st.composite
def tables(draw):
    n = draw(st.integers(min_value=1, max_value=5))
    return [dict(colour=draw(st.sampled_from(COLOURS)), name=draw(st.sampled_from(NAMES)),
                 shape=draw(st.sampled_from(("box", "round"))), x=draw(st.integers(0, 600))) for _ in range(n)]


def python_reading(spec: dict, table: list[dict]) -> set[str]:
    """Which objects the words forbid, read in Python (thirds of the table's span for left/right)."""
    xs = [o["x"] for o in table]
    low, high = min(xs), max(xs)
    forbidden = set()
    for i, o in enumerate(table, start=1):
        where = {"left": 3 * o["x"] < 2 * low + high, "right": 3 * o["x"] > low + 2 * high}
        fits = all([spec["color"] in (None, o["colour"]), spec["name"] in (None, o["name"]),
                    spec["shape"] in (None, o["shape"]), spec["position"] is None or where[spec["position"]]])
        if fits:
            forbidden.add(f"o{i}")
    return forbidden


def table_atoms(table: list[dict]) -> list[str]:
    atoms = []
    for i, o in enumerate(table, start=1):
        atoms += [f"object(o{i}).", f"dominant(o{i},{o['colour']}).", f"image_x(o{i},{o['x']}).",
                  f"solid(o{i},{'box' if o['shape'] == 'box' else 'cylinder'}).", f"height_mm(o{i},150).",
                  f"footprint_mm(o{i},50,50)."]
        if o["name"]:
            atoms.append(f'looks_like(o{i},"{o["name"]}").')
    return atoms


@settings(max_examples=40, deadline=None)
@given(rules(), tables())
def test_any_taught_rule_round_trips_to_the_same_decisions(said, table):
    sentence, spec = said
    parsed = PARSER.parse(sentence)
    assert parsed.ok, parsed.error
    rule = rule_from_request(request_from_slots(parsed.meaning), sentence)
    with Memory.open("memory:") as memory:
        store = RuleStore(memory)
        stored = store.add(rule, URIRef("https://w3id.org/eli-kg/patient/patient"),
                           URIRef("https://w3id.org/eli-kg/dialog/utterance/x"))
        (back,) = store.rules()
    assert back == stored and back.condition == rule.condition and back.action == spec["command"]
    program = compile_rules([back], load_cover())
    facts = "\n".join([program, *table_atoms(table), *doing_atoms([spec["command"]]), "#show forbidden/1."])
    shown = solve(RULES, facts, rule_constants()).shown
    assert {str(s.arguments[0]) for s in shown if s.name == "forbidden"} == python_reading(spec, table)


GRADES = {"always": True, "usually": True, "often": True, "sometimes": False, "rarely": False, "never": False}


@st.composite
def general_rules(draw):
    colour = draw(st.sampled_from((None, *COLOURS)))
    shape = draw(st.sampled_from(sorted(SHAPES, key=str)))
    grade = draw(st.sampled_from(sorted(GRADES)))
    words = " ".join(w for w in (colour, SHAPES[shape]) if w)
    return f"Eli, {words} are {grade} fragile.", dict(color=colour, name=None, shape=shape, position=None), grade


@settings(max_examples=30, deadline=None)
@given(general_rules(), tables())
def test_a_general_rule_round_trips_through_the_quality_a_prohibition_is_about(said, table):
    sentence, spec, grade = said
    taught = []
    for words in (sentence, "Eli, don't ever touch the fragile things."):
        parsed = PARSER.parse(words)
        assert parsed.ok, parsed.error
        taught.append(rule_from_request(request_from_slots(parsed.meaning), words))
    with Memory.open("memory:") as memory:
        store = RuleStore(memory)
        for rule in taught:
            store.add(rule, None, None)
        back = store.rules()
    assert [(r.kind.value, r.condition, r.quality, r.holds) for r in back] == \
        [(r.kind.value, r.condition, r.quality, r.holds) for r in taught]
    facts = "\n".join([compile_rules(back, load_cover()), *table_atoms(table), *doing_atoms(["hand_give"]),
                       "#show forbidden/1."])
    shown = solve(RULES, facts, rule_constants()).shown
    expected = python_reading(spec, table) if GRADES[grade] else set()
    assert {str(s.arguments[0]) for s in shown if s.name == "forbidden"} == expected
