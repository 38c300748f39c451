"""The trust policy: whose teaching the robot takes, how fast, and whose counts as reviewed.

A policy file (YAML, `data/trust.yaml` by default; an operator's own with `$APPRENTICE_TRUST`)::

    teachings_per_hour: 20     # new teachings one source may make in any hour; 0: no limit
    trusted: [Max]             # what they teach or confirm counts as reviewed (kb review)
    banned: [Eve]              # nothing they teach or confirm is learned

The knowledge base (`KnowledgeBase(trust=...)`) applies it to what is learned in conversation:
a banned person and a source over its allowance get `Declined` and nothing is stored. Support
itself is counted by source (`knowledge.records.Credit.source`), with or without a policy.
Names are compared without regard to case or surrounding spaces.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import timedelta
from importlib import resources
from pathlib import Path
from typing import Annotated

from pydantic import Field

from apprentice.knowledge.documents import Schema, load
from apprentice.knowledge.entries import Tag
from apprentice.knowledge.errors import TrustFileError

__all__ = ["TrustPolicy", "TrustFile", "load_policy", "default_policy", "WINDOW"]

WINDOW = timedelta(hours=1)
"""The window of the teaching rate: `teachings_per_hour` in any hour."""


class TrustFile(Schema):
    """The policy file's schema."""

    teachings_per_hour: Annotated[int, Field(ge=0, le=100_000)] = 20
    trusted: list[Tag] = []
    banned: list[Tag] = []


def _name(name: str) -> str:
    return " ".join(name.split()).casefold()


@dataclass(frozen=True)
class TrustPolicy:
    """Whose teaching the robot takes (see the module docstring); the default is the
    shipped file's policy."""

    teachings_per_hour: int = 20
    trusted: frozenset[str] = frozenset()
    banned: frozenset[str] = frozenset()
    file: str = ""  # where it was read, for messages

    @classmethod
    def of(cls, doc: TrustFile, file: str = "") -> TrustPolicy:
        """The policy a checked file states."""
        return cls(doc.teachings_per_hour, frozenset(map(_name, doc.trusted)),
                   frozenset(map(_name, doc.banned)), file)

    def is_banned(self, person: str) -> bool:
        """Nothing this person teaches or confirms is learned."""
        return _name(person) in self.banned

    def is_trusted(self, person: str) -> bool:
        """What this person teaches counts as reviewed, and no rate limit applies to them."""
        return _name(person) in self.trusted and not self.is_banned(person)


def load_policy(path: str | Path) -> TrustPolicy:
    """Read a policy file.

    Raises:
        TrustFileError: (a KnowledgeError) one line naming the file and key path.
    """
    return TrustPolicy.of(load(TrustFile, path, error=TrustFileError), str(path))


def default_policy() -> TrustPolicy:
    """The shipped policy, `data/trust.yaml`."""
    return load_policy(Path(str(resources.files("apprentice.data"))) / "trust.yaml")
