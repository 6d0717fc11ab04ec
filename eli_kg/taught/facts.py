"""The clingo facts of taught rules for one decision: the rules compiled (read again only when
they changed in memory), what learned names are kinds of and whose they are, and the command
the request is about. Only the rules about that command (and the general rules, when one of
them is about a quality) are ground: a decision about something else is not slowed by them."""

from __future__ import annotations

from rdflib import URIRef

from eli_kg.clingo_runner import clingo_string
from eli_kg.memory import GraphName, Memory, as_iri
from eli_kg.memory.query_files import read_query
from eli_kg.clingo_runner import name_term
from eli_kg.taught.compile import compile_rules, doing_atoms, load_cover, rule_id
from eli_kg.taught.rule import ActionCover, RuleKind, TaughtRule
from eli_kg.taught.store import RuleStore

_KNOWLEDGE = read_query(__file__, "scene_knowledge")
_DOING = read_query(__file__, "doing")
_OVERRIDDEN = read_query(__file__, "overridden")


class TaughtFacts:
    """Reads the taught rules through memory; keeps the compiled text while their triples stay the same."""

    def __init__(self, memory: Memory, cover: ActionCover | None = None):
        self.store = RuleStore(memory)
        self.memory = memory
        self.cover = cover or load_cover()
        self._rules: tuple[tuple[int, int], tuple[TaughtRule, ...]] | None = None
        self._lexicon_changes: int | None = None  # Memory.changes of the lexicon when the rules were read
        self._compiled: dict[tuple[TaughtRule, ...], str] = {}  # the clingo text of a choice of the rules read

    def rules(self) -> tuple[TaughtRule, ...]:
        """Every applied rule (rules awaiting confirmation left out), read again only when changed:
        not even their signature is asked while this process has not written the lexicon since."""
        changes = self.memory.changes(GraphName.LEXICON)
        if self._rules is not None and changes is not None and changes == self._lexicon_changes:
            return self._rules[1]
        signature = self.store.signature()
        if self._rules is None or self._rules[0] != signature:
            self._rules, self._compiled = (signature, tuple(self.store.rules())), {}
        self._lexicon_changes = changes
        return self._rules[1]

    def program(self, doing: set[str], qualities: bool = False) -> str:
        """The rules about what is being done as clingo text, with the general rules when one
        of them is about a quality or the request is (`qualities`: "grab the fragile thing",
        "is the cup fragile?"); rules about other acts are left out of grounding."""
        rules = self.rules()
        about = [r for r in rules if r.kind is not RuleKind.PROPERTY and doing & set(self.cover.covers(r.action or ""))]
        if not about and not qualities:
            return ""
        if qualities or any(r.condition.value("quality") for r in about):
            about += [r for r in rules if r.kind is RuleKind.PROPERTY]
        chosen = sorted(about, key=lambda r: r.order)
        key = tuple(chosen)  # the rules themselves (frozen): equal rules, equal text
        if key not in self._compiled:
            self._compiled[key] = compile_rules(chosen, self.cover)
        return self._compiled[key]

    def atoms(self, utterance: URIRef | None, qualities: bool = False) -> list[str]:
        if utterance is None or not self.rules():  # no rules taught: nothing to say what the turn does
            return []
        doing = {str(row["command"]) for row in self.memory.query(_DOING, {"utterance": utterance}).rows}
        atoms = self.atoms_for(doing, qualities)
        return atoms + self.overridden(utterance) if atoms else atoms

    def overridden(self, utterance: URIRef | None) -> list[str]:
        """The graded rules the person said yes to setting aside for this request."""
        if utterance is None:
            return []
        rules = {r.iri: r for r in self.rules()}
        return [f"overridden({rule_id(rules[iri])})." for iri in
                (as_iri(row["rule"]) for row in self.memory.query(_OVERRIDDEN, {"utterance": utterance}).rows)
                if iri in rules]

    def atoms_for(self, doing: set[str], qualities: bool = False) -> list[str]:
        """The rules about doing these commands (and the general rules, with `qualities`), what
        names are, and doing/1 itself."""
        program = self.program(doing, qualities) if doing or qualities else ""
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
        return atoms + doing_atoms(sorted(doing))
