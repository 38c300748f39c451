"""The planner actor: learned rules and the world, solved with clingo."""

from __future__ import annotations

from concurrent.futures import Future

from apprentice.actors.messages import (
    About,
    Everything,
    KnowledgeChanged,
    KnownIds,
    KnownProblem,
    Observe,
    Perceive,
    Program,
    Reason,
    TripleOf,
    WorldNow,
)
from apprentice.actors.shell import Shell
from apprentice.knowledge.records import RuleTable, TripleRecord
from apprentice.nlp.lexicon import context_lexicon
from apprentice.rules.planner import Planner, warm_up
from apprentice.rules.reasoner import RuleBook


class PlannerActor(Shell):
    """Answers what to suggest; listens for knowledge and world changes.

    It may start with its index still being built (`Mind.start` builds it beside the first
    turns, so start-up does not grow with the knowledge): the first message that needs the
    planner waits for it, in this actor's thread, and every later one finds it.
    """

    name = "planner"

    def __init__(self, triples: tuple[TripleRecord, ...] | RuleTable | Future[RuleBook]) -> None:
        super().__init__()
        self._indexing = triples if isinstance(triples, Future) else None
        self._planner = None if isinstance(triples, Future) else Planner(
            triples, context_lexicon().exposure)
        self.handlers = {
            Reason: lambda m: self.planner.reason(self.planner.situation(
                m.person, m.said, m.activities, m.rejected, m.at)),
            Observe: lambda m: self.planner.world.tell(m.context, m.value, m.at.date()),
            Perceive: lambda m: self.planner.world.perceive(m.context, m.value),
            About: lambda m: tuple(self.planner.book.about(m.key)),
            KnownProblem: lambda m: self.planner.book.known_problem(m.keys),
            Everything: lambda m: tuple(sorted(self.planner.book.triples.values(),
                                               key=lambda t: t.id)),
            KnownIds: lambda m: frozenset(self.planner.book.triples),
            Program: lambda m: self.planner.program(m.situation),
            WorldNow: lambda m: self.planner.world.facts(m.at.date()),
            TripleOf: lambda m: self.planner.book.triples.get(m.triple_id),
            KnowledgeChanged: lambda m: self.planner.learned(m.triple),
        }

    @property
    def planner(self) -> Planner:
        """The planner, once its index is built (waited for the first time)."""
        if self._planner is None:
            assert self._indexing is not None
            self._planner = Planner(self._indexing.result(), context_lexicon().exposure)
        return self._planner

    def on_start(self) -> None:
        """Warm up clingo, so the first suggestion is as fast as the rest."""
        warm_up()
