"""'Why did you do that?', 'why not?', 'why did you ask?', 'how do you know it's Tylenol?':
answered in plain words from the decision records (taught/because.py) and the lessons'
provenance in memory, never from what the running program remembers."""

from __future__ import annotations

from datetime import datetime

from rdflib import Literal

from eli_kg.memory import Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.replies import Replies
from eli_kg.taught.store import RuleStore
from eli_kg.taught.words import rule_words, when_words

_LAST = read_query(__file__, "last_decision")
_RULES = read_query(__file__, "record_rules")
_MODEL_TAUGHT = read_query(__file__, "model_taught")
_KIND_LESSON = read_query(__file__, "kind_lesson")
_KNOWLEDGE = read_query(__file__, "scene_knowledge")
_VETOES = {"veto:intolerant": "why_veto_intolerant", "veto:too_soon": "why_veto_too_soon",
           "veto:no_known_dose": "why_veto_no_known_dose"}
_SIMPLE = {"confused": "why_confused", "suggest": "why_suggest", "none": "why_none",
           "refuse:too_big": "why_too_big", "refuse:out_of_reach": "why_out_of_reach",
           "unavailable": "why_unavailable", "ask:is_medicine": "why_ask_medicine"}


def why_words(memory: Memory, replies: Replies) -> str | None:
    """Why the latest decision was made; None when nothing was decided yet."""
    rows = memory.query(_LAST).rows
    if not rows:
        return None
    row = rows[0]
    decided = str(row["decided"])
    asked, chosen = _str(row.get("asked")) or replies.phrase("np_that"), _str(row.get("seen")) or ""
    fired = [as_iri(r["rule"]) for r in memory.query(_RULES, {"record": row["record"]}).rows]
    store = RuleStore(memory)
    rules = [rule for rule in (store.find(iri) for iri in fired) if rule is not None]
    if rules and decided in ("refuse:taught", "ask:rule_caution"):
        forbidding = [r for r in rules if r.kind.value == "forbid"]
        # a refusal is an absolute rule's doing, a question a graded one's (both may have held it back)
        meant = [r for r in forbidding if r.absolute == (decided == "refuse:taught")] or forbidding
        rule = max(meant, key=lambda r: r.order, default=rules[-1])
        wanted = rule.condition.value("quality")
        gave = [r for r in rules if r.kind.value == "property" and r.quality == wanted and r.holds]
        if gave:  # "... the fragile things, and that the yellow things are fragile"
            return replies.say("why_rule_because", rule=rule_words(replies, rule),
                               quality_rule=rule_words(replies, max(gave, key=lambda r: r.order)))
        return replies.say("why_rule", rule=rule_words(replies, rule))
    if decided.startswith("veto:"):
        drug = _str(row.get("drug")) or replies.phrase("drug_unnamed")
        return replies.say(_VETOES.get(decided, "why_veto_other"), drug=drug)
    if decided in _SIMPLE:
        count = int(str(row["candidates"])) if row.get("candidates") is not None else 0
        return replies.say(_SIMPLE[decided], asked=asked, chosen=chosen, count=replies.number(count))
    if decided == "act" and chosen:
        if _str(row.get("verdict")) == "accept":
            return replies.say("why_supervised", asked=asked)
        if asked == replies.phrase("np_that"):
            return replies.say("why_act_pointed")
        return replies.say("why_act", asked=asked, chosen=chosen)
    return replies.say("why_said", utterance=_str(row.get("text")) or "")


def how_know_words(memory: Memory, replies: Replies, name: str, seen_name: str | None,
                   kinds_of_seen: tuple[str, ...], now: datetime) -> str:
    """How the robot knows the object it means is `name`: the view it was shown, or the kind it was told."""
    if seen_name is not None and seen_name.casefold() == name.casefold():
        rows = memory.query(_MODEL_TAUGHT, {"name": Literal(name)}).rows
        first = rows[0].get("first") if rows else None
        if isinstance(first, Literal) and isinstance(first.toPython(), datetime):
            return replies.say("how_know_model", name=seen_name, when=when_words(replies, first.toPython(), now))
    if seen_name is not None and name.casefold() in (k.casefold() for k in kinds_of_seen):
        rows = memory.query(_KIND_LESSON, {"name": Literal(seen_name)}).rows
        at = rows[0].get("at") if rows else None
        if isinstance(at, Literal) and isinstance(at.toPython(), datetime):  # the lesson: who said it, when
            return replies.say("how_know_kind_when", name=seen_name, kind=name,
                               when=when_words(replies, at.toPython(), now))
        return replies.say("how_know_kind", name=seen_name, kind=name)
    return replies.say("how_know_not", name=name)


def kinds_of(memory: Memory, name: str) -> tuple[str, ...]:
    """The labels of every kind a learned name was said to be (up rdfs:subClassOf)."""
    return tuple(str(row["label"]) for row in memory.query(_KNOWLEDGE).rows
                 if str(row["what"]) == "kind" and row.get("label") is not None
                 and str(row["name"]).casefold() == name.casefold())


def _str(value: object) -> str | None:
    return str(value) if value is not None else None


