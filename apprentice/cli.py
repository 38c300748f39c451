"""The ``apprentice`` command: one tree of subcommands, one way to fail.

``build_parser`` describes every subcommand (chat, rules, test, graph, kb ..., sim) without
importing any of them: building it loads neither spaCy, clingo, MuJoCo, SQLAlchemy, alembic,
networkx nor matplotlib, so ``apprentice --help`` answers at once. Each parsed command names its
run function as ``"module:function"``; ``main`` imports it only when that command runs.

Exit codes and errors, the same for every command:

    0    success.
    1    the command ran and its result is a failure (a suite or a scenario check failed, there
         is no triple to forget), or it could not do its job: an ApprenticeError or an OSError
         (an unreachable knowledge base, a missing or malformed file), told in one line on
         stderr, ``apprentice: <message>``.
    2    a usage error: argparse's own (an unknown option, a missing argument) and options that
         cannot be honoured (``graph --format png`` to a terminal, ``sim --viewer`` without a
         display), in the same style: ``apprentice: <message>``.
    130  interrupted (Ctrl-C), at any moment (while imports run and spaCy loads too), quietly.

An unexpected exception is a bug: ``apprentice: internal error: <Type>: <message> (details in
<log file>)``, exit 1; the traceback goes to the log file only. A closed pipe on standard output
(``apprentice kb list | head -1``) ends the command quietly with 1.

Environment variables (see :mod:`apprentice.settings`): ``APPRENTICE_DB`` (the knowledge base
when ``--db`` is not given), ``APPRENTICE_LOG_DIR`` (the log file's folder), ``APPRENTICE_USER``
(``chat --user``), ``APPRENTICE_LOG_RETENTION`` (``--log-retention``); ``MUJOCO_GL=egl``
renders the simulation without a display.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NoReturn

from apprentice import __version__
from apprentice.settings import (
    default_retention,
    default_robot,
    default_user,
    resolve_db,
    retention_days,
    setup_logging,
)

__all__ = ["FAILURE", "INTERRUPTED", "OK", "USAGE", "UsageError", "build_parser", "main",
           "run_command"]

log = logging.getLogger(__name__)

OK, FAILURE, USAGE, INTERRUPTED = 0, 1, 2, 130

# The names of `apprentice.presentation.formats.FORMATS`, here so that the parser does not import
# networkx (tests/test_cli.py keeps the two equal).
GRAPH_FORMATS = ("text", "json", "graphml", "gexf", "dot", "png", "svg", "html")

LOADING = "Loading the language model…"


class UsageError(Exception):
    """Options that cannot be honoured together or here; exit 2, like argparse's own errors."""


class Parser(argparse.ArgumentParser):
    """argparse, with its errors in the one style: ``apprentice: <message>``, exit 2."""

    def error(self, message: str) -> NoReturn:
        """Print the usage error as one line and exit 2."""
        where = self.prog.removeprefix("apprentice").strip()
        self.exit(USAGE, f"apprentice: {where + ': ' if where else ''}{message} "
                         f"(see '{self.prog} --help')\n")


Predicate = Callable[[argparse.Namespace], bool]


def _never(_args: argparse.Namespace) -> bool:
    return False


def _always(_args: argparse.Namespace) -> bool:
    return True


def _loadable(scenario: str | None) -> bool:
    """Whether to load the language model first for a scenario: not for a mistyped file name,
    which is reported at once instead."""
    return scenario is None or Path(scenario).is_file()


def _command(parser: argparse.ArgumentParser, run: str | Callable[[argparse.Namespace], str], *,
             language: Predicate = _never,
             temporary_db: Predicate = _never, check: str | None = None) -> None:
    """What a parsed command does: its run function and what ``main`` prepares for it.

    Args:
        run: ``"module:function"`` (or a function of the parsed arguments naming one): the
            function taking the parsed arguments and returning the exit code; imported only
            when the command runs.
        language: Whether the command needs the language model (loaded first, with a line on
            stderr saying so).
        temporary_db: Whether the command's default knowledge base is a temporary one.
        check: ``"module:function"`` refusing options that cannot be honoured (a UsageError),
            called before anything else, so they are refused before long work starts.
    """
    parser.set_defaults(run=run, language=language, temporary_db=temporary_db, check=check)


def _options(db: bool = True) -> list[argparse.ArgumentParser]:
    """The options every subcommand takes (``-v`` may also follow the subcommand)."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-v", "--verbose", action="store_true", default=argparse.SUPPRESS,
                        help="log to stderr too")
    if db:
        common.add_argument("--db", metavar="PATH_OR_URL",
                            help="knowledge base: a SQLite file or any SQLAlchemy URL "
                                 "(default: $APPRENTICE_DB, else the user's data directory)")
    return [common]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand; it imports none of them."""
    parser = Parser(prog="apprentice",
                    description="A social robot's mind that learns from conversation.",
                    epilog="Exit codes: 0 success, 1 failed or could not do its job, "
                           "2 usage error, 130 interrupted.")
    parser.add_argument("--version", action="version", version=f"apprentice {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log to stderr too")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    _chat(commands)
    _rules(commands)
    _test(commands)
    _graph(commands)
    _kb(commands)
    _sim(commands)
    return parser


Subparsers = argparse._SubParsersAction  # type: ignore[type-arg]


def _chat(commands: Subparsers) -> None:
    chat = commands.add_parser("chat", parents=_options(), help="talk to the robot in the console",
                               description="Talk to the robot. Piped, each line is one "
                               "utterance and each reply is printed as 'Robot: <text>'.")
    chat.add_argument("--user", default=default_user(),
                      help="who is talking (default: $APPRENTICE_USER, else Visitor)")
    _robot_option(chat)
    _retention_option(chat)
    _trust_option(chat)
    chat.add_argument("--trace", action="store_true",
                      help="print the messages flowing between actors (to stderr)")
    chat.add_argument("--sim", metavar="SCENARIO",
                      help="attach the console to a simulated mall (without --db: a temporary "
                           "knowledge base holding the scenario's knowledge)")
    _command(chat, lambda args: ("apprentice.sim_chat:run_sim_chat" if args.sim
                                 else "apprentice.chat:run_chat"),
             language=lambda args: _loadable(args.sim),
             temporary_db=lambda args: bool(args.sim))


def _rules(commands: Subparsers) -> None:
    rules = commands.add_parser("rules", parents=_options(),
                                help="print the ASP program the planner solves")
    rules.add_argument("--say", metavar="TEXT",
                       help="print exactly the program solved for this utterance")
    rules.add_argument("--user", default="Visitor", help="who says it (with --say)")
    rules.add_argument("--world", nargs="*", default=[], metavar="KEY=VALUE",
                       help="what the robot perceives (with --say)")
    _command(rules, "apprentice.rules_command:print_rules",
             language=lambda args: bool(args.say))


def _test(commands: Subparsers) -> None:
    test = commands.add_parser("test", parents=_options(db=False),
                               help="run dialogue suites (YAML) against the robot")
    test.add_argument("paths", nargs="+", metavar="FILE_OR_DIR",
                      help="suite files, or directories searched for *.yaml / *.yml")
    test.add_argument("--junit-xml", metavar="FILE", help="also write a JUnit XML report")
    test.add_argument("-j", "--jobs", type=int, default=1, metavar="N",
                      help="run suites in N parallel processes (default 1)")
    test.add_argument("--update", action="store_true",
                      help="rewrite each suite's expectations from this run (golden update)")
    # With -j N the worker processes load the model, not this one.
    _command(test, "apprentice.suite_command:run_command", language=lambda args: args.jobs <= 1,
             check="apprentice.preflight:check_test")


def _graph(commands: Subparsers) -> None:
    graph = commands.add_parser("graph", parents=_options(),
                                help="the learned knowledge as a graph",
                                description="Draw or export the knowledge graph.")
    graph.add_argument("--format", choices=GRAPH_FORMATS, default="text")
    graph.add_argument("--out", type=Path, help="write to this file instead of standard output")
    graph.add_argument("--around", metavar="CONCEPT",
                       help="only the neighbourhood of this concept (matched like the dialogue)")
    graph.add_argument("--depth", type=int, default=2, help="how far --around reaches")
    _command(graph, "apprentice.kb_command:run_graph", language=lambda args: bool(args.around),
             check="apprentice.preflight:check_graph")


KB_COMMANDS = (("list", "a table of the learned triples"),
               ("show", "everything about one triple"),
               ("why", "why the robot would suggest something"),
               ("stats", "counts, most supported, never confirmed"),
               ("words", "the phrases learned to mean a known concept"),
               ("forget", "retract a triple, or forget a learned phrase (wID)"),
               ("review", "what was learned and not approved yet, newest first"),
               ("approve", "record that you reviewed a triple and approve it"),
               ("export", "write the knowledge to a JSON file"),
               ("import", "merge a JSON file into the knowledge"),
               ("erase-person", "erase what a person said, and their name"),
               ("prune-log", "delete what the log holds beyond the retention"))


def _forget_id(text: str) -> int | str:
    """A triple id (12, #12), or a learned phrase's id as "w12"."""
    word = text.strip().lower().removeprefix("#")
    digits = word.removeprefix("w")
    if not digits.isdigit():
        raise argparse.ArgumentTypeError(f"{text!r} is not a triple id (12) or a learned "
                                         "phrase's id (w12)")
    return word if word.startswith("w") else int(digits)


def _kb(commands: Subparsers) -> None:
    kb = commands.add_parser("kb", parents=_options(db=False),
                             help="inspect and clean the knowledge base",
                             description="Inspect, explain, forget and move learned knowledge.")
    subcommands = kb.add_subparsers(dest="kb_command", required=True, metavar="COMMAND")
    for name, text in KB_COMMANDS:
        sub = subcommands.add_parser(name, parents=_options(), help=text,
                                     description=text[0].upper() + text[1:] + ".")
        if name == "list":
            sub.add_argument("--all", action="store_true", help="include retracted triples")
        elif name in ("show", "approve"):
            sub.add_argument("id", type=int, help="the triple id (see kb list)")
        elif name == "forget":
            sub.add_argument("id", type=_forget_id,
                             help="the triple id (see kb list), or w and the id of a learned "
                                  "phrase (see kb words), e.g. w3")
        if name in ("show", "review"):
            _trust_option(sub)
        elif name == "approve":
            sub.add_argument("--by", metavar="NAME",
                             help="who approves it (default: your login name)")
        if name in ("forget", "erase-person"):
            sub.add_argument("--yes", action="store_true", help="do not ask for confirmation")
        if name == "forget":
            sub.add_argument("--reason", default="", help="why it is forgotten (kept in the log)")
        elif name == "erase-person":
            sub.add_argument("name", metavar="NAME",
                             help="the person, as the robot knows them (see kb stats)")
        elif name == "prune-log":
            _retention_option(sub)
        elif name == "why":
            sub.add_argument("text", nargs="+", help='what a person says, e.g. "I am freezing"')
        elif name in ("export", "import"):
            sub.add_argument("file", type=Path)
        if name == "import":
            sub.add_argument("--vouch", action="store_true",
                             help="keep each credit's own source in support (your own backup); "
                                  "without it the file counts as one source")
        _command(sub, f"apprentice.kb_command:run_{name.replace('-', '_')}",
                 language=_always if name == "why" else _never)


def _retention_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--log-retention", metavar="DAYS", type=retention_days,
                        default=default_retention(),
                        help="days the log keeps what was said; older entries are deleted "
                             "(default: $APPRENTICE_LOG_RETENTION, else 30; 'forever' keeps "
                             "everything)")


def _trust_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--trust", metavar="FILE", type=Path,
                        help="the trust policy: teaching rate, trusted and banned people "
                             "(default: $APPRENTICE_TRUST, else the shipped data/trust.yaml)")


def _robot_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--robot", metavar="NAME", default=default_robot(),
                        help="which robot of a fleet this is, recorded with what it learns, "
                             "e.g. entrance (default: $APPRENTICE_ROBOT, else the host name)")


def _sim(commands: Subparsers) -> None:
    sim = commands.add_parser("sim", parents=_options(),
                              help="run a mall scenario in the MuJoCo simulation",
                              description="Run a scenario headless, print its timeline and "
                              "check it. Without --db (and $APPRENTICE_DB) the scenario's "
                              "knowledge is taught into a temporary knowledge base.")
    sim.add_argument("scenario", help="scenario YAML file, e.g. data/scenarios/rainy_exit.yaml")
    _robot_option(sim)
    sim.add_argument("--render", metavar="DIR", help="save PNG frames at key moments here")
    sim.add_argument("--video", metavar="FILE", help="save a .gif (or .mp4) of the run")
    sim.add_argument("--realtime", action="store_true", help="run at wall-clock speed")
    sim.add_argument("--viewer", action="store_true",
                     help="open MuJoCo's interactive viewer (needs a display)")
    _command(sim, "apprentice.sim_command:run_cli", language=lambda args: _loadable(args.scenario),
             temporary_db=_always, check="apprentice.preflight:check_sim")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``apprentice`` console command; returns the exit code.

    Never raises (not even SystemExit for ``--help`` or a usage error): the exit code says it.
    """
    try:
        parser = build_parser()
        try:
            args = parser.parse_args(argv)
        except SystemExit as done:  # --help, --version, a usage error
            return done.code if isinstance(done.code, int) else (OK if done.code is None
                                                                 else USAGE)
        if args.command is None:
            parser.print_help(sys.stderr)
            return USAGE
        return run_command(args, setup_logging(args.verbose))
    except KeyboardInterrupt:
        return _interrupted()


def run_command(args: argparse.Namespace, log_file: Path | None = None) -> int:
    """Run a parsed command: resolve its knowledge base, load what it needs, turn errors into
    the exit codes and lines of the module docstring."""
    try:
        if getattr(args, "check", None):
            _function(args.check)(args)
        if hasattr(args, "db"):
            args.db = resolve_db(args.db, temporary=args.temporary_db(args))
        if args.language(args):
            _load_language()
        target = args.run(args) if callable(args.run) else args.run
        return int(_function(target)(args) or OK)
    except KeyboardInterrupt:
        return _interrupted()
    except UsageError as exc:
        print(f"apprentice: {_one_line(exc)}", file=sys.stderr)
        return USAGE
    except BrokenPipeError:
        _quiet_stdout()
        return FAILURE
    except Exception as exc:  # noqa: BLE001 - every failure leaves as an exit code
        return _failed(args, exc, log_file)


def _function(target: str) -> Callable[[argparse.Namespace], int | None]:
    """The function a ``"module:function"`` names, imported now."""
    module, _, function = target.partition(":")
    return getattr(importlib.import_module(module), function)  # type: ignore[no-any-return]


def _failed(args: argparse.Namespace, exc: Exception, log_file: Path | None) -> int:
    command = " ".join(part for part in (args.command, getattr(args, "kb_command", None))
                       if part)
    if _told_in_words(exc):
        log.warning("apprentice %s: %s", command, exc, exc_info=True)
        print(f"apprentice: {_one_line(exc)}", file=sys.stderr)
        return FAILURE
    log.critical("apprentice %s: internal error", command, exc_info=True)
    _stop_actors()
    where = f"details in {log_file}" if log_file else "details below"
    print(f"apprentice: internal error: {type(exc).__name__}: {_one_line(exc)} ({where})",
          file=sys.stderr)
    if log_file is None:  # nowhere else to keep the traceback
        import traceback

        traceback.print_exception(exc, file=sys.stderr)
    return FAILURE


def _told_in_words(exc: BaseException) -> bool:
    """An error that says in words what went wrong: ours (ApprenticeError) or the system's."""
    if isinstance(exc, OSError):
        return True
    # The error tree lives on the knowledge floor; if it was never imported, this is not ours.
    errors = sys.modules.get("apprentice.knowledge.errors")
    return errors is not None and isinstance(exc, errors.ApprenticeError)


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror and exc.filename is not None:
        return f"{exc.strerror}: {exc.filename}"
    return " ".join(line.strip() for line in str(exc).splitlines() if line.strip()) or repr(exc)


def _load_language() -> None:
    """Load the language model first, saying so on a terminal (it takes seconds)."""
    from apprentice.progress import Status

    with Status(LOADING):
        from apprentice.nlp.pipeline import load_pipeline

        load_pipeline()


def _interrupted() -> int:
    """Ctrl-C: stop what still runs, say nothing, exit 130."""
    try:
        _stop_actors()
    except KeyboardInterrupt:  # pressed again while stopping
        pass
    return INTERRUPTED


def _stop_actors() -> None:
    """Stop every actor still running, so that the process can end (their threads would hold it)."""
    shell = sys.modules.get("apprentice.actors.shell")  # loaded with any actor of ours
    if shell is not None:
        shell.stop_every_actor()


def _quiet_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null, so the exit flush does not fail too."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":  # python -m apprentice.cli: run the module as imported, so that
    from apprentice.cli import main as imported_main  # its classes are the ones others raise

    sys.exit(imported_main())
