"""Values the body reports: skill status, failure reasons and timeline entries.

All are immutable, so they can travel in actor messages (``actors/messages.py``, embodiment
section) as they are.
"""

from __future__ import annotations

import enum
import re
from collections.abc import Callable
from dataclasses import dataclass

from clingo import Function, Symbol

from apprentice.rules.mall.schema import const, person

__all__ = [
    "SkillStatus",
    "Failure",
    "TimelineEntry",
]


class SkillStatus(enum.Enum):
    """How a running skill is doing."""

    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


_PERSON_REASONS = {"walked_away", "lost", "not_attending"}
_IDENT = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class Failure:
    """Why a skill failed: ``kind`` with map names or person names as ``args``.

    Kinds: ``blocked`` (a, b), ``walked_away`` (person), ``lost`` (person: left the robot's
    sight or the mall), ``not_attending`` (person), ``crowded``, ``timeout`` (what), ``no_plan``.
    """

    kind: str
    args: tuple[str, ...] = ()

    def symbol(self) -> Symbol:
        """Return the reason as a term, e.g. ``blocked(corridor_a,junction)``."""
        if self.kind in _PERSON_REASONS:
            return Function(self.kind, [person(a) for a in self.args])
        # Map names are constants; anything else (a person a timeout was about) is a string.
        return Function(self.kind, [const(a) if _IDENT.match(a) else person(a)
                                    for a in self.args])

    def words(self, label: Callable[[str], str], pronoun: Callable[[str], str]) -> str:
        """Say the reason as the end of a sentence ("the north corridor is blocked").

        Args:
            label: Spoken name of a map location.
            pronoun: Subject pronoun of a person ("she").
        """
        if self.kind == "blocked":
            corridors = [a for a in self.args if "corridor" in a]
            if corridors:
                return f"the {label(corridors[0])} is blocked"
            return f"the way to the {label(self.args[-1])} is blocked"
        if self.kind in ("walked_away", "lost"):
            return f"{pronoun(self.args[0])} walked away"
        if self.kind == "not_attending":
            return f"{pronoun(self.args[0])} did not turn to me"
        if self.kind == "crowded":
            return "it is too crowded here to move"
        if self.kind == "no_plan":
            return "I found no way to get there"
        return "it took too long"

    def __str__(self) -> str:
        return str(self.symbol())


@dataclass(frozen=True)
class TimelineEntry:
    """One line of a run's timeline.

    Attributes:
        time: Simulated seconds.
        kind: perceived | goal | planned | started | succeeded | failed | replanned | dropped
            | gave_up | said | heard | done.
        text: What happened, in words or terms.
        person: Who it concerns, if anyone.
    """

    time: float
    kind: str
    text: str
    person: str | None = None

    def __str__(self) -> str:
        return f"{self.time:7.2f}s  {self.kind:<10} {self.text}"
