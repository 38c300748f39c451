"""What the body says to people: proactive suggestions from the learned knowledge, and replies.

The robot's knowledge is the knowledge base, compiled into ASP rules and solved by the mind's
planner core (:class:`rules.planner.Planner`). :class:`LearnedSuggestions` asks it, for one person
in view, "what should this person do, given what they are doing and what holds now?", and words
the answer with the dialogue's own ``suggest`` prompt, so the body says exactly what the console
would ("In order to avoid getting wet, you should take an umbrella."). The item the solution
needs ("umbrella") is found among the shops' items, so the body can add where to buy it.

Where the reasoning runs is a ``ReasonFn``: :func:`planner_reasoner` solves in this thread (unit
tests), :class:`actors.body_link.MindLink` asks the running mind's planner actor (scenario runs and
the console), so proactive suggestions and learning share one knowledge base.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from datetime import date, datetime, timedelta
from typing import Protocol, runtime_checkable

from lemminflect import getLemma

from apprentice.knowledge.records import Concept
from apprentice.nlp.concepts import base, gerund
from apprentice.nlp.script import script
from apprentice.rules.mall.mallmap import MallMap
from apprentice.rules.planner import Planner
from apprentice.rules.reasoner import Reasoning

__all__ = [
    "ProactiveSuggestion",
    "SpokenReply",
    "SuggestionSource",
    "ConversationSource",
    "ReasonFn",
    "LearnedSuggestions",
    "planner_reasoner",
    "suggestion_text",
    "item_for",
    "SimClock",
]

# (person, activities, world as (context, value) pairs, when) -> what the planner would suggest
ReasonFn = Callable[[str, tuple[str, ...], tuple[tuple[str, str], ...], datetime], Reasoning]


@dataclass(frozen=True)
class ProactiveSuggestion:
    """A solution the robot could offer a person without being asked.

    Attributes:
        person: Who it is for.
        text: The words to say ("In order to avoid getting wet, you should take an umbrella.").
        solution: The solution's phrase ("take an umbrella").
        item: The thing one needs for it ("umbrella"), if a shop sells it.
        triple_id: The learned triple it comes from.
    """

    person: str
    text: str
    solution: str
    item: str | None = None
    triple_id: int | None = None


@dataclass(frozen=True)
class SpokenReply:
    """The learning dialogue's reply to something a person said, for the body to say.

    Attributes:
        person: Who said it (and gets the reply).
        text: The reply.
        acts: The dialogue acts it performs (``suggest``, ``ask_why``...).
        solution: The solution's phrase when the reply suggests one.
        item: The thing that solution needs, if a shop sells it.
    """

    person: str
    text: str
    acts: tuple[str, ...] = ()
    solution: str | None = None
    item: str | None = None


@runtime_checkable
class SuggestionSource(Protocol):
    """Anything that can say which solutions would help a person in the current situation."""

    def suggestions_for(self, person: str, world: Mapping[str, str], activities: Sequence[str],
                        now: float) -> Sequence[ProactiveSuggestion]:
        """Return suggestions for ``person``, best first.

        Args:
            person: The person's name.
            world: What holds in the mall, e.g. ``{"weather": "rain"}``.
            activities: What the person is doing, e.g. ``["going_out"]``.
            now: Simulated seconds since the scenario started.
        """
        ...


@runtime_checkable
class ConversationSource(Protocol):
    """Anything that answers what a person says (the learning dialogue)."""

    def answer(self, person: str, text: str, now: float) -> SpokenReply | None:
        """Return the reply to ``text`` said by ``person`` (None or silent: say nothing)."""
        ...

    def adopt(self, person: str, triple_id: int, now: float) -> None:
        """The body suggested a learned triple to ``person``: their thanks now confirm it."""
        ...


def suggestion_text(cause: Concept, solution: Concept) -> str:
    """Word a suggestion with the dialogue's own prompt, as the console says it."""
    text, _act = script().prompt("suggest", cause=gerund(cause), solution=base(solution),
                                 you="you")
    return text[:1].upper() + text[1:]


def _noun(word: str) -> str:
    lemmas = getLemma(word, upos="NOUN")
    return lemmas[0] if lemmas else word


def item_for(solution: Concept, mall: MallMap) -> str | None:
    """Return the shop item a solution needs: "take an umbrella" -> "umbrella", else None.

    The solution's key holds its content lemmas; an item matches when one of them is the item's
    singular ("boots" is sold, "wear boots" has the lemma "boot").
    """
    words = set(solution.key.split()) | {w.lower() for w in solution.phrase.split()}
    for items in (shop.sells for shop in mall.shops.values()):
        for item in items:
            if item in words or _noun(item) in words:
                return item
    return None


class LearnedSuggestions:
    """Proactive suggestions from the learned rules (a :class:`SuggestionSource`).

    The answer depends only on what a person does and what holds, not on who they are, so one
    reasoning is kept per (activities, world, day) until :meth:`invalidate` says the knowledge
    changed: ten people in view cost one solve, not ten per tick.

    Args:
        reason: Where the planner's reasoning runs (:func:`planner_reasoner`, or a mind link).
        mall: The map: which shop sells the item a solution needs.
        clock: Simulated seconds to the date and time the mind reasons at.
    """

    def __init__(self, reason: ReasonFn, mall: MallMap, clock: Callable[[float], datetime]) -> None:
        self.reason, self.mall, self.clock = reason, mall, clock
        self._known: dict[tuple[tuple[str, ...], tuple[tuple[str, str], ...], date],
                          Reasoning] = {}
        self.solves = 0

    def invalidate(self) -> None:
        """The knowledge (or the mind's world) may have changed: reason afresh next time."""
        self._known.clear()

    def suggestions_for(self, person: str, world: Mapping[str, str], activities: Sequence[str],
                        now: float) -> Sequence[ProactiveSuggestion]:
        """Return the learned solution for this person now, if the rules suggest one."""
        at = self.clock(now)
        key = (tuple(sorted(activities)), tuple(sorted(world.items())), at.date())
        reasoning = self._known.get(key)
        if reasoning is None:
            reasoning = self._known[key] = self.reason(person, key[0], key[1], at)
            self.solves += 1
        found = reasoning.suggestion
        if found is None:
            return ()
        return (ProactiveSuggestion(person, suggestion_text(found.cause, found.solution),
                                    found.solution.phrase, item_for(found.solution, self.mall),
                                    found.triple.id),)


def planner_reasoner(planner: Planner) -> ReasonFn:
    """Reason with a plain :class:`Planner` in this thread (tests, benchmarks).

    The world values are what the planner's sensors perceive (``Planner.world.perceive``).
    """

    def reason(person: str, activities: tuple[str, ...], world: tuple[tuple[str, str], ...],
               at: datetime) -> Reasoning:
        for context, value in world:
            planner.world.perceive(context, value)
        return planner.reason(planner.situation(person, (), activities, (), at))

    return reason


@dataclass(frozen=True)
class SimClock:
    """Simulated seconds as the date and time the mind hears and reasons at.

    Day 1 of every scenario is the same date, so "on another day" in a scenario file is a
    different date for the knowledge base as well (told facts hold for their day only).
    """

    day: int = 1
    opens: datetime = datetime(2025, 3, 3, 10, 0)

    def __call__(self, now: float) -> datetime:
        return self.opens + timedelta(days=self.day - 1, seconds=now)

    @property
    def before(self) -> datetime:
        """When pre-taught knowledge was taught: the evening before day 1."""
        return self.opens - timedelta(hours=14)
