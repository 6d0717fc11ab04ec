"""`eli bench motivation`: a simulated week of a person with habits, on the scene and the clock.

The person (data/bench/motivation_week.toml) asks for given objects at about given times,
says thank you now and then, and answers the robot's own offers: "yes" when they would
have asked within the next 30 minutes, "no, thanks" otherwise. Printed: offers made,
accepted, refused (and why: on a day the person skipped the habit, too early, after they had
it), habitual requests anticipated by an accepted offer, missed habits,
offers the supervisor held back (vetoes avoided), offers vetoed after "yes" (must be 0),
and the median time the motivation engine adds to a perception cycle.
"""

from __future__ import annotations

import argparse
import random
import statistics
import tempfile
import time
import tomllib
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

from eli_kg.clock import FixedClock
from eli_kg.decisions import DecisionCode
from eli_kg.dialog.record import TurnRecord
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.paths import DATA_DIR
from eli_kg.supervisor.local import open_supervisor

WEEK_PATH = DATA_DIR / "bench" / "motivation_week.toml"


@dataclass(frozen=True)
class Habit:
    item: str
    minute: int
    noise: int
    skip_days: frozenset[int]
    early_day: int | None
    early_minute: int | None


@dataclass
class Counts:
    offers: int = 0
    accepted: int = 0
    refused: int = 0
    refused_skipped: int = 0  # ... on a day the person does not ask for it at all (a skipped day)
    refused_had: int = 0  # ... after the person had it that day
    refused_early: int = 0  # ... too long before the person would have asked (over the window)
    vetoed_after_yes: int = 0
    habitual: int = 0  # requests of a habit already seen on min_days earlier days
    anticipated: int = 0  # ... met by an accepted offer before the person asked
    requests: int = 0  # every habitual request of the week, from the first day
    missed: int = 0  # habitual requests the person had to make themselves
    notices: int = 0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--week", type=Path, default=WEEK_PATH, help="the simulated person (TOML)")
    parser.add_argument("--days", type=int, default=None, help="simulate this many days instead")
    parser.add_argument("--orders", type=int, default=0,
                        help="standing orders active all week (none comes due): their cost per cycle is printed")


def _minute(text: str) -> int:
    hour, minute = text.split(":")
    return int(hour) * 60 + int(minute)


def _habits(data: dict[str, object]) -> list[Habit]:
    habits = []
    for raw in data["habit"]:  # type: ignore[attr-defined]
        early = raw.get("early")
        habits.append(Habit(raw["item"], _minute(raw["at"]), int(raw["noise_minutes"]), frozenset(raw["skip_days"]),
                            early["day"] if early else None, _minute(early["at"]) if early else None))
    return habits


def run(args: argparse.Namespace) -> int:
    data = tomllib.loads(args.week.read_text(encoding="utf-8"))
    habits, days = _habits(data), int(args.days or data["days"])
    rng = random.Random(int(data["seed"]))
    step, window, within = int(data["step_minutes"]), int(data["window_minutes"]), int(data["accept_within_minutes"])
    counts = Counts()
    start = datetime(2026, 3, 2, 5, 0).astimezone()  # a Monday, 05:00 local time
    clock = FixedClock(start=start.astimezone(timezone.utc))
    with tempfile.TemporaryDirectory() as folder, Memory.open("memory:") as memory:
        session = Session.open(str(data["scene"]), memory, clock, open_supervisor(None, Path(folder) / "lifelog"))
        try:
            for line in data["teach"]:
                session.say(str(line))
            motivation = session.motivation
            assert motivation is not None
            min_days = motivation.settings.habit.min_days
            order_seconds = _standing_orders(session, int(args.orders), clock.now().astimezone())
            asked_days: dict[str, int] = {h.item: 0 for h in habits}
            for day in range(1, days + 1):
                plan = _plan(habits, day, rng)  # (minute, item, early) the person will ask at
                pending = {item: minute for minute, item, early in plan if not early}
                got: set[str] = set()
                early_done: set[str] = set()
                for minute in _ticks(plan, habits, step, window):
                    _set_time(clock, start, day, minute)
                    for early_minute, item, early in plan:  # an early dose: asked for, hours before
                        if early and early_minute <= minute and item not in early_done:
                            early_done.add(item)
                            session.say(f"Eli, give me some {item}.")
                    own = session.own_accord()
                    if own is not None and own.decision == DecisionCode.NOTICE:
                        counts.notices += 1
                    if own is not None and own.decision == DecisionCode.OFFER:
                        counts.offers += 1
                        item = next((h.item for h in habits if h.item in own.say), "")
                        due = pending.get(item)
                        if due is not None and item not in got and 0 <= due - minute <= within:
                            answer = session.say("Yes, please.")
                            if _vetoed(answer):
                                counts.vetoed_after_yes += 1
                            elif _handed(answer):
                                counts.accepted += 1
                                got.add(item)
                                counts.requests += 1
                                counts.anticipated += 1 if asked_days[item] >= min_days else 0
                                counts.habitual += 1 if asked_days[item] >= min_days else 0
                                asked_days[item] += 1
                                _thank(session, rng, float(data["thanks_share"]))
                        else:
                            counts.refused += 1
                            if due is None:
                                counts.refused_skipped += 1
                            elif item in got:
                                counts.refused_had += 1
                            else:
                                counts.refused_early += 1
                            session.say("No, thanks.")
                    for item, due in pending.items():
                        if due <= minute and item not in got:  # the person asks themselves
                            got.add(item)
                            session.say(f"Eli, give me some {item}.")
                            counts.requests += 1
                            if asked_days[item] >= min_days:
                                counts.habitual += 1
                                counts.missed += 1
                            asked_days[item] += 1
                            _thank(session, rng, float(data["thanks_share"]))
            cycles, cpu = motivation.tally.cycle_seconds, motivation.tally.cycle_cpu_seconds
            held_back = motivation.tally.held_back
        finally:
            session.close()
    _report(counts, days, min_days, held_back, cycles, cpu)
    if args.orders and order_seconds:
        ms = sorted(wall * 1000 for wall, _cpu in order_seconds)
        print(f"standing orders ({args.orders} active) per perception cycle: median {statistics.median(ms):.2f} ms, "
              f"p90 {ms[int(0.9 * (len(ms) - 1))]:.2f} ms over {len(ms)} cycles (target <= 2 ms median); "
              f"CPU time median {statistics.median(cpu * 1000 for _wall, cpu in order_seconds):.2f} ms")
    return 0


def _standing_orders(session: Session, count: int, now: datetime) -> list[tuple[float, float]]:
    """`count` orders that stay active all week (things never on the table, times after it,
    gestures at things never pointed at), and
    the wall and CPU time the standing-orders source takes at each cycle (its rules run with them)."""
    from eli_kg.motivation.initiative import InitiativeContext, OwnAct
    from eli_kg.orders import store

    seconds: list[tuple[float, float]] = []
    motivation = session.motivation
    if count <= 0 or motivation is None:
        return seconds
    with session.memory.transaction():
        for n in range(count):  # a third each: seeing, the clock, a gesture at a described object (two steps)
            if n % 3 == 1:
                watched = store.Watched(f"thing {n}", name=f"nothing-{n}", color="purple")
                store.put(session.memory, store.StandingOrder(store.new_iri(), store.SEES, store.TELL, now, watched))
            elif n % 3 == 2:
                watched = store.Watched(f"the thing {n}", name=f"nothing-{n}", shape="round")
                store.put(session.memory, store.StandingOrder(
                    store.new_iri(), store.POINTED, store.DO, now, watched, one_shot=False, pointed_action="it_command",
                    pointed_command="hand_grab", doing="grab it and give it to you",
                    then=(store.ThenStep("hand_give", "give it to me"),)))
            else:
                store.put(session.memory, store.StandingOrder(store.new_iri(), store.CLOCK, store.REMIND, now,
                                                              due=now + timedelta(days=365), hour="nine", task=f"task {n}"))
    source = motivation.sources["standing"]

    def timed(ctx: InitiativeContext) -> tuple[OwnAct, ...]:
        started, cpu = time.perf_counter(), time.thread_time()
        try:
            return source(ctx)
        finally:
            seconds.append((time.perf_counter() - started, time.thread_time() - cpu))

    motivation.sources = {**motivation.sources, "standing": timed}
    return seconds


def _plan(habits: list[Habit], day: int, rng: random.Random) -> list[tuple[int, str, bool]]:
    plan = []
    for habit in habits:
        if habit.early_day == day and habit.early_minute is not None:
            plan.append((habit.early_minute, habit.item, True))
            continue  # had it early: no usual request that day
        if day in habit.skip_days:
            continue
        plan.append((habit.minute + rng.randint(-habit.noise, habit.noise), habit.item, False))
    return sorted(plan)


def _ticks(plan: list[tuple[int, str, bool]], habits: list[Habit], step: int, window: int) -> list[int]:
    """The clock steps of one day: every `step` minutes around each habit's usual time and each
    planned request (the robot looks whether or not the person will ask)."""
    ticks: set[int] = set()
    for minute in [m for m, _item, _early in plan] + [h.minute for h in habits]:
        ticks.update(range(max(minute - window, 0) // step * step, min(minute + window, 1439) + 1, step))
    ticks.update(m for m, _item, _early in plan)
    return sorted(ticks)


def _set_time(clock: FixedClock, start: datetime, day: int, minute: int) -> None:
    target = (start.replace(hour=0, minute=0) + timedelta(days=day - 1, minutes=minute)).astimezone(timezone.utc)
    if target > clock.now():
        clock.advance(target - clock.now())


def _vetoed(record: TurnRecord) -> bool:
    return str(record.decision).startswith("veto:") or any(a.status == "refused" for a in record.actions)


def _handed(record: TurnRecord) -> bool:
    return any(a.routine == "HandOff" and a.status == "done" for a in record.actions)


def _thank(session: Session, rng: random.Random, share: float) -> None:
    if rng.random() < share:
        session.say("Eli, thank you.")


def _report(counts: Counts, days: int, min_days: int, held_back: int, cycles: list[float],
            cpu: list[float]) -> None:
    def share(part: int, whole: int) -> str:
        return f"{100.0 * part / whole:.0f}%" if whole else "n/a"

    print(f"simulated days: {days} (a habit is one after {min_days} days of asking)")
    print(f"offers made: {counts.offers}, accepted: {counts.accepted}, refused: {counts.refused} "
          f"({share(counts.refused, counts.offers)} of offers; target <= 10%)")
    # why: a day the person skips is one nothing the robot knew predicts; the others are its mistakes
    print(f"refused offers: {counts.refused_skipped} on a day the person skipped that habit, "
          f"{counts.refused_early} more than the window before they would ask, {counts.refused_had} after they had it")
    print(f"habitual requests anticipated by an accepted offer: {counts.anticipated}/{counts.habitual} "
          f"({share(counts.anticipated, counts.habitual)}; target >= 80%); "
          f"all requests of the week: {counts.accepted}/{counts.requests} ({share(counts.accepted, counts.requests)})")
    print(f"missed habits (the person had to ask): {counts.missed}")
    print(f"offers held back by the supervisor (vetoes avoided): {held_back}; "
          f"offers vetoed after yes: {counts.vetoed_after_yes} (target 0)")
    print(f"notices (looking for a missing object): {counts.notices}")
    if cycles:
        ms = sorted(c * 1000 for c in cycles)
        print(f"motivation per perception cycle: median {statistics.median(ms):.2f} ms, "
              f"p90 {ms[int(0.9 * (len(ms) - 1))]:.2f} ms over {len(ms)} cycles (target <= 2 ms median); "
              f"CPU time median {statistics.median(c * 1000 for c in cpu):.2f} ms")
