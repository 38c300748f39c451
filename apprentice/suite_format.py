"""Dialogue suites (format version 1): the schema of a suite file, reading and checking it.

The format is a contract (see shared/dialogue-suite-format.md): suites written by other people
must run unchanged, and a file that is not a valid suite is reported with the key path and why.
Unknown keys and act names are errors, never silently ignored. The classes below are the schema
(checked by knowledge.documents) and also what the suite runner reads.
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Annotated, Any

from pydantic import (
    AfterValidator,
    BeforeValidator,
    Field,
    PrivateAttr,
    StringConstraints,
)

from apprentice.knowledge.documents import (
    QUOTE_HINT,
    Invalid,
    Many,
    Regex,
    Schema,
    kind_of,
    parse_text,
    read_document,
    validate,
)
from apprentice.knowledge.entries import KnowledgeEntry, KnowledgePattern
from apprentice.knowledge.errors import DocumentError

__all__ = ["FORMAT_ACTS", "OUR_ACTS", "KNOWN_ACTS", "SuiteError", "Expect", "Turn", "Session",
           "Fact", "Suite", "parse_suite", "load_suite", "find_suites"]

# The fixed act names of the format, and the acts this system adds.
FORMAT_ACTS = frozenset({"ask_bothered", "ask_problem", "ask_why", "ask_solvable",
                         "ask_solution", "learned", "suggest", "welcome", "explain", "tell",
                         "sympathize", "clarify", "chat", "goodbye", "check_meaning", "decline"})
OUR_ACTS = frozenset({"apologize"})
KNOWN_ACTS = FORMAT_ACTS | OUR_ACTS


class SuiteError(DocumentError):
    """A suite file is not valid: ``path`` is the key path, ``why`` says why (and what to do:
    the suite runner reports ``path: why``, so the hint is part of it)."""

    def __init__(self, file: str, path: str, why: str, hint: str | None = None) -> None:
        super().__init__(file, path, f"{why} ({hint})" if hint else why)


def _acts(value: Any) -> Any:
    """One act name or a non-empty list of them, each a known act."""
    names = [value] if isinstance(value, str) else value
    if not isinstance(names, list) or not names:
        raise Invalid("expected an act name or a non-empty list of act names, got "
                      f"{kind_of(value) if value != [] else 'an empty list'}")
    for index, name in enumerate(names):
        if isinstance(name, str) and name not in KNOWN_ACTS:
            close = difflib.get_close_matches(name, KNOWN_ACTS, n=1)
            raise Invalid(f"unknown act {name!r} (known: {', '.join(sorted(KNOWN_ACTS))})",
                          *(() if isinstance(value, str) else (index,)),
                          hint=f"did you mean {close[0]!r}?" if close else None)
    return tuple(names)


def _world(value: Any) -> Any:
    """A mapping of context tag to value, as (tag, value or None) pairs in file order."""
    if not isinstance(value, dict):
        raise Invalid(f"expected a mapping of context to value, got {kind_of(value)}")
    pairs = []
    for key, raw in value.items():
        if not isinstance(key, str) or not key.strip():
            raise Invalid(f"context {key!r} must be a non-empty string")
        if isinstance(raw, bool):
            raise Invalid("expected a word or phrase, got a boolean", key, hint=QUOTE_HINT)
        if raw is not None and not isinstance(raw, str | int | float):
            raise Invalid("a world value is one word or phrase", key)
        pairs.append((key, None if raw is None or raw == "" else str(raw)))
    return tuple(pairs)


Acts = Annotated[tuple[str, ...], BeforeValidator(_acts)]
World = Annotated[tuple[tuple[str, str | None], ...], BeforeValidator(_world)]
Speaker = Annotated[str, StringConstraints(strip_whitespace=True, min_length=1)]


class Expect(Schema):
    """The checks on one reply."""

    act: Acts = ()
    not_act: Acts = ()
    text: str | None = None
    matches: Regex | None = None
    not_matches: Regex | None = None
    problem: str | None = None
    cause: str | None = None
    solution: str | None = None
    silent: bool | None = None


class Turn(Schema):
    """What the person says (any string, the empty one too), and what must hold of the reply."""

    say: str
    expect: Expect | None = None


class Session(Schema):
    """One person's conversation on one day, in a world.

    ``day`` is 0 only while the file is read: a session without a day gets the previous
    session's (day 1 for the first).
    """

    speaker: Speaker
    day: Annotated[int, Field(ge=1)] = 0
    world: World = ()
    turns: Many[Turn]


Fact = KnowledgePattern
"""A triple pattern (expect_knowledge, expect_no_knowledge): a part left out matches all."""


def _days(sessions: tuple[Session, ...]) -> tuple[Session, ...]:
    """Each session's day: given, or the previous session's; never before the previous one."""
    if not sessions:
        raise Invalid("a suite needs at least one session")
    out, last = [], 1
    for index, session in enumerate(sessions):
        day = session.day or last
        if day < last:
            raise Invalid(f"day {day} is before the previous session's {last}", index, "day")
        out.append(session if session.day == day else session.model_copy(update={"day": day}))
        last = day
    return tuple(out)


class Suite(Schema):
    """A whole dialogue suite; ``file`` is where it was read from."""

    name: str
    description: str = ""
    knowledge: Many[KnowledgeEntry] = ()
    world: World = ()
    sessions: Annotated[Many[Session], AfterValidator(_days)]
    expect_knowledge: Many[Fact] = ()
    expect_no_knowledge: Many[Fact] = ()
    _file: str = PrivateAttr(default="")

    @property
    def file(self) -> str:
        """The file the suite was read from."""
        return self._file


def _checked(raw: Any, file: str) -> Suite:
    suite = validate(Suite, raw, file, error=SuiteError)
    suite._file = file
    return suite


def parse_suite(text: str, file: str) -> Suite:
    """Parse and validate a suite document.

    Raises:
        SuiteError: With the key path (or the line, for YAML that does not parse) and why.
    """
    return _checked(parse_text(text, file, error=SuiteError), file)


def load_suite(path: Path) -> Suite:
    """Read (within the bounds of knowledge.documents) and validate one suite file.

    Raises:
        SuiteError: As parse_suite, and for a file that cannot be read, is too large or too
            deep, or is not UTF-8.
    """
    return _checked(read_document(path, error=SuiteError), str(path))


def find_suites(paths: list[str]) -> list[Path]:
    """Every *.yaml / *.yml file named, or found below named directories, in order."""
    found: list[Path] = []
    for name in paths:
        path = Path(name)
        if path.is_dir():
            found.extend(sorted(p for p in path.rglob("*") if p.suffix in (".yaml", ".yml")
                                and p.is_file()))
        else:
            found.append(path)
    return found
