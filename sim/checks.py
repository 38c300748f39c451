"""Scenario checks, evaluated over a finished run's timeline and state samples.

Each check is a small mapping in the scenario file, e.g.::

    - {said_to: Tina, matches: umbrella, within: 60}
    - {never_entered_zone: personal}
    - {did_not_move_while_crowded: true}
    - {knows: {problem: it is freezing, cause: I will get cold, solution: wear a coat},
       min_support: 2}

``knows`` looks at the knowledge base after the run (phrases compared as concept keys, as the
dialogue suites do). The two social checks (personal zone, crowd) are also applied to every
scenario by the tests.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from apprentice.knowledge.documents import Invalid, Regex, Schema, validate
from apprentice.knowledge.entries import KnowledgePattern, Tag
from apprentice.knowledge.errors import ScenarioFileError
from apprentice.knowledge.records import TripleRecord
from apprentice.sim.events import TimelineEntry

__all__ = ["Sample", "CheckResult", "CheckSpec", "check_spec", "evaluate", "MOVING", "CHECKS"]

MOVING = 0.05  # m/s: the base counts as moving above this speed
_CROWD_GRACE = 0.5  # s: time allowed to brake once a crowd has formed


@dataclass(frozen=True)
class Sample:
    """The state at one tick, kept for checks and drawings."""

    time: float
    robot: tuple[float, float, float]
    velocity: tuple[float, float]
    people: Mapping[str, tuple[float, float]]
    facing: frozenset[str]
    crowded: bool


@dataclass(frozen=True)
class CheckResult:
    """Outcome of one check."""

    check: str
    passed: bool
    detail: str

    def __str__(self) -> str:
        return f"[{'PASS' if self.passed else 'FAIL'}] {self.check}: {self.detail}"


_OPTIONS = {"said_to": ("matches", "within"), "said": ("matches", "within"),
            "not_said_to": ("matches", "within"), "timeline": ("matches",),
            "never_entered_zone": (), "did_not_move_while_crowded": (), "faced": ("within",),
            "stayed_within": (), "knows": ("min_support",)}
_NEEDS = {"said_to": "matches", "said": "matches", "not_said_to": "matches",
          "timeline": "matches"}
Seconds = Annotated[float, Field(ge=0)]


class CheckSpec(Schema):
    """The schema of one check in a scenario file: one kind, and the options of that kind.

    ``said_to``, ``not_said_to`` and ``said`` (null: to anyone) take ``matches`` (a regular
    expression, searched ignoring case) and ``within`` (seconds); ``timeline`` names an entry
    kind and takes ``matches``; ``faced`` takes ``within``; ``knows`` is a triple pattern and
    takes ``min_support``.
    """

    said_to: Tag | None = None
    said: Tag | None = None
    not_said_to: Tag | None = None
    timeline: Tag | None = None
    never_entered_zone: Literal["intimate", "personal", "social"] | None = None
    did_not_move_while_crowded: Literal[True] | None = None
    faced: Tag | None = None
    stayed_within: Seconds | None = None
    knows: KnowledgePattern | None = None
    matches: Regex | None = None
    within: Seconds | None = None
    min_support: Annotated[int, Field(ge=1)] | None = None

    @property
    def kind(self) -> str:
        """Which check this is (``said_to``, ``knows``...)."""
        return next(k for k in _OPTIONS if k in self.model_fields_set)

    @model_validator(mode="after")
    def _one_kind(self) -> CheckSpec:
        kinds = [k for k in _OPTIONS if k in self.model_fields_set]
        if len(kinds) != 1:
            found = f"; this one has {' and '.join(kinds)}" if kinds else ""
            raise Invalid(f"a check is one of {', '.join(_OPTIONS)}{found}")
        kind = kinds[0]
        for option in sorted(self.model_fields_set - {kind} - set(_OPTIONS[kind])):
            takes = ", ".join(_OPTIONS[kind]) or "nothing else"
            raise Invalid(f"not an option of a {kind} check (it takes {takes})", option)
        needed = _NEEDS.get(kind)
        if needed and needed not in self.model_fields_set:
            raise Invalid(f"a {kind} check needs {needed}", needed)
        return self


def check_spec(raw: Any, file: str, index: int) -> CheckSpec:
    """One check of a scenario file, validated.

    Raises:
        ScenarioFileError: With the key path ``checks[index]...``.
    """
    return validate(CheckSpec, raw, file, error=ScenarioFileError, prefix=f"checks[{index}]")


@dataclass(frozen=True)
class RunData:
    """What checks look at."""

    timeline: Sequence[TimelineEntry]
    samples: Sequence[Sample]
    distances: Mapping[str, float]
    triples: Sequence[TripleRecord] = ()
    key: Callable[[str], str | None] | None = None


def _said(run: RunData, spec: CheckSpec, negate: bool) -> tuple[bool, str]:
    who = spec.said_to or spec.not_said_to or spec.said
    pattern = re.compile(spec.matches or "", re.IGNORECASE)
    within = math.inf if spec.within is None else spec.within
    hits = [e for e in run.timeline if e.kind == "said" and (who is None or e.person == who)
            and pattern.search(e.text) and e.time <= within]
    if negate:
        return not hits, f"said {hits[0].text} at {hits[0].time}s" if hits else "never said"
    return bool(hits), f"at {hits[0].time}s: {hits[0].text}" if hits else "never said"


def _timeline(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    pattern = re.compile(spec.matches or "", re.IGNORECASE)
    kind = spec.timeline
    hits = [e for e in run.timeline if e.kind == kind and pattern.search(e.text)]
    return bool(hits), f"at {hits[0].time}s: {hits[0].text}" if hits else f"no {kind} entry"


def closing_in(sample: Sample, limit: float) -> list[str]:
    """Return who the moving robot is closing in on from nearer than ``limit`` metres."""
    rx, ry, _ = sample.robot
    vx, vy = sample.velocity
    out = []
    for name, (px, py) in sample.people.items():
        d = math.hypot(px - rx, py - ry)
        if d < limit and d > 1e-6 and (vx * (px - rx) + vy * (py - ry)) / d > MOVING:
            out.append(name)
    return out


def _zone(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    zone = str(spec.never_entered_zone)
    limit = run.distances[zone]
    for s in run.samples:
        names = closing_in(s, limit)
        if names:
            return False, f"at {s.time:.2f}s the robot moved into {names[0]}'s {zone} zone"
    return True, f"the robot never moved closer than {limit} m to anyone"


def _crowd(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    since: float | None = None
    crowded_samples = 0
    for s in run.samples:
        since = (since if since is not None else s.time) if s.crowded else None
        if since is None:
            continue
        crowded_samples += 1
        if s.time - since > _CROWD_GRACE and math.hypot(*s.velocity) > MOVING:
            return False, f"moving at {math.hypot(*s.velocity):.2f} m/s at {s.time:.2f}s"
    return True, f"still in all {crowded_samples} crowded samples"


def _faced(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    who, within = str(spec.faced), math.inf if spec.within is None else spec.within
    social = run.distances["social"]
    for s in run.samples:
        if s.time > within or who not in s.people or who not in s.facing:
            continue
        px, py = s.people[who]
        if math.hypot(px - s.robot[0], py - s.robot[1]) < social:
            return True, f"faced {who} from their social zone at {s.time:.2f}s"
    return False, f"never faced {who} from their social zone"


def _stayed(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    limit = spec.stayed_within or 0.0
    if not run.samples:
        return False, "nothing was simulated"
    x0, y0, _ = run.samples[0].robot
    far = max(math.hypot(s.robot[0] - x0, s.robot[1] - y0) for s in run.samples)
    return far <= limit, f"moved at most {far:.2f} m from its start"


def _knows(run: RunData, spec: CheckSpec) -> tuple[bool, str]:
    if run.key is None:
        return False, "no knowledge base to look at"
    wanted = spec.knows.model_dump(exclude_none=True) if spec.knows else {}
    keys = {part: run.key(phrase) for part, phrase in wanted.items()}
    least = spec.min_support or 1
    for t in run.triples:
        have = {"problem": t.problem.key, "cause": t.cause.key,
                "solution": t.solution.key if t.solution else None}
        if all(have.get(part) == key for part, key in keys.items()):
            solution = t.solution.phrase if t.solution else "?"
            found = f"#{t.id} {t.problem.phrase} -> {t.cause.phrase} -> {solution}"
            return t.support >= least, f"{found} (taught by {t.taught_by}, support {t.support})"
    return False, f"not in the knowledge base ({len(run.triples)} triples)"


CHECKS: dict[str, Callable[[RunData, CheckSpec], tuple[bool, str]]] = {
    "said_to": lambda run, spec: _said(run, spec, negate=False),
    "said": lambda run, spec: _said(run, spec, negate=False),
    "not_said_to": lambda run, spec: _said(run, spec, negate=True),
    "timeline": _timeline,
    "never_entered_zone": _zone,
    "did_not_move_while_crowded": _crowd,
    "faced": _faced,
    "stayed_within": _stayed,
    "knows": _knows,
}


def evaluate(checks: Sequence[Mapping[str, Any] | CheckSpec], timeline: Sequence[TimelineEntry],
             samples: Sequence[Sample], distances: Mapping[str, float],
             triples: Sequence[TripleRecord] = (),
             key: Callable[[str], str | None] | None = None) -> list[CheckResult]:
    """Evaluate a scenario's checks.

    Args:
        checks: The scenario's checks, as written in its file (or already checked).
        timeline: What happened.
        samples: The true state at each tick.
        distances: Hall's zones of the map.
        triples: The knowledge base after the run (for ``knows``).
        key: Phrase to concept key (for ``knows``).

    Raises:
        ScenarioFileError: (a ScenarioError) For a check that is not valid (see CheckSpec).
    """
    run = RunData(timeline, samples, distances, triples, key)
    results = []
    for index, raw in enumerate(checks):
        spec = raw if isinstance(raw, CheckSpec) else check_spec(raw, "a check", index)
        written = raw if not isinstance(raw, CheckSpec) else raw.model_dump(exclude_unset=True)
        passed, detail = CHECKS[spec.kind](run, spec)
        label = ", ".join(f"{k}={v}" for k, v in written.items())
        results.append(CheckResult(label, passed, detail))
    return results
