"""The planner actor: learned rules and the world, solved with clingo."""

from __future__ import annotations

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
from apprentice.rules.planner import Planner
from apprentice.rules.reasoner import RuleBook


class PlannerActor(Shell):
    """Answers what to suggest; listens for knowledge and world changes."""

    name = "planner"

    def __init__(self, triples: tuple[TripleRecord, ...] | RuleTable | RuleBook) -> None:
        super().__init__()
        self.planner = p = Planner(triples, context_lexicon().exposure)
        self.handlers = {
            Reason: lambda m: p.reason(p.situation(m.person, m.said, m.activities,
                                                   m.rejected, m.at)),
            Observe: lambda m: p.world.tell(m.context, m.value, m.at.date()),
            Perceive: lambda m: p.world.perceive(m.context, m.value),
            About: lambda m: tuple(p.book.about(m.key)),
            KnownProblem: lambda m: p.book.known_problem(m.keys),
            Everything: lambda m: tuple(sorted(p.book.triples.values(), key=lambda t: t.id)),
            KnownIds: lambda m: frozenset(p.book.triples),
            Program: lambda m: p.program(m.situation),
            WorldNow: lambda m: p.world.facts(m.at.date()),
            TripleOf: lambda m: p.book.triples.get(m.triple_id),
            KnowledgeChanged: lambda m: p.learned(m.triple),
        }

    def on_start(self) -> None:
        """Warm up clingo, so the first suggestion is as fast as the rest."""
        self.planner.warm_up()
