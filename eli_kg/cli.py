"""The `eli` command: one entry point, subcommands in a plain registry.

Each subcommand lives in its own module with `add_arguments(parser)` and
`run(args) -> int`; modules are imported only when their command runs, so
`eli --help` stays fast and one broken part does not take down the others.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

# name -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "chat": ("eli_kg.dialog.chat_cli", "talk to the robot (REPL, or replay a script)"),
    "sparql": ("eli_kg.sparql_cli", "run a SPARQL query or update over robot memory"),
    "memory": ("eli_kg.memory_cli", "export or import the whole memory as TriG"),
    "look": ("eli_kg.look_cli", "render a scene, run perception, draw what was found"),
    "parse": ("eli_kg.language.parse_cli", "parse an utterance: tree and slots"),
    "listen": ("eli_kg.speech.listen_cli", "recognize a WAV file: text heard and slots"),
    "supervisor": ("eli_kg.supervisor.cli", "run the vetting supervisor service"),
    "rules": ("eli_kg.taught.cli", "the rules taught by talk: clingo text and the sentence that taught each"),
    "bench": ("eli_kg.bench", "benchmarks: memory, arm, perception, parse, turn, supervisor, asr"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="eli", description="ELI, the Extensible Language Interface.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (_module, help_text) in COMMANDS.items():
        sub.add_parser(name, help=help_text, add_help=False)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        build_parser().print_help()
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"eli: unknown command {name!r}; try 'eli --help'", file=sys.stderr)
        return 2
    module_name, help_text = COMMANDS[name]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name and module_name.startswith(err.name):
            print(f"eli {name}: this part of ELI is not built yet ({module_name})", file=sys.stderr)
            return 2
        raise
    parser = argparse.ArgumentParser(prog=f"eli {name}", description=help_text)
    module.add_arguments(parser)
    args = parser.parse_args(rest)
    return int(module.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
