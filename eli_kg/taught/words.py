"""A taught rule said back ("never to give you the aspirin"), and a time said as people say it."""

from __future__ import annotations

from datetime import datetime

from eli_kg.replies import Replies
from eli_kg.taught.rule import RuleKind, TaughtRule
from eli_kg.learning.knowledge import ME

# the reply keys (data/templates/replies.toml) each verb, shape and grade is said with
VERB_KEYS = {"hand_give": "rule_verb_hand_give", "hand_grab": "rule_verb_hand_grab",
             "hand_indicate": "rule_verb_hand_indicate", "hand_select": "rule_verb_hand_select",
             "hand_place": "rule_verb_hand_place"}
NOUN_KEYS = {"box": "rule_noun_box", "round": "rule_noun_round", "ball": "rule_noun_ball"}
GRADE_KEYS = ((100, "rule_grade_always"), (80, "rule_grade_usually"), (60, "rule_grade_often"),
              (30, "rule_grade_sometimes"))


def what_words(replies: Replies, rule: TaughtRule) -> str:
    """The things the rule is about: 'the aspirin', 'the glass things', 'the round things on the right'."""
    condition = rule.condition
    name = condition.value("name")
    if name is not None:
        return replies.say("rule_what_named", name=name)
    if not condition.pairs:
        return replies.say("rule_what_anything")
    adjectives = "".join(f"{v} " for v in (condition.value("quality"), condition.value("color")) if v)
    noun = replies.say(NOUN_KEYS.get(condition.value("shape") or "", "rule_noun_none"))
    position = condition.value("position")
    where = "" if position is None else (replies.say("rule_where_middle") if position == "middle"
                                         else replies.say("rule_where", position=position))
    if rule.owner_label is not None:  # "Anna's cup", "your cup": whose, in the words the rule was said with
        owner = replies.say("rule_owner_me") if rule.owner_label == ME else \
            replies.say("rule_owner_person", name=rule.owner_label)
        return replies.say("rule_what_owned", owner=owner, adjectives=adjectives, noun=rule.noun or noun, where=where)
    return replies.say("rule_what_things", adjectives=adjectives, noun=noun, where=where)


def verb_words(replies: Replies, action: str | None) -> str:
    return replies.say(VERB_KEYS.get(action or "", "rule_verb_other"))


def rule_words(replies: Replies, rule: TaughtRule) -> str:
    """The rule as a clause after "You told me ...": 'never to give you the aspirin'."""
    what = what_words(replies, rule)
    if rule.kind is RuleKind.FORBID:
        key = "rule_never" if rule.absolute else "rule_usually_not"
        return replies.say(key, verb=verb_words(replies, rule.action), what=what)
    if rule.kind is RuleKind.PERMIT:
        return replies.say("rule_may", verb=verb_words(replies, rule.action), what=what)
    verb = "is" if rule.condition.value("name") else "are"
    if not rule.holds:
        return replies.say("rule_not_quality", what=f"{what} {verb}", quality=rule.quality)
    grade = _grade_key(rule.weight)
    return replies.say("rule_quality", what=f"{what} {verb}", grade=replies.say(grade), quality=rule.quality)


def _grade_key(weight: int) -> str:
    for least, key in GRADE_KEYS:
        if weight >= least:
            return key
    return "rule_grade_rarely"


def when_words(replies: Replies, at: datetime, now: datetime) -> str:
    """'today at 3 pm', 'yesterday at 9:30 am', 'on 14 December at 3 pm'."""
    hour = at.hour % 12 or 12
    time = f"{hour} {'am' if at.hour < 12 else 'pm'}" if at.minute == 0 else \
        f"{hour}:{at.minute:02d} {'am' if at.hour < 12 else 'pm'}"
    days = (now.date() - at.date()).days
    if days == 0:
        return replies.say("when_today", time=time)
    if days == 1:
        return replies.say("when_yesterday", time=time)
    return replies.say("when_date", date=f"{at.day} {at.strftime('%B')}", time=time)
