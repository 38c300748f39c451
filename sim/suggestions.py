"""Where proactive suggestions come from: the protocols, and the scenarios' stand-in source.

The real source is the learned knowledge (ASP rules compiled from conversations), built
elsewhere; it plugs in through :class:`SuggestionSource` (and :class:`ConversationSource` for
answers to what a person says). :class:`ScenarioKnowledge` is **only the scenario files'
stand-in** until that reasoner is wired in: it matches the scenario's pre-taught
problem/cause/solution entries against the weather, the person's activities and their words.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

__all__ = [
    "ProactiveSuggestion",
    "SuggestionSource",
    "ConversationSource",
    "KnowledgeEntry",
    "ScenarioKnowledge",
]


@dataclass(frozen=True)
class ProactiveSuggestion:
    """A solution the robot could offer a person.

    Attributes:
        person: Who it is for.
        text: The words to say ("In order to avoid getting wet, you should take an umbrella.").
        solution: The solution itself ("take an umbrella").
        item: The thing one needs for it ("umbrella"), if any: a shop selling it is mentioned.
    """

    person: str
    text: str
    solution: str
    item: str | None = None


@runtime_checkable
class SuggestionSource(Protocol):
    """Anything that can say which solutions would help a person in the current situation."""

    def suggestions_for(self, person: str, world: Mapping[str, str],
                        activities: Sequence[str]) -> Sequence[ProactiveSuggestion]:
        """Return suggestions for ``person``.

        Args:
            person: The person's name.
            world: Facts about the situation, e.g. ``{"weather": "rain"}``.
            activities: What the person is doing, e.g. ``["going_out"]``.
        """
        ...


@runtime_checkable
class ConversationSource(Protocol):
    """Anything that answers what a person says with a suggestion (e.g. "I am freezing")."""

    def replies_to(self, person: str, text: str) -> Sequence[ProactiveSuggestion]:
        """Return suggestions that answer ``text`` said by ``person`` (empty: no answer)."""
        ...


@dataclass(frozen=True)
class KnowledgeEntry:
    """One pre-taught piece of knowledge in a scenario file.

    ``cause`` is written as it is said after "to avoid" ("getting wet"); ``context`` may hold
    ``weather``, ``activity`` and ``said`` (a word that, said by a person, raises the problem).
    """

    problem: str
    cause: str
    solution: str
    context: Mapping[str, str] = field(default_factory=dict)
    item: str | None = None

    @classmethod
    def from_yaml(cls, raw: Mapping[str, Any]) -> KnowledgeEntry:
        """Build an entry from a scenario's ``knowledge`` list item."""
        solution = str(raw["solution"])
        item = raw.get("item", solution.split()[-1] if solution.split() else None)
        return cls(str(raw["problem"]), str(raw["cause"]), solution,
                   {str(k): str(v) for k, v in (raw.get("context") or {}).items()}, item)

    def suggestion(self, person: str) -> ProactiveSuggestion:
        """Return this entry as a suggestion for a person."""
        text = f"In order to avoid {self.cause}, you should {self.solution}."
        return ProactiveSuggestion(person, text, self.solution, self.item)


class ScenarioKnowledge:
    """Stand-in for the knowledge reasoner: matches a scenario's pre-taught entries.

    An entry applies proactively when its ``weather`` matches the world and its ``activity`` is
    among the person's activities (an entry with a ``said`` context never applies proactively);
    it answers an utterance that contains its ``said`` word.
    """

    def __init__(self, entries: Sequence[KnowledgeEntry]) -> None:
        self.entries = tuple(entries)

    def suggestions_for(self, person: str, world: Mapping[str, str],
                        activities: Sequence[str]) -> Sequence[ProactiveSuggestion]:
        """Return the entries whose context holds for this person now."""
        out = []
        for entry in self.entries:
            ctx = entry.context
            if "said" in ctx or not ctx:
                continue
            if "weather" in ctx and world.get("weather") != ctx["weather"]:
                continue
            if "activity" in ctx and ctx["activity"] not in activities:
                continue
            out.append(entry.suggestion(person))
        return out

    def replies_to(self, person: str, text: str) -> Sequence[ProactiveSuggestion]:
        """Return the entries whose ``said`` word occurs in ``text``."""
        words = set(re.findall(r"[a-z']+", text.lower()))
        return [e.suggestion(person) for e in self.entries if e.context.get("said") in words]
