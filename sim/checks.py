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
from typing import Any

from apprentice.knowledge.errors import ScenarioError
from apprentice.knowledge.records import TripleRecord
from apprentice.sim.events import TimelineEntry

__all__ = ["Sample", "CheckResult", "evaluate", "MOVING", "CHECKS"]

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


@dataclass(frozen=True)
class RunData:
    """What checks look at."""

    timeline: Sequence[TimelineEntry]
    samples: Sequence[Sample]
    distances: Mapping[str, float]
    triples: Sequence[TripleRecord] = ()
    key: Callable[[str], str | None] | None = None


def _said(run: RunData, spec: Mapping[str, Any], negate: bool) -> tuple[bool, str]:
    who = spec.get("said_to", spec.get("not_said_to"))
    pattern = re.compile(str(spec["matches"]), re.IGNORECASE)
    within = float(spec.get("within", math.inf))
    hits = [e for e in run.timeline if e.kind == "said" and (who is None or e.person == who)
            and pattern.search(e.text) and e.time <= within]
    if negate:
        return not hits, f"said {hits[0].text} at {hits[0].time}s" if hits else "never said"
    return bool(hits), f"at {hits[0].time}s: {hits[0].text}" if hits else "never said"


def _timeline(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
    pattern = re.compile(str(spec["matches"]), re.IGNORECASE)
    kind = str(spec["timeline"])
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


def _zone(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
    zone = str(spec["never_entered_zone"])
    limit = run.distances[zone]
    for s in run.samples:
        names = closing_in(s, limit)
        if names:
            return False, f"at {s.time:.2f}s the robot moved into {names[0]}'s {zone} zone"
    return True, f"the robot never moved closer than {limit} m to anyone"


def _crowd(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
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


def _faced(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
    who, within = str(spec["faced"]), float(spec.get("within", math.inf))
    social = run.distances["social"]
    for s in run.samples:
        if s.time > within or who not in s.people or who not in s.facing:
            continue
        px, py = s.people[who]
        if math.hypot(px - s.robot[0], py - s.robot[1]) < social:
            return True, f"faced {who} from their social zone at {s.time:.2f}s"
    return False, f"never faced {who} from their social zone"


def _stayed(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
    limit = float(spec["stayed_within"])
    x0, y0, _ = run.samples[0].robot
    far = max(math.hypot(s.robot[0] - x0, s.robot[1] - y0) for s in run.samples)
    return far <= limit, f"moved at most {far:.2f} m from its start"


def _knows(run: RunData, spec: Mapping[str, Any]) -> tuple[bool, str]:
    wanted = spec["knows"]
    if run.key is None:
        return False, "no knowledge base to look at"
    keys = {part: run.key(str(phrase)) for part, phrase in wanted.items()}
    least = int(spec.get("min_support", 1))
    for t in run.triples:
        have = {"problem": t.problem.key, "cause": t.cause.key,
                "solution": t.solution.key if t.solution else None}
        if all(have.get(part) == key for part, key in keys.items()):
            solution = t.solution.phrase if t.solution else "?"
            found = f"#{t.id} {t.problem.phrase} -> {t.cause.phrase} -> {solution}"
            return t.support >= least, f"{found} (taught by {t.taught_by}, support {t.support})"
    return False, f"not in the knowledge base ({len(run.triples)} triples)"


CHECKS: dict[str, Callable[[RunData, Mapping[str, Any]], tuple[bool, str]]] = {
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


def evaluate(checks: Sequence[Mapping[str, Any]], timeline: Sequence[TimelineEntry],
             samples: Sequence[Sample], distances: Mapping[str, float],
             triples: Sequence[TripleRecord] = (),
             key: Callable[[str], str | None] | None = None) -> list[CheckResult]:
    """Evaluate a scenario's checks.

    Args:
        checks: The scenario's check mappings.
        timeline: What happened.
        samples: The true state at each tick.
        distances: Hall's zones of the map.
        triples: The knowledge base after the run (for ``knows``).
        key: Phrase to concept key (for ``knows``).

    Raises:
        ScenarioError: For a check of an unknown kind.
    """
    run = RunData(timeline, samples, distances, triples, key)
    results = []
    for spec in checks:
        kind = next((k for k in spec if k in CHECKS), None)
        if kind is None:
            raise ScenarioError(f"unknown check {dict(spec)}")
        passed, detail = CHECKS[kind](run, spec)
        label = ", ".join(f"{k}={v}" for k, v in spec.items())
        results.append(CheckResult(label, passed, detail))
    return results
