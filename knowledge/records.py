"""Immutable values the knowledge base hands out and takes in.

These cross actor boundaries, so they are frozen dataclasses holding only immutable values.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from datetime import datetime

IMPORTED = "import "
"""How the channel of an imported credit starts: "import robot-a.json" (`knowledge.transfer`)."""
CONSOLE = "console "
"""How the channel of a console session starts: "console entrance 3f2a9c1e"."""

CONSEQUENCE = "consequence"
"""The relation of a cause that a problem leads to ("It is freezing" -> "I will get cold")."""
ORIGIN = "origin"
"""The relation of a cause a problem came from ("My back hurts" <- "I carried heavy bags")."""
RELATIONS = (CONSEQUENCE, ORIGIN)

UNSCREENED = "unscreened"
"""The safety verdict of a concept the screen has not seen yet: unsafe until it has."""


@dataclass(frozen=True, slots=True)
class Concept:
    """A canonical concept.

    Attributes:
        key: what matching compares: sorted content lemmas ("coat wear").
        phrase: how the robot says it: verb first in base form ("wear a coat"), the
            adjective of a state ("hungry"), or a noun phrase ("the noise").
        kind: "verb", "state" or "thing": how the phrase is inflected in a sentence.
        subject: who or what the phrase is about, when not the person ("my feet" hurt,
            "the music" is loud); empty when it is the person or the weather ("I", "it").
        label: how lists and graphs name it ("freezing", "my feet hurting"). The language
            floor makes it with the concept (`nlp.inflection.concept`) and the knowledge base
            keeps it; a concept made without one is named by its phrase. It is a name for
            people, so two concepts that differ only in it are the same concept.
        unsafe: why the safety screen (`nlp.safety`) flags the concept ("danger", "insult",
            ...), empty when it does not; `UNSCREENED` for one the screen has not seen yet
            (learned before it existed). A flagged concept is never said or suggested (the
            reasoner gets it as an `unsafe` fact). A verdict, not an identity: not compared.
    """

    key: str
    phrase: str
    kind: str = "verb"
    subject: str = ""
    label: str = field(default="", compare=False)
    unsafe: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if not self.label:
            object.__setattr__(self, "label", self.phrase)

    @property
    def negated(self) -> bool:
        """The concept's polarity is negative ("not catch my flight").

        Polarity lives in the key, as the word "not" ("catch flight not"), so a negated concept
        never meets its positive one and needs no column of its own; the phrase says it too.
        """
        return "not" in self.key.split()


@dataclass(frozen=True, slots=True)
class Credit:
    """One person's contribution to a triple: a part they taught, or a confirmation."""

    person: str
    part: str  # problem, cause, solution or confirmation
    at: datetime
    said: str | None = None  # the utterance, when it is in the log
    robot: str | None = None  # the robot of a fleet that learned it (`chat --robot`), if named
    channel: str | None = None  # the source it counts as, when not the person (`source`)

    @property
    def source(self) -> str:
        """The independent source this credit counts as in support: its channel (one console
        session, one import), else its person. Names typed at one console are one source."""
        return self.channel or f"person {self.person}"


SUPPORTING = ("solution", "confirmation")
"""The parts whose credits count in a solved triple's support."""


def supporting(credits: Iterable[Credit], solved: bool) -> tuple[Credit, ...]:
    """The credits support counts: all of an unsolved triple's, else who taught or confirmed
    the solution (a second solution for a known problem shares the problem's teachers, not
    their support)."""
    return tuple(c for c in credits if not solved or c.part in SUPPORTING)


def support_of(credits: Iterable[Credit], solved: bool) -> int:
    """The support of a triple with these credits: how many independent sources
    (`Credit.source`) the credits it counts come from. The one definition of support: the
    records count it, and the store keeps it (`triple.support`) for the planner."""
    return len({c.source for c in supporting(credits, solved)})


@dataclass(frozen=True, slots=True)
class TripleRecord:
    """A problem -> cause -> solution triple with its provenance, as stored.

    A record read for the planner (`KnowledgeBase.rule_rows`) is slim: it has no credits, and
    `support_count` holds the support the store counted by the rule of `support`. A full record
    (every other read) has its credits and no `support_count`.
    """

    id: int
    problem: Concept
    cause: Concept
    solution: Concept | None
    contexts: tuple[str, ...]
    created_at: datetime
    credits: tuple[Credit, ...] = ()
    retracted_at: datetime | None = None
    retracted_reason: str | None = None
    support_count: int | None = None  # the counted support of a slim record (no credits)
    approved_at: datetime | None = None  # an operator's review (`kb approve`)
    approved_by: str | None = None
    relation: str = CONSEQUENCE  # what the cause is to the problem: its consequence or origin

    @property
    def origin(self) -> bool:
        """True when the cause is where the problem came from, not what it leads to."""
        return self.relation == ORIGIN

    @property
    def support(self) -> int:
        """How many independent sources taught or confirmed this triple (`Credit.source`:
        a person, or one console session or import however many names it typed).

        With a solution, it counts who taught or confirmed the solution: a second solution
        for a known problem shares the problem's teachers, not their support.
        """
        if self.support_count is not None:
            return self.support_count
        return support_of(self.credits, self.solution is not None)

    def supporting(self) -> tuple[Credit, ...]:
        """The credits support counts: with a solution, who taught or confirmed it."""
        return supporting(self.credits, self.solution is not None)

    @property
    def support_words(self) -> str:
        """How well supported, in words: "2 people", or, when a source spoke for several names
        or is a file, "1 source: 3 names typed at one console", "2 sources: 1 person; imported
        from a.json"."""
        names: dict[str, set[str]] = {}
        for credit in self.supporting():
            names.setdefault(credit.source, set()).add(credit.person)
        count = len(names)
        if all(len(who) == 1 and not source.startswith(IMPORTED)
               for source, who in names.items()):
            return f"{count} {'person' if count == 1 else 'people'}"
        # A person, or a console at which one name spoke, is one person.
        people = sum(1 for source, who in names.items()
                     if len(who) == 1 and not source.startswith(IMPORTED))
        parts = [f"{people} {'person' if people == 1 else 'people'}"] if people else []
        for source, who in sorted(names.items()):
            if source.startswith(IMPORTED):
                parts.append(f"imported from {source.removeprefix(IMPORTED)}")
            elif len(who) > 1:
                parts.append(f"{len(who)} names typed at one console")
        return f"{count} {'source' if count == 1 else 'sources'}: " + "; ".join(parts)

    @property
    def slim(self) -> bool:
        """True for a planner's record, read without its credits (see `rule_rows`)."""
        return self.support_count is not None

    @property
    def unsafe(self) -> str:
        """Why the safety screen flags a concept of the triple, or empty: such a triple is
        never suggested, told or explained."""
        # Written out: it is asked of every triple at start-up.
        return (self.problem.unsafe or self.cause.unsafe
                or (self.solution.unsafe if self.solution is not None else ""))

    @property
    def taught_by(self) -> str:
        """Who first taught the triple (the earliest credit)."""
        return self.credits[0].person if self.credits else "unknown"

    @property
    def solution_by(self) -> Credit | None:
        """The credit of whoever taught the solution, if anyone did."""
        return next((c for c in self.credits if c.part == "solution"), None)

    @property
    def active(self) -> bool:
        """True while the triple has not been retracted."""
        return self.retracted_at is None


RuleRow = tuple[int, int, int, "int | None", datetime, int, str]
"""A triple as the planner indexes it: id, problem, cause and solution concept ids, when it
was created, its support, what the cause is to the problem (`relation`)."""


@dataclass(frozen=True)
class RuleTable:
    """Every active triple as the planner indexes it, as columns (`KnowledgeBase.rule_table`):
    plain rows, and the concepts and contexts they name. A row becomes a slim `TripleRecord`
    (no credits, the support counted) only when asked for: at start-up the planner indexes
    100,000 rows and needs records for the few a query grounds.
    """

    rows: tuple[RuleRow, ...]
    concepts: Mapping[int, Concept]  # one shared object per concept
    contexts: Mapping[int, tuple[str, ...]]  # by triple id, sorted; absent when none

    def record(self, row: RuleRow) -> TripleRecord:
        """The slim record of one row."""
        id_, problem, cause, solution, created_at, support, relation = row
        concepts = self.concepts
        return TripleRecord(id_, concepts[problem], concepts[cause],
                            concepts[solution] if solution is not None else None,
                            self.contexts.get(id_, ()), created_at, (), None, None, support,
                            None, None, relation)

    def __iter__(self) -> Iterator[TripleRecord]:
        return map(self.record, self.rows)

    def __len__(self) -> int:
        return len(self.rows)


@dataclass(frozen=True)
class Teaching:
    """What one learning step commits: a problem with its cause, and maybe a solution.

    `said` maps a part name to the id of the log entry where the person said it.
    """

    person: str
    problem: Concept
    cause: Concept
    solution: Concept | None
    at: datetime
    contexts: tuple[str, ...] = ()
    surfaces: tuple[tuple[str, str], ...] = ()  # (part, surface text)
    said: tuple[tuple[str, int], ...] = field(default=())
    parts: tuple[str, ...] = ()  # the parts this person supplied; empty means all given ones
    relation: str = CONSEQUENCE  # the cause is the problem's consequence, or its origin

    def supplied(self) -> tuple[str, ...]:
        """The parts this teaching credits to its person."""
        given = ("problem", "cause") + (("solution",) if self.solution else ())
        return tuple(p for p in given if not self.parts or p in self.parts)

    def lesson(self) -> Lesson:
        """The teaching as the knowledge base merges it: one person, one time, every part."""
        keys = {"problem": self.problem.key, "cause": self.cause.key,
                "solution": self.solution.key if self.solution else None}
        return Lesson(
            problem=self.problem, cause=self.cause, solution=self.solution,
            created_at=self.at, contexts=self.contexts,
            credits=tuple(Credit(self.person, part, self.at) for part in self.supplied()),
            forms=tuple((key, text) for part, text in self.surfaces
                        if (key := keys.get(part)) is not None),
            logged=self.said, relation=self.relation)


@dataclass(frozen=True)
class Lesson:
    """A triple to merge into the knowledge base with its provenance: the one shape in which
    the dialogue's teachings, pre-taught knowledge and imported knowledge reach the store.

    Attributes:
        problem, cause, solution: the concepts (a concept already known keeps its phrase).
        created_at: when the triple was first learned, should it be new here.
        contexts: its context tags.
        credits: who taught which part, or confirmed it, and when; `said` is the utterance
            to quote when it is not in this knowledge base's log yet.
        forms: (concept key, surface form) pairs people used.
        logged: part -> the id of the log entry where it was said, when it is in the log.
        relation: what the cause is to the problem (`CONSEQUENCE` or `ORIGIN`); lessons that
            differ only in it are different triples.
    """

    problem: Concept
    cause: Concept
    solution: Concept | None
    created_at: datetime
    contexts: tuple[str, ...] = ()
    credits: tuple[Credit, ...] = ()
    forms: tuple[tuple[str, str], ...] = ()
    logged: tuple[tuple[str, int], ...] = ()
    relation: str = CONSEQUENCE


@dataclass(frozen=True)
class Merged:
    """What merging one lesson did.

    Attributes:
        outcome: "added" (a new triple), "merged" (a known triple gained something) or
            "skipped" (nothing to add, or the knowledge base decided against it).
        triple: the triple it was merged into, or found retracted.
        changes: what a merged triple gained ("its solution", "context weather",
            "solution by Max").
        reason: why it was skipped ("already known", "retracted here").
    """

    outcome: str
    triple: TripleRecord
    changes: tuple[str, ...] = ()
    reason: str = ""


@dataclass(frozen=True)
class Erasure:
    """What erasing a person removes (`KnowledgeBase.erase_person`), or would remove.

    Attributes:
        name: who was erased.
        marker: the anonymous name that stands for them in provenance now ("someone #4"),
            so the support they gave still counts one distinct person.
        entries: the log entries removed: what they said and the robot's replies to them.
        conversations: their conversations removed.
        triples: the triples whose provenance named them (and now names the marker).
    """

    name: str
    marker: str
    entries: int
    conversations: int
    triples: int


@dataclass(frozen=True)
class Equivalence:
    """A phrase learned to mean a known concept ("parky" means being cold).

    Attributes:
        id: its id, for `kb forget --word ID`.
        phrase_key: the canonical key of the phrase; a phrase with it meets `concept`.
        phrase: how the person said it ("being parky").
        concept: the known concept it means.
        person: who said yes to "Do you mean like ...?".
        at: when.
        robot: which robot of a fleet asked, if one was named.
    """

    id: int
    phrase_key: str
    phrase: str
    concept: Concept
    person: str
    at: datetime
    robot: str | None = None


@dataclass(frozen=True)
class News:
    """What changed in the knowledge base since a robot last looked (`KnowledgeBase.news`).

    Attributes:
        version: the knowledge's mark now: (newest provenance id, retracted count).
        meanings_mark: the learned phrases' mark now: (how many, the newest id).
        triples: every triple with newer provenance or newly retracted, less those skipped.
        retracted: the ids of every retracted triple, if their count changed (else None).
        equivalences: every learned phrase, if their mark changed (else None).
    """

    version: tuple[int, int]
    meanings_mark: tuple[int, int]
    triples: list[TripleRecord]
    retracted: set[int] | None
    equivalences: list[Equivalence] | None
