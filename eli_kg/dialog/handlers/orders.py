"""Standing orders by talk (issue 22 item 3): "if you see the Tylenol, tell me", "when the clock
says nine, remind me to take my pills", "whenever I point at something, tell me its color",
"wait until I point, then grab it", "what are you waiting for?", "stop waiting", "forget that
order". Orders are kept in memory (eli_kg/orders/store.py); the robot carries them out of its
own accord (eli_kg/orders/source.py, an initiative source; at a pointing gesture, eli_kg/dialog/standing.py)."""

from __future__ import annotations

from datetime import datetime, timedelta

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.describe import kind_words
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request, RequestKind, request_from_slots
from eli_kg.orders import store
from eli_kg.dialog.standing import action_slots
from eli_kg.orders.store import CLOCK, DO, POINTED, REMIND, SEES, TELL, StandingOrder, ThenStep, Watched

HOURS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
         "ten": 10, "eleven": 11, "twelve": 12}  # grammar/orders.grammar's HOUR words
_FROM_ROBOT = {"my": "your", "me": "you", "i": "you", "mine": "yours", "myself": "yourself"}  # said back
_KEEP = StateChange(keep_pending=True)  # an order given while a question waits leaves it waiting


def next_time_of(hour: int, after: datetime) -> datetime:
    """The first o'clock after `after` that the clock shows as `hour` (nine: 09:00 or 21:00)."""
    at = after.replace(minute=0, second=0, microsecond=0)
    while True:
        at += timedelta(hours=1)
        if at.hour % 12 == hour % 12:
            return at


def from_robot(words: str) -> str:
    """The person's words as the robot says them back: "take my pills" -> "take your pills"."""
    return " ".join(_FROM_ROBOT.get(w.lower(), w) for w in words.split())


class Orders(Handler):
    asks_when_unsure = False  # nothing here moves the arm

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        services, request = turn.services, turn.ctx.request
        replies, memory = services.replies, services.memory
        now = services.clock.now().astimezone()
        if request.standing == "watch_for":
            np = request.noun_phrase
            watched = Watched(kind_words(replies, np), np.name, np.color, np.shape)
            store.put(memory, StandingOrder(store.new_iri(), SEES, TELL, now, watched=watched,
                                            utterance=turn.ctx.utterance))
            return TurnOutcome(say=(replies.say("order_set_seen", what=watched.words),), decision=DecisionCode.ORDER_SET,
                               change=_KEEP)
        if request.standing == "remind_at" and request.hour in HOURS and request.task:
            task = from_robot(request.task)
            store.put(memory, StandingOrder(store.new_iri(), CLOCK, REMIND, now, due=next_time_of(HOURS[request.hour], now),
                                            hour=request.hour, task=task, utterance=turn.ctx.utterance))
            return TurnOutcome(say=(replies.say("order_set_reminder", hour=request.hour, task=task),),
                               decision=DecisionCode.ORDER_SET, change=_KEEP)
        if request.standing in _POINTING:
            return _on_pointing(turn, request, now)
        orders = store.active(memory)
        if request.standing == "waiting_for":
            if not orders:
                return TurnOutcome(say=(replies.say("order_none"),), decision=DecisionCode.ORDER_LIST, change=_KEEP)
            listed = replies.listed(tuple(_waiting_words(turn, o) for o in orders))
            return TurnOutcome(say=(replies.say("order_list", orders=listed),), decision=DecisionCode.ORDER_LIST,
                               change=_KEEP)
        if not orders:
            return TurnOutcome(say=(replies.say("order_nothing_to_cancel"),), decision=DecisionCode.ORDER_CANCELLED,
                               change=_KEEP)
        if request.standing == "stop_waiting":
            for order in orders:
                store.end(memory, order.iri, now, cancelled=True)
            return TurnOutcome(say=(replies.say("order_cancelled_all"),), decision=DecisionCode.ORDER_CANCELLED,
                               change=_KEEP)
        last = orders[-1]  # "forget that order": the one set last
        store.end(memory, last.iri, now, cancelled=True)
        return TurnOutcome(say=(replies.say("order_cancelled_one", order=_waiting_words(turn, last)),),
                           decision=DecisionCode.ORDER_CANCELLED, change=_KEEP)


_POINTING = {"on_point": "each", "wait_point": "next"}  # STANDING -> which gesture: every one, or the next
_ACTS = frozenset({RequestKind.COMMAND, RequestKind.QUERY})  # what a pointing order may make of "it"


def _on_pointing(turn: Turn, request: Request, now: datetime) -> TurnOutcome:
    """'whenever I point at something, tell me its color' (every gesture, until cancelled),
    'wait until I point, then grab it and give it to me' (the next gesture only); 'whenever I
    point at a bottle, ...' only at a gesture whose object fits."""
    replies = turn.services.replies
    slots = action_slots(request.pointed, request.command)
    refused = TurnOutcome(say=(replies.say("order_cant_on_pointing"),), decision=DecisionCode.ORDER_REFUSED,
                          change=_KEEP)
    if slots is None or request_from_slots(slots).kind not in _ACTS:
        return refused
    if any(request_from_slots(dict(step.slots)).kind is not RequestKind.COMMAND for step in request.steps):
        return refused  # a later step that is no command ("... and stop it")
    np, watched = request.noun_phrase, None
    if request.pointed_at:
        if np.name is None and np.color is None and np.shape is None:  # nothing a gesture's object can be checked for
            return TurnOutcome(say=(replies.say("order_cant_tell_pointed"),), decision=DecisionCode.ORDER_REFUSED,
                               change=_KEEP)
        watched = Watched(from_robot(request.pointed_at), np.name, np.color, np.shape)
    doing, every = from_robot(request.task or ""), _POINTING[request.standing or ""] == "each"
    then = tuple(ThenStep(step.request.command or "", step.text) for step in request.steps)
    store.put(turn.services.memory, StandingOrder(store.new_iri(), POINTED, DO, now, watched=watched, one_shot=not every,
                                                  pointed_action=request.pointed, pointed_command=request.command,
                                                  doing=doing, utterance=turn.ctx.utterance, then=then))
    key = "order_set_pointed_each" if every else "order_set_pointed_next"
    return TurnOutcome(say=(replies.say(key, doing=doing, what=_pointed_words(turn, watched)),),
                       decision=DecisionCode.ORDER_SET, change=_KEEP)


def _pointed_words(turn: Turn, watched: Watched | None) -> str:
    """What a pointing order waits for, as the robot says it back: "a bottle", or "something"."""
    return watched.words if watched is not None else turn.services.replies.phrase("pointed_anything")


def _waiting_words(turn: Turn, order: StandingOrder) -> str:
    replies = turn.services.replies
    if order.condition == SEES and order.watched is not None:
        return replies.say("order_waiting_seen", what=order.watched.words)
    if order.condition == POINTED:
        key = "order_waiting_pointed_next" if order.one_shot else "order_waiting_pointed_each"
        return replies.say(key, doing=order.doing or "", what=_pointed_words(turn, order.watched))
    return replies.say("order_waiting_reminder", hour=order.hour or "", task=order.task or "")
