"""The agent: one `turn(utterance) -> TurnRecord`, in one direction (DESIGN.md).

parse -> interpret -> decide -> vet -> act -> remember. The CLI, the tests and the
benchmarks all drive this same call; all state between turns is in memory.
"""

from __future__ import annotations

import time
import uuid
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from eli_kg.dialog import acting, asking, item_kinds, teaching
from eli_kg.dialog.context import Outcome, Services, TurnContext
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.watch import FileWatch
from eli_kg.dialog.state import StateChange, apply_change, forget_conversation, read_state
from eli_kg.interpret import NounPhrase, Request, RequestKind, request_from_slots, utterance_triples
from eli_kg.language import Grammar, Lexicon, Parser, lexicon_from_graph
from eli_kg.language.grammar import Word
from eli_kg.memory import GraphName
from eli_kg.paths import GRAMMAR_DIR
from eli_kg.reasoning.decide import DecisionKind
from eli_kg.reasoning.facts import name_term
from eli_kg.scene_bridge import SceneBridge, SceneSnapshot
from perception.types import Click, Percept

UTTERANCE_BASE = "https://w3id.org/eli-kg/dialog/utterance/"
# What an unsure hearing is asked about before it is done: whatever acts or teaches.
# Questions are answered (a wrong answer harms nothing), and "stop" is never held up.
CONFIRMED_WHEN_UNSURE = frozenset({
    RequestKind.COMMAND, RequestKind.FACT, RequestKind.LEARNED_VERB, RequestKind.UNKNOWN_VERB,
    RequestKind.TEACH_OPEN, RequestKind.TEACH_FINISH, RequestKind.CORRECT, RequestKind.KIND,
})

_SLOTS_OF = """
PREFIX eli: <https://w3id.org/eli-kg/ns#>
SELECT ?name ?value WHERE { GRAPH <https://w3id.org/eli-kg/graph/dialog> {
  ?utterance eli:slot ?slot . ?slot eli:slotName ?name ; eli:slotValue ?value } }
"""


def reserved_words(grammar: Grammar) -> frozenset[str]:
    """Words a name may not be: the grammar's own words, except its built-in names."""
    names: set[str] = set()
    rule = grammar.rules.get("NAME")
    if rule is not None:
        for expansion in rule.expansions:
            names.update(item.text for item in expansion.items if isinstance(item, Word))
    return frozenset(grammar.vocabulary - names)


class Agent:
    """ELI's dialog manager over one memory, one robot body and one supervisor."""

    def __init__(self, services: Services, grammar: Grammar, look: Callable[[], Percept | None],
                 grammar_folder: Path = GRAMMAR_DIR):
        self.services = services
        self.grammar = grammar
        self._grammar_folder = grammar_folder
        self._grammar_watch = FileWatch(grammar_folder, "*.grammar")
        self._rules_watch = FileWatch(services.reasoner.rules.folder, "*.lp")
        self.reserved = reserved_words(grammar)
        self._look = look
        self._parser = Parser(grammar, self._lexicon())
        self.bridge = SceneBridge(services.memory)
        self._percept: Percept | None = None
        self._models_dirty = True
        self.scene = SceneSnapshot({})
        self._handlers: dict[RequestKind, Callable[[TurnContext], Outcome]] = {
            RequestKind.COMMAND: self._command,
            RequestKind.QUERY: self._query,
            RequestKind.FACT: self._fact,
            RequestKind.ANSWER: self._answer,
            RequestKind.LEARNED_VERB: self._learned_verb,
            RequestKind.UNKNOWN_VERB: self._unknown_verb,
            RequestKind.TEACH_OPEN: self._teach_open,
            RequestKind.TEACH_FINISH: lambda ctx: teaching.finish_procedure(self.services, ctx, self.reserved),
            RequestKind.CORRECT: lambda ctx: teaching.correct_word(self.services, ctx),
            RequestKind.KIND: lambda ctx: item_kinds.tell_kind(self.services, ctx, self._rerun_pending),
            RequestKind.STOP: lambda ctx: Outcome(say=(self.services.replies.say("stopped"),), decision="stop"),
        }

    # -- the turn ------------------------------------------------------------------
    def turn(self, utterance: str, heard: str | None = None, *, unsure: bool = False) -> TurnRecord:
        """One utterance: typed (`heard` None) or the recognizer's text. With `unsure` (speech
        made out only on a second hearing) a request that would act or teach is asked about
        first ("Did you say ...?") and done on "yes"."""
        started = time.perf_counter()
        services, memory = self.services, self.services.memory
        heard_text = utterance if heard is None else heard
        warnings = self._reload_edited_files()
        if not heard_text.strip():  # nothing heard (speech outside the grammar): not for Eli
            return TurnRecord(utterance, heard_text, {}, "", (), "ignored", warnings=warnings)
        state = read_state(memory)
        result = self._parser.parse(heard_text, expecting_answer=state.pending is not None)
        if result.ignored:
            return TurnRecord(utterance, heard_text, {}, "", (), "ignored", warnings=warnings)
        if not result.ok:
            key = "not_understood" if result.first_bad_word else "not_understood_end"
            say = services.replies.say(key, word=result.first_bad_word or "")
            return TurnRecord(utterance, heard_text, {}, say, (), "not_understood", warnings=warnings)
        slots = dict(result.slots)
        request = request_from_slots(slots)
        parsed = time.perf_counter()
        if self._needs_scene(request):
            self.refresh_scene()
        at = Literal(services.clock.now(), datatype=XSD.dateTime)
        iri = URIRef(UTTERANCE_BASE + uuid.uuid4().hex)
        ctx = TurnContext(iri, request, state, self.scene, at)
        # A pointing gesture counts for this utterance only, so it cannot wait for a "yes".
        confirm = unsure and request.kind in CONFIRMED_WHEN_UNSURE and self.scene.pointed is None
        with memory.transaction():  # a turn that fails leaves no trace, not even its utterance
            memory.add(GraphName.DIALOG, utterance_triples(iri, utterance, heard_text, slots, request, at))
            outcome = self._confirm_heard(ctx, heard_text) if confirm else self._handlers[request.kind](ctx)
            apply_change(memory, state, outcome.change)
            if self.scene.pointed is not None:
                self.bridge.point(None, None)  # a gesture counts for one utterance
        self.scene = replace(self.scene, pointed=None)
        if outcome.lexicon_changed:
            self._parser = self._parser.with_lexicon(self._lexicon())
        if outcome.models_changed:
            self._models_dirty = True
        timings = {"parse": parsed - started, "total": time.perf_counter() - started}
        return TurnRecord(utterance, heard_text, slots, " ".join(outcome.say), outcome.actions,
                          outcome.decision, timings, warnings)

    def _reload_edited_files(self) -> tuple[str, ...]:
        """Pick up edits to rules/, grammar/ and ontology/; a broken file is named and the last
        good one kept."""
        warnings = [f"{problem}; keeping its previous triples" for problem in self.services.memory.reload_edited_ontology()]
        if self._rules_watch.changed():
            warnings += [f"{err}; keeping the previous rules" for err in self.services.reasoner.rules.reload()]
        if self._grammar_watch.changed():
            reloaded = Grammar.reload(self._grammar_folder, self.grammar)
            if reloaded.error is not None:
                err = reloaded.error
                warnings.append(f"{err.path}:{err.line}: {err.reason}; keeping the previous grammar")
            else:
                self.grammar = reloaded.grammar
                self.reserved = reserved_words(self.grammar)
                self._parser = Parser(self.grammar, self._parser.lexicon)
        return tuple(warnings)

    # -- perception ----------------------------------------------------------------
    def refresh_scene(self) -> SceneSnapshot:
        """Look again if the world may have changed; rewrite the scene graph if so."""
        percept = self._look()
        if percept is not None:
            self._percept = percept
        if self._percept is not None and (percept is not None or self._models_dirty):
            pointed = self.scene.pointed
            self.scene = self.bridge.publish(self._percept, self.services.nouns.models(),
                                             Literal(self.services.clock.now(), datatype=XSD.dateTime))
            self._models_dirty = False
            if self.scene.rearranged:
                forget_conversation(self.services.memory)  # "it" depends on the shared scene (Fig. 15)
            if pointed is not None and pointed in self.scene.objects:
                self.scene = replace(self.scene, pointed=pointed)
        return self.scene

    def _needs_scene(self, request: Request) -> bool:
        """Whether this request looks at the table (moving the arm out of the camera's view)."""
        if request.kind is RequestKind.COMMAND:
            spec = self.services.commands.commands.get(request.command or "")
            return spec is not None and spec.needs_object
        if request.kind in (RequestKind.TEACH_FINISH, RequestKind.CORRECT, RequestKind.STOP):
            return False
        if request.kind is RequestKind.TEACH_OPEN:
            return not request.noun_phrase.is_empty
        if request.kind is RequestKind.LEARNED_VERB:
            procedure = self.services.procedures.by_verb(request.verb or "")
            return procedure is not None and procedure.arity > 0
        if request.kind is RequestKind.UNKNOWN_VERB:
            return not request.noun_phrase.is_empty
        return True

    @property
    def lexicon(self) -> Lexicon:
        """The learned words the parser uses now."""
        return self._parser.lexicon

    @property
    def percept(self) -> Percept | None:
        """The last camera percept the scene graph was written from."""
        return self._percept

    def note_pointing(self, target: URIRef | None, click: Click | None) -> None:
        """The user's hand pointed at an object (perception chose `target`) for the next utterance."""
        self.bridge.point(target, click)
        self.scene = replace(self.scene, pointed=target)

    def _lexicon(self) -> Lexicon:
        return lexicon_from_graph(self.services.memory.graph(GraphName.LEXICON))

    # -- handlers ------------------------------------------------------------------
    def _needs(self, request: Request) -> tuple[str, ...]:
        commands = self.services.commands
        if request.kind is RequestKind.COMMAND:
            spec = commands.commands.get(request.command or "")
            return spec.needs if spec else ()
        if request.kind is RequestKind.QUERY:
            return commands.query_needs.get(request.query or "", ("unique",))
        if request.kind is RequestKind.LEARNED_VERB:
            return ("unique", "reach")
        return ("unique",)

    def _with_referent(self, ctx: TurnContext, pending_utterance: URIRef, extra: tuple[str, ...] = (),
                       from_utterance: bool = True) -> Outcome:
        """Resolve the object the request is about, then act on it or say why not."""
        services = self.services
        needs = self._needs(ctx.request)
        facts = services.facts.build(ctx.utterance if from_utterance else None, needs, extra)
        decision = services.reasoner.decide(facts)
        if decision.kind is DecisionKind.ACT and decision.target is not None:
            return self._act_on(ctx, decision.target)
        if decision.kind is DecisionKind.COUNT:
            return asking.answer_count(services, ctx, decision)
        np = ctx.request.noun_phrase
        if decision.kind is DecisionKind.NONE and (np.name or np.dictated):
            return self._missing_item(ctx, np.name or np.dictated or "")
        return acting.unresolved(services, ctx, decision, pending_utterance)

    def _act_on(self, ctx: TurnContext, target: URIRef) -> Outcome:
        request, services = ctx.request, self.services
        if request.kind is RequestKind.COMMAND:
            return acting.perform_command(services, ctx, services.commands.commands[request.command or ""], target)
        if request.kind is RequestKind.LEARNED_VERB:
            procedure = services.procedures.by_verb(request.verb or "")
            if procedure is None:
                return Outcome(say=(services.replies.say("dont_know_verb", verb=request.verb),), decision="unknown_verb")
            return acting.perform_learned(services, ctx, procedure, target)
        if request.kind is RequestKind.QUERY:
            return asking.answer_about(services, ctx, target)
        if request.kind is RequestKind.FACT:
            return teaching.name_object(services, ctx, target, self.reserved)
        if request.kind is RequestKind.UNKNOWN_VERB:
            return teaching.open_procedure(services, ctx, request.verb, target, 1, "dont_know_verb")
        return Outcome(say=(services.replies.say("cant_do"),), decision="unsupported")

    def _missing_item(self, ctx: TurnContext, name: str) -> Outcome:
        """A named item that is not seen: say so, and let the supervisor offer another."""
        services = self.services
        has_model = any(m.name.lower() == name.lower() for m in services.nouns.models())
        first = services.replies.say("no_model", name=name) if not has_model else \
            services.replies.say("none_seen", description=f"any {name}")
        action = ctx.request.command or ctx.request.verb or "hand_give"
        verdict = acting.vet(services, acting.proposal(services, ctx, action, name, None))
        if verdict.kind == "counter" and verdict.alternative:
            offer = services.replies.say("counter", drug_class=verdict.drug_class or "one", alternative=verdict.alternative)
            return Outcome(say=(first, offer), decision="counter",
                           change=StateChange(ask="offer", ask_utterance=ctx.utterance, offered_item=verdict.alternative))
        return Outcome(say=(first,), decision="none")

    def _command(self, ctx: TurnContext) -> Outcome:
        spec = self.services.commands.commands.get(ctx.request.command or "")
        if spec is None:
            return Outcome(say=(self.services.replies.say("cant_do"),), decision="unsupported")
        if not spec.needs_object:
            return acting.perform_command(self.services, ctx, spec, None)
        return self._with_referent(ctx, ctx.utterance)

    def _query(self, ctx: TurnContext) -> Outcome:
        return self._with_referent(ctx, ctx.utterance)

    def _fact(self, ctx: TurnContext) -> Outcome:
        refused = teaching.refuse_name(self.services, ctx.request.asserted_name or "", self.reserved)
        return refused if refused is not None else self._with_referent(ctx, ctx.utterance)

    def _learned_verb(self, ctx: TurnContext) -> Outcome:
        services = self.services
        procedure = services.procedures.by_verb(ctx.request.verb or "")
        if procedure is None:
            return Outcome(say=(services.replies.say("dont_know_verb", verb=ctx.request.verb),), decision="unknown_verb")
        if procedure.arity == 0:
            return acting.perform_learned(services, ctx, procedure, None)
        return self._with_referent(ctx, ctx.utterance)

    def _unknown_verb(self, ctx: TurnContext) -> Outcome:
        services, request = self.services, ctx.request
        if request.noun_phrase.is_empty:
            return teaching.open_procedure(services, ctx, request.verb, None, 0, "dont_know_verb0")
        decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",)))
        target = decision.target if decision.kind is DecisionKind.ACT else None
        return teaching.open_procedure(services, ctx, request.verb, target, 1, "dont_know_verb")

    def _teach_open(self, ctx: TurnContext) -> Outcome:
        services, request = self.services, ctx.request
        target = None
        if not request.noun_phrase.is_empty:
            decision = services.reasoner.decide(services.facts.build(ctx.utterance, ("unique",)))
            target = decision.target if decision.kind is DecisionKind.ACT else None
        arity = 1 if request.takes_object else 0
        return teaching.open_procedure(services, ctx, request.verb, target, arity,
                                       "teach_open" if arity else "teach_open0")

    def _confirm_heard(self, ctx: TurnContext, heard_text: str) -> Outcome:
        """Speech made out only on a second hearing: ask before acting on it."""
        return Outcome(say=(self.services.replies.say("heard_unsure", heard=heard_text),), decision="ask:heard",
                       change=StateChange(ask="heard", ask_utterance=ctx.utterance))

    def _answer(self, ctx: TurnContext) -> Outcome:
        """Yes / no / the other one / this one, to the robot's pending question."""
        services, state, answer = self.services, ctx.state, ctx.request
        if state.pending is None or state.pending_utterance is None:
            return Outcome(say=(services.replies.say("no_question"),), decision="no_question")
        pending = self.request_of(state.pending_utterance)
        pending_ctx = replace(ctx, request=pending)
        if state.pending == "heard":
            if answer.answer != "yes":
                return Outcome(say=(services.replies.say("say_again"),), decision="declined")
            return self._rerun_pending(ctx)  # as it was heard, as if it had been heard for sure
        if state.pending == "is_medicine":
            return item_kinds.answer_is_medicine(services, ctx, self._rerun_pending)
        if state.pending == teaching.RETEACH_QUESTION:
            return teaching.answer_reteach(services, pending_ctx, answer.answer == "yes")
        if state.pending == "offer":
            if answer.answer != "yes" or not state.offered_item:
                return Outcome(say=(services.replies.say("never_mind"),), decision="declined")
            offered = replace(pending, noun_phrase=NounPhrase(name=state.offered_item))
            return self._with_referent(replace(ctx, request=offered), state.pending_utterance,
                                       extra=(f"want(name,{name_term(state.offered_item)}).",), from_utterance=False)
        if answer.answer == "no" and not answer.noun_phrase.other:
            return Outcome(say=(services.replies.say("never_mind"),), decision="declined")
        extra = ("want(within_question).",) if state.pending == "which" and not answer.noun_phrase.other else ()
        facts = services.facts.build(ctx.utterance, self._needs(pending), extra)
        decision = services.reasoner.decide(facts)
        if decision.kind is DecisionKind.ACT and decision.target is not None:
            return self._act_on(pending_ctx, decision.target)
        return acting.unresolved(services, pending_ctx, decision, state.pending_utterance)

    def _rerun_pending(self, ctx: TurnContext) -> Outcome:
        """Carry out the request the pending question was about, as if it had just been said."""
        utterance = ctx.state.pending_utterance
        assert utterance is not None
        pending = self.request_of(utterance)
        return self._handlers[pending.kind](replace(ctx, request=pending, utterance=utterance))

    def request_of(self, utterance: URIRef) -> Request:
        """Re-read an earlier utterance's request from its slots in the dialog graph."""
        rows = self.services.memory.query(_SLOTS_OF, {"utterance": utterance}).rows
        return request_from_slots({str(row["name"]): str(row["value"]) for row in rows})
