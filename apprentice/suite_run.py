"""Running one dialogue suite through the real system, and checking what the robot did.

Each suite gets a fresh SQLite knowledge base in a temporary folder and a freshly started actor
system (the same `Mind` the console uses), on a simulated clock: day N starts at 09:00 of the
Nth day after DAY_ONE, and each utterance comes 20 seconds after the one before.
"""

from __future__ import annotations

import re
import tempfile
import time
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from pathlib import Path

from apprentice.actors.system import Mind
from apprentice.knowledge.errors import LanguageError
from apprentice.knowledge.records import Concept, TripleRecord
from apprentice.nlp.meaning import same_keys
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.nlp.preteach import preteach
from apprentice.nlp.replies import Reply
from apprentice.suite_format import Expect, Fact, Session, Suite

DAY_ONE = datetime(2026, 12, 14, 9, 0)
TURN_GAP = timedelta(seconds=20)
CONCEPT_ACTS = ("suggest", "tell", "explain")


@dataclass(frozen=True)
class TurnOutcome:
    """One utterance, the reply to it, and the checks that failed."""

    session: int
    speaker: str
    day: int
    turn: int
    say: str
    text: str
    acts: tuple[str, ...]
    concepts: tuple[tuple[str, str], ...]  # (part, phrase) of suggest/tell/explain replies
    failures: tuple[str, ...] = ()


@dataclass(frozen=True)
class SuiteResult:
    """What running one suite found."""

    file: str
    name: str
    seconds: float
    outcomes: tuple[TurnOutcome, ...] = ()
    knowledge_failures: tuple[str, ...] = ()
    held: tuple[str, ...] = ()  # the knowledge base after the last session, for reports
    error: str | None = None  # an invalid suite, or the system failing to start

    @property
    def passed(self) -> bool:
        """True when every check held and the suite was valid."""
        return (self.error is None and not self.knowledge_failures
                and not any(o.failures for o in self.outcomes))

    @property
    def turns(self) -> int:
        """How many utterances were said."""
        return len(self.outcomes)


def _folded(text: str) -> str:
    return " ".join(text.split()).casefold()


@dataclass
class Checker:
    """Checks replies and knowledge with the system's own normaliser."""

    normaliser: Normaliser
    _keys: dict[str, str | None] = field(default_factory=dict)
    _subjects_of: dict[str, str] = field(default_factory=dict)

    def key(self, text: str) -> str | None:
        """The canonical key of an expected phrase (cached: suites repeat them)."""
        if text not in self._keys:
            self._keys[text] = self.normaliser.key(text)
        return self._keys[text]

    def describes(self, wanted: str, held: Concept) -> bool:
        """True when a suite's phrase names a concept the robot holds: the same key (or the
        same words in other forms), or, for a state or an action, one saying a little more
        than the other with the same polarity ("hold it under the cold tap" names the taught
        "hold it under the cold tap for ten minutes", "my neck hurting" names "neck hurts on
        the sink"), about the same one. A thing the robot holds is only named by itself ("my
        phone" is no name for "my phone charger")."""
        key = self.key(wanted)
        if key is None:
            return False
        if key == held.key or key in same_keys(held.key) or held.key in same_keys(key):
            return True
        if held.kind == "thing":
            return False
        one, other = set(key.split()), set(held.key.split())
        if ("not" in one) != ("not" in other):
            return False
        small, large = sorted((one - {"not"}, other - {"not"}), key=len)
        return (bool(small) and small <= large and 2 * len(small) >= len(large)
                and self._subjects(wanted, held) <= small)

    def _subjects(self, wanted: str, held: Concept) -> set[str]:
        """The words of whom or what either phrase is about: "dead" (a person) never names
        "my phone being dead"."""
        if wanted not in self._subjects_of:  # cached: a suite's phrase meets many triples
            concept = self.normaliser.concept(wanted)
            self._subjects_of[wanted] = concept.subject if concept else ""
        words: set[str] = set()
        for subject in (held.subject, self._subjects_of[wanted]):
            words |= set((self.key(subject) or "").split()) if subject else set()
        return words

    def reply(self, expect: Expect, reply: Reply) -> list[str]:
        """Every failed check of one reply, in words."""
        failed: list[str] = []
        acts = ", ".join(reply.acts) or "none"
        if expect.act and not set(expect.act) & set(reply.acts):
            failed.append(f"act: expected {' or '.join(expect.act)}, got {acts}")
        if expect.not_act and set(expect.not_act) & set(reply.acts):
            unwanted = ", ".join(sorted(set(expect.not_act) & set(reply.acts)))
            failed.append(f"not_act: the reply has {unwanted}")
        if expect.text is not None and _folded(expect.text) != _folded(reply.text):
            failed.append(f"text: expected {expect.text!r}")
        if expect.matches is not None and not re.search(expect.matches, reply.text, re.I):
            failed.append(f"matches: {expect.matches!r} not found")
        if expect.not_matches is not None and re.search(expect.not_matches, reply.text, re.I):
            failed.append(f"not_matches: {expect.not_matches!r} found")
        if expect.silent is not None and expect.silent != reply.silent:
            failed.append("silent: expected silence" if expect.silent else
                          "silent: expected the robot to say something")
        for part in ("problem", "cause", "solution"):
            wanted = getattr(expect, part)
            if wanted is not None:
                failed.extend(self._concept(part, wanted, reply))
        return failed

    def _concept(self, part: str, wanted: str, reply: Reply) -> list[str]:
        if not set(CONCEPT_ACTS) & set(reply.acts):
            return [f"{part}: expected a suggest, tell or explain reply using {wanted!r}"]
        used: Concept | None = getattr(reply, part)
        if used is None or not self.describes(wanted, used):
            got = used.phrase if used else "nothing"
            return [f"{part}: expected {wanted!r}, the robot used {got!r}"]
        return []

    def matches(self, fact: Fact, triple: TripleRecord) -> bool:
        """True when a triple fits a pattern (a field left out matches anything)."""
        for part in ("problem", "cause", "solution"):
            wanted = getattr(fact, part)
            if wanted is None:
                continue
            concept: Concept | None = getattr(triple, part)
            if concept is None or not self.describes(wanted, concept):
                return False
        return fact.relation is None or fact.relation == triple.relation


def describe(fact: Fact) -> str:
    """A knowledge pattern as the suite wrote it."""
    fields = [f"{p}: {getattr(fact, p)}" for p in ("problem", "cause", "solution", "relation")
              if getattr(fact, p) is not None]
    return "{" + ", ".join(fields) + "}"


def _held(triples: list[TripleRecord]) -> tuple[str, ...]:
    return tuple(f"#{t.id} {t.problem.label} {'←' if t.origin else '→'} {t.cause.label} → "
                 f"{t.solution.label if t.solution else '(no solution)'}" for t in triples)


def run_suite(suite: Suite) -> SuiteResult:
    """Run every session of a suite through a fresh system and check it."""
    started = time.perf_counter()
    checker = Checker(Normaliser(load_pipeline()))
    outcomes: list[TurnOutcome] = []
    with tempfile.TemporaryDirectory(prefix="apprentice-suite-") as folder:
        db = str(Path(folder) / "knowledge.sqlite")
        try:
            preteach(db, suite.knowledge, checker.normaliser, DAY_ONE - timedelta(hours=1))
        except LanguageError as exc:
            return SuiteResult(suite.file, suite.name, time.perf_counter() - started,
                               error=str(exc))
        with Mind(db) as mind:
            for key, value in suite.world:
                mind.perceive(key, value)
            for number, session in enumerate(suite.sessions, 1):
                outcomes.extend(_session(mind, checker, number, session))
            triples = list(mind.triples())
    failures = [f"expected knowledge {describe(f)} is not in the knowledge base"
                for f in suite.expect_knowledge
                if not any(checker.matches(f, t) for t in triples)]
    failures += [f"knowledge {describe(f)} must not be in the knowledge base, but is"
                 for f in suite.expect_no_knowledge
                 if any(checker.matches(f, t) for t in triples)]
    return SuiteResult(suite.file, suite.name, time.perf_counter() - started, tuple(outcomes),
                       tuple(failures), _held(triples))


def _session(mind: Mind, checker: Checker, number: int, session: Session) -> list[TurnOutcome]:
    for key, value in session.world:
        mind.perceive(key, value)
    mind.meet(session.speaker)
    at = DAY_ONE + timedelta(days=session.day - 1)
    outcomes = []
    for index, turn in enumerate(session.turns, 1):
        reply = mind.hear(turn.say, at)
        at += TURN_GAP
        concepts = tuple((part, getattr(reply, part).phrase) for part in
                         ("problem", "cause", "solution") if getattr(reply, part) is not None)
        failures = tuple(checker.reply(turn.expect, reply)) if turn.expect else ()
        outcomes.append(TurnOutcome(number, session.speaker, session.day, index, turn.say,
                                    reply.text, reply.acts, concepts, failures))
    return outcomes
