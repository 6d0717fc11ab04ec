"""A whole ELI session: memory, the simulated robot, the supervisor, and the agent.

`Session.open(...)` builds every part from settings and files; `perform` plays the
simulated user's actions (`@point`, `@move`, `@clock`, ...); `say` runs one turn.
The CLI, the end-to-end tests and `eli bench turn` all use this.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from datetime import timedelta
from dataclasses import dataclass
from pathlib import Path

from rdflib import URIRef

from actuation.routines import ROUTINES
from actuation.scene import Scene, load_scene
from actuation.world import World
from eli_kg.calibration import default_homography
from eli_kg.clock import Clock
from eli_kg.dialog.agent import Agent
from eli_kg.commands import CommandTable
from eli_kg.dialog.context import Services
from eli_kg.dialog.record import TurnRecord
from eli_kg.replies import Replies
from eli_kg.dialog.state import forget_conversation, read_state
from eli_kg.dialog.script import ActionKind, ScriptError, ScriptLine, UserAction, Utterance
from eli_kg.embodiment import SimRobot
from eli_kg.language import Grammar
from eli_kg.last_good import LastGoodCopies
from eli_kg.learning.nouns import Nouns
from eli_kg.learning.procedures import ProcedureStore
from eli_kg.memory import Memory
from eli_kg.dialog.own_accord import Motivation, learned_on_table
from eli_kg.dialog.standing import pointed_turns, standing_turn
from eli_kg.paths import GRAMMAR_DIR, RULES_DIR, SCENES_DIR
from eli_kg.reasoning import Reasoner, RuleBook
from eli_kg.reasoning.facts import FactBuilder
from eli_kg.scene_bridge import SceneSnapshot
from eli_kg.supervisor.local import SupervisorLink


@dataclass
class Session:
    """Everything one conversation with the robot needs, opened and closed together."""

    memory: Memory
    robot: SimRobot
    agent: Agent
    clock: Clock
    supervisor: SupervisorLink | None
    warnings: tuple[str, ...] = ()  # broken files replaced by their last good copies at start
    motivation: Motivation | None = None  # own-accord offers (issue 17); None: --no-motivation (orders still hold)

    @classmethod
    def open(cls, scene: Scene | str | Path, memory: Memory, clock: Clock,
             supervisor: SupervisorLink | None, gui: bool = False,
             last_good: Path | None = None, motivation: bool = True) -> "Session":
        """With `last_good` (a folder), each rules and grammar file that loads is copied there,
        and a file that is broken at start is replaced by its copy (named in `warnings`);
        RulesError or GrammarError when a broken file has no copy. Without `motivation` the
        robot makes no offers of its own (`eli chat --no-motivation`), though it still carries
        out the standing orders the person gave; a broken data/motivation.toml is a
        MotivationSettingsError, rules/motivation.lp a RulesError."""
        rules = RuleBook(RULES_DIR, copies=LastGoodCopies(last_good / "rules") if last_good else None)
        grammar = Grammar.load(GRAMMAR_DIR, copies=LastGoodCopies(last_good / "grammar") if last_good else None)
        scene = scene if isinstance(scene, Scene) else load_scene(scene, SCENES_DIR)
        world = World(scene, gui=gui)
        robot = SimRobot(world, default_homography())
        services = Services(
            memory=memory, robot=robot, clock=clock, vetter=supervisor.client if supervisor else None,
            reasoner=Reasoner(rules), facts=FactBuilder(memory, robot.limits), replies=Replies.load(),
            commands=CommandTable.load(routines=ROUTINES), nouns=Nouns(memory), procedures=ProcedureStore(memory),
            motivation=Motivation(memory) if motivation else None,
        )
        forget_conversation(memory)  # a new conversation; what was learned stays
        agent = Agent(services, grammar, robot.look)
        return cls(memory, robot, agent, clock, supervisor, rules.start_warnings + grammar.warnings,
                   services.motivation)

    def say(self, text: str, heard: str | None = None) -> TurnRecord:
        record = self.agent.turn(text, heard)
        self.observe(record)
        return record

    def observe(self, record: TurnRecord) -> None:
        """After one of the person's turns: the motivation engine notes what was interesting."""
        if self.motivation is not None:
            self.motivation.observe(record, URIRef(record.turn) if record.turn else None,
                                    learned_on_table(self.agent.scene), self.clock.now().astimezone())

    def own_accord(self) -> TurnRecord | None:
        """The robot's chance to act of its own accord: one perception cycle (a look at the
        table), then the initiative sources (without motivation, the standing orders alone); a
        turn record with "utterance": null, or None."""
        self.agent.refresh_scene()
        if self.motivation is None:
            return standing_turn(self.agent.services, read_state(self.memory))
        return self.motivation.own_accord_turn(self.agent.services, self.agent.scene, read_state(self.memory),
                                               look=self.look_again)

    def look_again(self) -> SceneSnapshot:
        """A fresh perception even if nothing seems to have moved (looking for a missing object)."""
        self.robot.needs_look = True
        return self.agent.refresh_scene()

    def own_accord_after(self, action: UserAction, pointed: URIRef | None = None) -> tuple[TurnRecord, ...]:
        """The robot's chance after something the user did: a gesture that picked out `pointed`
        fires the orders waiting for one ("whenever I point at something, ...") and otherwise
        waits for its words; a clock step or a changed table is a perception cycle."""
        if action.kind is ActionKind.POINT:
            return self.pointed(pointed) if pointed is not None else ()
        own = self.own_accord()
        return (own,) if own is not None else ()

    def pointed(self, target: URIRef) -> tuple[TurnRecord, ...]:
        """The person pointed at `target`: each standing order waiting for a gesture, done to it."""
        return pointed_turns(self.agent, self.agent.services, read_state(self.memory), target)

    def perform(self, action: UserAction) -> URIRef | None:
        """One thing the simulated user does between utterances; for a gesture, the object
        perception took it to point at."""
        kind = action.kind
        if kind is ActionKind.POINT:
            return self.point_at(action.object_id or "")
        elif kind is ActionKind.MOVE:
            self.robot.move_object(action.object_id or "", action.x or 0.0, action.y or 0.0, action.yaw)
        elif kind is ActionKind.REMOVE:
            self.robot.remove_object(action.object_id or "")
        elif kind is ActionKind.CLOCK and action.time_of_day is not None:
            self.clock.advance_to_time_of_day(*action.time_of_day)
        elif kind is ActionKind.CLOCK:
            self.clock.advance(timedelta(seconds=action.seconds or 0.0))
        elif kind is ActionKind.SCENE:
            self.set_scene(load_scene(action.path or "", SCENES_DIR))
        else:
            raise ValueError(f"@{kind.value} is handled by the caller (it needs the speech recognizer)")
        return None

    def point_at(self, object_id: str) -> URIRef | None:
        """The user's hand points at a scene-file object; perception decides which object it was."""
        scene = self.agent.refresh_scene()
        if self.agent.percept is None:
            return None
        click = self.robot.user_points_at(object_id)
        target = scene.object_clicked(click) if click is not None else None
        self.agent.note_pointing(target, click if target is not None else None)
        return target

    def set_scene(self, scene: Scene) -> None:
        """The user clears the table and sets out another scene's objects."""
        self.robot.set_out(scene)

    def run_script(self, lines: Iterable[ScriptLine], hear: Callable[[Path], TurnRecord] | None = None,
                   on_action: Callable[[UserAction], None] | None = None,
                   source: str = "script") -> Iterator[TurnRecord]:
        """The turn of each utterance; other lines are user actions, performed in order.
        After each action (a clock step, an object moved: a perception cycle; a gesture, for
        the orders that wait for one) the robot gets its chance to act of its own accord, and
        what it says or does is yielded too. `hear` turns an `@say FILE` recording into a turn (without it @say is refused);
        `on_action` sees each other action just before it is performed. A recording that
        cannot be heard is a ScriptError naming `source` and the line."""
        for line in lines:
            item = line.item
            if isinstance(item, Utterance):
                yield self.say(item.text)
            elif item.kind is ActionKind.SAY and hear is not None:
                try:
                    record = hear(Path(item.path or ""))
                except ValueError as err:  # an unreadable recording (AudioError) or grammar
                    raise ScriptError(source, line.number, str(err)) from None
                self.observe(record)
                yield record
            else:
                if on_action is not None:
                    on_action(item)
                yield from self.own_accord_after(item, self.perform(item))

    def close(self) -> None:
        self.robot.close()
        if self.supervisor is not None:
            self.supervisor.close()
