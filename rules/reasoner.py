"""The reasoner: which learned solution to suggest to whom, solved by clingo.

It keeps the compiled knowledge in memory (`RuleBook`), indexed by concept, and for each query
grounds only the triples that can matter: those reachable from what the person said and what the
situation shows. A program of a few relevant triples solves in well under a millisecond, whatever
the size of the knowledge base.

What the answer means is decided in ASP only (rules/knowledge.lp): the risks, the chain of
causes, the ranking of suggestions, and the chain an explanation shows. Python reads the shown
atoms back (rules/schema.py) and never follows a chain or ranks on its own.
"""

from __future__ import annotations

import functools
import logging
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import clingo
import clingo.ast
from clingo import Symbol

from apprentice.knowledge.errors import RuleError
from apprentice.knowledge.records import Concept, TripleRecord
from apprentice.rules.compiler import program_text
from apprentice.rules.schema import (
    ENCODING,
    MAX_DEPTH,
    Exposure,
    Situation,
    exposure_facts,
    link_facts,
    read_answer,
    situation_facts,
    triple_facts,
)

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Suggestion:
    """A solution the robot would suggest, and the triple it comes from."""

    person: str
    triple: TripleRecord
    cause: Concept
    solution: Concept
    depth: int


@dataclass(frozen=True)
class ChainLink:
    """One triple of the chain the reasoning followed, as an explanation shows it.

    Attributes:
        triple: the triple.
        depth: the depth of the risk it took part in (0: a cause the person stated).
        under: the id of the triple it is shown under (None at the top of the chain).
        link: True when it is a link of the chain of causes (its problem was at risk, or
            faced); False when it is there for its cause (a risk its solution answers, a
            cause the person stated).
    """

    triple: TripleRecord
    depth: int
    under: int | None
    link: bool


@dataclass(frozen=True)
class Reasoning:
    """The answer to one query."""

    suggestion: Suggestion | None
    unsolved: tuple[TripleRecord, ...] = ()  # known problems the person stated, no solution
    # every triple the reasoning used, depth first (asked for with `explain`)
    chain: tuple[ChainLink, ...] = ()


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

    def about(self, key: str) -> list[TripleRecord]:
        """Triples in which a concept is the problem, the cause or the solution."""
        found = self._by_problem.get(key, set()) | self._by_cause.get(key, set())
        found |= {t.id for t in self.triples.values() if t.solution and t.solution.key == key}
        return [self.triples[i] for i in sorted(found)]

    def relevant(self, keys: Iterable[str]) -> list[TripleRecord]:
        """Retrieval: every triple a query about some concepts may ground.

        These are the triples whose problem or cause is a concept within `MAX_DEPTH` problem ->
        cause steps of the given ones (the encoding's own bound), a superset of what the
        encoding uses; which of them matter, and how, is for the encoding to say.
        """
        reached, frontier = set(keys), set(keys)
        for _ in range(MAX_DEPTH):
            frontier = {self.triples[tid].cause.key for key in frontier
                        for tid in self._by_problem.get(key, ())} - reached
            if not frontier:
                break
            reached |= frontier
        found: set[int] = set()
        for key in reached:
            found |= self._by_problem.get(key, set()) | self._by_cause.get(key, set())
        return [self.triples[i] for i in sorted(found)]


class Reasoner:
    """Answers "what should this person do?" with clingo over the relevant triples."""

    def __init__(self, book: RuleBook, exposure: Exposure) -> None:
        self.book = book
        self.static = exposure_facts(exposure)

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

    def reason(self, situation: Situation, explain: bool = False) -> Reasoning:
        """Solve one query: the suggestion and unsolved problems, as ASP decides, and with
        `explain` the chain it followed (the encoding's `explain` part, grounded only then)."""
        triples = self.relevant(situation)
        if not triples:
            return Reasoning(suggestion=None)
        facts: list[Symbol] = [*self.static, *situation_facts(situation)]
        for triple in triples:
            facts.extend(triple_facts(triple))
        answer = read_answer(solve(facts, explain))
        by_id = {t.id: t for t in triples}
        suggestion = None
        for _person, tid, depth in answer.suggested:
            triple = by_id[tid]
            assert triple.solution is not None
            suggestion = Suggestion(situation.person, triple, triple.cause, triple.solution, depth)
        unsolved = tuple(by_id[tid] for _person, tid in answer.unsolved)
        chain = tuple(ChainLink(by_id[a.triple], a.depth, a.under, a.how == "link")
                      for a in answer.chain)
        return Reasoning(suggestion=suggestion, unsolved=unsolved, chain=chain)


def follow_chains(links: Iterable[tuple[int, str, str]],
                  origins: Sequence[str]) -> dict[str, list[tuple[int, int, int | None]]]:
    """The chain of causes the reasoner follows from each of some concepts, as if stated.

    Args:
        links: bare (triple id, problem key, cause key) links, e.g. the edges of a graph.
        origins: concept keys; each is stated by a person of its own.

    Returns:
        Per origin, the links of its chain: (triple id, depth, the id of the triple it
        continues or None), depth first.
    """
    facts = link_facts(links)
    for origin in dict.fromkeys(origins):
        facts.extend(situation_facts(Situation(origin, said=((origin, True),))))
    found: dict[str, list[tuple[int, int, int | None]]] = {o: [] for o in origins}
    for atom in read_answer(solve(facts, explain=True)).chain:
        if atom.how == "link":  # not the triples that say where a stated origin comes from
            found[atom.person].append((atom.triple, atom.depth, atom.under))
    return found


def solve(facts: Iterable[Symbol], explain: bool = False) -> list[Symbol]:
    """Ground and solve the encoding with some facts; the shown atoms of its one answer set.

    Args:
        facts: the instance and the knowledge.
        explain: also ground the encoding's `explain` part (the chain).

    Raises:
        RuleError: clingo failed, or the program has no answer set.
    """
    try:
        control = clingo.Control(["--warn=none"], logger=_clingo_log)
        with clingo.ast.ProgramBuilder(control) as builder:
            for statement in _encoding():
                builder.add(statement)
        with control.backend() as backend:
            for fact in facts:
                backend.add_rule([backend.add_atom(fact)])
        control.ground([("base", []), *([("explain", [])] if explain else [])])
        shown: list[Symbol] = []

        def on_model(model: clingo.Model) -> None:
            # A Model is valid only inside this callback: copy the symbols out.
            shown.extend(model.symbols(shown=True))

        result = control.solve(on_model=on_model)
    except RuntimeError as exc:
        raise RuleError(f"the reasoner failed: {exc}") from exc
    if not result.satisfiable:
        raise RuleError("the knowledge program has no answer set")
    return shown


@functools.cache
def _encoding() -> tuple[clingo.ast.AST, ...]:
    """The encoding, parsed once per process (adding parsed statements is cheaper)."""
    statements: list[clingo.ast.AST] = []
    clingo.ast.parse_files([str(ENCODING)], statements.append)
    return tuple(statements)


def _clingo_log(code: clingo.MessageCode, message: str) -> None:
    log.warning("clingo %s: %s", code.name, message.strip())
