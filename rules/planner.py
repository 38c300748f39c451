"""The planner's plain core: learned rules, the world, and queries about one person."""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime

from apprentice.knowledge.records import Concept, Credit, RuleTable, TripleRecord
from apprentice.rules.reasoner import Reasoner, Reasoning, RuleBook
from apprentice.rules.schema import Exposure, Situation
from apprentice.rules.world import World


class Planner:
    """Chooses suggestions from learned knowledge and the situation of the day."""

    def __init__(self, triples: Iterable[TripleRecord] | RuleTable | RuleBook,
                 exposure: Exposure) -> None:
        self.book = triples if isinstance(triples, RuleBook) else RuleBook(triples)
        self.world = World()
        self.reasoner = Reasoner(self.book, exposure)

    def learned(self, triple: TripleRecord) -> None:
        """Knowledge changed: a triple was added, completed, confirmed or retracted."""
        self.book.update(triple)

    def situation(self, person: str, said: Iterable[tuple[str, bool]],
                  activities: Iterable[str], rejected: Iterable[str],
                  at: datetime) -> Situation:
        """The instance for one person now."""
        return Situation(person=person, said=tuple(said), world=self.world.facts(at.date()),
                         activities=tuple(activities), rejected=tuple(rejected))

    def reason(self, situation: Situation, explain: bool = False) -> Reasoning:
        """What to suggest in a situation (and, with `explain`, the chain that led there)."""
        return self.reasoner.reason(situation, explain)

    def program(self, situation: Situation | None = None) -> str:
        """The program text that is solved for a situation (or all knowledge)."""
        return self.reasoner.program(situation)


def warm_up() -> None:
    """Solve one tiny program: the first solve of a process pays clingo's set-up."""
    warm = Reasoner(RuleBook([_warm_triple()]), Exposure())
    warm.reason(Situation("warm-up", said=(("warm", True),)))


def _warm_triple() -> TripleRecord:
    at = datetime(2000, 1, 1)
    return TripleRecord(0, Concept("warm", "warm"), Concept("up", "up"), Concept("go", "go"),
                        (), at, (Credit("warm-up", "solution", at),))
