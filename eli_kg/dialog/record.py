"""The turn record: what was said, heard, understood, decided, done, and what really happened."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Mapping

from eli_kg.embodiment import ActionRecord


@dataclass(frozen=True)
class TurnRecord:
    """One utterance's whole turn (DESIGN.md contract: one JSON object per line)."""

    utterance: str | None  # None: what the robot says or does of its own accord
    heard: str
    slots: Mapping[str, str]
    say: str
    actions: tuple[ActionRecord, ...] = ()
    decision: str = "none"
    timings: Mapping[str, float] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()  # e.g. an edited rules file that does not parse
    parse_error: str | None = None  # outside the grammar: the parser's word-level error
    turn: str | None = None  # the utterance's IRI in the dialog graph (provenance; not in the JSON line)

    def to_json(self) -> str:
        data: dict[str, object] = {
            "utterance": self.utterance,
            "heard": self.heard,
            "slots": dict(self.slots),
            "say": self.say,
            "actions": [
                {"routine": a.routine, "target": a.target, "truth": a.truth, "status": a.status,
                 "reason": a.reason, "numbers": list(a.numbers), "disturbed": list(a.disturbed),
                 "blocking": a.blocking, "bumped": list(a.bumped),
                 **({"whereabouts": {"kind": a.whereabouts.kind, "distance": round(a.whereabouts.distance, 3)}}
                    if a.whereabouts is not None else {})} for a in self.actions
            ],
            "decision": self.decision,
        }
        if self.warnings:
            data["warnings"] = list(self.warnings)
        if self.parse_error is not None:
            data["parse_error"] = self.parse_error
        return json.dumps(data, ensure_ascii=False)

    def as_dict(self) -> dict[str, object]:
        return asdict(self)
