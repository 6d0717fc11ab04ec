"""A script played in a session that opens and closes with it, on a memory folder that
outlives it (so the next call is the robot after a restart), for dialog tests."""

from __future__ import annotations

from pathlib import Path

from eli_kg.clock import FixedClock
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.script import parse_script
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor

# The habit the motivation tests teach: the Tylenol asked for at nine, three mornings running.
THREE_MORNINGS = """
Eli, the object in the middle is called Tylenol.
@clock 09:00
Eli, give me some Tylenol.
@clock 09:00
Eli, give me some Tylenol.
@clock 09:00
Eli, give me some Tylenol.
"""


def run_in_folder(folder: Path, clock: FixedClock, scene: str, script: str, motivation: bool = True) -> list[TurnRecord]:
    """Every record of `script` on `scene`, memory in folder/memory, lifelog in folder/lifelog."""
    with Memory.open(str(folder / "memory")) as memory:
        session = Session.open(scene, memory, clock, open_supervisor(None, folder / "lifelog"), motivation=motivation)
        try:
            return list(session.run_script(parse_script(script)))
        finally:
            session.close()


def said(records: list[TurnRecord]) -> list[tuple[str | None, str]]:
    """What was said to the robot (None: nothing, it spoke of its own accord) and its reply."""
    return [(r.utterance, r.say) for r in records]
