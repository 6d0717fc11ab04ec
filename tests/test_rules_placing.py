"""rules/placing.lp as a property (issue 20): every spot it offers is free of every other
object, reachable, outside the transfer zone (unless putting back) and in the relation asked
for, in the person's frame; and the placing sentences parse to their slots."""

from __future__ import annotations

import math
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actuation.body import ArmLimits
from actuation.hand import TRANSFER
from eli_kg.dialog.placing import Footprint, PlacementAsk, PlacingConfig, choose_spots
from eli_kg.language import Grammar, Parser

CONFIG = PlacingConfig.load()
LIMITS = ArmLimits()
MM = 0.0015  # rounding to millimetres, both ways

coordinate = st.floats(-0.2, 0.2)
footprints = st.builds(Footprint, coordinate, coordinate, st.floats(0.015, 0.045))
RELATIONS = ("down", "back", "left", "right", "nearer", "further",
             "next_to", "left_of", "right_of", "in_front_of", "behind")


@st.composite
def asks(draw) -> PlacementAsk:
    relation = draw(st.sampled_from(RELATIONS))
    others = tuple(draw(st.lists(footprints, min_size=1, max_size=7)))
    landmark = draw(st.integers(0, len(others) - 1)) if relation in ("next_to", "left_of", "right_of",
                                                                       "in_front_of", "behind") else None
    back_to = (draw(st.floats(-0.25, 0.25)), draw(st.floats(-0.25, 0.25))) if relation == "back" else None
    return PlacementAsk(relation, draw(footprints), others, landmark, back_to)


def in_relation(ask: PlacementAsk, x: float, y: float) -> bool:
    m = ask.moved
    align, shift = CONFIG.align_mm / 1000 + MM, CONFIG.shift_min_mm / 1000 - MM
    if ask.landmark is not None:
        lm = ask.others[ask.landmark]
        reach = m.radius + lm.radius
        return {"next_to": math.hypot(x - lm.x, y - lm.y) <= reach + CONFIG.near_gap_mm / 1000 + MM,
                # wholly to that side, and more that way than any other (rules/relations.lp's cone)
                "left_of": x <= lm.x - reach + MM and abs(y - lm.y) <= min(align, lm.x - x + MM),
                "right_of": x >= lm.x + reach - MM and abs(y - lm.y) <= min(align, x - lm.x + MM),
                "in_front_of": y <= lm.y - reach + MM and abs(x - lm.x) <= min(align, lm.y - y + MM),
                "behind": y >= lm.y + reach - MM and abs(x - lm.x) <= min(align, y - lm.y + MM)}[ask.relation]
    if ask.relation == "back":
        assert ask.back_to is not None
        return abs(x - ask.back_to[0]) + abs(y - ask.back_to[1]) <= CONFIG.back_mm / 1000 + 2 * MM
    return {"down": True,
            "left": x <= m.x - shift and abs(y - m.y) <= align,
            "right": x >= m.x + shift and abs(y - m.y) <= align,
            "nearer": y <= m.y - shift and abs(x - m.x) <= align,
            "further": y >= m.y + shift and abs(x - m.x) <= align}[ask.relation]


@settings(max_examples=60, deadline=None)
@given(asks())
def test_every_chosen_spot_is_free_reachable_and_in_the_relation(ask):
    spots = choose_spots(ask, CONFIG, LIMITS)
    assert len(spots) <= CONFIG.tries
    back = ask.relation == "back"  # where it stood before: only room to stand, and anywhere the arm reaches
    room = (CONFIG.back_room_mm if back else CONFIG.room_mm) / 1000
    for x, y in spots:
        for other in ask.others:
            assert math.hypot(x - other.x, y - other.y) >= ask.moved.radius + other.radius + room - MM
        assert back or math.hypot(x, y) <= CONFIG.table_mm / 1000 + MM
        assert LIMITS.min_reach - MM <= LIMITS.distance_from_base(x, y) <= LIMITS.max_reach + MM
        if not back:
            assert math.hypot(x - TRANSFER.x, y - TRANSFER.y) >= TRANSFER.radius + ask.moved.radius - MM
        assert in_relation(ask, x, y), (ask.relation, x, y)


def test_an_empty_table_always_has_a_spot_to_the_left():
    spots = choose_spots(PlacementAsk("left", Footprint(0.05, 0.0, 0.03), ()), CONFIG, LIMITS)
    assert spots and spots[0][0] == pytest.approx(0.05 - CONFIG.shift_mm / 1000, abs=0.011)


PARSER = Parser(Grammar.load())


@pytest.mark.parametrize("text, slots", [
    ("Eli, put it down.", {"PUT": "put", "PRON": "it", "PLACE": "down"}),
    ("Eli, put the red block next to the blue one.",
     {"PUT": "put", "COLOR": "red", "PLACE": "next_to", "LANDMARK": "np", "LANDMARK-COLOR": "blue"}),
    ("Eli, move the cup to the left.", {"PUT": "move", "PLACE": "left"}),
    ("Eli, move the thing on the left to the right.", {"PUT": "move", "POSITION": "left", "PLACE": "right"}),
    ("Eli, move it closer to me.", {"PUT": "move", "PRON": "it", "PLACE": "nearer"}),
    ("Eli, move the white one further away.", {"PUT": "move", "COLOR": "white", "PLACE": "further"}),
    ("Eli, put it back.", {"PUT": "put", "PRON": "it", "PLACE": "back"}),
    ("Eli, put the Tylenol left of it.",
     {"PUT": "put", "NAME": "Tylenol", "PLACE": "left_of", "LANDMARK": "np", "LANDMARK-PRON": "it"}),
    ("Eli, move back.", {"CMD": "hand_retract"}),  # still the paper's retract
])
def test_placing_sentences_parse_to_their_slots(text, slots):
    result = PARSER.parse(text)
    assert result.ok and dict(result.slots) == slots


def test_a_placing_frame_is_a_place_request_with_its_landmark():
    from eli_kg.interpret import NounPhrase, RequestKind, request_from_slots

    request = request_from_slots(PARSER.parse("Eli, put the red block next to the blue one.").slots)
    assert request.kind is RequestKind.PLACE and request.placement == "next_to"
    assert request.noun_phrase == NounPhrase(color="red")
    assert request.landmark == NounPhrase(color="blue")
    assert request_from_slots(PARSER.parse("Eli, put it down.").slots).landmark is None


def test_a_bad_threshold_is_named_with_its_file(tmp_path):
    from eli_kg.dialog.placing import PLACING_CONFIG

    bad = tmp_path / "placing.toml"
    bad.write_text(re.sub(r"near_gap_mm = \d+", "near_gap_mm = -7", PLACING_CONFIG.read_text(encoding="utf-8")),
                   encoding="utf-8")
    with pytest.raises(ValueError, match=rf"{bad}: \[placing\] near_gap_mm must be a positive whole number"):
        PlacingConfig.load(bad)
    bad.write_text("[placing\ngrid_mm = 10\n", encoding="utf-8")
    with pytest.raises(ValueError, match=rf"{bad}: .*line 1"):
        PlacingConfig.load(bad)
