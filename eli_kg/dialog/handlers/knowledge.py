"""Facts told by talk and questions about them (issue 21, grammar/knowledge.grammar):
"the blue cup is Anna's", "Anna is my daughter", "the red pills are for the morning";
"whose cup is this?", "what are the red pills for?", "who is Anna?", "what is Advil?".

A fact is about what outlasts one look at the table (learning/knowledge.py): a bare name
("the pills") is its learned word; an object the rules pick is its visual model, or, with
none, a known look of it. Questions find the same things again.
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import BNode, URIRef

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting, teaching
from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange
from eli_kg.interpret import NounPhrase, Request, RequestKind, pattern_triples
from eli_kg.learning.kinds import ItemKinds
from eli_kg.learning.knowledge import ME, Knowledge, Told
from eli_kg.memory import GraphName
from eli_kg.memory.query_files import read_query
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.reasoning.knowledge_facts import SeenThing, seen_things, told_about
from eli_kg.vocab import ELI

_CLASS_LABEL = read_query(__file__, "class_label")


def bare_name(np: NounPhrase) -> str | None:
    """The name of a noun phrase that is a name alone ("the pills", "Advil"), else None."""
    name = np.name or np.dictated
    return name if name and NounPhrase(name=np.name, dictated=np.dictated) == np else None


def _object_things(turn: Turn, target: URIRef) -> tuple[URIRef, ...]:
    """What facts about the object `target` are kept on: its model and word, or its known look."""
    services = turn.services
    for seen in seen_things(services.memory, Knowledge(services.memory, services.patient)):
        if seen.obj == target:
            return seen.things
    return ()


class Tell(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        return request.person is None and bare_name(request.noun_phrase) is None

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request, replies = ctx.request, services.replies
        knowledge = Knowledge(services.memory, services.patient)
        if request.person is not None and request.kinship is not None:
            knowledge.tell_kin(request.person, request.kinship, ctx.at)
            return TurnOutcome(say=(replies.say("told_person", person=request.person, kinship=request.kinship),),
                               decision=DecisionCode.LEARN_PERSON)
        name = bare_name(request.noun_phrase)
        if name is not None:
            return self._tell(turn, self._word(turn, name), None)
        decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",)))
        if decision.kind is DecisionKind.ACT and decision.target is not None:
            return self.act_on(turn, decision.target)
        said = request.noun_phrase.name or request.noun_phrase.dictated
        if said and decision.kind is DecisionKind.NONE:
            target = self._described(turn)
            if target is not None:  # "the green mug", "mug" not known by sight: the green one, now a mug
                return self._learn_noun(turn, said, target)
            return self._tell(turn, self._word(turn, said), None)  # "the red pills" not on the table: the name itself
        return acting.unresolved(services, ctx, decision, ctx.utterance)

    @staticmethod
    def _described(turn: Turn) -> URIRef | None:
        """The one object the description picks without its noun ("the green mug": the green
        one), when it says more than the noun; None if it picks none or several."""
        services, ctx = turn.services, turn.ctx
        np = replace(ctx.request.noun_phrase, name=None, dictated=None)
        if np.is_empty or replace(np, owner=None).is_empty:
            return None
        described, asks = URIRef(f"{ctx.utterance}/described"), BNode()
        services.memory.add(GraphName.DIALOG, [(described, ELI.asks, asks), *pattern_triples(asks, np)])
        decision = services.reasoner.decide(services.facts.build(described, ("unique",)))
        return decision.target if decision.kind is DecisionKind.ACT else None

    def _learn_noun(self, turn: Turn, noun: str, target: URIRef) -> TurnOutcome:
        """The fact told of the object, and the noun learned as what it is called (a learned
        name, never a grammar word), unless it cannot be a name."""
        services, ctx = turn.services, turn.ctx
        learned = teaching.refuse_name(services, noun, turn.reserved) is None
        if learned:
            services.nouns.teach_name(noun, ctx.scene.objects[target].detected.features, ctx.at)
        outcome = self.act_on(turn, target)
        return replace(outcome, lexicon_changed=outcome.lexicon_changed or learned, models_changed=learned)

    def act_on(self, turn: Turn, target: URIRef) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        things = _object_things(turn, target)
        if things:
            return self._tell(turn, things[0], target)
        look = Knowledge(services.memory, services.patient).new_look(ctx.scene.objects[target].detected.features, ctx.at)
        return self._tell(turn, look, target)

    @staticmethod
    def _word(turn: Turn, name: str) -> URIRef:
        nouns = turn.services.nouns
        word = nouns.find_word(name)
        return (word or nouns.add_name(name, turn.ctx.at)).iri

    @staticmethod
    def _tell(turn: Turn, thing: URIRef, target: URIRef | None) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request, replies = ctx.request, services.replies
        knowledge = Knowledge(services.memory, services.patient)
        change = StateChange(focus=target)
        if request.owner is not None:
            knowledge.tell_owner(thing, request.owner, ctx.at)
            say = replies.say("told_mine") if request.owner == ME else replies.say("told_owner", owner=request.owner)
            return TurnOutcome(say=(say,), decision=DecisionCode.LEARN_OWNER, change=change, lexicon_changed=True)
        knowledge.tell_purpose(thing, request.purpose or "", ctx.at)
        return TurnOutcome(say=(replies.say("told_purpose", purpose=request.purpose),),
                           decision=DecisionCode.LEARN_PURPOSE, change=change, lexicon_changed=True)


class KnowQuestion(Handler):
    def looks_at_table(self, request: Request, services: Services) -> bool:
        return request.query in ("whose", "what_for", "what_is")

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        request, replies = ctx.request, services.replies
        knowledge = Knowledge(services.memory, services.patient)
        if request.query == "who":
            person = knowledge.person(request.person or "")
            if person is None or person.kinship is None:
                return TurnOutcome(say=(replies.say("dont_know_who", person=request.person),),
                                   decision=DecisionCode.ANSWER_UNTOLD)
            return TurnOutcome(say=(replies.say("who_is", person=person.label, kinship=person.kinship),),
                               decision=DecisionCode.ANSWER_TOLD)
        if request.query == "what_is":
            return self._what_is(turn)
        name = bare_name(request.noun_phrase)
        told, target = Told(), None
        if name is None or request.query == "whose":
            decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",)))
            if decision.kind is DecisionKind.ACT and decision.target is not None:
                target = decision.target
                told = self._told(turn, _object_things(turn, target))
            elif not (request.noun_phrase.name or request.noun_phrase.dictated) or decision.kind is not DecisionKind.NONE:
                return acting.unresolved(services, ctx, decision, ctx.utterance)
        if target is None:
            word = services.nouns.find_word(request.noun_phrase.name or request.noun_phrase.dictated or "")
            told = self._told(turn, (word.iri,) if word is not None else ())
        change = StateChange(focus=target)
        if request.query == "whose":
            if not told.owners:
                return TurnOutcome(say=(replies.say("dont_know_whose"),), decision=DecisionCode.ANSWER_UNTOLD,
                                   change=change)
            owner = told.owners[0]
            say = replies.say("whose_mine") if owner == ME else replies.say("whose_is", owner=owner)
            return TurnOutcome(say=(say,), decision=DecisionCode.ANSWER_TOLD, change=change)
        if not told.purposes:
            return TurnOutcome(say=(replies.say("dont_know_for"),), decision=DecisionCode.ANSWER_UNTOLD, change=change)
        return TurnOutcome(say=(replies.say("for_is", purpose=told.purposes[0]),), decision=DecisionCode.ANSWER_TOLD,
                           change=change)

    @staticmethod
    def _told(turn: Turn, things: tuple[URIRef, ...]) -> Told:
        services = turn.services
        told = Knowledge(services.memory, services.patient).told()
        return told_about(SeenThing(URIRef(""), things, None), told)

    @staticmethod
    def _what_is(turn: Turn) -> TurnOutcome:
        """'What is Advil?': what it was told to be; a name with no told kind is the paper's question."""
        services, ctx = turn.services, turn.ctx
        name = bare_name(ctx.request.noun_phrase) or ""
        word = services.nouns.find_word(name)
        kind = ItemKinds(services.memory).kind_of(word.iri) if word is not None else None
        rows = services.memory.query(_CLASS_LABEL, {"kind": kind}).rows if kind is not None else []
        if word is None or not rows:
            person = Knowledge(services.memory, services.patient).person(name)
            if person is not None and person.kinship is not None:
                return TurnOutcome(say=(services.replies.say("who_is", person=person.label, kinship=person.kinship),),
                                   decision=DecisionCode.ANSWER_TOLD)
            return turn.handlers[RequestKind.QUERY].handle(turn)
        return TurnOutcome(say=(services.replies.say("what_kind", name=word.label, kind=str(rows[0]["label"])),),
                           decision=DecisionCode.ANSWER_TOLD)
