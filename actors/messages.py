"""Every message the actors exchange, in one place, as frozen dataclasses.

Pykka does not copy messages, so they hold only immutable values. Requests (answered with
`ask`) flow downward, from the console to a dialogue, from a dialogue to the analysers, the KB
updater and the planner. Events (`tell`) flow to listeners and never wait for an answer.

    console ─Hear─▶ dialogue ─Understand─▶ semantic analyser (and context extractor)
                       │ ─Teach/Confirm/Log─▶ KB updater ─KnowledgeChanged (tell)─▶ planner
                       └─Reason/Observe/About─▶ planner
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any, Generic, TypeVar

from apprentice.knowledge.records import Concept, Equivalence, Teaching, TripleRecord
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.context import ContextReading
from apprentice.nlp.replies import Reply
from apprentice.rules.reasoner import Reasoning
from apprentice.rules.schema import Situation
from apprentice.sim.events import TimelineEntry

R = TypeVar("R", covariant=True)


class Request(Generic[R]):
    """Base of the messages sent with `ask`; ``R`` is the type of the answer.

    :func:`apprentice.actors.shell.request` returns an ``R``, so the type checker follows every
    question to its answer.
    """


class Event:
    """Base of the messages sent with `tell` to listeners; a listener never fails on one."""


@dataclass(frozen=True)
class Ping(Request[bool]):
    """Answered with True by every actor once it is running (checked at start-up)."""


# --- semantic analyser and context extractor ---------------------------------------------


@dataclass(frozen=True)
class Understand(Request[tuple[Analysis, ContextReading]]):
    """Analyse one utterance and read its contexts; answered with the `Analysis` and the
    `ContextReading`, in one hop."""

    text: str


# --- KB updater ----------------------------------------------------------------------------


@dataclass(frozen=True)
class StartConversation(Request[int]):
    """Open a conversation; answered with its id."""

    person: str
    at: datetime


@dataclass(frozen=True)
class Log(Request[int]):
    """Append to the conversation log; answered with the entry id."""

    conversation_id: int
    speaker: str
    text: str
    acts: tuple[str, ...]
    at: datetime


@dataclass(frozen=True)
class LogReply(Event):
    """Append the robot's reply to the log, without waiting (the reply is already said)."""

    conversation_id: int
    text: str
    acts: tuple[str, ...]
    at: datetime


@dataclass(frozen=True)
class Teach(Request[TripleRecord]):
    """Commit one learning step; answered with the `TripleRecord` once it is committed."""

    teaching: Teaching


@dataclass(frozen=True)
class Confirm(Request[TripleRecord]):
    """Record a confirmation of a triple; answered with the `TripleRecord`."""

    triple_id: int
    person: str
    at: datetime
    said: int | None


@dataclass(frozen=True)
class LearnMeaning(Request[Equivalence]):
    """Store that a phrase means a known concept ("Do you mean like being cold?" - "Yes.");
    answered with the `Equivalence` once it is committed."""

    phrase_key: str
    phrase: str
    concept_key: str
    person: str
    at: datetime


@dataclass(frozen=True)
class Retract(Request[TripleRecord]):
    """Retract a triple; answered with the `TripleRecord`."""

    triple_id: int
    at: datetime
    reason: str


@dataclass(frozen=True)
class ListTriples(Request[tuple[TripleRecord, ...]]):
    """All triples; answered with a tuple of `TripleRecord`."""

    include_retracted: bool = False


@dataclass(frozen=True)
class ReadTriple(Request[TripleRecord]):
    """One triple with its credits, read from the knowledge base (for an explanation: the
    planner holds slim records)."""

    triple_id: int


@dataclass(frozen=True)
class CatchUp(Request[int]):
    """Tell listeners of what other processes changed in the knowledge base; answered with
    the number of triples that changed."""


@dataclass(frozen=True)
class Subscribe(Request[None]):
    """Add a listener for `KnowledgeChanged` events; answered with None."""

    listener: Any  # a pykka.ActorRef; refs are safe to share between threads


@dataclass(frozen=True)
class KnowledgeChanged(Event):
    """A triple was added, completed, confirmed or retracted (and is committed)."""

    triple: TripleRecord


# --- planner -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Reason(Request[Reasoning]):
    """What to suggest to a person; answered with a `Reasoning`."""

    person: str
    said: tuple[tuple[str, bool], ...]
    activities: tuple[str, ...]
    rejected: tuple[str, ...]
    at: datetime


@dataclass(frozen=True)
class Observe(Request[None]):
    """A person said what the situation is today ("It is raining"); answered with None."""

    context: str
    value: str
    at: datetime


@dataclass(frozen=True)
class Perceive(Event):
    """The sensors (or `/world`) report a context's value; None clears it."""

    context: str
    value: str | None


@dataclass(frozen=True)
class KnownProblem(Request[Concept | None]):
    """The first of some concept keys that is a taught problem, not unsafe (a phrase's close
    keys, nlp/meaning.py); answered with its `Concept`, or None."""

    keys: tuple[str, ...]


@dataclass(frozen=True)
class About(Request[tuple[TripleRecord, ...]]):
    """Triples that mention a concept key; answered with a tuple of `TripleRecord`."""

    key: str


@dataclass(frozen=True)
class Everything(Request[tuple[TripleRecord, ...]]):
    """All active triples the planner reasons with; answered with a tuple."""


@dataclass(frozen=True)
class KnownIds(Request[frozenset[int]]):
    """The ids of the active triples the planner reasons with (no records made: a count, or
    what to read in full later); answered with a frozenset."""


@dataclass(frozen=True)
class Program(Request[str]):
    """The ASP program text solved for a situation (or for all knowledge); answered with str."""

    situation: Situation | None = None


@dataclass(frozen=True)
class TripleOf(Request[TripleRecord | None]):
    """One active triple the planner reasons with; answered with it, or None."""

    triple_id: int


@dataclass(frozen=True)
class WorldNow(Request[tuple[tuple[str, str], ...]]):
    """What holds now; answered with (context, value) pairs."""

    at: datetime


# --- dialogue ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Hear(Request[Reply]):
    """The person said something; answered with the robot's `Reply`."""

    text: str
    at: datetime


@dataclass(frozen=True)
class ExplainLast(Request[Reply]):
    """Explain the last suggestion (the console's /why); answered with a `Reply`."""


@dataclass(frozen=True)
class Adopt(Request[bool]):
    """The body suggested this triple to the person; the dialogue takes it as its own."""

    triple_id: int
    at: datetime


# --- embodiment ---
# Messages of the embodiment actor (actors/embodiment.py), which owns the MuJoCo simulation.
# The body asks the mind's planner and dialogue (downward); the console asks the body; the body
# tells its listeners (upward). Nothing here is ever asked of the console or of a listener.


@dataclass(frozen=True)
class SimAdvance(Event):
    """The embodiment actor's message to itself: simulate the next slice of time."""


@dataclass(frozen=True)
class BodyHears(Event):
    """Someone in the simulated mall says something; the body handles it as it handles a
    scripted line (the learning dialogue answers, the body says the reply)."""

    speaker: str
    text: str


@dataclass(frozen=True)
class WhatAreYouDoing(Request[str]):
    """Ask the body to narrate its current plan; answered with a str."""


@dataclass(frozen=True)
class BodyTimeline(Request[tuple[TimelineEntry, ...]]):
    """Ask for the run's timeline so far; answered with a tuple of sim.events.TimelineEntry."""


@dataclass(frozen=True)
class FacedPerson(Request[str | None]):
    """Who the robot faces now, near enough to talk; answered with a name or None."""


@dataclass(frozen=True)
class ConsoleHeard(Request[Any]):
    """The console user said ``text`` as ``speaker``: the body logs it as heard and answers
    what only it can ("What are you doing?", the way to a shop it named); answered with that
    answer, or None when the learning dialogue is to answer."""

    speaker: str
    text: str


@dataclass(frozen=True)
class BodySays(Request[None]):
    """The body says the dialogue's reply to ``person`` (and, when it suggests something a
    shop sells, where to buy ``item``); answered with None once it is in the timeline.
    ``suggests``: the reply offers a solution (the person's one suggestion for the day)."""

    person: str
    text: str
    item: str | None = None
    suggests: bool = False


@dataclass(frozen=True)
class KnowledgeMayHaveChanged(Event):
    """The console taught, confirmed or changed the world: suggestions are reasoned afresh."""


@dataclass(frozen=True)
class BodyEvent(Event):
    """To listeners: one timeline entry (perceived, planned, started, said, failed, ...)."""

    time: float
    kind: str
    text: str
    person: str | None = None


@dataclass(frozen=True)
class SkillProgress(Event):
    """To listeners: a skill is running, succeeded or failed (with the reason, e.g.
    ``blocked(corridor_a,junction)``)."""

    time: float
    action: str
    status: str  # "running" | "succeeded" | "failed"
    reason: str | None = None


@dataclass(frozen=True)
class ScenarioFinished(Event):
    """To listeners: the scenario's time is up; ``passed`` tells whether its checks held."""

    passed: bool
    report: str


# --- console frontend ----------------------------------------------------------------------


@dataclass(frozen=True)
class Line(Request["Output"]):
    """One line typed at the console; answered with the lines to print."""

    text: str


@dataclass(frozen=True)
class Output:
    """What the console prints for one input line."""

    lines: tuple[str, ...]
    done: bool = False
    reply: Reply | None = None
