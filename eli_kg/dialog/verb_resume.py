"""A learned verb one of whose steps asked a question (a graded rule's caution, "is Zorvex a
medicine?") goes on from that step once answered: the steps that ran before it are not run
again. How many ran is kept with the request in the dialog graph (eli:stepsDone), so the
answer may come after a restart too."""

from __future__ import annotations

from dataclasses import replace

from rdflib import Literal, URIRef

from eli_kg.dialog.context import Services, TurnOutcome
from eli_kg.memory import GraphName
from eli_kg.memory.query_files import read_query
from eli_kg.vocab import ELI

_STEPS_DONE = read_query(__file__, "steps_done")


def steps_done(services: Services, utterance: URIRef) -> int:
    """The steps of the verb `utterance` asked for that ran before its question; read once
    (a later question is counted afresh)."""
    rows = services.memory.query(_STEPS_DONE, {"utterance": utterance}).rows
    if not rows:
        return 0
    services.memory.remove(GraphName.DIALOG, (utterance, ELI.stepsDone, None))
    return max(int(str(row["done"])) for row in rows)


def resumable(outcome: TurnOutcome, utterance: URIRef, passed: int) -> TurnOutcome:
    """A stop that asks about `utterance` keeps how many steps had run before it."""
    change = outcome.change
    if change.ask is None or change.ask_utterance != utterance or passed == 0:
        return outcome
    return replace(outcome, change=replace(change, extra=change.extra + ((utterance, ELI.stepsDone, Literal(passed)),)))
