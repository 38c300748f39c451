"""Immutable values the knowledge base hands out and takes in.

These cross actor boundaries, so they are frozen dataclasses holding only immutable values.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime


@dataclass(frozen=True)
class Concept:
    """A canonical concept.

    Attributes:
        key: what matching compares: sorted content lemmas ("coat wear").
        phrase: how the robot says it: verb first in base form ("wear a coat"), the
            adjective of a state ("hungry"), or a noun phrase ("the noise").
        kind: "verb", "state" or "thing": how the phrase is inflected in a sentence.
        subject: who or what the phrase is about, when not the person ("my feet" hurt,
            "the music" is loud); empty when it is the person or the weather ("I", "it").
    """

    key: str
    phrase: str
    kind: str = "verb"
    subject: str = ""

    @property
    def label(self) -> str:
        """How lists and graphs name the concept: a lone verb as its -ing form ("freezing").

        "freeze -> get cold" reads wrong; "freezing -> get cold -> wear a coat" is how people
        say it. Longer phrases stay as said.
        """
        if self.subject:  # "my feet hurting", "the music being loud"
            from lemminflect import getInflection

            first, _, rest = self.phrase.partition(" ")
            if self.kind == "state":
                return f"{self.subject} being {self.phrase}"
            forms = getInflection(first, tag="VBG") if self.kind == "verb" else ()
            return " ".join(w for w in (self.subject, forms[0] if forms else first, rest) if w)
        if self.kind == "verb" and " " not in self.phrase and not self.phrase.endswith("ing"):
            from lemminflect import getInflection

            forms = getInflection(self.phrase, tag="VBG")
            return forms[0] if forms else self.phrase
        return self.phrase


@dataclass(frozen=True)
class Credit:
    """One person's contribution to a triple: a part they taught, or a confirmation."""

    person: str
    part: str  # problem, cause, solution or confirmation
    at: datetime
    said: str | None = None  # the utterance, when it is in the log


@dataclass(frozen=True)
class TripleRecord:
    """A problem -> cause -> solution triple with its provenance, as stored."""

    id: int
    problem: Concept
    cause: Concept
    solution: Concept | None
    contexts: tuple[str, ...]
    created_at: datetime
    credits: tuple[Credit, ...] = ()
    retracted_at: datetime | None = None
    retracted_reason: str | None = None

    @property
    def support(self) -> int:
        """How many distinct people taught or confirmed this triple.

        With a solution, it counts who taught or confirmed the solution: a second solution
        for a known problem shares the problem's teachers, not their support.
        """
        parts = ("solution", "confirmation") if self.solution is not None else None
        return len({c.person for c in self.credits if parts is None or c.part in parts})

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

    def supplied(self) -> tuple[str, ...]:
        """The parts this teaching credits to its person."""
        given = ("problem", "cause") + (("solution",) if self.solution else ())
        return tuple(p for p in given if not self.parts or p in self.parts)
