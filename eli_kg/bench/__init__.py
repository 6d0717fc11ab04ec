"""`eli bench NAME`: benchmarks, one module each, registered by name.

Speed is measured here, never asserted in tests: each benchmark prints medians
(and percentiles or ratios) measured in one run.
"""

from __future__ import annotations

import argparse
import importlib

BENCHMARKS: dict[str, tuple[str, str]] = {
    "memory": ("eli_kg.bench.memory", "last-dose query, embedded store vs rdflib in-memory"),
    "arm": ("eli_kg.bench.arm", "grab, give and point commands on cluttered tables, judged by the physics"),
    "perception": ("eli_kg.bench.perception", "frame to object records, ms per frame"),
    "parse": ("eli_kg.bench.parse", "parse time with a lexicon of 500 learned names"),
    "turn": ("eli_kg.bench.turn", "utterance to reply and decision, with the clingo share"),
    "supervisor": ("eli_kg.bench.supervisor", "vetting round trip on loopback"),
    "asr": ("eli_kg.bench.asr", "speech recognition real-time factor and slot accuracy"),
    "fleet": ("eli_kg.bench.fleet", "N robot processes teaching and asking on one Oxigraph server vs the embedded store"),
    "motivation": ("eli_kg.bench.motivation", "a simulated week of a person with habits: own offers made, accepted, refused, vetoes avoided, ms per cycle"),
    "vetting": ("eli_kg.bench.vetting", "unvetted releases across randomized cases and supervisor faults; approval latency"),
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("benchmark", choices=sorted(BENCHMARKS), help="which benchmark to run")
    parser.add_argument("bench_args", nargs=argparse.REMAINDER, help="options of that benchmark (see eli bench NAME --help)")


def run(args: argparse.Namespace) -> int:
    module_name, help_text = BENCHMARKS[args.benchmark]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name and module_name.startswith(err.name):
            print(f"eli bench {args.benchmark}: not built yet ({module_name})")
            return 2
        raise
    parser = argparse.ArgumentParser(prog=f"eli bench {args.benchmark}", description=help_text)
    module.add_arguments(parser)
    return int(module.run(parser.parse_args(args.bench_args)) or 0)
