"""The agent: one `turn(utterance) -> TurnRecord`, in one direction (DESIGN.md).

parse -> interpret -> perceive (when the request is about the table) -> decide -> vet ->
act -> remember -> reply. Deciding, vetting and acting are the request's handler's
(`dialog/handlers/`, one registry by request kind). The CLI, the tests and the benchmarks
all drive this same call; all state between turns is in memory.
"""

from __future__ import annotations

import time
import uuid
from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path

from rdflib import Literal, URIRef
from rdflib.namespace import XSD

from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services, TurnContext, TurnOutcome
from eli_kg.dialog.handlers import HANDLERS, Turn
from eli_kg.dialog.handlers.procedure import STEPWISE, remember_act
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.watch import FileWatch
from eli_kg.dialog.state import DialogState, StateChange, apply_change, forget_conversation, read_state
from eli_kg.interpret import Request, request_from_slots, utterance_triples, with_nouns
from eli_kg.language import Grammar, Lexicon, ParseResult, Parser, lexicon_from_graph
from eli_kg.language.closest import closest_sentence, with_attention
from eli_kg.language.grammar import REPLY_RULE, Word
from eli_kg.learning.lessons import Lessons, is_lesson, net_changes
from eli_kg.memory import GraphName
from eli_kg.memory.query_files import read_query
from eli_kg.paths import GRAMMAR_DIR
from eli_kg.scene_bridge import SceneBridge, SceneSnapshot
from eli_kg.taught.because import record_turn
from eli_kg.vocab import UTTERANCE_NS
from perception.types import Click, Percept

_SLOTS_OF = read_query(__file__, "utterance_slots")
_SHARED_LEARNING = read_query(__file__, "shared_learning")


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
        self._shared_seen = self._shared_learning()
        self.scene = SceneSnapshot({})

    # -- the turn ------------------------------------------------------------------
    def turn(self, utterance: str, heard: str | None = None, *, unsure: bool = False) -> TurnRecord:
        """One utterance: typed (`heard` None) or the recognizer's text. With `unsure` (speech
        made out only on a second hearing) a request that would act or teach is asked about
        first ("Did you say ...?") and done on "yes"."""
        started = time.perf_counter()
        services, memory = self.services, self.services.memory
        heard_text = utterance if heard is None else heard
        warnings = self._reload_edited_files()
        self._notice_shared_learning()
        # parse
        state = read_state(memory)
        result = self._parser.parse(heard_text, expecting_answer=state.pending is not None) \
            if heard_text.strip() else None  # nothing heard (speech outside the grammar): not for Eli
        if result is None or result.ignored or (heard is not None and _spoken_answer_unasked(result, state.pending)):
            return TurnRecord(utterance, heard_text, {}, "", (), DecisionCode.IGNORED, warnings=warnings)
        if not result.ok:
            return self._not_understood(utterance, heard_text, result, state, warnings)
        # interpret
        return self._carry_out(utterance, heard_text, result.meaning, dict(result.slots), state, warnings, started,
                               unsure, result.nouns)

    def own_turn(self, slots: Mapping[str, str], focus: URIRef) -> TurnRecord:
        """A request the robot makes of its own accord, as if the person had said it about
        `focus` ("it"): a standing order's "grab it" when the person points. It runs as any turn
        does (the same handler, rules and supervisor); its record has "utterance": null."""
        started, memory = time.perf_counter(), self.services.memory
        with memory.transaction():
            apply_change(memory, read_state(memory), StateChange(focus=focus, keep_pending=True))
        return self._carry_out(None, "", slots, dict(slots), read_state(memory), (), started, False)

    def _carry_out(self, utterance: str | None, heard_text: str, slots: Mapping[str, str],
                   said_slots: dict[str, str], state: DialogState, warnings: tuple[str, ...], started: float,
                   unsure: bool, nouns: Mapping[str, str] | None = None) -> TurnRecord:
        """Interpret the slots and do the rest of the turn: perceive, decide, vet, act, remember.
        `nouns`: the shape nouns as said (ParseResult.nouns), for asking back in the person's words."""
        services, memory = self.services, self.services.memory
        # the paper's slots, and the shape noun the frame leaves out (meant, and as said)
        request = with_nouns(request_from_slots(slots), nouns or {})
        handler = HANDLERS[request.kind]
        parsed = time.perf_counter()
        # perceive, when the request is about the table
        if handler.looks_at_table(request, services):
            self.refresh_scene()
        at = Literal(services.clock.now(), datatype=XSD.dateTime)
        iri = URIRef(UTTERANCE_NS + uuid.uuid4().hex)
        turn = Turn(services, TurnContext(iri, request, state, self.scene, at), self.reserved, HANDLERS, self,
                    self.refresh_scene, self._parser)
        # A pointing gesture counts for this utterance only, so it cannot wait for a "yes".
        confirm = unsure and handler.asks_when_unsure and self.scene.pointed is None
        with memory.transaction():  # a turn that fails leaves no trace, not even its utterance
            memory.add(GraphName.DIALOG, utterance_triples(iri, utterance or "", heard_text, slots, request, at))
            # decide, vet, act: the handler's (handlers/), through the rules and the supervisor
            with memory.recording() as writes:  # what a lesson changes, so "that's wrong" can undo it
                outcome = self._confirm_heard(turn, heard_text) if confirm else handler.handle(turn)
            if outcome.actions and request.kind not in STEPWISE:
                remember_act(services, iri)  # what "no, ... instead" would correct (steps keep their own)
            if is_lesson(outcome.decision):
                Lessons(memory).record(outcome.decision, iri, at, " ".join(outcome.say), net_changes(writes))
            # remember, and why it was decided (for "why?")
            record_turn(memory, iri, request.kind.value, outcome.decision, " ".join(outcome.say), at, outcome.because)
            apply_change(memory, state, outcome.change)
            if self.scene.pointed is not None:
                self.bridge.point(None, None)  # a gesture counts for one utterance
        self.scene = replace(self.scene, pointed=None)
        if outcome.lexicon_changed:
            self._parser = self._parser.with_lexicon(self._learned(outcome))
        if outcome.models_changed:
            self._models_dirty = True
        if outcome.lexicon_changed or outcome.models_changed:
            self._shared_seen = self._shared_learning()  # this robot's own lesson is not news to it
        # reply
        unreachable = memory.unreachable()
        if unreachable is not None:  # the turn went on from this robot's copy of memory
            warnings += (unreachable,)
        timings = {"parse": parsed - started, "total": time.perf_counter() - started}
        return TurnRecord(utterance, heard_text, said_slots, " ".join(outcome.say), outcome.actions,
                          outcome.decision, timings, warnings, turn=str(iri))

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

    def _shared_learning(self) -> int:
        rows = self.services.memory.query(_SHARED_LEARNING).rows
        return int(rows[0]["n"]) if rows else 0

    def _notice_shared_learning(self) -> None:
        """Another robot on the same memory may have learned a name, a verb or a look since this
        robot's last turn: then the parser takes the lexicon as it is now and the scene is
        matched against the models afresh, so what one robot was taught the others know at once."""
        seen = self._shared_learning()
        if seen == self._shared_seen:
            return
        lexicon = self._lexicon()
        if lexicon != self._parser.lexicon:
            self._parser = self._parser.with_lexicon(lexicon)
        if self.scene.pointed is not None:
            return  # a fresh look now would drop the pending gesture: match the scene next turn
        self._shared_seen = seen
        self._models_dirty = True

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

    def _learned(self, outcome: TurnOutcome) -> Lexicon:
        """The lexicon after a turn that taught words: the turn's own words added, or read afresh."""
        if not outcome.learned_words:
            return self._lexicon()
        lexicon = self._parser.lexicon
        for word in outcome.learned_words:
            lexicon = lexicon.with_word(word)
        return lexicon

    def _lexicon(self) -> Lexicon:
        return lexicon_from_graph(self.services.memory.graph(GraphName.LEXICON))

    def _not_understood(self, utterance: str, heard_text: str, result: ParseResult, state: DialogState,
                        warnings: tuple[str, ...]) -> TurnRecord:
        """Outside the grammar: offer the nearest sentence it has ("Did you mean ...?"), which "yes"
        carries out as if it had been said; with none near enough, name the first word that did not
        fit. The parser's own word-level error is kept in the turn record either way."""
        services = self.services
        closest = closest_sentence(self._parser, heard_text)
        meant = self._parser.parse(with_attention(self._parser, closest.sentence)) if closest else None
        if closest is None or meant is None or not meant.ok:
            key = "not_understood" if result.first_bad_word else "not_understood_end"
            say = services.replies.say(key, word=result.first_bad_word or "")
            return TurnRecord(utterance, heard_text, {}, say, (), DecisionCode.NOT_UNDERSTOOD, warnings=warnings,
                              parse_error=result.error)
        slots = meant.meaning
        at = Literal(services.clock.now(), datatype=XSD.dateTime)
        iri = URIRef(UTTERANCE_NS + uuid.uuid4().hex)
        with services.memory.transaction():  # kept as if heard so, to be done on "yes"
            services.memory.add(GraphName.DIALOG, utterance_triples(iri, utterance, closest.sentence, slots,
                                                                    request_from_slots(slots), at))
            apply_change(services.memory, state, StateChange(ask="heard", ask_utterance=iri))
        say = services.replies.say("did_you_mean", sentence=closest.sentence)
        return TurnRecord(utterance, heard_text, {}, say, (), DecisionCode.NOT_UNDERSTOOD, warnings=warnings,
                          parse_error=result.error)

    def _confirm_heard(self, turn: Turn, heard_text: str) -> TurnOutcome:
        """Speech made out only on a second hearing: ask before acting on it."""
        return TurnOutcome(say=(self.services.replies.say("heard_unsure", heard=heard_text),),
                           decision=DecisionCode.ASK_HEARD,
                       change=StateChange(ask="heard", ask_utterance=turn.ctx.utterance))

    def request_of(self, utterance: URIRef) -> Request:
        """Re-read an earlier utterance's request from its slots in the dialog graph."""
        rows = self.services.memory.query(_SLOTS_OF, {"utterance": utterance}).rows
        return request_from_slots({str(row["name"]): str(row["value"]) for row in rows})


def _spoken_answer_unasked(result: ParseResult, pending: str | None) -> bool:
    """A spoken answer ("eli, the white thing") when nothing was asked: far more often speech
    to someone else that the recognizer's language model gave an "eli" it did not have than
    an answer, so it is left alone (typed, it gets "I didn't ask anything.")."""
    return pending is None and result.ok and result.tree is not None and result.tree.label == REPLY_RULE
