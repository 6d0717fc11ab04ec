"""`eli sparql QUERY` (or `-f FILE`): run SELECT/ASK/CONSTRUCT/DESCRIBE or an Update on memory.

Answers print as a table by default (`--format json|csv|ttl` for programs). A malformed
request prints one line with its position and exits with status 2, changing nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from eli_kg.memory import Memory, MemoryInputError
from eli_kg.memory.errors import StoreReadOnly
from eli_kg.memory.render import FORMATS, RenderError, render
from eli_kg.memory.sparql_text import is_query
from eli_kg.memory_cli import MEMORY_HELP, ROBOT_HELP


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("query", nargs="?", help="the SPARQL query or update text")
    parser.add_argument("-f", "--file", type=Path, help="read the query or update from this file")
    parser.add_argument("--memory", metavar="STORE", default=None, help=MEMORY_HELP)
    parser.add_argument("--robot", metavar="NAME", default=None,
                        help=ROBOT_HELP + "; eligraph:scene and eligraph:dialog in the query are its graphs")
    parser.add_argument("--format", choices=FORMATS, default="table", help="how to print the answer")
    parser.add_argument("--lifelog", metavar="DIR", type=Path, default=None,
                        help="query the supervisor's dose lifelog folder (read-only, in its own "
                             "in-process memory with the ontology) instead of the robot's memory")


def _read_request(args: argparse.Namespace) -> str:
    if args.file is not None and args.query is not None:
        raise MemoryInputError("give the query as text or with -f FILE, not both")
    if args.file is not None:
        try:
            text: str = args.file.read_text(encoding="utf-8")
            return text
        except OSError as err:
            raise MemoryInputError(f"cannot read {args.file}: {err.strerror or err}") from None
    if args.query is None:
        raise MemoryInputError("say what to run: eli sparql 'SELECT …' or eli sparql -f FILE")
    query: str = args.query
    return query


def _run_on_lifelog(text: str, args: argparse.Namespace) -> int:
    """--lifelog DIR (supervisor's part): its doses in the lifelog graph of a throwaway memory."""
    from eli_kg.memory import GraphName
    from eli_kg.supervisor.lifelog import load_lifelog, read_lifelog

    if not is_query(text):
        raise MemoryInputError("the lifelog is append-only: it answers queries, not updates")
    for skipped in read_lifelog(args.lifelog).skipped:
        print(f"eli sparql: {skipped.file}:{skipped.line}: skipped a torn or incomplete lifelog line", file=sys.stderr)
    with Memory.open("memory:") as memory:
        memory.add(GraphName.LIFELOG, load_lifelog(args.lifelog))
        sys.stdout.write(render(memory.query(text), args.format))
    return 0


def _open(setting: str | None, robot: str | None, querying: bool) -> Memory:
    """The memory to run on; a read-only store folder still answers queries, as it is stored."""
    try:
        return Memory.open(setting, robot=robot)
    except StoreReadOnly as err:
        if not querying:
            raise
        memory = Memory.open(setting, read_only=True, robot=robot)
        print(f"eli sparql: note: memory folder {err.folder} is read-only: answering from it as stored "
              f"(ontology files not reloaded)", file=sys.stderr)
        return memory


def run(args: argparse.Namespace) -> int:
    try:
        text = _read_request(args)
        if args.lifelog is not None:
            return _run_on_lifelog(text, args)
        with _open(args.memory, args.robot, is_query(text)) as memory:
            for problem in memory.ontology_problems:
                print(f"eli sparql: warning: {problem} (its previous triples are kept)", file=sys.stderr)
            if is_query(text):
                sys.stdout.write(render(memory.query(text), args.format))
            else:
                before = memory.count()
                memory.update(text)
                after = memory.count()
                print(f"updated: memory holds {after} triples ({after - before:+d})")
    except (MemoryInputError, RenderError) as err:
        print(f"eli sparql: {err}", file=sys.stderr)
        return 2
    return 0
