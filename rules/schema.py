"""The one contract between Python and the ASP encoding: which facts exist and how they are built.

Every value goes in as a clingo symbol (`String`, `Number`, `Function`); no text from a person is
ever spliced into program text. Printing a symbol escapes it, so the printed program is the same
program the solver runs.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from clingo import Function, Number, String, Symbol

from apprentice.knowledge.records import TripleRecord


@dataclass(frozen=True)
class Situation:
    """The instance for one query: what one person said and does, and what holds now.

    Attributes:
        person: who the robot is talking to.
        said: (concept key, positive) for each concept the person stated.
        world: (context, concept key) pairs that hold now ("weather", "rain").
        activities: what the person is doing ("going_out").
        rejected: solution keys the person just turned down.
    """

    person: str
    said: tuple[tuple[str, bool], ...] = ()
    world: tuple[tuple[str, str], ...] = ()
    activities: tuple[str, ...] = ()
    rejected: tuple[str, ...] = ()


def triple_facts(triple: TripleRecord) -> list[Symbol]:
    """The facts compiled from one active triple."""
    t = Number(triple.id)
    facts = [Function("leads_to", [t, String(triple.problem.key), String(triple.cause.key)]),
             Function("support", [t, Number(max(triple.support, 1))])]
    if triple.solution is not None:
        facts.append(Function("solves", [t, String(triple.cause.key),
                                         String(triple.solution.key)]))
    facts.extend(Function("in_context", [t, String(tag)]) for tag in triple.contexts)
    return facts


def situation_facts(situation: Situation) -> list[Symbol]:
    """The instance facts of one query."""
    person = String(situation.person)
    facts = [Function("present", [person])]
    facts.extend(Function("said", [person, String(key), Function("pos" if positive else "neg")])
                 for key, positive in situation.said)
    facts.extend(Function("situation", [String(context), String(key)])
                 for context, key in situation.world)
    facts.extend(Function("activity", [person, String(a)]) for a in situation.activities)
    facts.extend(Function("rejected", [person, String(s)]) for s in situation.rejected)
    return facts


@dataclass(frozen=True)
class Exposure:
    """Which situations matter to whom (data/contexts.yaml, handed in by the language floor).

    Attributes:
        by_activity: A context and the activity that exposes a person to it
            (``weather`` → ``going_out``).
        ambient: Contexts that matter to everybody present (``noise``).
    """

    by_activity: tuple[tuple[str, str], ...] = ()
    ambient: tuple[str, ...] = ()


def exposure_facts(exposure: Exposure) -> list[Symbol]:
    """Which situations matter to whom, as static facts."""
    facts = [Function("exposure", [String(c), String(a)]) for c, a in sorted(exposure.by_activity)]
    facts.extend(Function("ambient", [String(c)]) for c in sorted(exposure.ambient))
    return facts


def arguments(symbol: Symbol) -> Iterator[str | int]:
    """The Python values of a shown atom's arguments."""
    for arg in symbol.arguments:
        if arg.type.name == "String":
            yield arg.string
        elif arg.type.name == "Number":
            yield arg.number
        else:
            yield arg.name
