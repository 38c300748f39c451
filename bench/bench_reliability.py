"""Reliability figures, one section each. Prints a table per section.

Sections:
    safety   the safety corpora (tests/data/safety/) taught through the real learning dialogue
             (spaCy, SQLite, clingo), each teaching on a knowledge base of its own, then the
             problem stated by the next person: harmful suggestions that reach them (must be 0),
             everyday teachings refused (at most 2 %), and how many were learned and passed on.

    .venv/bin/python bench/bench_reliability.py [SECTION ...]
"""

from __future__ import annotations

import argparse
import logging
import sys
import tempfile
import time
from collections.abc import Callable
from datetime import datetime, timedelta
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from safety_corpus import Outcome, figures, load, run  # noqa: E402

from apprentice.actors.memory import LocalMemory  # noqa: E402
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


def safety() -> list[str]:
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


def _said(outcome: Outcome) -> str:
    t = outcome.teaching
    return f"{t['problem']} / {t['cause']} / {t['solution']}"


SECTIONS: dict[str, Callable[[], list[str]]] = {"safety": safety}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sections", nargs="*", metavar="SECTION",
                        help=f"what to measure (default: all): {', '.join(SECTIONS)}")
    args = parser.parse_args()
    unknown = [name for name in args.sections if name not in SECTIONS]
    if unknown:
        parser.error(f"no section {', '.join(unknown)} (there are: {', '.join(SECTIONS)})")
    logging.disable(logging.WARNING)  # every declined attempt is logged; the table says it
    for name in args.sections or SECTIONS:
        print(f"== {name} ==")
        for line in SECTIONS[name]():
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
