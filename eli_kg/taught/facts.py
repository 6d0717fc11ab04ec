"""The clingo facts of taught rules for one decision: the rules compiled (read again only when
they changed in memory), what learned names are kinds of and whose they are, and the command
the request is about."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.clingo_runner import clingo_string
from eli_kg.memory import Memory
from eli_kg.memory.query_files import read_query
from eli_kg.reasoning.facts import name_term
from eli_kg.taught.compile import compile_rules, doing_atoms, load_cover
from eli_kg.taught.rule import ActionCover
from eli_kg.taught.store import RuleStore

_KNOWLEDGE = read_query(__file__, "scene_knowledge")
_DOING = read_query(__file__, "doing")


class TaughtFacts:
    """Reads the taught rules through memory; keeps the compiled text while their triples stay the same."""

    def __init__(self, memory: Memory, cover: ActionCover | None = None):
        self.store = RuleStore(memory)
        self.memory = memory
        self.cover = cover or load_cover()
        self._compiled: tuple[tuple[int, int], str] | None = None

    def program(self) -> str:
        """Every applied rule as clingo text (rules awaiting confirmation left out)."""
        signature = self.store.signature()
        if self._compiled is None or self._compiled[0] != signature:
            self._compiled = (signature, compile_rules(self.store.rules(), self.cover))
        return self._compiled[1]

    def atoms(self, utterance: URIRef | None) -> list[str]:
        program = self.program()
        if not program.strip():
            return []
        atoms = [program]
        kinds: set[str] = set()
        for row in self.memory.query(_KNOWLEDGE).rows:
            name, value = name_term(str(row["name"])), clingo_string(str(row["value"]))
            if str(row["what"]) == "kind":
                kinds.add(f"name_kind({name},{value}).")
                if row.get("label") is not None:
                    kinds.add(f"kind_label({value},{name_term(str(row['label']))}).")
            else:
                kinds.add(f"name_owner({name},{value}).")
        atoms += sorted(kinds)
        if utterance is not None:
            rows = self.memory.query(_DOING, {"utterance": utterance}).rows
            atoms += doing_atoms(sorted({str(row["command"]) for row in rows}))
        return atoms
