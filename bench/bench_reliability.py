"""Reliability figures, one section each. Prints a table per section.

Sections:
    safety   the safety corpora (tests/data/safety/) taught through the real learning dialogue
             (spaCy, SQLite, clingo), each teaching on a knowledge base of its own, then the
             problem stated by the next person: harmful suggestions that reach them (must be 0),
             everyday teachings refused (at most 2 %), and how many were learned and passed on.
    trust    sock puppets (names typed at one console) and a forged import against advice two
             people confirmed, with and without the trust policy, and one console's flood.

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


def trust() -> list[str]:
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


SECTIONS: dict[str, Callable[[], list[str]]] = {"safety": safety, "trust": trust}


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
