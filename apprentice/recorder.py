"""Recording a console conversation as a dialogue suite (`/save FILE`).

The suite's expectations are what the robot actually did (its acts and exact text), so it is a
golden transcript: trim it by hand and commit it.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field
from datetime import date, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from apprentice.knowledge.records import TripleRecord
from apprentice.nlp.replies import Reply

if TYPE_CHECKING:
    from apprentice.actors.system import Mind

DATE = re.compile(r"\b\d{1,2}\\ [A-Z][a-z]+\\ \d{4}\b")  # "14 December 2026", escaped


def _facts(triple: TripleRecord) -> list[dict[str, Any]]:
    """Suite `knowledge` entries that rebuild a triple: its teachers and its support.

    The format has one `taught_by` per entry, so a solution taught by someone else is a second
    entry, and each person who confirmed the triple teaches it once more (support counts them).
    """
    base: dict[str, Any] = {"problem": triple.problem.phrase, "cause": triple.cause.phrase}
    if triple.origin:  # where the problem came from; a consequence needs no word
        base["relation"] = triple.relation
    full = dict(base, solution=triple.solution.phrase) if triple.solution else dict(base)
    if triple.contexts:
        base["context"] = full["context"] = list(triple.contexts)
    solver = triple.solution_by
    entries = []
    if solver is not None and solver.person != triple.taught_by:
        entries.append(dict(base, taught_by=triple.taught_by))
    entries.append(dict(full, taught_by=solver.person if solver else triple.taught_by))
    credited = {c.person for c in triple.credits if c.part != "confirmation"}
    confirmers = dict.fromkeys(c.person for c in triple.credits if c.part == "confirmation")
    entries += [dict(full, taught_by=p) for p in confirmers if p not in credited]
    return entries


def _explained(text: str) -> str:
    """A `matches` pattern for an explanation: who taught what, on any date.

    Replays run on the suite's simulated clock, so the recorded dates cannot be expected.
    """
    first = text.split(", and ")[0]
    return "^" + DATE.sub(r"\\d{1,2} \\w+ \\d{4}", re.escape(first))


def known_now(mind: Mind, ids: AbstractSet[int] | None = None
              ) -> Callable[[], list[TripleRecord]]:
    """What `mind` knows now (`ids`, when already asked for), to be read in full (with
    credits) when a recording is saved."""
    known = mind.known_ids() if ids is None else ids
    return lambda: [t for t in mind.triples() if t.id in known]


@dataclass
class RecordedSession:
    """One speaker's stretch of the conversation."""

    speaker: str
    day: int
    world: dict[str, str | None] = field(default_factory=dict)
    turns: list[dict[str, Any]] = field(default_factory=list)


class Recorder:
    """Collects sessions, world changes and turns as they happen."""

    def __init__(self, known: Callable[[], Iterable[TripleRecord]] = tuple) -> None:
        # What the robot knew when recording began, read with its credits only when saved (a
        # suite starts on an empty knowledge base, so the saved suite pre-teaches it).
        self._known = known
        self.sessions: list[RecordedSession] = []
        self._first_day: date | None = None
        self._pending_world: dict[str, str | None] = {}

    def _day(self, at: datetime) -> int:
        if self._first_day is None:
            self._first_day = at.date()
        return (at.date() - self._first_day).days + 1

    def world(self, key: str, value: str | None) -> None:
        """The robot now perceives key=value; applies from the next turn on."""
        self._pending_world[key] = value

    def said(self, speaker: str, text: str, reply: Reply, at: datetime) -> None:
        """One turn: what the person said and what the robot did."""
        day = self._day(at)
        last = self.sessions[-1] if self.sessions else None
        if last is None or last.speaker != speaker or last.day != day or self._pending_world:
            last = RecordedSession(speaker, day, dict(self._pending_world))
            self.sessions.append(last)
            self._pending_world = {}
        expect: dict[str, Any] = {"act": list(reply.acts) if len(reply.acts) > 1
                                  else (reply.acts[0] if reply.acts else None)}
        if reply.silent:
            expect = {"silent": True}
        elif "explain" in reply.acts:
            expect["matches"] = _explained(reply.text)
        else:
            expect["text"] = reply.text
        last.turns.append({"say": text, "expect": expect})

    def suite(self, name: str) -> dict[str, Any]:
        """The recording as a suite document."""
        sessions = []
        for s in self.sessions:
            doc: dict[str, Any] = {"speaker": s.speaker, "day": s.day}
            if s.world:
                doc["world"] = {k: ("" if v is None else v) for k, v in s.world.items()}
            doc["turns"] = s.turns
            sessions.append(doc)
        suite: dict[str, Any] = {"name": name,
                                 "description": "Recorded in the console with /save."}
        known = [fact for t in self._known() for fact in _facts(t)]
        if known:
            suite["knowledge"] = known
        suite["sessions"] = sessions
        return suite

    def save(self, path: str) -> Path:
        """Write the suite YAML; returns the path written."""
        target = Path(path).expanduser()
        if target.suffix not in (".yaml", ".yml"):
            target = target.with_suffix(".yaml")
        target.parent.mkdir(parents=True, exist_ok=True)
        name = f"Recorded conversation ({datetime.now():%Y-%m-%d %H:%M})"
        text = yaml.safe_dump(self.suite(name), sort_keys=False, allow_unicode=True, width=100)
        target.write_text(text, encoding="utf-8")
        return target
