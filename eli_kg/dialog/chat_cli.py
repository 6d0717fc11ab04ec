"""`eli chat`: talk to the simulated robot, or replay a transcript of the paper's figures.

Interactive sessions get line editing and history (prompt_toolkit); `--script FILE`
replays utterances and `@` user actions; `--json` prints one turn record per line.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from eli_kg.clock import Clock
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.script import ActionKind, ScriptError, UserAction, Utterance, load_script, parse_action
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.local import open_supervisor


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scene", default="fig14", help="scene name under data/scenes/ or a TOML path (default fig14)")
    parser.add_argument("--memory", default=None, help="STORE: a folder (embedded Oxigraph), 'memory:', or 'sparql:URL' "
                                                       "(default $ELI_MEMORY or the user data folder)")
    parser.add_argument("--script", type=Path, help="replay a transcript: utterances, @actions, # comments")
    parser.add_argument("--json", action="store_true", help="print one JSON turn record per utterance")
    parser.add_argument("--supervisor", metavar="HOST:PORT", help="use this supervisor (token in $ELI_SUPERVISOR_TOKEN) "
                                                                  "instead of starting one on loopback")
    parser.add_argument("--lifelog", type=Path, default=LIFELOG_DIR, help="lifelog folder of the local supervisor")
    parser.add_argument("--voice", action="store_true", help="take speech from the microphone")
    parser.add_argument("--speak", action="store_true", help="speak replies with espeak-ng")
    parser.add_argument("--gui", action="store_true", help="show the pybullet GUI when a display exists")


def run(args: argparse.Namespace) -> int:
    try:
        lines = load_script(args.script) if args.script else None
    except (OSError, ScriptError) as err:
        print(f"eli chat: {err}", file=sys.stderr)
        return 2
    try:
        supervisor = open_supervisor(args.supervisor, args.lifelog)
    except (OSError, ValueError) as err:
        print(f"eli chat: cannot use the supervisor: {err}", file=sys.stderr)
        return 2
    memory = Memory.open(args.memory)
    session = Session.open(args.scene, memory, Clock(), supervisor, gui=args.gui)
    printer = _Printer(args.json, _speaker(args.speak))
    voice_input = _LazyVoice(session)
    try:
        if lines is not None:
            for line in lines:
                if isinstance(line.item, Utterance):
                    printer.turn(session.say(line.item.text))
                elif line.item.kind is ActionKind.SAY:
                    try:
                        printer.turn(voice_input.turn_from_file(Path(line.item.path or "")))
                    except ValueError as err:   # an unreadable recording (AudioError) or grammar
                        print(f"eli chat: {args.script}:{line.number}: {err}", file=sys.stderr)
                        return 2
                else:
                    printer.action(line.item)
                    session.perform(line.item)
            return 0
        return _interactive(session, printer, args.voice, voice_input)
    finally:
        session.close()
        memory.close()


class _Printer:
    """Prints turns for people (or as JSON lines) and speaks replies when asked."""

    def __init__(self, as_json: bool, speak):
        self.as_json = as_json
        self.speak = speak

    def turn(self, record: TurnRecord) -> None:
        if self.as_json:
            print(record.to_json(), flush=True)
        else:
            for warning in record.warnings:
                print(f"eli: {warning}", file=sys.stderr)
            print(f"You: {record.utterance}")
            for action in record.actions:
                where = f" -> {action.truth}" if action.truth else ""
                print(f"     <{action.routine}{where}{'' if action.status == 'done' else ': ' + action.status}>")
            if record.say:
                print(f"ELI: {record.say}")
            elif record.decision == "ignored":
                print("     (not addressed to Eli: ignored)")
            print(flush=True)
        if self.speak is not None and record.say:
            self.speak(record.say)

    def action(self, action: UserAction) -> None:
        if not self.as_json:
            print(f"     [{action.kind.value} {action.object_id or action.path or ''}".rstrip() + "]")


class _LazyVoice:
    """The recognizer is built (seconds of grammar compiling) only when speech is used."""

    def __init__(self, session: Session):
        self.session = session
        self._voice = None

    def turn_from_file(self, path: Path) -> TurnRecord:
        if self._voice is None:
            from eli_kg.dialog.voice import VoiceInput  # pocketsphinx only when speech is used

            self._voice = VoiceInput(self.session.agent)
        return self._voice.turn_from_file(path)


def _speaker(enabled: bool):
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
    prompt = _prompt()
    while True:
        try:
            text = prompt()
        except (EOFError, KeyboardInterrupt):
            return 0
        text = text.strip()
        if not text:
            continue
        if text.startswith("@"):
            try:
                action = parse_action(text)
                if action.kind is ActionKind.SAY:
                    printer.turn(voice_input.turn_from_file(Path(action.path or "")))
                else:
                    session.perform(action)
            except (ValueError, KeyError) as err:
                print(f"     [{err}]")
            continue
        printer.turn(session.say(text))


def _prompt():
    """prompt_toolkit with history on a terminal; plain lines from a pipe."""
    if not sys.stdin.isatty():
        def read() -> str:
            line = sys.stdin.readline()
            if not line:
                raise EOFError
            return line
        return read
    from platformdirs import user_data_path
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory

    folder = user_data_path("eli-kg", ensure_exists=True)
    session = PromptSession(history=FileHistory(str(folder / "chat_history")))
    return lambda: session.prompt("You: ")
