"""rules/motivation.lp at every perception cycle without grounding it every cycle.

What the triples say (their facts: bands, interest, what came of them today) changes only when
something is written or a day begins; what the moment says (the minute, the learned objects
on the table, a waiting question) changes every cycle. So the program is grounded once for
the triples' facts, with the moment as clingo externals, and each cycle only sets the
externals and solves again (multi-shot); the same moment over the same facts is not solved
at all. The conclusions are those of one fresh solve (tests/test_motivation_cycle.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import clingo

from eli_kg.clingo_runner import RuleText, ground
from eli_kg.motivation.rules import Conclusions, constants, conclusions
from eli_kg.motivation.settings import MotivationSettings
from eli_kg.motivation.timeband import DAY_MINUTES

# the moment's facts, declared as externals over the minutes and objects the triples can use
_EXTERNALS = "#external now(N) : cycle_minute(N).\n#external on_table(O) : needs(_, O).\n#external pending.\n"


@dataclass(frozen=True)
class _Moment:
    minute: int | None
    on_table: frozenset[str]
    pending: bool


class CycleSolver:
    """One session's motivation program, kept grounded between perception cycles."""

    def __init__(self, program: RuleText, settings: MotivationSettings):
        self.program, self.settings = program, settings
        self._facts: str | None = None
        self._minutes: frozenset[int] = frozenset()
        self._objects: frozenset[str] = frozenset()
        self._control: clingo.Control | None = None
        self._set: _Moment | None = None  # the externals as last set
        self._found: Conclusions | None = None  # ... and what they concluded
        self.groundings = 0  # how often the program was grounded (for tests and the bench)

    def conclude(self, triple_facts: str, bands: frozenset[int], needs: frozenset[str], minute: int,
                 on_table: frozenset[str], pending: bool) -> Conclusions:
        """The four rules over `triple_facts` at this moment. `bands` are the triples' usual
        minutes and `needs` the objects their situations need (the externals' domains)."""
        if self._control is None or triple_facts != self._facts:
            self._ground(triple_facts, bands, needs)
        # a minute beyond every band's reach makes no time rule hold: the same as no now(N) at all
        moment = _Moment(minute if minute in self._minutes else None, on_table & self._objects, pending)
        if moment == self._set and self._found is not None:
            return self._found  # nothing changed since the last cycle: no solve
        control = self._control
        assert control is not None
        before = self._set
        if before is None or before.minute != moment.minute:
            if before is not None and before.minute is not None:
                control.assign_external(clingo.Function("now", [clingo.Number(before.minute)]), False)
            if moment.minute is not None:
                control.assign_external(clingo.Function("now", [clingo.Number(moment.minute)]), True)
        for name in self._objects:
            control.assign_external(clingo.Function("on_table", [clingo.String(name)]), name in moment.on_table)
        control.assign_external(clingo.Function("pending", []), pending)
        shown: list[clingo.Symbol] = []
        control.solve(on_model=lambda model: shown.extend(model.symbols(shown=True)))
        self._set, self._found = moment, conclusions(shown)
        return self._found

    def _ground(self, triple_facts: str, bands: frozenset[int], needs: frozenset[str]) -> None:
        habit = self.settings.habit
        reach = habit.similar_minutes + habit.lead_minutes + habit.attend_minutes
        # the minutes where a band's rules can hold (reach covers every window of the rules):
        # grounding all 1440 would cost ~10 ms
        minutes = {(band + d) % DAY_MINUTES for band in bands for d in range(-reach, reach + 1)}
        domain = "".join(f"cycle_minute({m})." for m in sorted(minutes))
        self._control = ground([self.program], "\n".join([triple_facts, domain, _EXTERNALS]), constants(self.settings))
        self._facts, self._minutes, self._objects = triple_facts, frozenset(minutes), needs
        self._set, self._found = None, None
        self.groundings += 1
