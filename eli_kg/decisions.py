"""What a turn decided, as one closed set of codes: the `decision` of every turn record.

Each code has its entry, with the replies said for it, in data/templates/replies.toml;
loading that file checks that the two lists agree, and a test checks that every code is
produced somewhere (this module's users, or the rules in rules/*.lp through `coded`).
A new code is one member here and one `[decision."..."]` table there.
"""

from __future__ import annotations

import enum


class DecisionCode(enum.StrEnum):
    """A turn's decision, as it appears in the turn record (`"decision": "refuse:blocked"`)."""

    # not for Eli, or not understood (the parser's messages)
    IGNORED = "ignored"
    NOT_UNDERSTOOD = "not_understood"
    # questions the robot asks
    ASK_HEARD = "ask:heard"
    CONFUSED = "confused"
    SUGGEST = "suggest"
    CONFIRM_NAME = "ask:confirm_name"  # a fleet's robots see a name differently (issue 18)
    ASK_MOVE_OBSTACLE = "ask:move_obstacle"
    ASK_IS_MEDICINE = "ask:is_medicine"
    ASK_RETEACH = "ask:reteach"
    COUNTER = "counter"
    # answers and the answers to its questions
    ANSWER = "answer"
    ANSWER_UNKNOWN = "answer:unknown"
    ANSWER_YES = "answer:yes"  # a yes/no question about the table (issue 20)
    ANSWER_NO = "answer:no"
    ANSWER_NONE = "answer:none"  # a question about every object that fits, and none does
    ANSWER_SAME = "answer:same"  # "which is bigger ...?": about the same
    CONFUSED_LANDMARK = "confused:landmark"  # "next to the bottle" with several bottles
    HELP = "help"
    COUNT_NONE = "count:0"
    COUNT = "count:{count}"  # a family: fill it with `counted`
    NONE = "none"
    NO_QUESTION = "no_question"
    DECLINED = "declined"
    # acting
    ACT = "act"
    STOP = "stop"
    UNSUPPORTED = "unsupported"
    UNKNOWN_VERB = "unknown_verb"
    UNAVAILABLE = "unavailable"
    FAILED_MOVE = "failed:move"
    # refusals: the arm's limits (rules/decide.lp), the planner, teaching
    REFUSE_TOO_BIG = "refuse:too_big"
    REFUSE_OUT_OF_REACH = "refuse:out_of_reach"
    REFUSE_BLOCKED = "refuse:blocked"
    REFUSE_LOST_VERB = "refuse:lost_verb"
    REFUSE_RESERVED = "refuse:reserved"
    REFUSE_NAME_TOO_LONG = "refuse:name_too_long"
    REFUSE_UNKNOWN_WORD = "refuse:unknown_word"
    REFUSE_UNKNOWN_KIND = "refuse:unknown_kind"
    REFUSE_NOT_TEACHING = "refuse:not_teaching"
    REFUSE_EMPTY = "refuse:empty"
    REFUSE_SELF_CALL = "refuse:self_call"
    # placing (grammar/placing.grammar, rules/placing.lp)
    REFUSE_NO_SPOT = "refuse:no_spot"
    REFUSE_NOT_HELD = "refuse:not_held"
    REFUSE_NOTHING_MOVED = "refuse:nothing_moved"
    REFUSE_MOVED_GONE = "refuse:moved_gone"
    REFUSE_ITSELF = "refuse:itself"
    REFUSE_RULES = "refuse:rules"
    NONE_LANDMARK = "none:landmark"
    # the supervisor's vetoes (rules/supervisor.lp: verdict(veto, Reason, _))
    VETO_INTOLERANT = "veto:intolerant"
    VETO_TOO_SOON = "veto:too_soon"
    VETO_NO_KNOWN_DOSE = "veto:no_known_dose"
    VETO_UNIDENTIFIED = "veto:unidentified"
    VETO_UNKNOWN_PATIENT = "veto:unknown_patient"
    VETO_UNKNOWN_ITEM = "veto:unknown_item"
    VETO_NOT_ON_TABLE = "veto:not_on_table"
    # learning
    LEARN_NOUN = "learn:noun"
    LEARN_SPELLING = "learn:spelling"
    LEARN_KIND = "learn:kind"
    LEARN_OPEN = "learn:open"
    LEARN_VERB = "learn:verb"
    # rules taught by talk and why (issue 21 items 2 and 4: eli_kg/taught/)
    LEARN_RULE = "learn:rule"
    FORGET_RULE = "forget:rule"
    ASK_RULE_CONFLICT = "ask:rule_conflict"
    ASK_RULE_CAUTION = "ask:rule_caution"
    REFUSE_TAUGHT = "refuse:taught"
    WHY = "why"
    # knowledge told by talk, corrections, forgetting, undoing (issue 21, handlers/knowledge.py, amend.py)
    LEARN_OWNER = "learn:owner"
    LEARN_PERSON = "learn:person"
    LEARN_PURPOSE = "learn:purpose"
    LEARN_RENAME = "learn:rename"
    LEARN_NOT_VIEW = "learn:not_view"
    LEARN_CONDITION = "learn:condition"
    LEARN_FORGET = "learn:forget"
    UNDONE = "undone"
    ANSWER_TOLD = "answer:told"
    ANSWER_UNTOLD = "answer:untold"
    REFUSE_NOTHING_TO_UNDO = "refuse:nothing_to_undo"
    REFUSE_NO_MODEL_USED = "refuse:no_model_used"
    REFUSE_NAME_NUMBER = "refuse:name_number"
    # procedures by talk (issue 22): sequences, definitions in words, edits
    SAID = "said"
    STOPPED_MIDWAY = "stopped:midway"
    NONE_EACH = "none:each"
    ANSWER_MEANING = "answer:meaning"
    LEARN_EDIT = "learn:edit"
    LEARN_UNDO = "learn:undo"
    REFUSE_UNBOUNDED = "refuse:unbounded"
    REFUSE_UNKNOWN_STEP = "refuse:unknown_step"
    REFUSE_STEP = "refuse:step"
    REFUSE_NO_VERB = "refuse:no_verb"
    REFUSE_NO_CHANGE = "refuse:no_change"
    REFUSE_NOTHING_DONE = "refuse:nothing_done"
    # motivation: what the robot says of its own accord, and talk about it (issue 17)
    OFFER = "offer"  # an own-accord offer ("It's nine o'clock. Would you like your Tylenol?")
    NOTICE = "notice"  # an own-accord remark ("I don't see the Tylenol; it's nearly nine.")
    NOT_AGAIN = "declined:not_again"  # "no thanks, don't offer that again"
    MOTIVE_WHY = "motive:why"  # "why are you asking?" (an own offer)
    EXPECT = "motive:expect"  # "what do you expect me to want?"
    OFFERS_OFF = "motive:off"  # "stop making offers"
    OFFERS_ON = "motive:on"  # "you can offer things again"
    THANKED = "motive:thanked"  # "thank you" / "thanks, that was helpful"
    # standing orders (issue 22 item 3): set, carried out of the robot's own accord, listed, cancelled
    ORDER_SET = "order:set"  # "if you see the Tylenol, tell me", "when the clock says nine, remind me to ..."
    ORDER_DUE = "order:due"  # of its own accord: "I see the Tylenol.", "It's nine o'clock. Time to ..."
    ORDER_LIST = "order:list"  # "what are you waiting for?"
    ORDER_CANCELLED = "order:cancelled"  # "stop waiting", "forget that order"
    ORDER_REFUSED = "order:refused"  # "whenever I point at something, stop": nothing it can do to what is pointed at


def coded(family: str, reason: str | None) -> str:
    """`family:reason` ("veto:too_soon", "refuse:too_big"): the registered code when it is one.

    A reason the registry does not know (an edited rules file, another supervisor) is kept
    as it was said, so the turn record still shows it; its reply is the family's default.
    """
    code = f"{family}:{reason}"
    return DecisionCode(code) if code in DecisionCode._value2member_map_ else code


def counted(count: int) -> str:
    """'How many ...?' answered: count:0 has its own reply; any other count is count:N."""
    return DecisionCode.COUNT_NONE if count == 0 else DecisionCode.COUNT.format(count=count)
