"""The body's link to the running mind: pre-taught knowledge, proactive suggestions, replies.

A scenario runs against the real mind (:class:`actors.system.Mind`): its knowledge is taught into
a knowledge base first (:func:`apprentice.nlp.preteach.preteach`, as a dialogue suite's is), the
mind is started on that knowledge base, and the body

* asks the mind's planner actor what to suggest to people in view (:meth:`MindLink.reason`,
  telling it the weather the body perceives), and
* hands what people say to the learning dialogue (:class:`MindConversation`: ``meet`` the
  speaker, ``hear`` the words, say the reply).

Both go downward only: the mind's actors never wait on the body. :func:`scenario_mind` opens it
all for one scenario, on a temporary SQLite file unless a database is given;
:func:`run_fleet_on_mind` starts one mind per robot of a fleet scenario, all on one knowledge
base, each with its robot's name.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import ExitStack, contextmanager
from datetime import datetime
from pathlib import Path
from tempfile import TemporaryDirectory
from typing import Any

from apprentice.actors.messages import Perceive, Reason
from apprentice.actors.shell import request
from apprentice.actors.system import Mind
from apprentice.knowledge.records import TripleRecord
from apprentice.knowledge.trust import TrustPolicy
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.nlp.preteach import preteach
from apprentice.rules.mall.mallmap import MallMap
from apprentice.rules.reasoner import Reasoning
from apprentice.sim.events import TimelineEntry
from apprentice.sim.fleet import FleetRunResult, run_fleet
from apprentice.sim.scenario import RunResult, Scenario, load_fleet, load_scenario, run_scenario
from apprentice.sim.suggestions import LearnedSuggestions, SimClock, SpokenReply, item_for

__all__ = ["preteach", "MindConversation", "MindLink", "scenario_mind", "run_on_mind",
           "run_fleet_on_mind"]


class MindConversation:
    """The learning dialogue as a :class:`sim.suggestions.ConversationSource`.

    The mind talks with one person at a time: when someone else speaks, they are met first
    (``Mind.meet``), which ends the previous person's conversation.

    Args:
        mind: The running mind.
        mall: The map (which shop sells a suggested solution's item).
        clock: Simulated seconds to the time the mind hears at.
        on_heard: Called after each reply (what the person said may have taught something).
    """

    def __init__(self, mind: Mind, mall: MallMap, clock: Callable[[float], datetime],
                 on_heard: Callable[[], None] = lambda: None) -> None:
        self.mind, self.mall, self.clock, self.on_heard = mind, mall, clock, on_heard

    def adopt(self, person: str, triple_id: int, now: float) -> None:
        """The body suggested a triple to ``person``: the dialogue takes it as its own."""
        if self.mind.person != person:
            self.mind.meet(person, resume=True)
        self.mind.suggested(triple_id, self.clock(now))

    def answer(self, person: str, text: str, now: float) -> SpokenReply | None:
        """Hand ``text`` to the dialogue with ``person``; return its reply (None: silent)."""
        if self.mind.person != person:
            self.mind.meet(person, resume=True)
        reply = self.mind.hear(text, self.clock(now))
        self.on_heard()
        if reply.silent:
            return None
        suggests = reply.solution is not None and "suggest" in reply.acts
        item = item_for(reply.solution, self.mall) if suggests and reply.solution else None
        return SpokenReply(person, reply.text, reply.acts,
                           reply.solution.phrase if suggests and reply.solution else None, item)


class MindLink:
    """What a simulated body needs from a running mind.

    Attributes:
        mind: The running mind.
        source: Proactive suggestions from the mind's planner actor.
        conversation: The learning dialogue (None when a console does the talking).

    Args:
        mind: A started :class:`Mind`.
        mall: The scenario's map.
        weather: The scenario's weather as written ("rain", "raining", "sunny").
        day: The scenario's day (see :class:`SimClock`).
        phrases: Phrases the scenario's checks compare with knowledge (keyed once, here).
        converse: Whether people's words go to the dialogue (False for ``chat --sim``).
        clock: Simulated seconds to mind time (default: the scenario's :class:`SimClock`).
    """

    def __init__(self, mind: Mind, mall: MallMap, weather: str, day: int = 1,
                 phrases: Iterable[str] = (), converse: bool = True,
                 clock: Callable[[float], datetime] | None = None) -> None:
        self.mind = mind
        self.clock = clock or SimClock(day)
        normaliser = mind.normaliser
        # Normalised here, in the caller's thread: the body's thread never runs spaCy.
        self._values = {("weather", weather): normaliser.situation_value("weather", weather)}
        self._keys = {p: normaliser.key(p) for p in phrases}
        self._perceived: dict[str, str] = {}
        self.source = LearnedSuggestions(self.reason, mall, self.clock)
        self.conversation = (MindConversation(mind, mall, self.clock, self.source.invalidate)
                             if converse else None)

    def reason(self, person: str, activities: tuple[str, ...],
               world: tuple[tuple[str, str], ...], at: datetime) -> Reasoning:
        """Ask the mind's planner actor; first tell it what the body perceives, if new."""
        planner = self.mind.refs["planner"]
        for context, raw in world:
            value = self._values.get((context, raw), raw)
            if self._perceived.get(context) != value:
                planner.tell(Perceive(context, value))  # queued before the question below
                self._perceived[context] = value
        return request(planner, Reason(person, (), activities, (), at))

    def triples(self) -> tuple[TripleRecord, ...]:
        """The knowledge base's active triples, now."""
        return self.mind.triples()

    def key(self, phrase: str) -> str | None:
        """A check's phrase as a concept key (phrases named at construction only)."""
        return self._keys.get(phrase)


def check_phrases(checks: Iterable[Mapping[str, Any]]) -> list[str]:
    """The phrases of a scenario's ``knows`` checks, which are compared as concept keys."""
    return [str(v) for c in checks if isinstance(c.get("knows"), Mapping)
            for v in c["knows"].values() if v is not None]


@contextmanager
def scenario_mind(scenario: Scenario, db: str | None = None, *, converse: bool = True,
                  trace: bool = False,
                  clock: Callable[[float], datetime] | None = None,
                  robot: str | None = None, channel: str | None = None,
                  trust: TrustPolicy | None = None) -> Iterator[MindLink]:
    """Pre-teach a scenario's knowledge, start the mind on it, and link it for the body.

    Args:
        scenario: The loaded scenario.
        db: Knowledge base path or URL; None: a temporary SQLite file, removed afterwards.
        converse: Whether people's words go to the learning dialogue.
        trace: Print the messages between the mind's actors.
        clock: Simulated seconds to mind time (default: the scenario's day).
        robot: Which robot of a fleet the body is (recorded with what it learns).
        channel: The source what is taught counts as (a console session); None: per person.
        trust: The trust policy; None: the shipped one.

    Yields:
        The link; the mind stops (with every actor still running) when the block ends.
    """
    with ExitStack() as stack:
        db = _taught(stack, scenario, db)
        mind = stack.enter_context(Mind(db, trace=trace, robot=robot, channel=channel,
                                        trust=trust))
        yield MindLink(mind, scenario.mall, scenario.weather, scenario.day,
                       check_phrases(scenario.checks), converse, clock)


def _taught(stack: ExitStack, scenario: Scenario, db: str | None) -> str:
    """The knowledge base ``db`` (None: a temporary SQLite file, removed with ``stack``) with
    the scenario's knowledge pre-taught."""
    if db is None:
        folder = stack.enter_context(TemporaryDirectory(prefix="apprentice-sim-"))
        db = str(Path(folder) / "knowledge.sqlite")
    preteach(db, scenario.knowledge, Normaliser(load_pipeline()), SimClock(scenario.day).before)
    return db


def run_on_mind(path: str | Path, *, db: str | None = None, robot: str | None = None,
                **options: Any) -> RunResult:
    """Run a scenario file with the real mind: pre-teach, start the mind, run, check.

    Args:
        path: The scenario YAML file.
        db: Knowledge base (path or URL) the scenario's knowledge is taught into and the mind
            runs on; None: a temporary SQLite file.
        robot: Which robot of a fleet the body is.
        options: Passed on to :func:`apprentice.sim.scenario.run_scenario`.
    """
    scenario = load_scenario(path)
    with scenario_mind(scenario, db, robot=robot) as link:
        return run_scenario(scenario, link=link, **options)


def run_fleet_on_mind(path: str | Path, *, db: str | None = None, realtime: bool = False,
                      on_entry: Callable[[str, TimelineEntry], None] | None = None,
                      ) -> FleetRunResult:
    """Run a fleet scenario file: one mind per robot, named as the robot, on one knowledge base.

    The scenario's knowledge is pre-taught once; each robot's body is linked to its own mind
    and the bodies run in lockstep (:func:`apprentice.sim.fleet.run_fleet`).

    Args:
        path: The scenario YAML file (``robots:``; a one-robot file runs as a fleet of one).
        db: Knowledge base (path or URL) all robots share; None: a temporary SQLite file.
        realtime: Pace the run to the wall clock.
        on_entry: Called with the robot's name and each timeline entry as it happens.
    """
    scenarios = load_fleet(path)
    with ExitStack() as stack:
        db = _taught(stack, scenarios[0], db)
        links = []
        for scenario in scenarios:
            mind = stack.enter_context(Mind(db, robot=scenario.robot_name))
            links.append(MindLink(mind, scenario.mall, scenario.weather, scenario.day,
                                  check_phrases(scenario.checks)))
        return run_fleet(scenarios, links, realtime=realtime, on_entry=on_entry)
