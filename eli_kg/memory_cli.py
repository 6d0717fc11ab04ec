"""`eli memory export FILE.trig` / `import FILE` / `info`: back up, restore and inspect memory.

Export writes every named graph to one TriG file; import puts each graph of the file back,
replacing that graph, all in one transaction.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from eli_kg.memory import GraphName, Memory, MemoryInputError


MEMORY_HELP = ("a folder (embedded store), 'memory:' or 'sparql:QUERY_URL[,UPDATE_URL]' (a SPARQL server "
               "shared by a fleet of robots); default $ELI_MEMORY or the folder under your data directory")
ROBOT_HELP = ("this robot's id, naming its own scene and dialog graphs on a shared store "
              "(default $ELI_ROBOT or the host name)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--memory", metavar="STORE", default=None, help=MEMORY_HELP)
    parser.add_argument("--robot", metavar="NAME", default=None, help=ROBOT_HELP)
    store = argparse.ArgumentParser(add_help=False)  # --memory and --robot also after the action
    store.add_argument("--memory", metavar="STORE", default=argparse.SUPPRESS, help=MEMORY_HELP)
    store.add_argument("--robot", metavar="NAME", default=argparse.SUPPRESS, help=ROBOT_HELP)
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    export = sub.add_parser("export", parents=[store], help="write every graph to a TriG file")
    export.add_argument("file", type=Path, help="the TriG file to write (FILE.trig)")
    restore = sub.add_parser("import", parents=[store], help="restore graphs from a TriG (or N-Quads, Turtle, RDF/XML) file")
    restore.add_argument("file", type=Path, help="the file to read")
    restore.add_argument("--into", metavar="GRAPH", default=None,
                         help="graph for triples outside any named graph (e.g. lifelog)")
    sub.add_parser("info", parents=[store], help="where memory is and how many triples each graph holds")


def run(args: argparse.Namespace) -> int:
    try:
        into = GraphName.parse(args.into) if getattr(args, "into", None) else None
        with Memory.open(args.memory, robot=args.robot) as memory:
            if args.action == "export":
                memory.export_trig(args.file)
                print(f"exported {memory.count()} triples to {args.file}")
            elif args.action == "import":
                read = memory.import_file(args.file, into=into)
                print(f"imported {read} triples from {args.file}")
            else:
                print(memory.describe())
                for name in GraphName:
                    print(f"  {name.value:<11} {memory.count(name):>9}")
                for problem in memory.ontology_problems:
                    print(f"  ontology problem: {problem}")
    except (MemoryInputError, ValueError) as err:
        print(f"eli memory: {err}", file=sys.stderr)
        return 2
    return 0
