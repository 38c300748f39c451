"""A fleet scenario: two or more bodies in one mall, each with a mind, on one knowledge base.

Each robot of a fleet file (``robots:``) is a :class:`sim.scenario.Scenario` of its own (its
start, the people in its part of the mall, its checks; :func:`sim.scenario.load_fleet`), and so
a MuJoCo model and a :class:`sim.scenario.ScenarioSession` of its own. :func:`run_fleet` advances
all of them in lockstep, one executive tick each in turn, on one simulated clock, so what one
robot's mind commits (Max teaches the robot at the entrance) is there for the next turn of
another's (Tina asks the robot at the exit). The minds share nothing but the knowledge base
each was opened on; the mind's floor opens them (``actors.body_link.run_fleet_on_mind``).
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from apprentice.knowledge.errors import ScenarioError
from apprentice.sim.events import TimelineEntry
from apprentice.sim.scenario import TICK, MindSide, RunResult, Scenario, ScenarioSession

__all__ = ["FleetRunResult", "run_fleet"]


@dataclass
class FleetRunResult:
    """What a fleet run produced: one :class:`RunResult` per robot, in the file's order."""

    runs: tuple[RunResult, ...]

    @property
    def passed(self) -> bool:
        """True when every robot's checks passed."""
        return all(run.passed for run in self.runs)

    def run(self, robot: str) -> RunResult:
        """The run of the robot called ``robot``."""
        return next(r for r in self.runs if r.scenario.robot_name == robot)

    def report(self) -> str:
        """Each robot's timeline and check results."""
        return "\n".join(f"robot {r.scenario.robot_name}:\n{r.report()}" for r in self.runs)

    def summary(self) -> str:
        """Each robot's check results, then the shared knowledge base and the run's speed."""
        lines = []
        for run in self.runs:
            lines.append(f"robot {run.scenario.robot_name}:")
            lines += [f"  {line}" for line in run.check_lines()]
        last = self.runs[-1]
        sim_time = last.samples[-1].time if last.samples else 0.0
        lines += last.knowledge_lines()
        lines.append(f"simulated {len(self.runs)} robots for {sim_time:.1f}s in "
                     f"{last.wall_seconds:.2f}s")
        return "\n".join(lines)


def run_fleet(scenarios: Sequence[Scenario], links: Sequence[MindSide], *,
              realtime: bool = False,
              on_entry: Callable[[str, TimelineEntry], None] | None = None) -> FleetRunResult:
    """Run a fleet scenario's robots in lockstep and evaluate each robot's checks.

    Args:
        scenarios: One per robot (:func:`sim.scenario.load_fleet`), all of one file.
        links: The mind of each robot, in the same order.
        realtime: Pace the run to the wall clock.
        on_entry: Called with the robot's name and each timeline entry as it happens.
    """
    if len(scenarios) != len(links) or not scenarios:
        raise ScenarioError("a fleet runs one mind per robot")
    sessions = [ScenarioSession(s, link.source, link.conversation, link)
                for s, link in zip(scenarios, links, strict=True)]
    if on_entry is not None:
        for scenario, session in zip(scenarios, sessions, strict=True):
            session.executive.listeners.append(
                functools.partial(on_entry, scenario.robot_name or scenario.name))
    started = time.perf_counter()
    while not all(session.finished for session in sessions):
        for session in sessions:
            session.advance(TICK)
        if realtime:
            time.sleep(max(0.0, sessions[0].world.time - (time.perf_counter() - started)))
    wall = time.perf_counter() - started
    runs = []
    for scenario, session in zip(scenarios, sessions, strict=True):
        triples = session.triples()
        runs.append(RunResult(scenario, session.executive.timeline, session.samples,
                              session.checks(triples), wall, [], triples))
    return FleetRunResult(tuple(runs))
