"""The reasoner: which learned solution to suggest to whom, solved by clingo.

It keeps the compiled knowledge in memory (`RuleBook`), indexed by concept, and for each query
grounds only the triples that can matter: those reachable from what the person said and what the
situation shows. A program of a few relevant triples solves in well under a millisecond, whatever
the size of the knowledge base.
"""

from __future__ import annotations

import logging
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass

import clingo
from clingo import Symbol

from apprentice.knowledge.errors import RuleError
from apprentice.knowledge.records import Concept, TripleRecord
from apprentice.rules.compiler import ENCODING, program_text
from apprentice.rules.schema import (
    Exposure,
    Situation,
    arguments,
    exposure_facts,
    situation_facts,
    triple_facts,
)

log = logging.getLogger(__name__)
MAX_DEPTH = 6  # how far chains of causes are followed when choosing relevant triples


@dataclass(frozen=True)
class Suggestion:
    """A solution the robot would suggest, and the triple it comes from."""

    person: str
    triple: TripleRecord
    cause: Concept
    solution: Concept
    depth: int


@dataclass(frozen=True)
class Reasoning:
    """The answer to one query."""

    suggestion: Suggestion | None
    candidates: tuple[Suggestion, ...] = ()
    unsolved: tuple[TripleRecord, ...] = ()  # known problems the person stated, no solution


class RuleBook:
    """The active triples, indexed by the concepts that reach them."""

    def __init__(self, triples: Iterable[TripleRecord] = ()) -> None:
        self.triples: dict[int, TripleRecord] = {}
        self._by_problem: dict[str, set[int]] = defaultdict(set)
        self._by_cause: dict[str, set[int]] = defaultdict(set)
        for triple in triples:
            self.update(triple)

    def update(self, triple: TripleRecord) -> None:
        """Add, change or (when retracted) remove a triple."""
        self.remove(triple.id)
        if triple.active:
            self.triples[triple.id] = triple
            self._by_problem[triple.problem.key].add(triple.id)
            self._by_cause[triple.cause.key].add(triple.id)

    def remove(self, triple_id: int) -> None:
        """Forget a triple."""
        old = self.triples.pop(triple_id, None)
        if old is not None:
            self._by_problem[old.problem.key].discard(triple_id)
            self._by_cause[old.cause.key].discard(triple_id)

    def knows_problem(self, key: str) -> bool:
        """True when some triple has this problem."""
        return bool(self._by_problem.get(key))

    def about(self, key: str) -> list[TripleRecord]:
        """Triples in which a concept is the problem, the cause or the solution."""
        found = self._by_problem.get(key, set()) | self._by_cause.get(key, set())
        found |= {t.id for t in self.triples.values() if t.solution and t.solution.key == key}
        return [self.triples[i] for i in sorted(found)]

    def relevant(self, keys: Iterable[str]) -> list[TripleRecord]:
        """The triples reachable from some concepts by following problem -> cause chains."""
        frontier, seen_keys, found = set(keys), set[str](), set[int]()
        for _ in range(MAX_DEPTH):
            frontier -= seen_keys
            if not frontier:
                break
            seen_keys |= frontier
            nxt: set[str] = set()
            for key in frontier:
                for tid in self._by_problem.get(key, ()):
                    found.add(tid)
                    nxt.add(self.triples[tid].cause.key)
                found |= self._by_cause.get(key, set())
            frontier = nxt
        for key in seen_keys:  # solutions of every cause reached
            found |= self._by_cause.get(key, set())
        return [self.triples[i] for i in sorted(found)]


class Reasoner:
    """Answers "what should this person do?" with clingo over the relevant triples."""

    def __init__(self, book: RuleBook, exposure: Exposure) -> None:
        self.book = book
        self.static = exposure_facts(exposure)
        self._encoding = ENCODING.read_text(encoding="utf-8")

    def relevant(self, situation: Situation) -> list[TripleRecord]:
        """The triples a query grounds."""
        keys = [k for k, positive in situation.said if positive]
        keys += [k for _, k in situation.world]
        return self.book.relevant(keys)

    def program(self, situation: Situation | None = None) -> str:
        """The program text: for a situation exactly what is solved, else all knowledge."""
        triples = (self.relevant(situation) if situation is not None
                   else list(self.book.triples.values()))
        return program_text(triples, self.static, situation)

    def reason(self, situation: Situation) -> Reasoning:
        """Solve one query."""
        triples = self.relevant(situation)
        if not triples:
            return Reasoning(suggestion=None)
        atoms = self._solve(triples, situation)
        by_id = {t.id: t for t in triples}
        candidates = []
        for name, args in atoms:
            if name == "candidate":
                _person, tid, _cause, _sol, depth, _n = args
                triple = by_id[int(tid)]
                assert triple.solution is not None
                candidates.append(Suggestion(situation.person, triple, triple.cause,
                                             triple.solution, int(depth)))
        chosen = {int(args[1]) for name, args in atoms if name == "suggest"}
        best = next((c for c in candidates if c.triple.id in chosen), None)
        unsolved = tuple(by_id[tid] for tid in sorted(
            {t.id for name, args in atoms if name == "unsolved" for t in triples
             if t.problem.key == args[1] and t.cause.key == args[2]}))
        ranked = tuple(sorted(candidates, key=lambda c: (c.depth, -c.triple.support,
                                                          c.triple.id)))
        return Reasoning(suggestion=best, candidates=ranked, unsolved=unsolved)

    def _solve(self, triples: list[TripleRecord],
               situation: Situation) -> list[tuple[str, tuple[str | int, ...]]]:
        facts: list[Symbol] = [*self.static, *situation_facts(situation)]
        for triple in triples:
            facts.extend(triple_facts(triple))
        try:
            control = clingo.Control(["--warn=none"], logger=_clingo_log)
            control.add("base", [], self._encoding)
            with control.backend() as backend:
                for fact in facts:
                    backend.add_rule([backend.add_atom(fact)])
            control.ground([("base", [])])
            shown: list[tuple[str, tuple[str | int, ...]]] = []

            def on_model(model: clingo.Model) -> None:
                # A Model is valid only inside this callback: copy the symbols out.
                shown.extend((s.name, tuple(arguments(s))) for s in model.symbols(shown=True))

            result = control.solve(on_model=on_model)
        except RuntimeError as exc:
            raise RuleError(f"the reasoner failed: {exc}") from exc
        if not result.satisfiable:
            raise RuleError("the knowledge program has no answer set")
        return shown


def _clingo_log(code: clingo.MessageCode, message: str) -> None:
    log.warning("clingo %s: %s", code.name, message.strip())
