"""Speech into the same turn as typed text: recognition constrained by the live grammar.

The recognizer's JSGF is exported from the agent's grammar and lexicon, so a name learned
in one turn can be heard in the next; it is rebuilt only when the lexicon or the grammar
(an edited grammar file the agent reloaded) changes.
Misheard forms the user corrected ("offering" for aspirin) are mapped before parsing.
What only the recognizer's second hearing made out is passed on as unsure: the robot
asks "Did you say ...?" before it acts on it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

from eli_kg.dialog.agent import Agent
from eli_kg.dialog.record import TurnRecord
from eli_kg.language import Grammar, Lexicon, export_jsgf, load_dictation_words
from eli_kg.speech.asr import Heard, Recognizer, apply_misheard


class VoiceInput:
    """One recognizer for one agent, kept in step with the agent's lexicon."""

    def __init__(self, agent: Agent):
        self.agent = agent
        self._dictation = load_dictation_words()
        self._lexicon: Lexicon | None = None
        self._grammar: Grammar | None = None
        self._recognizer: Recognizer | None = None

    def recognizer(self) -> Recognizer:
        lexicon, grammar = self.agent.lexicon, self.agent.grammar
        if self._recognizer is None or lexicon != self._lexicon or grammar is not self._grammar:
            jsgf = export_jsgf(grammar, lexicon, self._dictation)
            self._recognizer = Recognizer(jsgf) if self._recognizer is None else self._recognizer.with_grammar(jsgf)
            self._lexicon, self._grammar = lexicon, grammar
        return self._recognizer

    def hear_file(self, path: Path) -> Heard:
        """What the robot heard in a recording, with corrected mishearings mapped."""
        return self._mapped(self.recognizer().recognize_file(path))

    def turn_from_file(self, path: Path) -> TurnRecord:
        heard = self.hear_file(path)
        return self.agent.turn(str(path), heard=heard.text, unsure=heard.second_hearing)

    def _mapped(self, heard: Heard) -> Heard:
        return replace(heard, text=apply_misheard(heard.text, self.agent.lexicon.misheard))

    def listen(self) -> Iterator[TurnRecord]:
        """Turns from the microphone, one utterance at a time, until interrupted."""
        from eli_kg.speech.microphone import listen_microphone

        while True:
            try:
                pcm = listen_microphone()
            except KeyboardInterrupt:
                return
            heard = self._mapped(self.recognizer().recognize_pcm(pcm))
            if heard.text:
                yield self.agent.turn(f"(spoken) {heard.text}", heard=heard.text, unsure=heard.second_hearing)
