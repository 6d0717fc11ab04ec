"""'Why did you do that?', 'why not?', 'why that one?', 'why did you ask?', 'how do you know
it's Tylenol?': answered from the decision records and lessons in memory (eli_kg/taught/why.py)."""

from __future__ import annotations

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers import referent
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.handlers.motive import why_own_offer
from eli_kg.dialog.handlers.own_offer import OWN_OFFER_QUESTION
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request
from eli_kg.taught.why import how_know_words, kinds_of, why_words


class Why(Handler):
    asks_when_unsure = False  # a question about the past changes nothing

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return request.why == "how_know"  # which object "it" is, as seen now

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        replies = services.replies
        keep = StateChange(keep_pending=ctx.state.pending is not None)  # a pending question still waits
        if ctx.state.pending == OWN_OFFER_QUESTION and ctx.request.why in ("why_ask", "why_did") \
                and services.motivation is not None:
            return why_own_offer(turn)  # the robot's own offer: from its desire's provenance (issue 17)
        if ctx.request.why == "how_know":
            target = referent.target_if_unique(turn)
            view = ctx.scene.objects.get(target) if target is not None else None
            name = ctx.request.asserted_name or ""  # the claim: "aspirin" of "how do you know Excedrin is aspirin?"
            np = ctx.request.noun_phrase
            # not on the table now (handed over): what it knows of the name said, or of the claim itself
            seen = view.model.name if view is not None and view.model is not None else \
                ((np.name or np.dictated or name) if view is None else None)
            said = how_know_words(services.memory, replies, name, seen, kinds_of(services.memory, seen or ""),
                                  services.clock.now())
            return TurnOutcome(say=(said,), decision=DecisionCode.WHY, change=keep)
        said = why_words(services.memory, replies) or replies.say("why_nothing")
        return TurnOutcome(say=(said,), decision=DecisionCode.WHY, change=keep)
