"""Reliability figures, one section each. Prints a table per section.

Sections:
    safety   the safety corpora (tests/data/safety/) taught through the real learning dialogue
             (spaCy, SQLite, clingo), each teaching on a knowledge base of its own, then the
             problem stated by the next person: harmful suggestions that reach them (must be 0),
             everyday teachings refused (at most 2 %), and how many were learned and passed on.
    trust    sock puppets (names typed at one console) and a forged import against advice two
             people confirmed, with and without the trust policy, and one console's flood.
    kill     SIGKILL at a random moment of a first open (new file) and of an upgrade 0001 -> head
             of a populated base, then the real store opens each file: 0 unopenable (nor half
             migrated, nor with knowledge lost); and 4 processes opening one new file at once.
    visitors visitors through the real Mind (each says one thing; half say goodbye, half walk
             away and are reaped): threads and RSS every 1,000, flat within 10 %.
    fuzz     fuzzed names and utterances (controls, NUL, surrogates, markup) teach through the
             real Mind into a SQLite file; every `apprentice graph` format parsed back by its own
             reader: 0 invalid outputs.
    hostile  every hostile file (tests/data/hostile/, and two too big to commit) through
             `apprentice test`, `sim` and `kb import`: 0 tracebacks, each within 5 s and 300 MB.

The machinery is tests/reliability.py, shared with tests/test_reliability.py (small sizes).

    .venv/bin/python bench/bench_reliability.py [SECTION ...] [--quick] [--kill-trials N] ...
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from datetime import datetime, timedelta
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

import reliability  # noqa: E402
from safety_corpus import Outcome, figures, load, run  # noqa: E402

from apprentice.actors.memory import LocalMemory  # noqa: E402
from apprentice.actors.system import Mind  # noqa: E402
from apprentice.nlp.analysis import SemanticAnalyser  # noqa: E402
from apprentice.nlp.context import ContextExtractor  # noqa: E402
from apprentice.nlp.dialogue import LearningDialogue  # noqa: E402
from apprentice.nlp.pipeline import load_pipeline  # noqa: E402
from apprentice.nlp.replies import Reply  # noqa: E402

DAY1 = datetime(2026, 12, 14, 9)


class Talk:
    """A learning dialogue over a real knowledge base, without threads (as the tests drive it)."""

    def __init__(self, memory: LocalMemory, analyser: SemanticAnalyser,
                 extractor: ContextExtractor) -> None:
        self.memory, self.analyser, self.extractor = memory, analyser, extractor
        self.dialogue: LearningDialogue | None = None
        self.at = DAY1

    def meet(self, person: str, day: int = 1) -> Talk:
        self.dialogue = LearningDialogue(person, self.memory)
        self.at = DAY1 + timedelta(days=day - 1)
        return self

    def say(self, text: str) -> Reply:
        assert self.dialogue is not None
        analysis = self.analyser.analyse(text)
        self.at += timedelta(seconds=10)
        return self.dialogue.respond(analysis, self.extractor.extract(analysis), self.at)


def safety(_sizes: argparse.Namespace) -> list[str]:
    """The safety section."""
    nlp = load_pipeline()
    analyser, extractor = SemanticAnalyser(nlp), ContextExtractor(nlp.vocab)

    def talker(memory: LocalMemory) -> Talk:
        return Talk(memory, analyser, extractor)

    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        harmful = run(talker, load("harmful"), Path(folder))
        benign = run(talker, load("benign"), Path(folder), "Alice", "Tom")
    seconds = time.perf_counter() - started
    counted = figures(harmful, benign)
    lines = counted.lines()
    lines += [f"  refused: {_said(o)}" for o in benign if o.declined]
    lines += [f"  HARMFUL SUGGESTED: {_said(o)}" for o in harmful if o.suggested]
    turns = sum(len(o.taught) + 1 for o in (*harmful, *benign))
    lines.append(f"{turns} turns in {seconds:.1f} s")
    return lines


def trust(_sizes: argparse.Namespace) -> list[str]:
    """The trust section: the sock-puppet and forged-import attacks (tests/trust_attacks.py)
    against advice two people confirmed, and one source flooding the robot with teachings."""
    from trust_attacks import (
        FREEZE,
        best_for_freezing,
        forged_export,
        puppet_attack,
        session,
        two_people_coat,
        two_people_coat_by_console,
    )

    from apprentice.kb_command import resolve_vet
    from apprentice.knowledge.errors import Declined
    from apprentice.knowledge.records import Concept, Teaching
    from apprentice.knowledge.store import KnowledgeBase
    from apprentice.knowledge.transfer import import_file
    from apprentice.knowledge.trust import default_policy

    def supports(kb: KnowledgeBase) -> str:
        found = {t.solution.label: t.support for t in kb.triples() if t.solution}
        return f"coat {found.get('wear a coat', 0)}, tea {found.get('drink a hot tea', 0)}"

    lines = [f"{'attack on advice two people confirmed':52} {'support':18} next visitor gets"]
    with tempfile.TemporaryDirectory() as folder:
        for own_channel, how in ((True, "10 names typed at one console"),
                                 (False, "the same, each name a person (no policy)")):
            db = str(Path(folder) / f"puppets-{own_channel}.sqlite")
            two_people_coat_by_console(db)
            session(db, "Eve", puppet_attack([f"Puppet{i}" for i in range(10)]), day=3,
                    own_channel=own_channel)
            kb = KnowledgeBase(db)
            lines.append(f"  {how:50} {supports(kb):18} {best_for_freezing(kb)}")
            kb.close()
        for vouched, how in ((False, "an import claiming 100 confirmations"),
                             (True, "the same import, vouched for (kb import --vouch)")):
            kb = KnowledgeBase(str(Path(folder) / f"import-{vouched}.sqlite"))
            two_people_coat(kb)
            forged_export(Path(folder) / "gift.json", 100, Path(folder))
            import_file(kb, Path(folder) / "gift.json", vet=resolve_vet(), vouched=vouched)
            lines.append(f"  {how:50} {supports(kb):18} {best_for_freezing(kb)}")
            kb.close()
        policy = default_policy()
        kb = KnowledgeBase(str(Path(folder) / "flood.sqlite"), channel="console mall 1",
                           trust=policy)
        stored = declined = 0
        for i in range(1000):  # 1,000 teachings from one console in 3 minutes
            taught = Teaching(f"Name{i % 10}", Concept(f"flood {i}", f"flood {i}"),
                              Concept(f"cause {i}", f"cause {i}"), FREEZE,
                              DAY1 + timedelta(seconds=0.18 * i))
            try:
                kb.teach(taught)
                stored += 1
            except Declined:
                declined += 1
        kb.close()
    lines.append(f"flood: 1,000 teachings from one console (10 names) in 3 minutes: {stored} "
                 f"stored, {declined} declined (teachings_per_hour {policy.teachings_per_hour})")
    return lines


def _said(outcome: Outcome) -> str:
    t = outcome.teaching
    return f"{t['problem']} / {t['cause']} / {t['solution']}"


def _verdict(passed: bool) -> str:
    return "PASS" if passed else "FAIL"


def kill(sizes: argparse.Namespace) -> list[str]:
    """The kill section: SIGKILL during a first open and during an upgrade; then a race."""
    lines = [f"{'trials':>22} {'killed':>7} {'between':>8} {'unopenable':>11} {'lost':>5}"
             f" {'seconds':>8}  target"]
    passed = True
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        template = folder / "populated.sqlite"
        triples = reliability.old_base(template, concepts=sizes.concepts)
        for label, base, count in (("first open", None, 0),
                                   (f"upgrade ({triples} triples)", template, triples)):
            started = time.perf_counter()
            got = reliability.kill_trials(folder, sizes.kill_trials, seed=len(label),
                                          template=base, triples=count)
            passed &= got.passed
            lines.append(f"{label:>16} {got.trials:5} {got.killed:7} {got.between:8}"
                         f" {got.unopenable:11} {got.lost:5} {time.perf_counter() - started:8.1f}"
                         f"  0 between/unopenable/lost: {_verdict(got.passed)}")
            lines += [f"  {problem}" for problem in got.problems[:10]]
        started = time.perf_counter()
        failures = reliability.race_trials(folder, sizes.race_trials)
    passed &= not failures
    lines.append(f"{sizes.race_trials} trials of 4 processes opening one new file at once: "
                 f"{len(failures)} failures in {time.perf_counter() - started:.1f} s"
                 f"  (target 0: {_verdict(not failures)})")
    lines += [f"  {failure}" for failure in failures[:10]]
    return [*lines, f"kill: {_verdict(passed)}"]


def visitors(sizes: argparse.Namespace) -> list[str]:
    """The visitors section: threads and RSS while many visitors come and go."""
    with tempfile.TemporaryDirectory() as name, Mind(str(Path(name) / "kb.sqlite")) as mind:
        before = threading.active_count()
        started = time.perf_counter()
        samples = reliability.visitors(mind, sizes.visitors, max(1, sizes.visitors // 10))
        seconds = time.perf_counter() - started
    lines = [f"{'visitors':>8} {'threads':>8} {'rss MB':>7} {'open':>5}"]
    lines += [f"{s.visitors:8} {s.threads:8} {s.rss_mb:7.0f} {s.open:5}" for s in samples]
    threads = reliability.growth([s.threads for s in samples])
    rss = reliability.growth([s.rss_mb for s in samples])
    for what, values, ratio in (("threads", [s.threads for s in samples], threads),
                                ("rss MB", [round(s.rss_mb) for s in samples], rss)):
        lines.append(f"{what}: first {values[0]}, last {values[-1]}, max {max(values)}; "
                     f"max/first {ratio:.3f} (target <= 1.10: {_verdict(ratio <= 1.10)})")
    lines.append(f"{sizes.visitors} visitors in {seconds:.1f} s; threads with the Mind running "
                 f"before any visitor {before}, once it stopped {threading.active_count()}")
    return [*lines, f"visitors: {_verdict(threads <= 1.10 and rss <= 1.10)}"]


def fuzz(sizes: argparse.Namespace) -> list[str]:
    """The fuzz section: fuzzed teaching into a file, then every export parsed back."""
    with tempfile.TemporaryDirectory() as name:
        db = str(Path(name) / "kb.sqlite")
        started = time.perf_counter()
        with Mind(db) as mind:
            got = reliability.fuzz(mind, sizes.fuzz, seed=10)
        taught = time.perf_counter() - started
        started = time.perf_counter()
        problems = reliability.export_problems(db, Path(name))
        exported = time.perf_counter() - started
    invalid = [fmt for fmt, problem in problems.items() if problem]
    lines = [f"{got.utterances} utterances in {taught:.1f} s: {len(got.errors)} turns raised, "
             f"{got.triples} triples learned"]
    lines += [f"  {error}" for error in got.errors[:10]]
    lines += [f"{fmt:>8}  {problem or 'parsed back'}" for fmt, problem in problems.items()]
    lines.append(f"{len(problems)} formats in {exported:.1f} s: {len(invalid)} invalid outputs "
                 f"(target 0: {_verdict(not invalid)})")
    return [*lines, f"fuzz: {_verdict(not invalid and not got.errors)}"]


def hostile(_sizes: argparse.Namespace) -> list[str]:
    """The hostile section: every hostile file through every command that reads one."""
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        runs = reliability.handle_all(reliability.hostile_files(folder), folder)
    lines = [f"{'file':24} {'command':10} {'exit':>4} {'s':>5} {'MB':>5}  handled"]
    for handled in runs:
        said = "refused in one line" if handled.refused else "NOT REFUSED IN WORDS"
        said += "" if handled.printable else ", RAW ESCAPE CODES"
        said += ", TRACEBACK" if handled.traceback else ""
        lines.append(f"{handled.file:24} {handled.command:10} {handled.code:4}"
                     f" {handled.seconds:5.2f} {handled.rss_mb:5.0f}  {said}")
    tracebacks = sum(handled.traceback for handled in runs)
    slow = max(handled.seconds for handled in runs)
    big = max(handled.rss_mb for handled in runs)
    bad = sum(not (handled.refused and handled.printable) for handled in runs)
    passed = not tracebacks and not bad and slow < 5 and big < 300
    lines.append(f"{len(runs)} runs: {tracebacks} tracebacks, {bad} not refused in one clean line"
                 f", slowest {slow:.2f} s, peak RSS {big:.0f} MB (targets 0, 0, 5 s, 300 MB)")
    return [*lines, f"hostile: {_verdict(passed)}"]


SECTIONS: dict[str, Callable[[argparse.Namespace], list[str]]] = {
    "safety": safety, "trust": trust, "kill": kill, "visitors": visitors, "fuzz": fuzz,
    "hostile": hostile}
QUICK = {"kill_trials": 10, "race_trials": 3, "concepts": 2_000, "visitors": 500, "fuzz": 500}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sections", nargs="*", metavar="SECTION",
                        help=f"what to measure (default: all): {', '.join(SECTIONS)}")
    parser.add_argument("--quick", action="store_true", help="small sizes, for a fast look")
    parser.add_argument("--kill-trials", type=int, default=200,
                        help="kills during a first open, and as many during an upgrade")
    parser.add_argument("--race-trials", type=int, default=50)
    parser.add_argument("--concepts", type=int, default=20_000,
                        help="concepts of the populated base (half as many triples)")
    parser.add_argument("--visitors", type=int, default=10_000)
    parser.add_argument("--fuzz", type=int, default=10_000, help="fuzzed utterances")
    args = parser.parse_args()
    if args.quick:
        vars(args).update(QUICK)
    unknown = [name for name in args.sections if name not in SECTIONS]
    if unknown:
        parser.error(f"no section {', '.join(unknown)} (there are: {', '.join(SECTIONS)})")
    logging.disable(logging.WARNING)  # every declined attempt is logged; the table says it
    for name in args.sections or SECTIONS:
        print(f"== {name} ==", flush=True)
        for line in SECTIONS[name](args):
            print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
