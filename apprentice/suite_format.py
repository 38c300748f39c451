"""Dialogue suites (format version 1): reading and validating a suite file.

The format is a contract (see shared/dialogue-suite-format.md): suites written by other people
must run unchanged, and a file that is not a valid suite is reported with the key path and why.
Unknown keys are errors, never silently ignored.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from apprentice.knowledge.errors import ApprenticeError

# The fixed act names of the format, and the acts this system adds.
FORMAT_ACTS = frozenset({"ask_bothered", "ask_problem", "ask_why", "ask_solvable",
                         "ask_solution", "learned", "suggest", "welcome", "explain", "tell",
                         "sympathize", "clarify", "chat", "goodbye"})
OUR_ACTS = frozenset({"apologize"})
KNOWN_ACTS = FORMAT_ACTS | OUR_ACTS
CHECK_KEYS = ("act", "not_act", "text", "matches", "not_matches", "problem", "cause",
              "solution", "silent")


class SuiteError(ApprenticeError):
    """A suite file is not valid: `path` is the key path, the message says why."""

    def __init__(self, file: str, path: str, why: str) -> None:
        super().__init__(f"{file}: {path or '(top)'}: {why}")
        self.file, self.path, self.why = file, path, why


@dataclass(frozen=True)
class Expect:
    """The checks on one reply."""

    act: tuple[str, ...] = ()
    not_act: tuple[str, ...] = ()
    text: str | None = None
    matches: str | None = None
    not_matches: str | None = None
    problem: str | None = None
    cause: str | None = None
    solution: str | None = None
    silent: bool | None = None


@dataclass(frozen=True)
class Turn:
    """What the person says, and what must hold of the reply."""

    say: str
    expect: Expect | None


@dataclass(frozen=True)
class Session:
    """One person's conversation on one day, in a world."""

    speaker: str
    day: int
    world: tuple[tuple[str, str | None], ...]
    turns: tuple[Turn, ...]


@dataclass(frozen=True)
class Fact:
    """A triple pattern (expect_knowledge) or a triple to pre-teach (knowledge)."""

    problem: str | None = None
    cause: str | None = None
    solution: str | None = None
    context: tuple[str, ...] = ()
    taught_by: str = "suite"


@dataclass(frozen=True)
class Suite:
    """A whole dialogue suite."""

    file: str
    name: str
    description: str = ""
    knowledge: tuple[Fact, ...] = ()
    world: tuple[tuple[str, str | None], ...] = ()
    sessions: tuple[Session, ...] = ()
    expect_knowledge: tuple[Fact, ...] = ()
    expect_no_knowledge: tuple[Fact, ...] = field(default=())

    @property
    def turn_count(self) -> int:
        """How many utterances the suite says."""
        return sum(len(s.turns) for s in self.sessions)


class _Reader:
    """Walks a parsed document, knowing the file and key path for error messages."""

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, path: str, why: str) -> SuiteError:
        return SuiteError(self.file, path, why)

    def mapping(self, value: Any, path: str, allowed: tuple[str, ...],
                required: tuple[str, ...] = ()) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(path, f"expected a mapping, got {_kind(value)}")
        for key in value:
            if not isinstance(key, str) or key not in allowed:
                raise self.fail(_join(path, str(key)), "unknown key "
                                f"(allowed: {', '.join(allowed)})")
        for key in required:
            if key not in value:
                raise self.fail(_join(path, key), "missing required key")
        return value

    def string(self, value: Any, path: str) -> str:
        if not isinstance(value, str):
            hint = " (quote it: YAML reads a bare yes/no/on/off or a number as another type)" \
                if isinstance(value, bool | int | float) else ""
            raise self.fail(path, f"expected a string, got {_kind(value)}{hint}")
        return value

    def strings(self, value: Any, path: str) -> tuple[str, ...]:
        if isinstance(value, str):
            return (value,)
        if not isinstance(value, list) or not value:
            raise self.fail(path, "expected a string or a non-empty list of strings")
        return tuple(self.string(v, f"{path}[{i}]") for i, v in enumerate(value))

    def items(self, value: Any, path: str) -> list[Any]:
        if not isinstance(value, list):
            raise self.fail(path, f"expected a list, got {_kind(value)}")
        return value

    def world(self, value: Any, path: str) -> tuple[tuple[str, str | None], ...]:
        if not isinstance(value, dict):
            raise self.fail(path, f"expected a mapping of context to value, got {_kind(value)}")
        pairs = []
        for key, raw in value.items():
            if not isinstance(key, str) or not key:
                raise self.fail(path, f"context {key!r} must be a non-empty string")
            if isinstance(raw, dict | list):
                raise self.fail(_join(path, key), "a world value is one word or phrase")
            pairs.append((key, None if raw is None or raw == "" else str(raw)))
        return tuple(pairs)


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _kind(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "a string", bool: "a boolean",
            int: "a number", float: "a number", type(None): "nothing"}.get(type(value),
                                                                           type(value).__name__)


def _expect(r: _Reader, raw: Any, path: str) -> Expect:
    doc = r.mapping(raw, path, CHECK_KEYS)
    values: dict[str, Any] = {}
    for key in ("act", "not_act"):
        if key in doc:
            acts = r.strings(doc[key], _join(path, key))
            unknown = [a for a in acts if a not in KNOWN_ACTS]
            if unknown:
                raise r.fail(_join(path, key), f"unknown act {unknown[0]!r} "
                             f"(known: {', '.join(sorted(KNOWN_ACTS))})")
            values[key] = acts
    for key in ("text", "matches", "not_matches", "problem", "cause", "solution"):
        if key in doc:
            values[key] = r.string(doc[key], _join(path, key))
    for key in ("matches", "not_matches"):
        if key in values:
            try:
                re.compile(values[key])
            except re.error as exc:
                raise r.fail(_join(path, key), f"not a valid regular expression: {exc}") \
                    from exc
    if "silent" in doc:
        if not isinstance(doc["silent"], bool):
            raise r.fail(_join(path, "silent"), "expected true or false")
        values["silent"] = doc["silent"]
    return Expect(**values)


def _fact(r: _Reader, raw: Any, path: str, teach: bool) -> Fact:
    allowed = ("problem", "cause", "solution", "context", "taught_by") if teach else (
        "problem", "cause", "solution")
    doc = r.mapping(raw, path, allowed, ("problem", "cause") if teach else ())
    return Fact(
        problem=r.string(doc["problem"], _join(path, "problem")) if "problem" in doc else None,
        cause=r.string(doc["cause"], _join(path, "cause")) if "cause" in doc else None,
        solution=(r.string(doc["solution"], _join(path, "solution"))
                  if doc.get("solution") is not None else None),
        context=r.strings(doc["context"], _join(path, "context")) if "context" in doc else (),
        taught_by=r.string(doc.get("taught_by", "suite"), _join(path, "taught_by")))


def _sessions(r: _Reader, raw: Any) -> tuple[Session, ...]:
    sessions, last_day = [], 1
    for i, item in enumerate(r.items(raw, "sessions")):
        path = f"sessions[{i}]"
        doc = r.mapping(item, path, ("speaker", "day", "world", "turns"), ("speaker", "turns"))
        speaker = r.string(doc["speaker"], f"{path}.speaker").strip()
        if not speaker:
            raise r.fail(f"{path}.speaker", "must not be empty")
        day = doc.get("day", last_day if i else 1)
        if isinstance(day, bool) or not isinstance(day, int) or day < 1:
            raise r.fail(f"{path}.day", "expected a whole number of at least 1")
        if day < last_day:
            raise r.fail(f"{path}.day", f"day {day} is before the previous session's {last_day}")
        last_day = day
        turns = []
        for j, turn in enumerate(r.items(doc["turns"], f"{path}.turns")):
            tpath = f"{path}.turns[{j}]"
            tdoc = r.mapping(turn, tpath, ("say", "expect"), ("say",))
            expect = _expect(r, tdoc["expect"], f"{tpath}.expect") if "expect" in tdoc else None
            turns.append(Turn(r.string(tdoc["say"], f"{tpath}.say"), expect))
        world = r.world(doc["world"], f"{path}.world") if "world" in doc else ()
        sessions.append(Session(speaker, day, world, tuple(turns)))
    if not sessions:
        raise r.fail("sessions", "a suite needs at least one session")
    return tuple(sessions)


TOP_KEYS = ("name", "description", "knowledge", "world", "sessions", "expect_knowledge",
            "expect_no_knowledge")


def parse_suite(text: str, file: str) -> Suite:
    """Parse and validate a suite document; raises SuiteError."""
    r = _Reader(file)
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise r.fail(where, f"not valid YAML: {getattr(exc, 'problem', None) or exc}") from exc
    doc = r.mapping(raw, "", TOP_KEYS, ("name", "sessions"))
    return Suite(
        file=file, name=r.string(doc["name"], "name"),
        description=r.string(doc.get("description", ""), "description"),
        knowledge=tuple(_fact(r, f, f"knowledge[{i}]", True)
                        for i, f in enumerate(r.items(doc.get("knowledge", []), "knowledge"))),
        world=r.world(doc["world"], "world") if "world" in doc else (),
        sessions=_sessions(r, doc["sessions"]),
        expect_knowledge=tuple(_fact(r, f, f"expect_knowledge[{i}]", False) for i, f in
                               enumerate(r.items(doc.get("expect_knowledge", []),
                                                 "expect_knowledge"))),
        expect_no_knowledge=tuple(_fact(r, f, f"expect_no_knowledge[{i}]", False) for i, f in
                                  enumerate(r.items(doc.get("expect_no_knowledge", []),
                                                    "expect_no_knowledge"))))


def load_suite(path: Path) -> Suite:
    """Read and validate one suite file."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SuiteError(str(path), "", f"cannot be read: {exc}") from exc
    return parse_suite(text, str(path))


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
