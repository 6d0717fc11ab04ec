"""`eli chat`: talk to the simulated robot, or replay a transcript of the paper's figures.

Interactive sessions get line editing and history (prompt_toolkit); `--script FILE`
replays utterances and `@` user actions; `--json` prints one turn record per line.
"""

from __future__ import annotations

import argparse
import queue
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, BinaryIO

from eli_kg.clingo_runner import RulesError
from eli_kg.clock import Clock
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.script import ActionKind, ScriptError, ScriptLine, UserAction, decode_text, load_script, parse_action
from eli_kg.dialog.session import Session
from eli_kg.language.grammar import GrammarError
from eli_kg.last_good import last_good_folder, user_data_folder
from eli_kg.memory import Memory, MemoryInputError
from eli_kg.memory.errors import StoreError
from eli_kg.memory_cli import MEMORY_HELP, ROBOT_HELP
from eli_kg.motivation.settings import MotivationSettingsError
from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.local import open_supervisor

if TYPE_CHECKING:  # speech (pocketsphinx) is imported only when speech is used
    from eli_kg.dialog.voice import VoiceInput


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scene", default="fig14", help="scene name under data/scenes/ or a TOML path (default fig14)")
    parser.add_argument("--memory", metavar="STORE", default=None, help=MEMORY_HELP)
    parser.add_argument("--robot", metavar="NAME", default=None, help=ROBOT_HELP)
    parser.add_argument("--script", type=Path, help="replay a transcript: utterances, @actions, # comments")
    parser.add_argument("--json", action="store_true", help="print one JSON turn record per utterance")
    parser.add_argument("--supervisor", metavar="HOST:PORT", help="use this supervisor (token in $ELI_SUPERVISOR_TOKEN) "
                                                                  "instead of starting one on loopback")
    parser.add_argument("--lifelog", type=Path, default=LIFELOG_DIR, help="lifelog folder of the local supervisor")
    parser.add_argument("--voice", action="store_true", help="take speech from the microphone")
    parser.add_argument("--speak", action="store_true", help="speak replies with espeak-ng")
    parser.add_argument("--gui", action="store_true", help="show the pybullet GUI when a display exists")
    parser.add_argument("--no-motivation", action="store_true",
                        help="make no offers of its own (no offers from habits, data/motivation.toml); "
                             "standing orders the person gives are still carried out")


def run(args: argparse.Namespace) -> int:
    """Every bad input (script, store, rules, grammar, ontology) is one line on stderr and
    status 2, with memory as it was; nothing here ends in a traceback."""
    try:
        lines = load_script(args.script) if args.script else None
    except (OSError, ScriptError) as err:
        print(f"eli chat: {err}", file=sys.stderr)
        return 2
    try:
        memory = Memory.open(args.memory, robot=args.robot)
    except MemoryInputError as err:
        print(f"eli chat: {err}", file=sys.stderr)
        return 2
    for problem in memory.ontology_problems:
        print(f"eli chat: warning: {problem}; keeping its previous triples", file=sys.stderr)
    session = None
    try:
        supervisor = open_supervisor(args.supervisor, args.lifelog)
    except (OSError, ValueError) as err:
        print(f"eli chat: cannot use the supervisor: {err}", file=sys.stderr)
        return _close(None, memory, 2)
    try:
        session = Session.open(args.scene, memory, Clock(), supervisor, gui=args.gui, last_good=last_good_folder(),
                               motivation=not args.no_motivation)
    except (RulesError, GrammarError, MemoryInputError, MotivationSettingsError) as err:
        supervisor.close()
        print(f"eli chat: {err}", file=sys.stderr)
        return _close(None, memory, 2)
    for warning in session.warnings:
        print(f"eli chat: warning: {warning}", file=sys.stderr)
    printer = _Printer(args.json, _speaker(args.speak))
    voice_input = _LazyVoice(session)
    try:
        if lines is not None:
            return _close(session, memory, _replay(session, lines, printer, voice_input, args.script))
        return _close(session, memory, _interactive(session, printer, args.voice, voice_input))
    except StoreError as err:  # the store failed under a turn (disk full): that turn left no trace
        print(f"eli chat: {err}", file=sys.stderr)
        return _close(session, memory, 2)


def _replay(session: Session, lines: list[ScriptLine], printer: "_Printer", voice_input: "_LazyVoice",
            script: Path) -> int:
    try:
        for record in session.run_script(lines, hear=voice_input.turn_from_file, on_action=printer.action,
                                         source=str(script)):
            printer.turn(record)
    except ScriptError as err:
        print(f"eli chat: {err}", file=sys.stderr)
        return 2
    return 0


def _close(session: Session | None, memory: Memory, status: int) -> int:
    """Close the session and memory; a store that cannot save (disk full) turns status into 2."""
    if session is not None:
        session.close()
    try:
        memory.close()
    except StoreError as err:
        print(f"eli chat: {err}", file=sys.stderr)
        return 2
    return status


class _Printer:
    """Prints turns for people (or as JSON lines) and speaks replies when asked."""

    def __init__(self, as_json: bool, speak: Callable[[str], bool] | None) -> None:
        self.as_json = as_json
        self.speak = speak

    def turn(self, record: TurnRecord) -> None:
        if self.as_json:
            print(record.to_json(), flush=True)
        else:
            for warning in record.warnings:
                print(f"eli: {warning}", file=sys.stderr)
            if record.utterance is not None:  # None: the robot speaks of its own accord
                print(f"You: {record.utterance}")
            for action in record.actions:
                where = f" -> {action.truth}" if action.truth else ""
                print(f"     <{action.routine}{where}{'' if action.status == 'done' else ': ' + action.status}>")
            if record.say:
                print(f"ELI: {record.say}")
            elif record.decision == DecisionCode.IGNORED:
                print("     (not addressed to Eli: ignored)")
            print(flush=True)
        if self.speak is not None and record.say:
            self.speak(record.say)

    def action(self, action: UserAction) -> None:
        if not self.as_json:
            print(f"     [{action.kind.value} {action.object_id or action.path or ''}".rstrip() + "]")


class _LazyVoice:
    """The recognizer is built (seconds of grammar compiling) only when speech is used."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self._voice: VoiceInput | None = None

    def turn_from_file(self, path: Path) -> TurnRecord:
        if self._voice is None:
            from eli_kg.dialog.voice import VoiceInput  # pocketsphinx only when speech is used

            self._voice = VoiceInput(self.session.agent)
        return self._voice.turn_from_file(path)


def _speaker(enabled: bool) -> Callable[[str], bool] | None:
    if not enabled:
        return None
    from eli_kg.speech.tts import Speaker

    return Speaker(enabled=True).speak


def _interactive(session: Session, printer: _Printer, voice: bool, voice_input: "_LazyVoice") -> int:
    if voice:
        from eli_kg.dialog.voice import VoiceInput
        from eli_kg.speech.microphone import MicrophoneUnavailable

        try:
            for record in VoiceInput(session.agent).listen():
                printer.turn(record)
        except MicrophoneUnavailable as err:
            print(str(err), file=sys.stderr)
            return 2
        return 0
    lines = _Lines(_prompt())
    while True:
        try:
            text = lines.next(IDLE_SECONDS)
        except (EOFError, KeyboardInterrupt):
            return 0
        if text is None:  # nothing said for a while: the robot's chance to act of its own accord
            _own_accord(session, printer)
            continue
        text = text.strip()
        if not text:
            continue
        if text.startswith("@"):
            try:
                action = parse_action(text)
                if action.kind is ActionKind.SAY:
                    printer.turn(voice_input.turn_from_file(Path(action.path or "")))
                else:  # a clock step, a changed table, a gesture: the robot's chance to act
                    for record in session.own_accord_after(action, session.perform(action)):
                        printer.turn(record)
            except (ValueError, KeyError) as err:
                print(f"     [{err}]")
            continue
        printer.turn(session.say(text))


IDLE_SECONDS = 30.0  # while waiting for input, the robot may speak of its own accord this often


def _own_accord(session: Session, printer: _Printer) -> None:
    record = session.own_accord()
    if record is not None:
        printer.turn(record)


class _Lines:
    """Input lines read on a thread of their own, so the session can act while it waits."""

    def __init__(self, read: Callable[[], str]) -> None:
        self._queue: queue.Queue[str | BaseException] = queue.Queue()
        self._read = read
        self._wanted = threading.Event()
        self._asked = False  # the reader is reading a line for us
        threading.Thread(target=self._reader, daemon=True).start()

    def _reader(self) -> None:
        while True:
            self._wanted.wait()
            self._wanted.clear()
            try:
                self._queue.put(self._read())
            except BaseException as err:  # EOF, ^C or a terminal error ends the session
                self._queue.put(err)
                return

    def next(self, timeout: float) -> str | None:
        """The next line, or None when none came within `timeout` seconds (asked again later)."""
        if not self._asked:
            self._asked = True
            self._wanted.set()
        try:
            item = self._queue.get(timeout=timeout)
        except queue.Empty:
            return None
        self._asked = False
        if isinstance(item, BaseException):
            raise EOFError from item
        return item


class _PipedLines:
    """Lines from a pipe, decoded one at a time: a line that is not UTF-8 is named and skipped."""

    def __init__(self, stream: BinaryIO) -> None:
        self.stream = stream
        self.number = 0

    def read(self) -> str:
        while True:
            raw = self.stream.readline()
            if not raw:
                raise EOFError
            self.number += 1
            try:
                return decode_text(raw, "standard input", self.number)
            except ScriptError as err:
                print(f"eli chat: {err}; line skipped", file=sys.stderr, flush=True)


def _prompt() -> Callable[[], str]:
    """prompt_toolkit with history on a terminal; plain lines from a pipe."""
    if not sys.stdin.isatty():
        return _PipedLines(sys.stdin.buffer).read
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory

    folder = user_data_folder()
    folder.mkdir(parents=True, exist_ok=True)
    session: PromptSession[str] = PromptSession(history=FileHistory(str(folder / "chat_history")))
    return lambda: session.prompt("You: ")
