"""`eli bench arm`: spoken-style commands on cluttered tables, utterance to physics.

For each clutter level (`--objects 3,5,7`) it builds one session the way `eli chat`
does (memory, simulated robot, local supervisor, agent) and says `--commands N`
commands ("Eli, grab / give me / point at the <colour> object.", the kinds in turn),
each on a fresh randomized table (`clutter_scenes.py`). Per level and kind it prints
success (judged by the physics), refusals and how many of them the oracle could do
(they count as failures), commands with collateral, wrong-object actions, failures by
what the robot said, silent failures (a failure or a disturbed object the reply does not
tell), how many "blocked" refusals name the object in the way, success on the commands
whose target has a clear approach corridor, and planning time (utterance to the arm's
first control tick: parse, look, resolve, vet, plan), median and 90th percentile, in wall
time and in the process's CPU time (which other loads on the machine do not inflate). With
`--list-failures` every command that failed or disturbed something is listed (level,
index, target, outcome, reason, collateral, reply). `--save FILE` appends each command's
result to FILE as one JSON line the moment it is judged, and skips the commands of the
same level and seed FILE already holds: a long run cut short is resumed by saying it
again, and split over sessions or processes by seed ranges (`--seed 1-4`, `--seed 5-8`);
`--report FILE...` prints the report of all saved results, merged (each command once),
with which seeds and commands they cover, without running anything. Seeded and
reproducible: a level's commands depend on its seed only, never on `--commands`.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass
import json
import statistics
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from eli_kg.bench.arm_trial import CommandResult, run_command
from eli_kg.bench.clutter_scenes import ClutterCommand, CommandFileError, clutter_commands, load_kinds
from eli_kg.clock import FixedClock
from eli_kg.commands import CommandTable
from eli_kg.dialog.session import Session
from eli_kg.memory import Memory
from eli_kg.supervisor.local import open_supervisor

MAX_OBJECTS = 9  # one per colour word


def _seeds(text: str) -> list[int]:
    first, dash, last = text.partition("-")
    try:
        seeds = list(range(int(first), int(last) + 1)) if dash else [int(text)]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seed takes a number or a range like 1-4, not {text!r}") from None
    if not seeds or seeds[0] < 0:
        raise argparse.ArgumentTypeError(f"--seed: {text!r} is no range of seeds (0 or more, the first not above the last)")
    return seeds


def _levels(text: str) -> list[int]:
    try:
        levels = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--objects takes counts like 3,5,7, not {text!r}") from None
    if not levels or any(not 1 <= n <= MAX_OBJECTS for n in levels):
        raise argparse.ArgumentTypeError(f"--objects: each count must be 1 to {MAX_OBJECTS} (one object per colour word)")
    return levels


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--objects", type=_levels, default=[3, 5, 7],
                        help="clutter levels: objects on the table, comma separated (default 3,5,7)")
    parser.add_argument("--commands", type=int, default=20,
                        help="commands per level, the kinds taken in turn (default 20; the issue's 1,000 "
                             "seven-object grasps: --objects 7 --kinds grab --commands 1000)")
    parser.add_argument("--kinds", default="grab,give,point",
                        help="command kinds from data/bench/arm_commands.toml (default grab,give,point)")
    parser.add_argument("--seed", type=_seeds, default=[1],
                        help="random seed of the tables and targets, or a range of them run in turn, like 1-4 "
                             "(default 1)")
    parser.add_argument("--list-failures", action="store_true",
                        help="list every command that failed or disturbed another object")
    parser.add_argument("--save", type=Path,
                        help="append each command's result to this file as a JSON line; commands of the same level "
                             "and seed already in it are skipped (run again to resume a run cut short)")
    parser.add_argument("--report", type=Path, nargs="+",
                        help="print the report of results saved with --save (merged), running nothing")


def run_level(count: int, commands: list[ClutterCommand], table: CommandTable,
              judged: Callable[[CommandResult], None] = lambda _r: None,
              skip: frozenset[int] = frozenset()) -> list[CommandResult]:
    """All commands of one level in one session, the way `eli chat` builds it, but those
    whose index is in `skip` (saved before); `judged` is told each result as soon as it is known."""
    results: list[CommandResult] = []
    todo = [(index, command) for index, command in enumerate(commands) if index not in skip]
    if not todo:
        return results
    with tempfile.TemporaryDirectory(prefix="eli-bench-arm-") as lifelog, Memory.open("memory:") as memory:
        session = Session.open(todo[0][1].scene, memory, FixedClock(), open_supervisor(None, Path(lifelog)))
        try:
            for index, command in todo:
                results.append(run_command(session, command, table.commands[command.kind.command], index))
                judged(results[-1])
            return results
        finally:
            session.close()


def _saver(path: Path | None, count: int, seed: int) -> Callable[[CommandResult], None]:
    """What to do with each judged result: append it to `path` (--save), or nothing."""
    def save(result: CommandResult) -> None:
        if path is not None:
            save_line(path, count, seed, result)
    return save


def save_line(path: Path, count: int, seed: int, result: CommandResult) -> None:
    with path.open("a", encoding="utf-8") as out:
        out.write(json.dumps({"objects": count, "seed": seed, **dataclasses.asdict(result)}) + "\n")


@dataclass(frozen=True)
class Saved:
    """One saved result with the level and seed it came from."""

    objects: int
    seed: int
    result: CommandResult

    @property
    def key(self) -> tuple[int, int, int]:
        """The same command in every run: level, seed, index."""
        return (self.objects, self.seed, self.result.index)


def load_saved(paths: list[Path]) -> tuple[list[Saved], int]:
    """Every saved result, each command once (the first saved), and how many repeats were
    left out. A malformed line is named by file and line; a last line without its end
    (a run killed while writing it) is left out, as if that command was never judged."""
    found: dict[tuple[int, int, int], Saved] = {}
    repeats = 0
    names = {f.name for f in dataclasses.fields(CommandResult)}
    for path in paths:
        text = path.read_text(encoding="utf-8")
        lines = text.splitlines()
        for number, line in enumerate(lines, 1):
            try:
                entry = json.loads(line)
                fields: dict[str, Any] = {k: tuple(v) if k == "collateral" else v for k, v in entry.items() if k in names}
                saved = Saved(int(entry["objects"]), int(entry["seed"]), CommandResult(**fields))
            except (ValueError, KeyError, TypeError) as err:
                if number == len(lines) and not text.endswith("\n"):
                    continue  # cut off while being written
                raise ValueError(f"{path}:{number}: not a saved `eli bench arm` result ({err})") from err
            if saved.key in found:
                repeats += 1
            else:
                found[saved.key] = saved
    return list(found.values()), repeats


def by_level(saved: list[Saved]) -> dict[int, list[CommandResult]]:
    levels: dict[int, list[CommandResult]] = {}
    for s in saved:
        levels.setdefault(s.objects, []).append(s.result)
    return levels


def coverage(saved: list[Saved]) -> list[str]:
    """Which seeds and commands the saved results cover, per level."""
    lines = []
    for count in sorted({s.objects for s in saved}):
        seeds: dict[int, list[int]] = {}
        for s in saved:
            if s.objects == count:
                seeds.setdefault(s.seed, []).append(s.result.index)
        parts = [f"seed {seed}: {len(ix)} commands" + (f" (#{min(ix)}-#{max(ix)})" if len(ix) == max(ix) - min(ix) + 1
                                                      else f" (#{min(ix)}-#{max(ix)}, {max(ix) - min(ix) + 1 - len(ix)} missing)")
                 for seed, ix in sorted(seeds.items())]
        total = sum(len(ix) for ix in seeds.values())
        lines.append(f"  objects {count}: {total} commands; " + "; ".join(parts))
    return lines


def check_resumable(saved: list[Saved], count: int, seed: int, commands: list[ClutterCommand]) -> str | None:
    """Why saved results cannot be those of these commands (other kinds given): else None."""
    for s in saved:
        if s.objects == count and s.seed == seed and s.result.index < len(commands):
            command = commands[s.result.index]
            if (s.result.kind, s.result.target_id) != (command.kind.name, command.target_id):
                return (f"objects {count} seed {seed} command #{s.result.index} was saved as {s.result.kind} "
                        f"{s.result.target_id}, but is {command.kind.name} {command.target_id} in this run "
                        "(other --kinds?): save to another file")
    return None


def print_level(count: int, names: list[str], results: list[CommandResult], list_failures: bool) -> None:
    print(f"objects {count}")
    for kind in names:
        mine = [r for r in results if r.kind == kind]
        if mine:
            print("\n".join(report_kind(kind, mine)))
    if list_failures:
        print("\n".join(failure_lines(count, results)) or "  (no failures)")


def _share(part: int, whole: int) -> str:
    return f"{part}/{whole} = {100.0 * part / whole:.1f}%" if whole else "0/0"


def report_kind(kind: str, results: list[CommandResult]) -> list[str]:
    """The lines for one kind of command at one level."""
    n = len(results)
    counts = Counter(r.outcome for r in results)
    refused = [r for r in results if r.outcome == "refused"]
    oracle = sum(1 for r in refused if r.oracle_could)
    collateral = sum(1 for r in results if r.collateral)
    times = [r.planning_seconds for r in results]
    cpu = [r.planning_cpu_seconds for r in results]
    impossible = sum(1 for r in refused if r.oracle_could is False)  # nor could the planner on true geometry
    lines = [
        f"  {kind:<6} {n} commands: success {_share(counts['success'], n)} (of what the oracle can do: "
        f"{_share(counts['success'], n - impossible)}), collateral {_share(collateral, n)}",
        f"         refused {counts['refused']} (the oracle could do {oracle}), wrong object {counts['wrong_object']}, "
        f"failed {counts['failed']}, no action {counts['no_action']}",
        f"         planning time median {statistics.median(times):.3f} s, p90 {float(np.percentile(times, 90)):.3f} s "
        f"(CPU time median {statistics.median(cpu):.3f} s, p90 {float(np.percentile(cpu, 90)):.3f} s)",
    ]
    blocked = [r for r in results if r.names_obstacle is not None]
    clear = [r for r in results if r.clear_approach]
    lines.append(f"         silent failures {sum(1 for r in results if r.silent)}, blocked refusals naming the "
                 f"obstacle {sum(1 for r in blocked if r.names_obstacle)}/{len(blocked)}, clear-approach success "
                 f"{_share(sum(1 for r in clear if r.outcome == 'success'), len(clear))}")
    said = Counter(r.said or "(nothing)" for r in results if r.outcome != "success")
    if said:
        lines.append("         said on failure: " + "; ".join(f"{text!r} x{k}" for text, k in said.most_common()))
    reasons = Counter(f"{r.outcome}:{r.reason}" for r in results if r.outcome != "success" and r.reason)
    if reasons:
        lines.append("         reasons: " + ", ".join(f"{reason} x{k}" for reason, k in sorted(reasons.items())))
    return lines


def failure_lines(count: int, results: list[CommandResult]) -> list[str]:
    """One line per command that failed or disturbed something (`--list-failures`)."""
    return [f"  #{r.index} {r.kind} {r.target_id}: {r.outcome}" + (f":{r.reason}" if r.reason else "")
            + (f" (oracle could: {r.oracle_could})" if r.oracle_could is not None else "")
            + (f" collateral {','.join(r.collateral)}" if r.collateral else "") + (" SILENT" if r.silent else "")
            + f" said {r.said!r}" for r in results if r.outcome != "success" or r.collateral or r.silent]


def run(args: argparse.Namespace) -> int:
    if args.report:
        try:
            saved, repeats = load_saved(args.report)
        except (OSError, ValueError) as err:
            print(f"eli bench arm: {err}")
            return 2
        print(f"eli bench arm: saved results from {', '.join(str(p) for p in args.report)}"
              + (f" ({repeats} saved twice, counted once)" if repeats else ""))
        print("\n".join(coverage(saved)))
        levels = by_level(saved)
        for count in sorted(levels):
            seen_kinds = list(dict.fromkeys(r.kind for r in levels[count]))
            print_level(count, seen_kinds, levels[count], args.list_failures)
        return 0
    if args.commands <= 0:
        print("eli bench arm: --commands must be a positive number")
        return 2
    try:
        known = load_kinds()
    except CommandFileError as err:
        print(f"eli bench arm: {err}")
        return 2
    names = [k.strip() for k in args.kinds.split(",") if k.strip()]
    unknown = [k for k in names if k not in known]
    if not names or unknown:
        print(f"eli bench arm: unknown kind(s) {', '.join(unknown) or '(none given)'}; known: {', '.join(known)}")
        return 2
    kinds = [known[k] for k in names]
    try:
        before = load_saved([args.save])[0] if args.save is not None and args.save.exists() else []
    except (OSError, ValueError) as err:
        print(f"eli bench arm: {err}")
        return 2
    table = CommandTable.load()
    seeds = ", ".join(str(s) for s in args.seed) if len(args.seed) <= 3 else f"{args.seed[0]}-{args.seed[-1]}"
    print(f"eli bench arm: utterance to physics, seed {seeds}, {args.commands} commands per level "
          f"(kinds in turn: {', '.join(names)})")
    print("success: the action's truth is the object meant and it is done (give: the user received it and it "
          "was put back); refusals count as failures; planning time: utterance to the arm's first tick")
    wall = time.perf_counter()
    for count in args.objects:
        results: list[CommandResult] = []
        for seed in args.seed:
            rng = np.random.default_rng([seed, count])  # each level and seed reproducible on its own
            commands = clutter_commands(rng, count, kinds, args.commands)
            problem = check_resumable(before, count, seed, commands)
            if problem is not None:
                print(f"eli bench arm: {args.save}: {problem}")
                return 2
            done = [s.result for s in before if s.objects == count and s.seed == seed and s.result.index < len(commands)]
            if done:
                print(f"objects {count} seed {seed}: {len(done)} commands already saved in {args.save}, skipped")
            results += done + run_level(count, commands, table, _saver(args.save, count, seed),
                                        frozenset(r.index for r in done))
        print_level(count, names, results, args.list_failures)
    print(f"wall time {time.perf_counter() - wall:.1f} s")
    return 0
