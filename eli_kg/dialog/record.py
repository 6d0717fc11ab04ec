"""The turn record: what was said, heard, understood, decided, done, and what really happened."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Mapping


@dataclass(frozen=True)
class ActionRecord:
    """One routine the arm ran; `truth` is the scene-file id the physics says it dealt with."""

    routine: str
    target: str | None  # the robot's belief: its scene-object IRI, or None
    truth: str | None  # ground truth from the simulator, never from the robot's belief
    status: str = "done"  # done | refused | stopped | failed
    numbers: tuple[float, ...] = ()
    reason: str | None = None  # why it was refused or failed (a routine's reason code)
    disturbed: tuple[str, ...] = ()  # scene-file ids of other objects moved > 1 cm or toppled (physics)
    blocking: str | None = None  # refused "blocked": the perceived object in the way (an obstacle id, or "table")
    bumped: tuple[str, ...] = ()  # perceived objects the arm touched or that moved (obstacle ids; the robot's own view)


@dataclass(frozen=True)
class TurnRecord:
    """One utterance's whole turn (DESIGN.md contract: one JSON object per line)."""

    utterance: str
    heard: str
    slots: Mapping[str, str]
    say: str
    actions: tuple[ActionRecord, ...] = ()
    decision: str = "none"
    timings: Mapping[str, float] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()  # e.g. an edited rules file that does not parse

    def to_json(self) -> str:
        data = {
            "utterance": self.utterance,
            "heard": self.heard,
            "slots": dict(self.slots),
            "say": self.say,
            "actions": [
                {"routine": a.routine, "target": a.target, "truth": a.truth, "status": a.status,
                 "reason": a.reason, "numbers": list(a.numbers), "disturbed": list(a.disturbed),
                 "blocking": a.blocking, "bumped": list(a.bumped)} for a in self.actions
            ],
            "decision": self.decision,
        }
        if self.warnings:
            data["warnings"] = list(self.warnings)
        return json.dumps(data, ensure_ascii=False)

    def as_dict(self) -> dict:
        return asdict(self)
