"""Scenario files (``data/scenarios/*.yaml``): loading, running headless, checking.

A scenario names the map, the weather, the robot's start, the people and their scripts, the
knowledge to pre-teach and the checks. :func:`run_scenario` teaches that knowledge into a
knowledge base, starts the mind on it, runs the scenario against it faster than real time (or in
real time), returns the timeline and the check results, and can save frames and a video.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Mapping, Sequence
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from apprentice.knowledge.documents import key_path, read_document, validate
from apprentice.knowledge.entries import ScenarioKnowledge
from apprentice.knowledge.errors import ScenarioError, ScenarioFileError
from apprentice.knowledge.records import TripleRecord
from apprentice.rules.mall import MallPlanner
from apprentice.rules.mall.mallmap import DEFAULT_MAP, MallMap, load_map
from apprentice.sim.checks import CheckResult, Sample, evaluate
from apprentice.sim.events import TimelineEntry
from apprentice.sim.executive import Executive
from apprentice.sim.goals import GoalChooser
from apprentice.sim.people import Leg, PersonScript
from apprentice.sim.perception import Percept
from apprentice.sim.scenario_file import PersonFile, RobotFile, ScenarioFile
from apprentice.sim.suggestions import ConversationSource, SuggestionSource
from apprentice.sim.world import World

__all__ = [
    "Scenario",
    "ScenarioSession",
    "RunResult",
    "load_scenario",
    "load_fleet",
    "run_scenario",
    "shipped_scenarios",
    "TICK",
    "SCENARIO_DIR",
]

TICK = 0.1  # s of simulated time between two decisions of the executive
SCENARIO_DIR = DEFAULT_MAP.parent / "scenarios"


@dataclass(frozen=True)
class Scenario:
    """A loaded scenario file."""

    name: str
    path: Path
    mall: MallMap
    weather: str
    day: int
    duration: float
    robot: tuple[float, float, float]
    people: tuple[PersonScript, ...]
    knowledge: tuple[ScenarioKnowledge, ...]
    checks: tuple[Mapping[str, Any], ...]  # as written in the file, checked (sim.checks)
    robot_name: str | None = None  # one robot of a fleet scenario (``robots:``)


@dataclass
class RunResult:
    """What a run produced."""

    scenario: Scenario
    timeline: list[TimelineEntry]
    samples: list[Sample]
    checks: list[CheckResult]
    wall_seconds: float
    frames: list[Path] = field(default_factory=list)
    triples: tuple[TripleRecord, ...] = ()

    @property
    def passed(self) -> bool:
        """True when every check passed."""
        return all(c.passed for c in self.checks)

    def report(self) -> str:
        """Return the timeline and the check results as text."""
        lines = [f"scenario: {self.scenario.name} ({self.scenario.path.name})", "timeline:"]
        lines += [f"  {e}" for e in self.timeline]
        return "\n".join(lines) + "\n" + self.summary()

    def summary(self) -> str:
        """Return the check results, the speed of the run and the files written."""
        sim_time = self.samples[-1].time if self.samples else 0.0
        speed = sim_time / self.wall_seconds if self.wall_seconds else math.inf
        lines = [*self.check_lines(), *self.knowledge_lines(),
                 f"simulated {sim_time:.1f}s in {self.wall_seconds:.2f}s ({speed:.0f}x)"]
        lines += [f"frame: {p}" for p in self.frames]
        return "\n".join(lines)

    def check_lines(self) -> list[str]:
        """The check results: a count, then one line per check."""
        passed = sum(c.passed for c in self.checks)
        return [f"checks ({passed}/{len(self.checks)} passed):", *(f"  {c}" for c in self.checks)]

    def knowledge_lines(self) -> list[str]:
        """The knowledge base after the run, one line per triple."""
        lines = [f"knowledge base after the run: {len(self.triples)} triple(s)"]
        for t in self.triples:
            solution = t.solution.phrase if t.solution else "?"
            lines.append(f"  #{t.id} {t.problem.phrase} -> {t.cause.phrase} -> {solution} "
                         f"(taught by {t.taught_by}; support {t.support})")
        return lines


def _xy(mall: MallMap, place: str | tuple[float, float], file: str,
        *at: str | int) -> tuple[float, float]:
    """Resolve a location name or an (x, y) pair to floor coordinates."""
    if isinstance(place, str):
        if place not in mall.locations:
            raise ScenarioFileError(file, key_path(at), f"unknown location {place!r}",
                                    f"the map has {', '.join(mall.locations)}")
        return mall.xy(place)
    return place


def _person(mall: MallMap, raw: PersonFile, file: str, index: int) -> PersonScript:
    x, y = _xy(mall, raw.start, file, "people", index, "start")
    legs = []
    for number, leg in enumerate(raw.path):
        lx, ly = _xy(mall, leg.to, file, "people", index, "path", number, "to")
        legs.append(Leg(lx, ly, leg.speed, leg.depart, leg.leaves))
    return PersonScript(
        name=raw.name, x=x, y=y, yaw=math.radians(raw.yaw), pronoun=raw.pronoun,
        legs=tuple(legs), loop=raw.loop, says=tuple((s.at, s.text) for s in raw.says),
        replies=raw.replies, stops_for_robot=raw.stops_for_robot, attention=raw.attention)


def _map_file(path: Path, name: str) -> Path:
    """The map a scenario names: next to (or below) the scenario, or one of the shipped maps.

    A scenario is a file someone handed us; the map it names must not be any file at all.
    """
    where = (path.parent / name).resolve()
    roots = (path.parent.resolve(), DEFAULT_MAP.parent.resolve())
    if not any(where.is_relative_to(root) for root in roots):
        raise ScenarioFileError(str(path), "map", f"{name!r} is outside the scenario's folder "
                                "and the shipped maps", "put the map next to the scenario")
    if where.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise ScenarioFileError(str(path), "map", f"{name!r} is not a YAML file")
    return where


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario file of one robot (schema: sim.scenario_file.ScenarioFile).

    Raises:
        ScenarioFileError: (a ScenarioError) If the file, or the map it names, cannot be read
            or is not valid, or names places the map does not have: one line with the key path;
            also for a fleet scenario (``robots:``), which :func:`load_fleet` loads.
    """
    scenarios = load_fleet(path)
    if len(scenarios) > 1:
        raise ScenarioFileError(str(path), "robots", f"this scenario is a fleet of "
                                f"{len(scenarios)} robots", "run it with `apprentice sim`")
    return scenarios[0]


def load_fleet(path: str | Path) -> tuple[Scenario, ...]:
    """Load and validate a scenario file: one :class:`Scenario` per robot.

    A one-robot file gives one; a fleet file (``robots:``) gives one per robot, each with its
    name, its start, its people, and the file's checks followed by its own.

    Raises:
        ScenarioFileError: As :func:`load_scenario`.
    """
    path = Path(path)
    file = str(path)
    data = read_document(path, error=ScenarioFileError)
    raw = validate(ScenarioFile, data, file, error=ScenarioFileError)
    mall = load_map(_map_file(path, raw.map)) if raw.map is not None else load_map()
    checks = tuple(data.get("checks") or ())  # as written (checked): reports quote them
    people = {p.name: _person(mall, p, file, i) for i, p in enumerate(raw.people)}
    scenario = Scenario(
        name=raw.name or path.stem, path=path, mall=mall, weather=raw.weather, day=raw.day,
        duration=raw.duration, robot=_pose(mall, raw.robot, file, "robot"),
        people=tuple(people.values()), knowledge=raw.knowledge, checks=checks)
    if not raw.robots:
        return (scenario,)
    return tuple(dataclasses.replace(
        scenario, robot=_pose(mall, robot, file, "robots", index),
        people=tuple(people[name] for name in robot.people), robot_name=robot.name,
        checks=checks + tuple(data["robots"][index].get("checks") or ()))
        for index, robot in enumerate(raw.robots))


def _pose(mall: MallMap, robot: RobotFile, file: str,
          *at: str | int) -> tuple[float, float, float]:
    """Where a robot starts: its place (or x, y) moved by its offset, and its heading."""
    rx, ry = _xy(mall, robot.at if robot.at is not None else (robot.x, robot.y), file,
                 *at, "at")
    ox, oy = robot.offset
    return (rx + ox, ry + oy, math.radians(robot.yaw))


class MindSide(Protocol):
    """What the body needs from a mind (the mind's floor implements it: ``MindLink``)."""

    @property
    def source(self) -> SuggestionSource:
        """Proactive suggestions from the learned rules."""
        ...

    @property
    def conversation(self) -> ConversationSource | None:
        """The learning dialogue (None: the robot only listens)."""
        ...

    def triples(self) -> tuple[TripleRecord, ...]:
        """The knowledge base's active triples, now."""
        ...

    def key(self, phrase: str) -> str | None:
        """A check's phrase as a concept key."""
        ...


class ScenarioSession:
    """A scenario being run: world, planner and executive, advanced in slices of sim time.

    The scenario runner and the embodiment actor both drive one of these; tests can too.

    Args:
        scenario: The loaded scenario.
        source: Where proactive suggestions come from (the learned rules: a
            :class:`sim.suggestions.LearnedSuggestions`, usually ``MindLink.source``).
        conversation: What answers people's words (the learning dialogue; None: the robot
            only listens).
        link: The mind link, whose knowledge base the ``knows`` checks read (optional).
        scripted_speech: False mutes the people's scripted lines and replies (a console then
            speaks for the person the robot faces).
    """

    def __init__(self, scenario: Scenario, source: SuggestionSource,
                 conversation: ConversationSource | None = None, link: MindSide | None = None,
                 scripted_speech: bool = True) -> None:
        self.scenario = scenario
        people = scenario.people
        if not scripted_speech:
            people = tuple(dataclasses.replace(p, says=(), replies=()) for p in people)
        self.world = World(scenario.mall, people, scenario.robot, scenario.weather)
        self.world.setup()
        self.source, self.link = source, link
        self.chooser = GoalChooser(scenario.mall, source, conversation, scenario.day)
        self.executive = Executive(self.world, MallPlanner(scenario.mall), self.chooser,
                                   {p.name: p.pronoun for p in scenario.people})
        self.samples: list[Sample] = []
        self.on_tick: list[Callable[[], None]] = []
        self.percept = self.world.perceive()

    @property
    def finished(self) -> bool:
        """True once the scenario's duration has been simulated."""
        return self.world.time >= self.scenario.duration - 1e-9

    def advance(self, seconds: float) -> None:
        """Simulate ``seconds`` more (in executive ticks), stopping at the scenario's end."""
        end = min(self.world.time + seconds, self.scenario.duration)
        while self.world.time < end - 1e-9:
            self.world.step(TICK)
            self.percept = percept = self.world.perceive()
            self.executive.tick(percept)
            self.samples.append(_sample(self.world, percept))
            for callback in self.on_tick:
                callback()

    def faced(self) -> str | None:
        """The person the robot faces now, near enough to talk to it (the nearest such)."""
        hearing = self.scenario.mall.perception["hearing"]
        views = [self.percept.people[n] for n in self.percept.robot_facing
                 if n in self.percept.people]
        near = sorted((v.distance, v.name) for v in views if v.distance <= hearing)
        return near[0][1] if near else None

    def triples(self) -> tuple[TripleRecord, ...]:
        """The knowledge base now (empty without a mind link)."""
        return self.link.triples() if self.link is not None else ()

    def checks(self, triples: Sequence[TripleRecord] | None = None) -> list[CheckResult]:
        """Evaluate the scenario's checks on what has run so far."""
        if triples is None:
            triples = self.triples()
        key = self.link.key if self.link is not None else None
        return evaluate(self.scenario.checks, self.executive.timeline, self.samples,
                        self.scenario.mall.distances, triples, key)


def run_scenario(
    scenario: Scenario | str | Path,
    *,
    link: MindSide | None = None,
    realtime: bool = False,
    render_dir: str | Path | None = None,
    video: str | Path | None = None,
    source: SuggestionSource | None = None,
    conversation: ConversationSource | None = None,
    on_entry: Callable[[TimelineEntry], None] | None = None,
) -> RunResult:
    """Run a scenario headless and evaluate its checks.

    Args:
        scenario: The scenario, or its YAML file.
        link: The mind the body talks to (suggestions, the dialogue, the knowledge the
            ``knows`` checks read); the mind's floor opens it (``actors.body_link``).
        realtime: Pace the run to the wall clock instead of running as fast as possible.
        render_dir: Save PNG frames (top-down and head camera) at key moments here.
        video: Save a GIF (or MP4, with imageio installed) of the top-down view here.
        source: Proactive suggestions to use without a mind (tests); people's words then go
            to ``conversation`` (None: nobody answers).
        conversation: What answers people's words, with ``source``.
        on_entry: Called with each timeline entry as it happens (e.g. to print it).

    Returns:
        The timeline, the state samples, the check results and the knowledge afterwards.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if link is not None:
        source, conversation = link.source, link.conversation
    if source is None:
        raise ScenarioError("a scenario runs with a mind or a suggestion source")
    with ExitStack() as stack:
        session = ScenarioSession(scenario, source, conversation, link)
        executive = session.executive
        if on_entry is not None:
            executive.listeners.append(on_entry)
        recorder = None
        if render_dir is not None or video is not None:
            from apprentice.sim.render import (
                FrameRecorder,  # needs an OpenGL context: import when asked
            )

            recorder = FrameRecorder(session.world, executive, render_dir, video)
            stack.callback(recorder.close)
            executive.listeners.append(recorder.on_entry)
            session.on_tick.append(recorder.tick)
        started = time.perf_counter()
        while not session.finished:
            session.advance(TICK)
            if realtime:
                time.sleep(max(0.0, session.world.time - (time.perf_counter() - started)))
        frames = recorder.finish() if recorder is not None else []
        wall = time.perf_counter() - started
        triples = session.triples()
        return RunResult(scenario, executive.timeline, session.samples,
                         session.checks(triples), wall, frames, triples)


def _sample(world: World, percept: Percept) -> Sample:
    """Record the true state of robot and people (not their percept) for the checks."""
    base = world.body.base
    people = {n: (p.x, p.y) for n, p in world.people.items() if p.mode != "gone"}
    return Sample(world.time, base.pose(), base.velocity(), people, percept.robot_facing,
                  percept.crowded)


def shipped_scenarios() -> Sequence[Path]:
    """Return the scenario files shipped in ``data/scenarios``."""
    return sorted(SCENARIO_DIR.glob("*.yaml"))
