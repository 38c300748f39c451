"""`apprentice graph` and `apprentice kb ...`: inspecting and cleaning what the robot learned.

The arguments are in the command tree (`apprentice.cli`); each `run_*` function takes the parsed
arguments (`args.db` already resolved to a URL) and returns an exit code. A knowledge or file
error is raised (`KnowledgeError`, `OSError`): the command tree says it in one line, exit 1.

The language normaliser (for `--around` and `why`), the safety screen (for `import`) and the
ASP compiler (for `show`) are imported only when a command needs them, so listing knowledge
does not load spaCy.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable, Sequence
from datetime import datetime, timedelta
from pathlib import Path

from sqlalchemy.engine import make_url

from apprentice.cli import UsageError
from apprentice.inspection import (
    Decider,
    RuleCompiler,
    approve,
    forget,
    forget_word,
    list_triples,
    list_words,
    review,
    show_triple,
    stats,
    why,
)
from apprentice.knowledge.graph import Normaliser, around, find_concept, graph_of
from apprentice.knowledge.records import Erasure, TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError
from apprentice.knowledge.transfer import Vet, export_file, import_file
from apprentice.presentation.formats import BINARY_FORMATS, render
from apprentice.presentation.safe import printable
from apprentice.progress import Progress
from apprentice.settings import RETENTION_VARIABLE

log = logging.getLogger(__name__)


def resolve_normaliser() -> Normaliser:
    """The dialogue's text -> canonical key function."""
    from apprentice.nlp.normaliser import Normaliser as LanguageNormaliser
    from apprentice.nlp.pipeline import load_pipeline

    return LanguageNormaliser(load_pipeline()).key


def resolve_vet() -> Vet:
    """The safety screen over imported knowledge (nlp/safety.py): flags what must never be
    suggested."""
    from apprentice.nlp.pipeline import load_pipeline
    from apprentice.nlp.safety import screen_for, vet

    screen = screen_for(load_pipeline())
    return lambda lessons: vet(lessons, screen)


def resolve_decider() -> Decider:
    """The ASP reasoner's answer (its suggestion and the chain it followed) for a concept."""
    from apprentice.inspection import reasoning_for
    from apprentice.nlp.lexicon import context_lexicon
    from apprentice.rules.reasoner import Reasoning

    def decide(triples: Sequence[TripleRecord], key: str) -> Reasoning:
        return reasoning_for(triples, key, context_lexicon().exposure)

    return decide


def resolve_compiler() -> RuleCompiler:
    """The ASP compiler's one-triple function."""
    from apprentice.rules.compiler import triple_rules

    return triple_rules


def _open(args: argparse.Namespace, create: bool = False) -> KnowledgeBase:
    url = args.db
    parsed = make_url(url)
    # Opening a mistyped path would silently create an empty knowledge base; only commands
    # that add knowledge may do that.
    if (not create and parsed.get_backend_name() == "sqlite" and parsed.database
            and parsed.database != ":memory:" and not Path(parsed.database).exists()):
        raise KnowledgeError(f"there is no knowledge base at {parsed.database}")
    return KnowledgeBase(url)


def _say(text: str) -> None:
    """Write text taught by people to stdout: escape codes are shown, never obeyed."""
    sys.stdout.write(printable(text))


def run_graph(args: argparse.Namespace) -> int:
    """`apprentice graph`: the knowledge graph, or one concept's neighbourhood, in a format."""
    if args.format in BINARY_FORMATS and args.out is None and sys.stdout.isatty():
        raise UsageError(f"--format {args.format} needs --out FILE (or a pipe)")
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
        _say(list_triples(kb, include_retracted=args.all))
    finally:
        kb.close()
    return 0


def _report(args: argparse.Namespace, text: Callable[[KnowledgeBase], str]) -> int:
    """Say what `text` finds in the knowledge base."""
    kb = _open(args)
    try:
        _say(text(kb))
    finally:
        kb.close()
    return 0


def run_words(args: argparse.Namespace) -> int:
    """`kb words`."""
    return _report(args, list_words)


def run_show(args: argparse.Namespace) -> int:
    """`kb show ID`."""
    from apprentice.settings import resolve_trust

    kb = _open(args)
    try:
        _say(show_triple(kb, args.id, resolve_compiler(), resolve_trust(args.trust)))
    finally:
        kb.close()
    return 0


def run_why(args: argparse.Namespace) -> int:
    """`kb why TEXT`."""
    kb = _open(args)
    try:
        _say(why(kb, " ".join(args.text), resolve_normaliser(), resolve_decider()))
    finally:
        kb.close()
    return 0


def run_stats(args: argparse.Namespace) -> int:
    """`kb stats`."""
    return _report(args, stats)


def run_review(args: argparse.Namespace) -> int:
    """`kb review`: what was learned and not approved yet, newest first."""
    from apprentice.settings import resolve_trust

    trust = resolve_trust(args.trust)
    kb = _open(args)
    try:
        _say(review(kb, trust))
    finally:
        kb.close()
    return 0


def run_approve(args: argparse.Namespace) -> int:
    """`kb approve ID`: record who approved it, and when."""
    import getpass

    try:
        login = getpass.getuser()
    except (OSError, KeyError):  # no login name (a container without a passwd entry)
        login = "operator"
    by = " ".join((args.by or login or "operator").split())[:200]
    kb = _open(args)
    try:
        _say(approve(kb, args.id, by, datetime.now()))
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
    """`kb forget ID`: retract after asking, unless --yes; `kb forget wID` forgets a learned
    phrase."""
    kb = _open(args)
    confirm = None if args.yes else _ask
    try:
        if isinstance(args.id, str):
            done, message = forget_word(kb, int(args.id[1:]), confirm)
        else:
            done, message = forget(kb, args.id, datetime.now(), args.reason, confirm)
    finally:
        kb.close()
    _say(message)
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
        screen = resolve_vet()
        with Progress(f"Importing {args.file}", 0) as progress:
            report = import_file(kb, args.file, progress, screen, vouched=args.vouch)
    finally:
        kb.close()
    _say(f"imported {args.file}: " + report.text())
    return 0


def run_erase_person(args: argparse.Namespace) -> int:
    """`kb erase-person NAME`: erase what they said and their name, after asking unless
    --yes; 1 if no one has that name (or the answer is no)."""
    from apprentice.knowledge.text import clean_name

    name = clean_name(args.name)
    kb = _open(args)
    try:
        found = kb.erase_person(name, dry_run=True)
        if found is None:
            raise KnowledgeError(f"no one called {name!r} is known here (kb stats lists "
                                 "those who taught)")
        if not args.yes and not _ask(f"Erase {_erasure(found)}?"):
            _say("Nothing was erased.\n")
            return 1
        erased = kb.erase_person(name)
    finally:
        kb.close()
    assert erased is not None
    one = erased.triples == 1
    _say(f"Erased {_erasure(erased)}. {erased.triples} triple{'' if one else 's'} "
         f"keep{'s' if one else ''} the support they gave, credited to {erased.marker!r}.\n")
    return 0


def _erasure(erasure: Erasure) -> str:
    return (f"what {erasure.name} said ({erasure.entries} log entr"
            f"{'y' if erasure.entries == 1 else 'ies'} in {erasure.conversations} "
            f"conversation{'' if erasure.conversations == 1 else 's'}) and their name")


def run_prune_log(args: argparse.Namespace) -> int:
    """`kb prune-log`: delete the log entries older than the retention."""
    if args.log_retention is None:
        print("the log is kept forever (--log-retention forever); nothing to delete")
        return 0
    kb = _open(args)
    try:
        deleted = prune_log(kb, args.log_retention)
    finally:
        kb.close()
    print(f"deleted {deleted} log entr{'y' if deleted == 1 else 'ies'} older than "
          f"{args.log_retention} day{'' if args.log_retention == 1 else 's'}")
    return 0


def prune_log(kb: KnowledgeBase, days: int | None, now: datetime | None = None) -> int:
    """Delete what the log holds beyond `days` (None: nothing); returns how many entries."""
    if days is None:
        return 0
    return kb.prune_log((now or datetime.now()) - timedelta(days=days))


def prune_at_start(url: str, days: int | None) -> None:
    """`chat` starting: apply the retention. A knowledge base that cannot be written (or
    opened) is reported when it matters, by the dialogue; here only in the log."""
    if days is None:
        return
    try:
        kb = KnowledgeBase(url)
        try:
            deleted = prune_log(kb, days)
        finally:
            kb.close()
    except KnowledgeError as exc:
        log.warning("cannot apply the log retention (%s=%s): %s", RETENTION_VARIABLE, days, exc)
        return
    if deleted:
        log.info("deleted %d log entries older than %d days", deleted, days)
