"""Outcomes as data: every decision code with its replies in data/templates/replies.toml.

A code that something produces (the dialog's code, or the rules in rules/*.lp) but that has
no replies, or a code or reply that nothing produces, fails here, naming it. A malformed
replies file is refused naming the file, the line and the key.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from eli_kg.decisions import DecisionCode, coded, counted
from eli_kg.learning.nouns import MAX_NAME_CHARS, name_refusal
from eli_kg.paths import PROJECT_ROOT, RULES_DIR
from eli_kg.replies import REPLIES_PATH, Replies, RepliesError

REPLIES = Replies.load()
PRODUCT = [p for p in sorted((PROJECT_ROOT / "eli_kg").rglob("*.py")) if p.name != "decisions.py"]
SOURCE = "\n".join(p.read_text(encoding="utf-8") for p in PRODUCT)


def _rule_codes() -> set[str]:
    """The codes the shipped rules can lead to: the arm's refusals and the supervisor's vetoes."""
    decide = (RULES_DIR / "decide.lp").read_text(encoding="utf-8")
    supervisor = (RULES_DIR / "supervisor.lp").read_text(encoding="utf-8")
    refusals = set(re.findall(r"^decision\(refuse,\s*([a-z_]+)", decide, re.MULTILINE))
    vetoes = set(re.findall(r"^verdict\(veto,\s*([a-z_]+)", supervisor, re.MULTILINE))
    vetoes |= set(re.findall(r"^missing\(([a-z_]+)\)", supervisor, re.MULTILINE))  # verdict(veto, R, G) :- missing(R)
    assert refusals and vetoes
    return {f"refuse:{r}" for r in refusals} | {f"veto:{v}" for v in vetoes}


def _produced() -> set[str]:
    named = {DecisionCode[name].value for name in re.findall(r"DecisionCode\.([A-Z_]+)", SOURCE)}
    named |= {counted(0), DecisionCode.COUNT} if "counted(" in SOURCE else set()
    refusal = name_refusal("x" * (MAX_NAME_CHARS + 1))
    return named | _rule_codes() | ({f"refuse:{refusal}"} if refusal else set())


@pytest.mark.parametrize("code", sorted(_rule_codes()))
def test_every_code_the_rules_lead_to_has_replies(code):
    assert code in REPLIES.decisions, f"rules/*.lp lead to {code!r}, which has no [decision] table in replies.toml"
    assert coded(*code.split(":")) == code


@pytest.mark.parametrize("code", sorted(c.value for c in DecisionCode))
def test_every_code_is_produced_and_has_something_to_say(code):
    assert code in _produced(), f"nothing in eli_kg/ or rules/ produces {code!r}"
    entry = REPLIES.decisions[code]
    assert entry.means
    assert entry.replies or entry.says or code == DecisionCode.IGNORED


def test_no_decision_code_is_typed_by_hand():
    typed = re.findall(r"""decision\s*(?:=|==|!=)\s*f?["']([^"']*)["']""", SOURCE)
    assert typed == [], f"decision codes typed by hand instead of DecisionCode: {typed}"


@pytest.mark.parametrize("key", sorted(REPLIES.entries))
def test_every_reply_is_said_somewhere(key):
    through_rules = {REPLIES.reply_of(code, "") for code in _rule_codes()}  # acting.veto_words, acting.unresolved
    assert f'"{key}"' in SOURCE or key in through_rules, \
        f"reply {key!r} (decision {REPLIES.entries[key].decision!r}) is never said"


@pytest.mark.parametrize("key", sorted(REPLIES.phrases))
def test_every_phrase_is_used_somewhere(key):
    assert f'"{key}"' in SOURCE, f"phrase {key!r} is never used"


def test_a_count_and_an_unknown_reason_keep_their_codes():
    assert counted(0) == "count:0" and counted(3) == "count:3"
    assert coded("veto", "too_soon") is DecisionCode.VETO_TOO_SOON
    assert coded("veto", "some_new_reason") == "veto:some_new_reason"
    assert REPLIES.reply_of("veto:some_new_reason", "veto_other") == "veto_other"
    assert REPLIES.say(REPLIES.reply_of(DecisionCode.VETO_UNKNOWN_ITEM, "x")) == "I'd better not do that."


def test_noun_phrases_are_said_back_from_the_phrase_pieces():
    from eli_kg.dialog.describe import noun_phrase_words
    from eli_kg.interpret import NounPhrase

    assert noun_phrase_words(REPLIES, NounPhrase(color="white", position="left")) == "a white thing on the left"
    assert noun_phrase_words(REPLIES, NounPhrase(position="middle")) == "a thing in the middle"
    assert noun_phrase_words(REPLIES, NounPhrase(name="Tylenol")) == "any Tylenol"
    assert noun_phrase_words(REPLIES, NounPhrase()) == "that"
    assert REPLIES.listed(("shimmy", "twirl", "wiggle")) == "shimmy, twirl and wiggle"


def _broken(tmp_path: Path, old: str, new: str) -> Path:
    text = REPLIES_PATH.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "replies.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


def _line(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if needle in line)


@pytest.mark.parametrize(("old", "new", "key", "needle", "says"), [
    ('means = "\'stop\'"\n', "", "stop", "[decision.stop]", "means"),
    ('[decision.stop]', '[decision."stop:now"]', "stop:now", '[decision."stop:now"]', "not a DecisionCode"),
    ('cant_do = "Sorry', 'stopped = "Sorry', "stopped", 'stopped = "Sorry', "unique"),
    ('here = "Here."', 'here = { text = "Here.", example = ["x"] }', "here", "here = {", "examples"),
    ('here = "Here."', 'here = 3', "here", "here = 3", "string"),
    ('thanks = "Thanks."', 'thanks = "Thanks.{"', "thanks", 'thanks = "Thanks.{"', "template"),
    ('says = "veto_other"', 'says = "veto_others"', "veto:unidentified", 'says = "veto_others"', "no reply"),
    ('\n[phrase]\n', '\n[phrases]\n', "phrases", "[phrases]", "unknown table"),
    ('np_that = "that"', 'np_that = "that', "toml", 'np_that = "that', ""),
])
def test_a_malformed_replies_file_is_named_with_its_line_and_key(tmp_path, old, new, key, needle, says):
    path = _broken(tmp_path, old, new)
    with pytest.raises(RepliesError) as raised:
        Replies.load(path)
    err = raised.value
    assert err.path == path and err.key == key and says in err.problem
    assert err.line == _line(path, needle), str(err)
    assert f"{path}:{err.line}: {key}" in str(err)


def test_a_code_with_no_table_is_named(tmp_path):
    text = REPLIES_PATH.read_text(encoding="utf-8")
    start = text.index("[decision.stop]")
    path = tmp_path / "replies.toml"
    path.write_text(text[:start] + text[text.index("[decision.unsupported]"):], encoding="utf-8")
    with pytest.raises(RepliesError, match=r"stop: a DecisionCode .* with no \[decision\] table"):
        Replies.load(path)
