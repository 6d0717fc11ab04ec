"""Procedures by talk (issue 22): several steps in one utterance, verbs defined and edited in words.

A sequence runs each step through the handler of that step's kind, exactly as if it had
been said alone (`Turn.about` a step utterance of its own in the dialog graph): the same
rules pick its object, the same supervisor vets it, the same planner checks its motion. A
step done to "each" or "all" of some objects resolves them all first (rules/questions.lp's
plural needs), then does the step to "it" with each in turn as the focus, left to right as
the person sees them unless said otherwise. A step that does not succeed stops the rest, and
the robot says where it stopped. A step that asks a question ("Do you mean this one?") leaves
the rest waiting: the answer settles that step, then `continue_after_answer` does the rest; asked
about one of several objects, the others after it wait too (eli_kg/dialog/each_waiting.py).
"""

from __future__ import annotations

from dataclasses import replace

from rdflib import Literal, URIRef
from rdflib.namespace import PROV

from eli_kg.decisions import DecisionCode
from eli_kg.dialog import acting, defining, each_waiting
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.describe import noun_phrase_words
from eli_kg.dialog.handlers.base import Handler, Turn
from eli_kg.dialog.state import StateChange, apply_change, read_state
from eli_kg.embodiment import ActionRecord
from eli_kg.interpret import PLACE_COMMAND, NounPhrase, Request, RequestKind, StepRequest, utterance_triples
from eli_kg.learning.versions import PROCTERMS
from eli_kg.memory import GraphName, as_iri
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.vocab import DIALOG_STATE_IRI, ELI

# What a step may end in and still let the next one run: it acted, or it answered.
_SUCCEEDED = frozenset({DecisionCode.ACT, DecisionCode.ANSWER, DecisionCode.ANSWER_YES, DecisionCode.ANSWER_NO,
                        DecisionCode.ANSWER_SAME, DecisionCode.SAID})


STEPWISE = frozenset({RequestKind.SEQUENCE, RequestKind.INSTEAD})  # requests that remember each step's act


def succeeded(outcome: TurnOutcome) -> bool:
    return outcome.decision in _SUCCEEDED and all(a.status == "done" for a in outcome.actions)


class Sequence(Handler):
    """'Grab the red thing and then give me the Tylenol', 'point at each bottle', 'extend your hand twice'."""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return True

    def handle(self, turn: Turn) -> TurnOutcome:
        return run_steps(turn, turn.ctx.request.steps, turn.ctx.request.unbounded)


def run_steps(turn: Turn, steps: tuple[StepRequest, ...], unbounded: bool, first: int = 0) -> TurnOutcome:
    """Each step in turn from `first` (the steps before it are done), as if said alone; the first
    that does not succeed stops the rest, and one that asks a question leaves the rest for the answer."""
    services, ctx = turn.services, turn.ctx
    replies = services.replies
    if unbounded:
        return TurnOutcome(say=(replies.say("unbounded"),), decision=DecisionCode.REFUSE_UNBOUNDED)
    unknown = next((s for s in steps if s.request.kind is RequestKind.UNKNOWN_VERB), None)
    if unknown is not None:  # never half a sequence for a verb nobody taught
        return TurnOutcome(say=(replies.say("unknown_step", step=unknown.request.verb),),
                           decision=DecisionCode.REFUSE_UNKNOWN_STEP)
    said: list[str] = []
    actions: list[ActionRecord] = []
    done = first
    for index in range(first, len(steps)):
        step = steps[index]
        step_ctx = _step_context(turn, ctx, index, step)
        if index and turn.handlers[step.request.kind].looks_at_table(step.request, services):
            step_ctx = replace(step_ctx, scene=turn.look())
        outcomes = _each(turn, step_ctx, step) if step.over is not None else [_one(turn, step_ctx)]
        for outcome in outcomes:
            said += outcome.say
            actions += outcome.actions
            if _asks_about(outcome, step_ctx.utterance):
                # the question stays asked; its answer does this step and then the rest (the last
                # step too: it has not failed, so no "I stopped before" while the question waits)
                return TurnOutcome(say=tuple(said), actions=tuple(actions), decision=outcome.decision,
                                   change=outcome.change)
            if not succeeded(outcome):
                return _stopped(turn, outcome, said, actions, done, step)
            if outcome.change.focus is not None:
                _focus(services, outcome.change.focus)
            if outcome.actions:
                remember_act(services, step_ctx.utterance)
            done += 1
    return TurnOutcome(say=tuple(said), actions=tuple(actions), decision=DecisionCode.ACT)


def _asks_about(outcome: TurnOutcome, utterance: URIRef) -> bool:
    """The step asked a question about itself ("which one?", "shall I do it anyway?"), which it
    will do once answered; a step done to each object keeps the objects after it waiting too."""
    change = outcome.change
    return change.ask is not None and not change.keep_pending and change.ask_utterance == utterance


def continue_after_answer(turn: Turn, step: URIRef, outcome: TurnOutcome) -> TurnOutcome:
    """After the answer to a question a step of a sequence asked: the steps after it, once the
    answer has done that step; otherwise the robot says that it stopped there. An answer that
    asks again about the same step (\"the other one?\") leaves the rest waiting still."""
    services = turn.services
    dialog = services.memory.graph(GraphName.DIALOG)
    parent, number = dialog.value(step, PROV.wasDerivedFrom), dialog.value(step, PROCTERMS.stepNumber)
    if parent is None or not isinstance(number, Literal) or (outcome.change.ask is not None and
                                                             outcome.change.ask_utterance == step):
        return outcome  # not a step of a sequence, or still asking about it
    sequence = turn.history.request_of(as_iri(parent))
    asked = int(number.toPython())  # 1 the first: the index of the step after it
    left = each_waiting.waiting(services.memory, step)  # a step done to each: the objects after this one
    if sequence.kind not in STEPWISE or (asked >= len(sequence.steps) and left is None):
        return outcome  # the last step: nothing waits
    if left is not None:
        each_waiting.clear(services.memory, step)
    # "no" to a question about one of several objects leaves that one out; the others are done
    skipped = left is not None and outcome.decision is DecisionCode.DECLINED
    if not succeeded(outcome) and not skipped:
        where = services.replies.say("stopped_at", step=sequence.steps[asked - 1].text or
                                     services.replies.say("stopped_step"))
        return replace(outcome, say=outcome.say + (where,))
    if outcome.change.focus is not None and not skipped:
        _focus(services, outcome.change.focus)  # "it" in the next step is what this one acted on
    if outcome.actions:
        remember_act(services, step)
    ctx = replace(turn.ctx, utterance=as_iri(parent), request=sequence, state=read_state(services.memory))
    said, actions = list(outcome.say), list(outcome.actions)
    if left:
        step_ctx = _step_context(turn, ctx, asked - 1, sequence.steps[asked - 1])
        for done in _each_of(turn, replace(step_ctx, scene=turn.look()), left):
            said += done.say
            actions += done.actions
            if _asks_about(done, step):  # another of them asks: the rest wait again
                return TurnOutcome(say=tuple(said), actions=tuple(actions), decision=done.decision, change=done.change)
            if not succeeded(done):
                return _stopped(turn, done, said, actions, asked, sequence.steps[asked - 1])
            if done.actions:
                remember_act(services, step)
    if asked >= len(sequence.steps):
        return TurnOutcome(say=tuple(said), actions=tuple(actions), decision=DecisionCode.ACT)
    rest = run_steps(turn.about(replace(ctx, state=read_state(services.memory))), sequence.steps,
                     sequence.unbounded, first=asked)
    return replace(rest, say=tuple(said) + rest.say, actions=tuple(actions) + rest.actions)


def _stopped(turn: Turn, outcome: TurnOutcome, said: list[str], actions: list[ActionRecord], done: int,
             step: StepRequest) -> TurnOutcome:
    """Where a sequence stopped, said after what the step itself said (a question stays asked)."""
    replies = turn.services.replies
    if done == 0:
        return replace(outcome, say=tuple(said), actions=tuple(actions))
    where = replies.say("stopped_at", step=step.text or replies.say("stopped_step"))
    change = replace(outcome.change, focus=None)
    return TurnOutcome(say=tuple(said) + (where,), actions=tuple(actions), decision=DecisionCode.STOPPED_MIDWAY,
                       change=change)


def _step_context(turn: Turn, ctx: TurnContext, index: int, step: StepRequest) -> TurnContext:
    """A step as an utterance of its own (its slots and query pattern in the dialog graph)."""
    memory = turn.services.memory
    iri = URIRef(f"{ctx.utterance}/step/{index + 1}")
    if (iri, ELI.text, None) not in memory.graph(GraphName.DIALOG):
        memory.add(GraphName.DIALOG, utterance_triples(iri, step.text, step.text, dict(step.slots), step.request,
                                                       ctx.at) + [(iri, PROV.wasDerivedFrom, ctx.utterance),
                                                                  (iri, PROCTERMS.stepNumber, Literal(index + 1))])
    return replace(ctx, utterance=iri, request=step.request, state=read_state(memory))


def _one(turn: Turn, ctx: TurnContext) -> TurnOutcome:
    return turn.handlers[ctx.request.kind].handle(turn.about(ctx))


def _each(turn: Turn, ctx: TurnContext, step: StepRequest) -> list[TurnOutcome]:
    """The step done to each object that fits, in the order said; none fits: said so."""
    services = turn.services
    over = step.over or NounPhrase()
    members = members_of(turn, ctx, over, step.order)
    if not members:
        description = noun_phrase_words(services.replies, replace(over, pronoun=False))
        return [TurnOutcome(say=(services.replies.say("none_each", description=_plural(services, over, description)),),
                            decision=DecisionCode.NONE_EACH)]
    return _each_of(turn, ctx, members)


def _each_of(turn: Turn, ctx: TurnContext, members: list[URIRef]) -> list[TurnOutcome]:
    """The step done to each of `members` in turn (ctx.scene the look for the first), until one
    does not succeed; one that asks a question keeps the members after it for the answer."""
    services = turn.services
    outcomes: list[TurnOutcome] = []
    for n, member in enumerate(members):
        _focus(services, member)
        scene = turn.look() if n else ctx.scene
        if member not in scene.objects:  # it went while the others were done
            outcomes.append(TurnOutcome(say=(services.replies.say("member_gone"),), decision=DecisionCode.NONE_EACH))
            break
        outcome = _one(turn, replace(ctx, scene=scene, state=read_state(services.memory)))
        outcomes.append(outcome)
        if _asks_about(outcome, ctx.utterance):
            each_waiting.keep(services.memory, ctx.utterance, members[n + 1:])
            break
        if not succeeded(outcome):
            break
    return outcomes


def members_of(turn: Turn, ctx: TurnContext, over: NounPhrase, order: str) -> list[URIRef]:
    """Every object the noun phrase fits (the rules' plural reading), left to right or right to left."""
    services = turn.services
    probe = URIRef(f"{ctx.utterance}/set")
    if (probe, ELI.text, None) not in services.memory.graph(GraphName.DIALOG):
        services.memory.add(GraphName.DIALOG, utterance_triples(probe, "", "", {}, Request(RequestKind.QUESTION, over),
                                                                ctx.at))
    decision = services.reasoner.decide(services.facts.build(probe, ("plural",)))
    if decision.kind is DecisionKind.NONE and not decision.candidates:
        return []
    seen = [c for c in decision.candidates if c in ctx.scene.objects]

    def x_of(iri: URIRef) -> float:
        xy = ctx.scene.objects[iri].detected.table_xy
        return xy[0] if xy is not None else 0.0

    return sorted(seen, key=x_of, reverse=order == "right_to_left")


def _plural(services: Services, over: NounPhrase, description: str) -> str:
    """'any blue things' from 'a blue thing': the words the person used, as a plural."""
    words = description.split()
    if words and words[0] in ("a", "an", "the", "any"):
        words = words[1:]
    if words:
        words[-1] = services.replies.plural(words[-1])
    return " ".join(["any"] + words)


def _focus(services: Services, target: URIRef) -> None:
    """`target` becomes "it" for the next step, at once (the turn's own change comes later)."""
    memory = services.memory
    apply_change(memory, read_state(memory), StateChange(focus=target, keep_pending=True))


def remember_act(services: Services, utterance: URIRef) -> None:
    """The last utterance (or step) that moved the arm: what "no, ... instead" corrects."""
    memory = services.memory
    memory.remove(GraphName.DIALOG, (DIALOG_STATE_IRI, PROCTERMS.lastAct, None))
    memory.add(GraphName.DIALOG, [(DIALOG_STATE_IRI, PROCTERMS.lastAct, utterance)])


class Define(Handler):
    """'To knock on something, point at it and then extend your hand twice.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        allowed: frozenset[str] = frozenset()
        if turn.parser is not None and defining.VERB_WORDS_RULE in turn.parser.grammar.rules:
            rule = turn.parser.grammar.rules[defining.VERB_WORDS_RULE]
            allowed = frozenset(item.value or "" for item in rule.expansions)
        return defining.define_verb(turn.services, turn.ctx, turn.reserved, allowed)


class AddStep(Handler):
    """'Add: say done at the end.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return defining.add_steps(turn.services, turn.ctx)


class Meaning(Handler):
    """'What does poke mean?'"""

    asks_when_unsure = False

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return defining.explain(turn.services, turn.ctx.request.verb or "")


class UndoChange(Handler):
    """'Undo that change.'"""

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return defining.undo_change(turn.services)


class Say(Handler):
    """A step that says words ("say done")."""

    asks_when_unsure = False

    def looks_at_table(self, request: Request, services: Services) -> bool:
        return False

    def handle(self, turn: Turn) -> TurnOutcome:
        return TurnOutcome(say=(acting.said_words(turn.services, turn.ctx.request.words or ""),),
                           decision=DecisionCode.SAID)


class Instead(Handler):
    """'No, point at it instead': undo what the last action left changed, then do this."""

    def handle(self, turn: Turn) -> TurnOutcome:
        services, ctx = turn.services, turn.ctx
        replies = services.replies
        dialog = services.memory.graph(GraphName.DIALOG)
        last = dialog.value(DIALOG_STATE_IRI, PROCTERMS.lastAct)
        if last is None:
            return TurnOutcome(say=(replies.say("nothing_to_correct"),), decision=DecisionCode.REFUSE_NOTHING_DONE)
        kind = dialog.value(as_iri(last), ELI.requestKind)
        draft = ctx.state.open_procedure
        if draft is not None and dialog.value(DIALOG_STATE_IRI, PROCTERMS.lastShown) == last:
            services.procedures.drop_last_step(draft)  # shown wrong: the corrected steps take its place
        said: list[str] = []
        actions: list[ActionRecord] = []
        if kind is not None and str(kind) == RequestKind.PLACE.value:  # it moved something: put it back first
            back = Request(RequestKind.PLACE, NounPhrase(), command=PLACE_COMMAND, placement="back")
            undone = turn.handlers[RequestKind.PLACE].handle(turn.about(replace(ctx, request=back)))
            if not succeeded(undone):
                return undone
            said.append(replies.say("put_back_first"))
            actions += undone.actions
            if undone.change.focus is not None:
                _focus(services, undone.change.focus)
            ctx = replace(ctx, scene=turn.look(), state=read_state(services.memory))
        outcome = run_steps(turn.about(ctx), ctx.request.steps, ctx.request.unbounded)
        return replace(outcome, say=tuple(said) + outcome.say, actions=tuple(actions) + outcome.actions)
