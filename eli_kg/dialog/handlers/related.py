"""'What is next to the Tylenol?', 'what is left of the red block?': every object in that
relation to the landmark, named left to right ("The blue block and the white box are ...");
'what is closest to me?': the one that is."""

from __future__ import annotations

from eli_kg.dialog import spatial
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import TurnOutcome, Services
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request


CLOSEST_REPLIES = {"me": "closest_me", "you": "closest_you"}  # "what is closest to me / to you?"

class Related(Handler):
    asks_when_unsure = False  # a wrong answer harms nothing

    def referent_needs(self, request: Request, services: Services) -> tuple[str, ...]:
        return ("count",)  # every object that fits, not one

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        np = ctx.request.noun_phrase
        decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("count",)))
        unclear = spatial.unclear_landmark(services, ctx, decision, plural_ok=np.relation == "between")
        if unclear is not None:
            return unclear
        found = sorted(decision.candidates, key=lambda o: ctx.scene.objects[o].detected.base_px[0])
        if np.relation is None and np.closest and found:  # "what is closest to me?"
            said = spatial.sentence(services.replies.say(CLOSEST_REPLIES[np.closest or "me"], what=spatial.listing(services, ctx, found)))
            return TurnOutcome(say=(said,), decision=DecisionCode.ANSWER, change=StateChange(focus=found[0]))
        landmark = " and ".join(spatial.landmark_words(services, ctx, lm, found)
                                for lm, found in zip(np.landmarks, decision.grounds))
        relation = spatial.relation_words(services, np.relation or "next_to")
        if not found:
            return TurnOutcome(say=(services.replies.say("related_none", relation=relation, landmark=landmark),),
                           decision=DecisionCode.ANSWER_NONE)
        key = "related_one" if len(found) == 1 else "related_many"
        said = spatial.sentence(services.replies.say(key, what=spatial.listing(services, ctx, found), relation=relation,
                                                     landmark=landmark))
        return TurnOutcome(say=(said,), decision=DecisionCode.ANSWER,
                       change=StateChange(focus=found[0] if len(found) == 1 else None))
