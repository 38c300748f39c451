"""The `apprentice` command: chat, rules, and the subcommands other packages register."""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import platformdirs

from apprentice.knowledge.db import as_url, default_url
from apprentice.knowledge.errors import ApprenticeError

log = logging.getLogger(__name__)
# Packages that add their own subcommands with a `register(subparsers)` function.
SUBCOMMAND_MODULES = ("apprentice.suite_command", "apprentice.kb_command", "apprentice.sim_command")


def resolve_db(db: str | None) -> str:
    """The knowledge base to open: --db, else $APPRENTICE_DB, else the user's data directory."""
    return as_url(db or os.environ.get("APPRENTICE_DB") or default_url())


def shown_url(url: str) -> str:
    """A URL fit to print: passwords hidden."""
    from sqlalchemy.engine import make_url

    return make_url(url).render_as_string(hide_password=True)


def setup_logging(verbose: bool) -> Path:
    """Log to a file in the user's log directory; with --verbose, to stderr as well.

    Tracebacks go to the file: a person at the console gets words, not a stack.
    """
    folder = Path(platformdirs.user_log_dir("apprentice"))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "apprentice.log"
    handlers: list[logging.Handler] = [logging.FileHandler(path, encoding="utf-8")]
    if verbose:
        handlers.append(logging.StreamHandler(sys.stderr))
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, handlers=handlers,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    return path


def _add_db(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--db", metavar="PATH_OR_URL",
                        help="knowledge base: a SQLite file or any SQLAlchemy URL "
                             "(default: $APPRENTICE_DB or the user's data directory)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="apprentice", description="A social robot's mind that learns from conversation.")
    parser.add_argument("-v", "--verbose", action="store_true", help="log to stderr too")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    chat = commands.add_parser("chat", help="talk to the robot in the console")
    chat.add_argument("--user", default=os.environ.get("APPRENTICE_USER", "Visitor"),
                      help="who is talking (default: Visitor)")
    _add_db(chat)
    chat.add_argument("--trace", action="store_true",
                      help="print the messages flowing between actors (to stderr)")
    chat.add_argument("--sim", metavar="SCENARIO", help="attach the console to a simulated mall")
    chat.set_defaults(run=_run_chat)
    rules = commands.add_parser("rules", help="print the ASP program the planner solves")
    _add_db(rules)
    rules.add_argument("--say", metavar="TEXT",
                       help="print exactly the program solved for this utterance")
    rules.add_argument("--user", default="Visitor", help="who says it (with --say)")
    rules.add_argument("--world", nargs="*", default=[], metavar="KEY=VALUE",
                       help="what the robot perceives (with --say)")
    rules.set_defaults(run=_run_rules)
    for register in _registrations():
        register(commands)
    return parser


def _registrations() -> list[Callable[[argparse._SubParsersAction], None]]:  # type: ignore[type-arg]
    found = []
    for module in SUBCOMMAND_MODULES:
        try:
            found.append(importlib.import_module(module).register)
        except ModuleNotFoundError as exc:
            if exc.name != module:
                raise  # a real missing dependency must not hide a command silently
    return found


def _run_chat(args: argparse.Namespace) -> int:
    if args.sim:
        from apprentice.sim_chat import run_sim_chat  # the console attached to the simulated mall

        return run_sim_chat(args, resolve_db(args.db))
    from apprentice.chat import run_chat

    return run_chat(args, resolve_db(args.db))


def _run_rules(args: argparse.Namespace) -> int:
    from apprentice.rules_command import print_rules

    return print_rules(args, resolve_db(args.db))


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `apprentice` console command."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help()
        return 2
    setup_logging(args.verbose)
    try:
        return int(args.run(args) or 0)
    except KeyboardInterrupt:
        return 130
    except ApprenticeError as exc:  # words for the person; the traceback goes to the log
        log.exception("apprentice %s failed", args.command)
        print(f"apprentice: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
