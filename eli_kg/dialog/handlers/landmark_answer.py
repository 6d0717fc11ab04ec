"""The answer to "Which white thing do you mean, the box or the bottle?" (dialog/spatial.py):
"the box", "the one on the left", or "this one" with a pointing hand picks the landmark among
the objects asked about; it is kept with the request (eli:meantLandmark), which is then
carried out as if it had been said with that landmark."""

from __future__ import annotations

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome
from eli_kg.dialog.handlers.base import Turn
from eli_kg.dialog.spatial import LANDMARK_QUESTIONS
from eli_kg.dialog.state import StateChange
from eli_kg.memory import GraphName
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.reasoning.facts import MEANT_LINKS


def answer_landmark(turn: Turn) -> TurnOutcome:
    services, ctx = turn.services, turn.ctx
    state, answer = ctx.state, ctx.request
    assert state.pending in LANDMARK_QUESTIONS and state.pending_utterance is not None
    if answer.answer == "no" and not answer.noun_phrase.other:
        return TurnOutcome(say=(services.replies.say("never_mind"),), decision=DecisionCode.DECLINED)
    # "this one" while pointing is the object pointed at (without a gesture: the one talked about)
    extra = ("want(within_question).",) + (("want(pointing).",) if answer.noun_phrase.yes else ())
    decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",), extra))
    if decision.kind is not DecisionKind.ACT or decision.target is None:  # not told apart: asked again
        return TurnOutcome(say=(services.replies.say("landmark_again"),), decision=DecisionCode.CONFUSED_LANDMARK,
                           change=StateChange(keep_pending=True))
    link = MEANT_LINKS[LANDMARK_QUESTIONS.index(state.pending)]
    services.memory.add(GraphName.DIALOG, [(state.pending_utterance, link, decision.target)])
    return turn.rerun_pending()
