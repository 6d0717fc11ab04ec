"""`eli bench turn`: typed utterance to reply and decision, with the clingo share.

20 objects on the table (one rendered frame, perceived once: rendering is excluded),
the scene graph rewritten every turn as a perception cycle would, memory on the embedded
store filled with lifelog-shaped triples to each size. Arm motion is excluded: routines
return at once from a still robot. Reports median and 99th percentile per size.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from rdflib import Literal, URIRef
from rdflib.term import Node

from actuation.body import Target
from actuation.routines import ROUTINES
from eli_kg.bench.memory import lifelog
from eli_kg.bench.perception import grid_scene
from eli_kg.clock import FixedClock
from eli_kg.dialog.agent import Agent
from eli_kg.commands import CommandTable
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.context import Services
from eli_kg.embodiment import ActionRecord, keep_hold
from eli_kg.replies import Replies
from eli_kg.language import Grammar
from eli_kg.learning.nouns import Nouns
from eli_kg.learning.procedures import ProcedureStore
from eli_kg.memory import GraphName, Memory
from eli_kg.reasoning import Reasoner, RuleBook
from eli_kg.reasoning.decide import Decision
from eli_kg.reasoning.facts import FactBase, FactBuilder, RuleLimits
from perception.types import Percept

UTTERANCES = (
    "Eli, what color is the object on the left?",
    "Eli, grab the blue thing.",
    "Eli, how many red things do you see?",
    "Eli, point at the big green object.",
    "Eli, what is the object in the middle?",
    "Eli, grab it.",
    "Eli, where is the smallest white thing?",
    "Eli, touch the object on the right.",
)


@dataclass
class StillRobot:
    """A robot whose routines take no time: the benchmark measures thinking, not moving."""

    limits: RuleLimits = field(default_factory=lambda: RuleLimits(68, 800, (0.0, 0.6)))
    holding: None = None  # nothing is ever held: its routines take no time

    def run(self, routine: str, target: Target | None, numbers: tuple[float, ...],
            target_iri: URIRef | None = None, may_release: Callable[[], bool] = keep_hold) -> ActionRecord:
        iri = str(target_iri) if target_iri else None
        if ROUTINES[routine].releases_to_person and not may_release():  # the release gate holds here too
            return ActionRecord(routine, iri, None, "failed", tuple(numbers), reason="not_released")
        return ActionRecord(routine, iri, None, "done", tuple(numbers))


class TimedReasoner(Reasoner):
    """The reasoner, adding up the seconds clingo spends (ground + solve)."""

    clingo_seconds = 0.0

    def decide(self, facts: FactBase) -> Decision:
        decision = super().decide(facts)
        self.clingo_seconds += decision.solve_seconds
        return decision


@dataclass(frozen=True)
class TurnTimes:
    triples: int
    median_ms: float
    p99_ms: float
    clingo_share: float
    publish_ms: float  # one perception cycle's rewrite of the scene graph
    definition_ms: float = 0.0  # a five-step verb defined in words: parsed and stored (issue 22)
    definition_cpu_ms: float = 0.0  # ... the CPU time of it (on a shared machine the wall time waits for a core)


def percept_of_20() -> Percept:
    """Render and perceive a 20-object table once."""
    from eli_kg.calibration import default_homography
    from actuation.world import World
    from perception.pipeline import perceive

    with World(grid_scene(20, "bench20")) as world:
        return perceive(world.render().rgb, default_homography().array)


def taught_rules(count: int) -> list[tuple[Node, Node, Node]]:
    """`count` taught prohibitions and general rules of the shapes people say, none about the
    bench's table ("never give me the aspirin 7"), so every decision weighs them all."""
    from eli_kg.taught.rule import Condition, RuleKind, TaughtRule
    from eli_kg.taught.store import rule_triples
    from eli_kg.learning.taught_vocab import RULE_NS

    triples: list[tuple[Node, Node, Node]] = []
    colours = ("red", "blue", "green", "white", "yellow")
    for i in range(count):
        if i % 4 == 3:  # about grabbing, and about a quality: every grab weighs all the general rules too
            rule = TaughtRule(RuleKind.FORBID, Condition((("name", f"aspirin {i}"), ("quality", "fragile"))),
                              action="hand_grab", sentence=f"Eli, don't touch the fragile aspirin {i}.", order=i + 1)
        elif i % 2:
            rule = TaughtRule(RuleKind.FORBID, Condition((("name", f"aspirin {i}"),)), action="hand_give",
                              sentence=f"Eli, never give me the aspirin {i}.", order=i + 1)
        else:
            rule = TaughtRule(RuleKind.PROPERTY, Condition((("color", colours[i % 5]), ("name", f"cup {i}"))),
                              quality="fragile", weight=80, sentence=f"Eli, cup {i} is usually fragile.", order=i + 1)
        triples += rule_triples(rule, URIRef(f"{RULE_NS}bench{i}"))
    return triples


def measure(percept: Percept, filler: int, turns: int, folder: Path, rules: int = 0, names: int = 0) -> TurnTimes:
    import random

    from eli_kg.bench.parse import made_up_names

    with Memory.open(str(folder / f"turn-{filler}-{rules}-{names}")) as memory:
        memory.add(GraphName.LIFELOG, lifelog(filler, 50).triples)
        memory.add(GraphName.LEXICON, taught_rules(rules))
        with memory.transaction():  # learned names the parser must index and every turn's lexicon read carries
            for name in made_up_names(names, random.Random(3)):
                Nouns(memory).add_name(name, Literal(FixedClock().now()))
        reasoner = TimedReasoner(RuleBook())
        robot = StillRobot()
        services = Services(memory=memory, robot=robot, clock=FixedClock(), vetter=None, reasoner=reasoner,
                            facts=FactBuilder(memory, robot.limits), replies=Replies.load(),
                            commands=CommandTable.load(), nouns=Nouns(memory), procedures=ProcedureStore(memory))
        looks = iter([percept])  # one perception cycle; a still robot has no reason to look again
        agent = Agent(services, Grammar.load(), lambda: next(looks, None))
        for text in UTTERANCES:  # warm-up: SPARQL parse caches, first clingo run
            agent.turn(text)
        cycles = []
        for _ in range(10):  # what one perception cycle costs in memory: the scene graph rewritten
            t0 = time.perf_counter()
            agent.bridge.publish(percept, services.nouns.models(), Literal(services.clock.now()))
            cycles.append(time.perf_counter() - t0)
        total = memory.count()
        reasoner.clingo_seconds = 0.0
        times: list[float] = []
        for i in range(turns):
            t0 = time.perf_counter()
            agent.turn(UTTERANCES[i % len(UTTERANCES)])
            times.append(time.perf_counter() - t0)
        times.sort()
        p99 = times[min(len(times) - 1, round(0.99 * (len(times) - 1)))]
        wall, cpu = definitions_ms(agent, max(5, turns // 4))
        return TurnTimes(total, statistics.median(times) * 1000, p99 * 1000, reasoner.clingo_seconds / sum(times),
                         statistics.median(cycles) * 1000, wall, cpu)


def definitions_ms(agent: Agent, count: int) -> tuple[float, float]:
    """Median ms (wall, CPU) of a five-step spoken definition, each of a new made-up verb (parse and store)."""
    import random

    from eli_kg.bench.parse import FIVE_STEP_DEFINITION, made_up_names

    verbs = made_up_names(count, random.Random(7))
    times, cpu = [], []
    for verb in verbs:
        t0, c0 = time.perf_counter(), time.thread_time()
        record = agent.turn(FIVE_STEP_DEFINITION.format(verb=verb.lower()))
        times.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
        if record.decision != DecisionCode.LEARN_VERB:
            raise RuntimeError(f"the definition of {verb} was not learned: {record.say}")
    return statistics.median(times) * 1000, statistics.median(cpu) * 1000


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sizes", default="1000,1000000", help="filler triples in memory, comma-separated")
    parser.add_argument("--turns", type=int, default=200, help="timed turns per size")
    parser.add_argument("--rules", default="0", help="taught rules in memory, comma-separated (each size is run with each)")
    parser.add_argument("--names", type=int, default=0,
                        help="learned names in the lexicon beside each nonzero count of taught rules (issue 21's target: 500)")


def run(args: argparse.Namespace) -> int:
    sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    rule_counts = [int(s) for s in args.rules.split(",") if s.strip()] or [0]
    percept = percept_of_20()
    print(f"turn: {len(percept.objects)} objects perceived; {args.turns} turns per size; arm motion and rendering excluded")
    print(f"{'triples':>10} {'rules':>6} {'names':>6} {'median ms':>10} {'p99 ms':>8} {'clingo share':>13} {'scene write ms':>15} "
          f"{'5-step definition ms':>21} {'(CPU ms)':>9}")
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for size in sizes:
            for count in rule_counts:
                names = args.names if count else 0
                row = measure(percept, size, args.turns, Path(folder), count, names)
                rows.append(row)
                print(f"{row.triples:>10} {count:>6} {names:>6} {row.median_ms:>10.2f} {row.p99_ms:>8.2f} {row.clingo_share:>12.0%} "
                      f"{row.publish_ms:>15.2f} {row.definition_ms:>21.2f} {row.definition_cpu_ms:>9.2f}", flush=True)
    print("a five-step verb defined in words, parsed and stored: target median <= 20 ms")
    if len(rows) > 1:
        print(f"ratio of medians, largest to smallest: {rows[-1].median_ms / rows[0].median_ms:.2f}")
    return 0
