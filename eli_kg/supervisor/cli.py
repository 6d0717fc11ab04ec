"""`eli supervisor serve`: run the vetting supervisor as a TCP service.

The token comes from --token-file or the ELI_SUPERVISOR_TOKEN environment variable
(never from a flag's value, which other users could read in the process list).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import signal
import sys
from collections.abc import Sequence
from pathlib import Path

from eli_kg.clingo_runner import RulesError
from eli_kg.paths import LIFELOG_DIR
from eli_kg.supervisor.knowledge import DRUGS_PATH, FORMULARY_PATH, PATIENTS_PATH, KnowledgeError
from eli_kg.supervisor.rules import RULES_PATH
from eli_kg.supervisor.server import ServerConfig, Supervisor, SupervisorServer

TOKEN_ENV = "ELI_SUPERVISOR_TOKEN"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    serve = sub.add_parser("serve", help="serve vetting requests until interrupted")
    serve.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    serve.add_argument("--port", type=int, default=7878, help="TCP port; 0 picks a free one (default 7878)")
    serve.add_argument("--token-file", type=Path, help=f"file holding the shared robot token (else ${TOKEN_ENV})")
    serve.add_argument("--lifelog", type=Path, default=LIFELOG_DIR, help="lifelog folder (default data/lifelog)")
    serve.add_argument("--drugs", type=Path, default=DRUGS_PATH, help="OWL drug taxonomy (RDF/XML)")
    serve.add_argument("--patients", type=Path, default=PATIENTS_PATH, help="patient records (Turtle)")
    serve.add_argument("--formulary", type=Path, default=FORMULARY_PATH,
                       help="the care home's brand names typed by drug class (Turtle)")
    serve.add_argument("--rules", type=Path, default=RULES_PATH, help="clingo decision rules")
    serve.add_argument("--idle-timeout", type=float, default=60.0, help="seconds before a silent client is dropped")
    serve.add_argument("--auth-deadline", type=float, default=2.0,
                       help="seconds a new connection has to present the token (default 2)")
    serve.add_argument("--max-unauthenticated", type=int, default=256,
                       help="connections without a token at once, from all addresses (default 256)")
    serve.add_argument("--max-unauthenticated-per-peer", type=int, default=16,
                       help="connections without a token at once from one address (default 16)")


def _token(args: argparse.Namespace) -> str | None:
    if args.token_file is not None:
        try:
            return args.token_file.read_text(encoding="utf-8").strip() or None
        except OSError as err:
            print(f"eli supervisor: cannot read token file {args.token_file}: {err}", file=sys.stderr)
            return None
    return os.environ.get(TOKEN_ENV) or None


async def _serve(server: SupervisorServer, host: str, port: int) -> None:
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    bound_host, bound_port = await server.start(host, port)
    print(f"eli supervisor: listening on {bound_host}:{bound_port}", flush=True)
    await stop.wait()
    await server.close()


def run(args: argparse.Namespace) -> int:
    token = _token(args)
    if not token:
        print(f"eli supervisor: no token; set {TOKEN_ENV} or pass --token-file", file=sys.stderr)
        return 2
    config = ServerConfig(token=token, lifelog_dir=args.lifelog, drugs_path=args.drugs, patients_path=args.patients,
                          formulary_path=args.formulary, rules_path=args.rules, idle_timeout_s=args.idle_timeout,
                          auth_deadline_s=args.auth_deadline, max_unauthenticated=args.max_unauthenticated,
                          max_unauthenticated_per_peer=args.max_unauthenticated_per_peer)
    try:
        supervisor = Supervisor.from_config(config)
    except (KnowledgeError, RulesError, OSError) as err:
        print(f"eli supervisor: {err}", file=sys.stderr)
        return 2
    for skipped in supervisor.lifelog.skipped:
        print(f"eli supervisor: lifelog {skipped.file}:{skipped.line}: skipped torn or incomplete line", file=sys.stderr)
    try:
        asyncio.run(_serve(SupervisorServer(supervisor, config), args.host, args.port))
    except OSError as err:
        print(f"eli supervisor: cannot listen on {args.host}:{args.port}: {err}", file=sys.stderr)
        return 2
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="eli supervisor", description="run the vetting supervisor service")
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
