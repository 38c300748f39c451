"""The planner's plain core: learned rules, the world, and queries about one person."""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime

from knowledge.records import TripleRecord
from nlp.lexicon import context_lexicon
from rules.reasoner import Reasoner, Reasoning, RuleBook
from rules.schema import Situation
from rules.world import World


class Planner:
    """Chooses suggestions from learned knowledge and the situation of the day."""

    def __init__(self, triples: Iterable[TripleRecord] = ()) -> None:
        lexicon = context_lexicon()
        self.book = RuleBook(triples)
        self.world = World()
        self.reasoner = Reasoner(self.book, lexicon.exposure, lexicon.ambient)

    def learned(self, triple: TripleRecord) -> None:
        """Knowledge changed: a triple was added, completed, confirmed or retracted."""
        self.book.update(triple)

    def situation(self, person: str, said: Iterable[tuple[str, bool]],
                  activities: Iterable[str], rejected: Iterable[str],
                  at: datetime) -> Situation:
        """The instance for one person now."""
        return Situation(person=person, said=tuple(said), world=self.world.facts(at.date()),
                         activities=tuple(activities), rejected=tuple(rejected))

    def reason(self, situation: Situation) -> Reasoning:
        """What to suggest in a situation."""
        return self.reasoner.reason(situation)

    def program(self, situation: Situation | None = None) -> str:
        """The program text that is solved for a situation (or all knowledge)."""
        return self.reasoner.program(situation)
