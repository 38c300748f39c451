"""`Memory` for the learning dialogue: the knowledge base for teaching, the planner for reasoning.

`LocalMemory` calls both directly (tests, the suite runner's single-threaded checks); the
dialogue actor uses `ActorMemory`, which asks the KB-updater and planner actors.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from datetime import datetime
from typing import Any

import pykka

from apprentice.actors.messages import (
    About,
    Confirm,
    Everything,
    KnownProblem,
    LearnMeaning,
    Observe,
    ReadTriple,
    Reason,
    Retract,
    Teach,
)
from apprentice.actors.shell import request
from apprentice.knowledge.records import Concept, Teaching, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.lexicon import context_lexicon
from apprentice.nlp.meaning import Meanings
from apprentice.rules.planner import Planner
from apprentice.rules.reasoner import Reasoning


class LocalMemory:
    """A Memory over a knowledge base and a planner in this thread."""

    def __init__(self, kb: KnowledgeBase, planner: Planner | None = None) -> None:
        self.kb = kb
        self.planner = planner or Planner(kb.rule_table(), context_lexicon().exposure)

    def teach(self, teaching: Teaching) -> TripleRecord:
        """Commit a teaching, then let the planner know."""
        triple = self.kb.teach(teaching)
        self.planner.learned(triple)
        return triple

    def retract(self, triple_id: int, at: datetime, reason: str) -> TripleRecord:
        """Retract a triple, then let the planner know."""
        triple = self.kb.retract(triple_id, at, reason)
        self.planner.learned(triple)
        return triple

    def confirm(self, triple_id: int, person: str, at: datetime,
                said: int | None) -> TripleRecord:
        """Record a confirmation, then let the planner know."""
        triple = self.kb.confirm(triple_id, person, at, said)
        self.planner.learned(triple)
        return triple

    def reason(self, person: str, said: Iterable[tuple[str, bool]], activities: Iterable[str],
               rejected: Iterable[str], at: datetime) -> Reasoning:
        """Ask the planner what to suggest."""
        return self.planner.reason(self.planner.situation(person, said, activities, rejected, at))

    def observe(self, context: str, value: str, at: datetime) -> None:
        """Someone said what the situation is today."""
        self.planner.world.tell(context, value, at.date())

    def about(self, key: str) -> list[TripleRecord]:
        """Triples mentioning a concept."""
        return self.planner.book.about(key)

    def known_problem(self, keys: Sequence[str]) -> Concept | None:
        """The first of the keys that is a taught problem, if any."""
        return self.planner.book.known_problem(keys)

    def everything(self) -> list[TripleRecord]:
        """All active triples."""
        return sorted(self.planner.book.triples.values(), key=lambda t: t.id)

    def credited(self, triple: TripleRecord) -> TripleRecord:
        """The triple with its credits (the planner's records may be slim)."""
        return self.kb.triple(triple.id) if triple.slim else triple

    def meaning(self, phrase_key: str) -> Concept | None:
        """The known concept a phrase was learned to mean, if any."""
        found = self.kb.meaning(phrase_key)
        return found.concept if found is not None else None

    def learn_meaning(self, phrase_key: str, phrase: str, concept_key: str, person: str,
                      at: datetime) -> None:
        """Commit that a phrase means a known concept."""
        self.kb.learn_meaning(phrase_key, phrase, concept_key, person, at)


class ActorMemory:
    """A Memory that asks the KB-updater and planner actors (both below the dialogue), and
    looks learned phrases up in `meanings`, which the KB actors keep fresh (no hop, no read)."""

    def __init__(self, kb: pykka.ActorRef[Any], planner: pykka.ActorRef[Any],
                 meanings: Meanings) -> None:
        self.kb = kb
        self.planner = planner
        self.meanings = meanings

    def teach(self, teaching: Teaching) -> TripleRecord:
        """Commit a teaching; returns once it is committed."""
        return request(self.kb, Teach(teaching))

    def retract(self, triple_id: int, at: datetime, reason: str) -> TripleRecord:
        """Retract a triple; returns once it is committed."""
        return request(self.kb, Retract(triple_id, at, reason))

    def confirm(self, triple_id: int, person: str, at: datetime,
                said: int | None) -> TripleRecord:
        """Record a confirmation."""
        return request(self.kb, Confirm(triple_id, person, at, said))

    def reason(self, person: str, said: Iterable[tuple[str, bool]], activities: Iterable[str],
               rejected: Iterable[str], at: datetime) -> Reasoning:
        """Ask the planner what to suggest."""
        message = Reason(person, tuple(said), tuple(activities), tuple(rejected), at)
        return request(self.planner, message)

    def observe(self, context: str, value: str, at: datetime) -> None:
        """Tell the planner what the situation is today."""
        request(self.planner, Observe(context, value, at))

    def about(self, key: str) -> list[TripleRecord]:
        """Triples mentioning a concept."""
        return list(request(self.planner, About(key)))

    def known_problem(self, keys: Sequence[str]) -> Concept | None:
        """The first of the keys that is a taught problem, if any: one hop for them all."""
        return request(self.planner, KnownProblem(tuple(keys)))

    def everything(self) -> list[TripleRecord]:
        """All active triples."""
        return list(request(self.planner, Everything()))

    def credited(self, triple: TripleRecord) -> TripleRecord:
        """The triple with its credits (the planner's records may be slim)."""
        return request(self.kb, ReadTriple(triple.id)) if triple.slim else triple

    def meaning(self, phrase_key: str) -> Concept | None:
        """The known concept a phrase was learned to mean, if any."""
        return self.meanings.get(phrase_key)

    def learn_meaning(self, phrase_key: str, phrase: str, concept_key: str, person: str,
                      at: datetime) -> None:
        """Commit that a phrase means a known concept; returns once it is committed."""
        request(self.kb, LearnMeaning(phrase_key, phrase, concept_key, person, at))
