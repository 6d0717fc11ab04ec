"""Corrections, forgetting and undoing (issue 21): "no, that is the fish oil", "no, that's not
the Tylenol", "Tums has to be yellow", "forget what Tums looks like", "forget how to poke",
"that's wrong". Each is a lesson too (learning/lessons.py records what it removed), so it can be
undone in turn, and the robot says what it changed.
"""

from __future__ import annotations


from eli_kg.decisions import DecisionCode
from eli_kg.dialog import teaching
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import Request
from eli_kg.language.lexicon import name_key
from eli_kg.learning.knowledge import Knowledge
from eli_kg.learning.lessons import Lessons
from eli_kg.memory import GraphName
from eli_kg.vocab import ELI


class Amend(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        return request.amend != "condition"

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request, replies = ctx.request, services.replies
        name = request.asserted_name or ""
        if request.amend == "condition":
            word = services.nouns.find_word(name)
            if word is None or request.noun_phrase.color is None:
                return TurnOutcome(say=(replies.say("unknown_correction", heard=name),),
                                   decision=DecisionCode.REFUSE_UNKNOWN_WORD)
            Knowledge(services.memory, services.patient).require_color(word.iri, ELI[request.noun_phrase.color])
            return TurnOutcome(say=(replies.say("condition_told", name=word.label, color=request.noun_phrase.color),),
                               decision=DecisionCode.LEARN_CONDITION, lexicon_changed=True)
        target = next((o for o in ctx.state.focus if o in ctx.scene.objects), None)
        view = ctx.scene.objects.get(target) if target is not None else None
        if view is None or view.model is None:
            return TurnOutcome(say=(replies.say("no_model_used"),), decision=DecisionCode.REFUSE_NO_MODEL_USED)
        old = view.model.name
        if request.amend == "not_view":
            if name_key(old) != name_key(name):
                return TurnOutcome(say=(replies.say("not_that_name", name=name, old=old),),
                                   decision=DecisionCode.REFUSE_NO_MODEL_USED)
            services.memory.remove(GraphName.MODELS, (view.model.model, None, None))
            return TurnOutcome(say=(replies.say("view_removed", name=old),), decision=DecisionCode.LEARN_NOT_VIEW,
                               models_changed=True)
        refused = teaching.refuse_name(services, name, turn.reserved)
        if refused is not None:
            return refused
        word = services.nouns.find_word(name)
        new_word = word is None
        if word is None:
            word = services.nouns.add_name(name, ctx.at)
        services.memory.remove(GraphName.MODELS, (view.model.model, ELI.namesWord, None))
        services.memory.add(GraphName.MODELS, [(view.model.model, ELI.namesWord, word.iri)])
        return TurnOutcome(say=(replies.say("renamed", name=word.label, old=old),), decision=DecisionCode.LEARN_RENAME,
                           change=StateChange(focus=target), lexicon_changed=new_word, models_changed=True)


class Forget(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request, replies = ctx.request, services.replies
        if request.forget == "verb":
            verb = request.verb or ""
            procedure = services.procedures.by_verb(verb)
            if procedure is None:
                return TurnOutcome(say=(replies.say("forget_no_verb", verb=verb),), decision=DecisionCode.REFUSE_UNKNOWN_WORD)
            word = services.nouns.find_word(verb)
            services.procedures.discard(procedure.iri)
            if word is not None:
                services.memory.remove(GraphName.LEXICON, (word.iri, None, None))
            return TurnOutcome(say=(replies.say("forgot_verb", verb=verb),), decision=DecisionCode.LEARN_FORGET,
                               lexicon_changed=True)
        name = request.noun_phrase.name or ""
        models = [m for m in services.nouns.models() if name_key(m.name) == name_key(name)]
        if not models:
            return TurnOutcome(say=(replies.say("no_model", name=name),), decision=DecisionCode.REFUSE_UNKNOWN_WORD)
        for model in models:
            services.memory.remove(GraphName.MODELS, (model.model, None, None))
        return TurnOutcome(say=(replies.say("forgot_look", name=models[0].name),), decision=DecisionCode.LEARN_FORGET,
                           models_changed=True)


class Undo(Handler):
    asks_when_unsure = True

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        lessons = Lessons(services.memory)
        lesson = lessons.last()
        if lesson is None:
            return TurnOutcome(say=(services.replies.say("nothing_to_undo"),), decision=DecisionCode.REFUSE_NOTHING_TO_UNDO)
        lessons.undo(lesson, ctx.utterance, ctx.at)
        return TurnOutcome(say=(services.replies.say("undone", said=lesson.said),), decision=DecisionCode.UNDONE,
                           change=StateChange(), lexicon_changed=True, models_changed=True)


