"""Yes / no / the other one / this one: the answer to the robot's pending question.

Each kind of question (dialog graph, eli:pendingQuestion) is answered its own way; an
answer that picks an object is resolved with the rules and carried out by the handler of
the request the question was about.
"""

from __future__ import annotations

from dataclasses import replace

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting, blocked, item_kinds, teaching
from eli_kg.dialog.describe import object_words
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers import referent, taught_rule
from eli_kg.dialog import taught_caution as caution
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.interpret import NounPhrase
from eli_kg.dialog.handlers.own_offer import OWN_OFFER_QUESTION, answer_own_offer
from eli_kg.dialog.handlers.procedure import continue_after_answer
from eli_kg.dialog.handlers.landmark_answer import answer_landmark
from eli_kg.dialog.spatial import LANDMARK_QUESTIONS
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.clingo_runner import name_term


class Answer(Handler):
    asks_when_unsure = False  # answering is harmless; what it leads to was asked about already

    def handle(self, turn: Turn) -> TurnOutcome:
        outcome = self._answer(turn)
        asked = turn.ctx.state.pending_utterance
        # a question one step of a sequence asked: the steps after it follow the answer
        return continue_after_answer(turn, asked, outcome) if asked is not None else outcome

    def _answer(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        state, answer = ctx.state, ctx.request
        if state.pending is None or state.pending_utterance is None:
            return TurnOutcome(say=(services.replies.say("no_question"),), decision=DecisionCode.NO_QUESTION)
        pending = turn.history.request_of(state.pending_utterance)
        about = turn.about(replace(ctx, request=pending))
        if state.pending == "heard":
            if answer.answer != "yes":
                return TurnOutcome(say=(services.replies.say("say_again"),), decision=DecisionCode.DECLINED)
            return turn.rerun_pending()  # as it was heard, as if it had been heard for sure
        if state.pending == taught_rule.CONFLICT_QUESTION:
            return taught_rule.answer_conflict(services, ctx)
        if state.pending == caution.CAUTION_QUESTION:
            if answer.answer != "yes":
                return TurnOutcome(say=(services.replies.say("never_mind"),), decision=DecisionCode.DECLINED)
            caution.set_aside(services, state.pending_utterance)
            return turn.rerun_pending()  # decided again, with the graded rule set aside this once
        if state.pending == "is_medicine":
            return item_kinds.answer_is_medicine(services, ctx, turn.rerun_pending)
        if state.pending == teaching.RETEACH_QUESTION:
            return teaching.answer_reteach(services, about.ctx, answer.answer == "yes")
        if state.pending in LANDMARK_QUESTIONS:
            return answer_landmark(turn)
        handler = turn.handlers[pending.kind]
        if state.pending == blocked.MOVE_QUESTION:
            return _move_then_do(turn, handler)
        if state.pending == OWN_OFFER_QUESTION:
            return answer_own_offer(turn, handler)
        if state.pending == "offer":
            if answer.answer != "yes" or not state.offered_item:
                return TurnOutcome(say=(services.replies.say("never_mind"),), decision=DecisionCode.DECLINED)
            offered = turn.about(replace(ctx, request=replace(pending, noun_phrase=NounPhrase(name=state.offered_item))))
            return referent.resolve(offered, handler, state.pending_utterance,
                                    extra=(f"want(name,{name_term(state.offered_item)}).",), from_utterance=False)
        if answer.answer == "no" and not answer.noun_phrase.other:
            return TurnOutcome(say=(services.replies.say("never_mind"),), decision=DecisionCode.DECLINED)
        if state.pending == acting.CONFIRM_NAME_QUESTION and answer.answer == "yes" and state.suggested is not None:
            seen = ctx.scene.objects.get(state.suggested)
            if seen is not None and seen.model is not None:
                services.nouns.confirm(seen.model.model)  # this robot's person says so: not asked again
        extra = ("want(within_question).",) if state.pending == "which" and not answer.noun_phrase.other else ()
        facts = services.facts.build(ctx.utterance, handler.referent_needs(pending, services), extra)
        decision = services.reasoner.decide(facts)
        if decision.kind is DecisionKind.ACT and decision.target is not None:
            return handler.act_on(about, decision.target)
        return acting.unresolved(services, about.ctx, decision, state.pending_utterance)


def _move_then_do(turn: Turn, handler: Handler) -> TurnOutcome:
    """'Shall I move it?' - 'yes': carry the obstacle to a free spot, look again, do the request."""
    services, ctx = turn.services, turn.ctx
    state, replies = ctx.state, services.replies
    if ctx.request.answer != "yes" or state.suggested is None or state.pending_utterance is None:
        return TurnOutcome(say=(replies.say("never_mind"),), decision=DecisionCode.DECLINED)
    obstacle = ctx.scene.objects.get(state.suggested)
    what = object_words(replies, obstacle)
    pending = turn.history.request_of(state.pending_utterance)
    aim = services.reasoner.decide(services.facts.build(state.pending_utterance,
                                                        handler.referent_needs(pending, services)))
    meant = ctx.scene.objects.get(aim.target) if aim.target is not None else None
    moves, where = blocked.move_out_of_the_way(services, ctx, state.suggested, [meant] if meant else [])
    if where is None:
        return TurnOutcome(say=(replies.say("couldnt_move", what=what),), actions=moves,
                           decision=DecisionCode.FAILED_MOVE)
    seen = turn.look()  # the table changed: look again, then do what was asked
    done = turn.about(replace(ctx, scene=seen)).rerun_pending()
    return TurnOutcome(say=(replies.say("moved_it", what=what, where=where),) + done.say, actions=moves + done.actions,
                   decision=done.decision, change=done.change)
