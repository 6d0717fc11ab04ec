"""`eli rules`: the rules taught by talk, as clingo text and as the sentence that taught each."""

from __future__ import annotations

import argparse

from eli_kg.memory import Memory, MemoryInputError
from eli_kg.memory_cli import MEMORY_HELP
from eli_kg.taught.compile import compile_rule, load_cover, cover_facts
from eli_kg.taught.store import RuleStore


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--memory", metavar="STORE", default=None, help=MEMORY_HELP)
    parser.add_argument("--clingo", action="store_true", help="print only the clingo program (what every decision uses)")


def run(args: argparse.Namespace) -> int:
    try:
        memory = Memory.open(args.memory)
    except MemoryInputError as err:
        print(f"eli rules: {err}")
        return 2
    with memory:
        rules = RuleStore(memory).rules(with_awaiting=True)
        if args.clingo:
            print("\n".join([*cover_facts(load_cover()), *(compile_rule(r) for r in rules if not r.awaiting)]))
            return 0
        if not rules:
            print("no taught rules")
            return 0
        for rule in rules:
            when = rule.at.isoformat(timespec="minutes") if rule.at else "?"
            state = " (awaiting confirmation: not applied)" if rule.awaiting else ""
            print(f"# {rule.iri}  taught {when}{state}")
            print(f"#   said: {rule.sentence}")
            print(compile_rule(rule))
            print()
    return 0
