"""`apprentice graph` and `apprentice kb ...`: inspecting and cleaning what the robot learned.

`register` adds both commands to the `apprentice` command tree; each parsed command carries a
`run` function taking the parsed arguments and returning an exit code.

The language normaliser (for `--around` and `why`) and the ASP compiler (for `show`) are
imported only when a command needs them, so listing knowledge does not load spaCy.
"""

from __future__ import annotations

import argparse
import functools
import os
import sys
from collections.abc import Callable, Sequence
from datetime import datetime
from pathlib import Path

from sqlalchemy.engine import make_url

from apprentice.inspection import (
    Decider,
    RuleCompiler,
    forget,
    list_triples,
    show_triple,
    stats,
    why,
)
from apprentice.knowledge.db import as_url, default_url
from apprentice.knowledge.graph import Normaliser, around, find_concept, graph_of
from apprentice.knowledge.records import TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError
from apprentice.knowledge.transfer import export_file, import_file
from apprentice.presentation.formats import BINARY_FORMATS, FORMATS, render


def resolve_normaliser() -> Normaliser:
    """The dialogue's text -> canonical key function."""
    from apprentice.nlp.normaliser import Normaliser as LanguageNormaliser
    from apprentice.nlp.pipeline import load_pipeline

    return LanguageNormaliser(load_pipeline()).key


def resolve_decider() -> Decider:
    """The ASP reasoner's choice of suggestion."""
    from apprentice.nlp.lexicon import context_lexicon
    from apprentice.rules.planner import Planner
    from apprentice.rules.schema import Situation

    def decide(triples: Sequence[TripleRecord], key: str) -> TripleRecord | None:
        planner = Planner(triples, context_lexicon().exposure)
        found = planner.reason(Situation("someone", said=((key, True),))).suggestion
        return found.triple if found else None

    return decide


def resolve_compiler() -> RuleCompiler:
    """The ASP compiler's one-triple function."""
    from apprentice.rules.compiler import triple_rules

    return triple_rules


def database(args: argparse.Namespace) -> str:
    """The knowledge base a command uses: --db, else $APPRENTICE_DB, else the default file."""
    return str(args.db or os.environ.get("APPRENTICE_DB") or default_url())


def _open(args: argparse.Namespace, create: bool = False) -> KnowledgeBase:
    url = as_url(database(args))
    parsed = make_url(url)
    # Opening a mistyped path would silently create an empty knowledge base; only commands
    # that add knowledge may do that.
    if (not create and parsed.get_backend_name() == "sqlite" and parsed.database
            and parsed.database != ":memory:" and not Path(parsed.database).exists()):
        raise KnowledgeError(f"there is no knowledge base at {parsed.database}")
    return KnowledgeBase(url)


def run_graph(args: argparse.Namespace) -> int:
    """`apprentice graph`: the knowledge graph, or one concept's neighbourhood, in a format."""
    if args.format in BINARY_FORMATS and args.out is None and sys.stdout.isatty():
        print(f"error: --format {args.format} needs --out FILE (or a pipe)", file=sys.stderr)
        return 2
    kb = _open(args)
    try:
        graph = graph_of(kb)
    finally:
        kb.close()
    if args.around:
        node = find_concept(graph, args.around, resolve_normaliser())
        graph = around(graph, node, args.depth)
    output = render(graph, args.format)
    if args.out is not None:
        data = output if isinstance(output, bytes) else output.encode("utf-8")
        args.out.write_bytes(data)
        print(f"wrote {args.out} ({args.format}, {graph.number_of_nodes()} nodes, "
              f"{graph.number_of_edges()} edges)", file=sys.stderr)
    elif isinstance(output, bytes):
        sys.stdout.buffer.write(output)
    else:
        sys.stdout.write(output)
    return 0


def run_list(args: argparse.Namespace) -> int:
    """`kb list`."""
    kb = _open(args)
    try:
        sys.stdout.write(list_triples(kb, include_retracted=args.all))
    finally:
        kb.close()
    return 0


def run_show(args: argparse.Namespace) -> int:
    """`kb show ID`."""
    kb = _open(args)
    try:
        sys.stdout.write(show_triple(kb, args.id, resolve_compiler()))
    finally:
        kb.close()
    return 0


def run_why(args: argparse.Namespace) -> int:
    """`kb why TEXT`."""
    kb = _open(args)
    try:
        sys.stdout.write(why(kb, " ".join(args.text), resolve_normaliser(), resolve_decider()))
    finally:
        kb.close()
    return 0


def run_stats(args: argparse.Namespace) -> int:
    """`kb stats`."""
    kb = _open(args)
    try:
        sys.stdout.write(stats(kb))
    finally:
        kb.close()
    return 0


def _ask(question: str) -> bool:
    try:
        answer = input(f"{question} [y/N] ")
    except EOFError:  # no one to answer (a pipe, a script): the safe answer is no
        return False
    return answer.strip().lower() in ("y", "yes")


def run_forget(args: argparse.Namespace) -> int:
    """`kb forget ID`: retract after asking, unless --yes."""
    kb = _open(args)
    try:
        done, message = forget(kb, args.id, datetime.now(), args.reason,
                               confirm=None if args.yes else _ask)
    finally:
        kb.close()
    sys.stdout.write(message)
    return 0 if done else 1


def run_export(args: argparse.Namespace) -> int:
    """`kb export FILE`."""
    kb = _open(args)
    try:
        count = export_file(kb, args.file, datetime.now())
    finally:
        kb.close()
    print(f"exported {count} triples to {args.file}")
    return 0


def run_import(args: argparse.Namespace) -> int:
    """`kb import FILE`: merge, then say what was added, merged and skipped."""
    if not args.file.is_file():  # checked first, so a mistyped name creates no database
        raise KnowledgeError(f"there is no file {args.file}")
    kb = _open(args, create=True)
    try:
        report = import_file(kb, args.file)
    finally:
        kb.close()
    sys.stdout.write(f"imported {args.file}: " + report.text())
    return 0


def _guarded(run: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """`run`, with knowledge and file errors turned into one line on stderr and exit code 1.

    The main command calls `args.run(args)` directly, so the guard travels with the command.
    """
    @functools.wraps(run)
    def guarded(args: argparse.Namespace) -> int:
        try:
            return run(args)
        except (KnowledgeError, OSError) as exc:  # OSError: a file to read or write
            print(f"error: {exc}", file=sys.stderr)
            return 1

    return guarded


def _db_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--db", help="knowledge base file or SQLAlchemy URL "
                        "(default: $APPRENTICE_DB, else the user data directory)")


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the `graph` and `kb` commands to the main command's subparsers."""
    graph = subparsers.add_parser("graph", help="the learned knowledge as a graph",
                                  description="Draw or export the knowledge graph.")
    _db_option(graph)
    graph.add_argument("--format", choices=FORMATS, default="text")
    graph.add_argument("--out", type=Path, help="write to this file instead of standard output")
    graph.add_argument("--around", metavar="CONCEPT",
                       help="only the neighbourhood of this concept (matched like the dialogue)")
    graph.add_argument("--depth", type=int, default=2, help="how far --around reaches")
    graph.set_defaults(run=_guarded(run_graph))
    kb = subparsers.add_parser("kb", help="inspect and clean the knowledge base",
                               description="Inspect, explain, forget and move learned knowledge.")
    commands = kb.add_subparsers(dest="kb_command", required=True, metavar="COMMAND")
    for name, run, text in (("list", run_list, "a table of the learned triples"),
                            ("show", run_show, "everything about one triple"),
                            ("why", run_why, "why the robot would suggest something"),
                            ("stats", run_stats, "counts, most supported, never confirmed"),
                            ("forget", run_forget, "retract a triple"),
                            ("export", run_export, "write the knowledge to a JSON file"),
                            ("import", run_import, "merge a JSON file into the knowledge")):
        sub = commands.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".")
        _db_option(sub)
        sub.set_defaults(run=_guarded(run))
        _arguments(name, sub)


def _arguments(name: str, sub: argparse.ArgumentParser) -> None:
    if name == "list":
        sub.add_argument("--all", action="store_true", help="include retracted triples")
    elif name in ("show", "forget"):
        sub.add_argument("id", type=int, help="the triple id (see kb list)")
    if name == "forget":
        sub.add_argument("--yes", action="store_true", help="do not ask for confirmation")
        sub.add_argument("--reason", default="", help="why it is forgotten (kept in the log)")
    elif name == "why":
        sub.add_argument("text", nargs="+", help='what a person says, e.g. "I am freezing"')
    elif name in ("export", "import"):
        sub.add_argument("file", type=Path)
