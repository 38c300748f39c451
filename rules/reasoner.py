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
import threading
from bisect import bisect_left
from bisect import insort as _insort
from collections import OrderedDict, defaultdict
from collections.abc import Iterable, Iterator, MutableMapping, Sequence
from dataclasses import dataclass, replace
from heapq import nsmallest

import clingo
import clingo.ast
from clingo import Symbol

from apprentice.knowledge.errors import RuleError
from apprentice.knowledge.records import ORIGIN, Concept, RuleRow, RuleTable, TripleRecord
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

SOLVE_SECONDS = 1.0  # the longest a turn waits for the solver; then the turn goes on without it
# Up to this many facts the solve is synchronous: a thread to time it would cost more than it.
SYNC_FACTS = 2_000
# More triples than this are not ground to check a staged answer: the check would cost a turn.
CHECK_LIMIT = 5_000
# Answers kept for programs solved before (a solve is a function of its facts alone); only
# programs solved without a thread are kept, so the memory stays small.
KEPT_ANSWERS = 256
# Every query is about one person: solved under this name, a question asked again by somebody
# else is the same program (the answer is read back without the name).
ASKER = "asker"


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
    """The active triples, indexed by the concepts that reach them.

    Besides the concept indexes, every cause keeps its solved triples in the encoding's order of
    preference (most support first, then the oldest), so that retrieval can hand the solver the
    few triples that can win instead of every triple reachable (see :meth:`contenders`).
    """

    def __init__(self, triples: Iterable[TripleRecord] | RuleTable = ()) -> None:
        self.triples = _Records()
        self._by_problem: dict[str, set[int]] = defaultdict(set)
        self._by_cause: dict[str, set[int]] = defaultdict(set)
        self._links: dict[str, dict[str, list[int]]] = defaultdict(dict)  # problem → cause → ids
        # problem → origin → ids: where a faced problem came from, one link away (no chain)
        self._origins: dict[str, dict[str, list[int]]] = defaultdict(dict)
        self._solved: dict[str, list[tuple[int, int]]] = defaultdict(list)  # (-support, id)
        self._by_solution: dict[str, set[int]] = defaultdict(set)
        # Summaries of each concept's links (`_first`), patched when a cause's best changes
        # and dropped when the concept's own links change.
        self._firsts: dict[str, _Links] = {}
        self._parents: dict[str, set[str]] = defaultdict(set)  # cause → problems linking to it
        if isinstance(triples, RuleTable):
            self._load_table(triples)
        else:
            self._load(triples)

    def _load(self, triples: Iterable[TripleRecord]) -> None:
        """Index many triples at once: appended, then each list sorted once."""
        for triple in triples:
            if not triple.active:
                continue
            if triple.id in self.triples:
                self.update(triple)
                continue
            self.triples[triple.id] = triple
            self._index(triple.id, *_keys(triple), triple.support, triple.origin, insort=False)
        self._sort()

    def _load_table(self, table: RuleTable) -> None:
        """Index the planner's rows (start-up): a row becomes a record only when asked for."""
        self.triples = _Records(table)
        keys = {id_: concept.key for id_, concept in table.concepts.items()}
        unsafe = {id_ for id_, concept in table.concepts.items() if concept.unsafe}
        index = self._index
        for id_, problem, cause, solution, _, support, relation in table.rows:
            index(id_, keys[problem], keys[cause], keys[solution] if solution is not None
                  else None, problem in unsafe or cause in unsafe or solution in unsafe,
                  support, relation == ORIGIN, False)
        self._sort()

    def _sort(self) -> None:
        for links in (*self._links.values(), *self._origins.values()):
            for ids in links.values():
                ids.sort()
        for ranked in self._solved.values():
            ranked.sort()

    def update(self, triple: TripleRecord) -> None:
        """Add, change or (when retracted) remove a triple."""
        self._change(triple.id, triple if triple.active else None)

    def remove(self, triple_id: int) -> None:
        """Forget a triple."""
        self._change(triple_id, None)

    def _change(self, triple_id: int, new: TripleRecord | None) -> None:
        """Replace a triple (None: remove it), keeping the summaries true. A confirmation
        changes one cause's ranking: that patches the summaries of the problems linking to the
        cause instead of dropping them (a popular problem's summary covers thousands of causes)."""
        old = self.triples.pop(triple_id, None)
        causes = {t.cause.key for t in (old, new) if t is not None}
        heads = {cause: self._head(cause) for cause in causes}
        if old is not None:
            self._unindex(old)
        if new is not None:
            self.triples[new.id] = new
            self._index(new.id, *_keys(new), new.support, new.origin, insort=True)
        if _link(old) != _link(new):  # the problems' own links changed: summarise them again
            for triple in (old, new):
                if triple is not None:
                    self._firsts.pop(triple.problem.key, None)
        for cause, head in heads.items():
            if self._head(cause) != head:
                for key in self._parents.get(cause, ()):
                    self._patch(key, cause, head)

    def _index(self, id_: int, problem: str, cause: str, solution: str | None, blocked: bool,
               support: int, origin: bool, insort: bool) -> None:
        """Add an active triple to every index by its concepts' keys (kept sorted with
        `insort`); a `blocked` one (a concept the safety screen flags) only to the lookups."""
        self._by_problem[problem].add(id_)
        self._by_cause[cause].add(id_)
        if solution is not None:
            self._by_solution[solution].add(id_)
        if blocked:
            return  # the encoding blocks it: no link of a chain, no contender, not unsolved
        links = (self._origins if origin else self._links)[problem]
        ids = links.get(cause)
        if ids is None:
            ids = links[cause] = []
            self._parents[cause].add(problem)
        add = _insort if insort else list.append
        add(ids, id_)
        if solution is not None:
            add(self._solved[cause], _rank(support, id_))

    def _unindex(self, old: TripleRecord) -> None:
        """Take a triple out of every index."""
        self._by_problem[old.problem.key].discard(old.id)
        self._by_cause[old.cause.key].discard(old.id)
        if old.solution is not None:
            self._by_solution[old.solution.key].discard(old.id)
        problem, cause = old.problem.key, old.cause.key
        links = (self._origins if old.origin else self._links)[problem]
        ids = links.get(cause, [])
        if old.id in ids:
            ids.remove(old.id)
        if not ids:
            links.pop(cause, None)
            if cause not in self._links.get(problem, {}) and \
                    cause not in self._origins.get(problem, {}):
                self._parents[cause].discard(problem)
        if old.solution is not None:
            ranked = self._solved[cause]
            index = bisect_left(ranked, _rank(old.support, old.id))
            if index < len(ranked) and ranked[index][1] == old.id:
                del ranked[index]

    def _head(self, cause: str) -> tuple[int, int] | None:
        """The cause's most preferred solved triple (rank, id), if it has one."""
        ranked = self._solved.get(cause)
        return ranked[0] if ranked else None

    def _patch(self, key: str, cause: str, old: tuple[int, int] | None) -> None:
        """A cause of ``key`` has a new best (it was ``old``): move it in ``key``'s summary."""
        summary = self._firsts.get(key)
        if summary is None:
            return
        ordered, unsolved = list(summary.ordered), summary.unsolved
        steps = [ids for c, ids in self._one_step(key) if c == cause]  # a link, an origin
        if old is None:
            gone = {i for ids in steps for i in ids}
            unsolved = tuple(i for i in unsolved if i not in gone)
        else:
            index = bisect_left(ordered, (*old, cause))
            if ordered[index:index + len(steps)] != [(*old, cause)] * len(steps):
                del self._firsts[key]  # not as expected: summarise it again when asked
                return
            del ordered[index:index + len(steps)]
        new = self._head(cause)
        if new is None:
            unsolved += tuple(i for ids in steps for i in ids)
        else:
            for _ in steps:
                _insort(ordered, (*new, cause))
        self._firsts[key] = _Links(ordered[0] if ordered else None, unsolved, tuple(ordered))

    def about(self, key: str) -> list[TripleRecord]:
        """Triples in which a concept is the problem, the cause or the solution."""
        found = (self._by_problem.get(key, set()) | self._by_cause.get(key, set())
                 | self._by_solution.get(key, set()))
        return [self.triples[i] for i in sorted(found)]

    def known_problem(self, keys: Iterable[str]) -> Concept | None:
        """The first key that is the problem of a triple, as that concept, if it is safe."""
        for key in keys:
            for i in sorted(self._by_problem.get(key, ())):
                problem = self.triples[i].problem
                if not problem.unsafe:
                    return problem
        return None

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


    def contenders(self, sources: Iterable[str], stated: Iterable[str],
                   rejected: Iterable[str], top: int = 3) -> Contenders:
        """Retrieval in stages, nearest depth first: the triples that can win, and the ids of
        the best of them in the encoding's order.

        Causes are reached depth by depth from the concepts a person may face (``sources``: a
        superset, since only the encoding knows who is exposed to what). At the first depth
        where some cause has a solution the person did not reject, each such cause offers its
        best solved triple, and the ``top`` best of those are kept, with one chain of links
        leading to each. The triples of stated problems whose causes have no usable solution
        come too (the encoding calls them unsolved). Which triple is suggested is still for
        the encoding to say: the reasoner checks that it chose ``ranked[0]`` and otherwise
        grounds everything :meth:`relevant` returns.
        """
        refused, stated = set(rejected), list(dict.fromkeys(stated))
        roots = list(dict.fromkeys(sources))
        quick = self._one_link(roots, stated, refused, top)
        if quick is not None:
            return quick
        found: set[int] = set()
        for key in stated:  # what the encoding may call unsolved
            for cause, ids in self._one_step(key):
                if self._best(cause, refused) is None:
                    found.update(ids)
        via: dict[str, tuple[str, int]] = {}  # a cause reached → the key and link reaching it
        ends: set[str] = set()  # causes reached only as origins: a chain stops there
        level = [k for k in stated if k in self._solved]  # depth 0: a stated cause
        for depth in range(MAX_DEPTH + 1):
            best = self._bests(level, refused)
            if best:
                ranked = tuple(tid for _, tid in nsmallest(top, best))
                for tid in ranked:
                    found.add(tid)
                    found.update(self._path(self.triples[tid].cause.key, via, depth))
                return Contenders(tuple(self.triples[i] for i in sorted(found)), ranked)
            if depth == MAX_DEPTH:
                break
            reached: list[str] = []
            # Consequences first: a concept some link raises goes on; one reached only as the
            # origin of a faced problem (depth 0 → 1) raises nothing, so no chain goes on from it.
            for origins in (False, True) if not depth else (False,):
                for key in [k for k in (level if depth else roots) if k not in ends]:
                    links = self._origins if origins else self._links
                    for cause, ids in links.get(key, {}).items():
                        if cause not in via:
                            via[cause] = (key, ids[0])
                            reached.append(cause)
                            if origins:
                                ends.add(cause)
            level = reached
        return Contenders(tuple(self.triples[i] for i in sorted(found)), ())

    def _one_link(self, roots: list[str], stated: list[str], refused: set[str],
                  top: int) -> Contenders | None:
        """The contenders when the best lie within one link: read from a summary of each
        concept's links, kept until the knowledge changes."""
        firsts = {key: self._first(key) for key in roots}
        if any(key in self._solved and self._solved[key] for key in stated):
            return None  # a stated cause (depth 0) comes first: the general way handles it
        usable = ((self._usable(f, refused), key) for key, f in firsts.items())
        best = sorted((b, key) for b, key in usable if b is not None)[:top]
        if not best:
            return None
        found = {tid for key in stated for tid in firsts[key].unsolved}
        found.update(self._refused_out(stated, refused))
        for (_, tid, cause), key in best:
            link = self._links[key].get(cause) or self._origins[key][cause]
            found.update((tid, link[0]))
        return Contenders(tuple(self.triples[i] for i in sorted(found)),
                          tuple(b[0][1] for b in best))

    def _first(self, key: str) -> _Links:
        summary = self._firsts.get(key)
        if summary is None:
            ordered: list[tuple[int, int, str]] = []
            unsolved: list[int] = []
            for cause, ids in self._one_step(key):
                ranked = self._solved.get(cause)
                if ranked:
                    ordered.append((*ranked[0], cause))
                else:
                    unsolved.extend(ids)
            ordered.sort()
            summary = self._firsts[key] = _Links(ordered[0] if ordered else None,
                                                 tuple(unsolved), tuple(ordered))
        return summary

    def _usable(self, links: _Links, refused: set[str]) -> tuple[int, int, str] | None:
        """The best solved triple one link away whose solution was not refused: causes are
        taken best first, and none after one whose first is worse than the best found."""
        if not refused:
            return links.best
        best: tuple[int, int, str] | None = None
        for first in links.ordered:
            if best is not None and best <= first:
                break  # this cause's best, and every later one's, is no better
            rank = self._best(first[2], refused)
            if rank is not None and (best is None or (*rank, first[2]) < best):
                best = (*rank, first[2])
        return best

    def _refused_out(self, stated: list[str], refused: set[str]) -> set[int]:
        """The links of stated problems to causes whose every solution was refused (the
        encoding calls those problems unsolved, as the causes without a solution)."""
        found: set[int] = set()
        for solution in refused:
            for tid in self._by_solution.get(solution, ()):
                cause = self.triples[tid].cause.key
                for key in stated:
                    ids = self._links.get(key, {}).get(cause) or \
                        self._origins.get(key, {}).get(cause)
                    if ids and self._best(cause, refused) is None:
                        found.update(ids)
        return found

    def _bests(self, causes: Iterable[str], refused: set[str]) -> list[tuple[int, int]]:
        """Each cause's most preferred solved triple whose solution was not refused."""
        solved, triples = self._solved, self.triples  # a level may hold a thousand causes
        firsts = [(ranked[0], cause) for cause in causes if (ranked := solved.get(cause))]
        if not refused:
            return [first for first, _ in firsts]
        found = []
        for first, cause in firsts:
            solution = triples[first[1]].solution
            if solution is None or solution.key in refused:  # rare: look further down
                best = self._best(cause, refused)
                if best is not None:
                    found.append(best)
            else:
                found.append(first)
        return found

    def _one_step(self, key: str) -> list[tuple[str, list[int]]]:
        """The causes one link from a concept the person faces, with the ids of the links:
        its consequences, then where it came from."""
        return [*self._links.get(key, {}).items(), *self._origins.get(key, {}).items()]

    def _best(self, cause: str, refused: set[str]) -> tuple[int, int] | None:
        """The cause's most preferred solved triple whose solution was not refused."""
        for rank in self._solved.get(cause, ()):
            solution = self.triples[rank[1]].solution
            if solution is not None and solution.key not in refused:
                return rank
        return None

    @staticmethod
    def _path(cause: str, via: dict[str, tuple[str, int]], depth: int) -> list[int]:
        """The ids of the links of one shortest chain from a source concept to ``cause``."""
        path = []
        for _ in range(depth):
            key, link = via[cause]
            path.append(link)
            cause = key
        return path


def _rank(support: int, triple_id: int) -> tuple[int, int]:
    """The encoding's order of preference among solved triples of one risk."""
    return (-max(support, 1), triple_id)


def _keys(triple: TripleRecord) -> tuple[str, str, str | None, bool]:
    """A triple's concept keys, and whether the safety screen blocks it."""
    solution = triple.solution
    blocked = bool(triple.problem.unsafe or triple.cause.unsafe or (solution and solution.unsafe))
    return (triple.problem.key, triple.cause.key, solution.key if solution else None, blocked)


def _link(triple: TripleRecord | None) -> tuple[str, str, bool] | None:
    """What a triple is as a link of the indexes (None: none, e.g. an unsafe triple)."""
    if triple is None:
        return None
    problem, cause, _, blocked = _keys(triple)
    return None if blocked else (problem, cause, triple.origin)


class _Records(MutableMapping[int, TripleRecord]):
    """The book's triples by id. Those indexed from a `RuleTable` stay rows until asked for
    (then each becomes its record once); those added later are records."""

    def __init__(self, table: RuleTable | None = None) -> None:
        self._table = table
        self._rows: dict[int, RuleRow] = {row[0]: row for row in table.rows} if table else {}
        self._made: dict[int, TripleRecord] = {}

    def __getitem__(self, triple_id: int) -> TripleRecord:
        found = self._made.get(triple_id)
        if found is None:
            row = self._rows.pop(triple_id)  # KeyError: not a triple of the book
            assert self._table is not None
            found = self._made[triple_id] = self._table.record(row)
        return found

    def __setitem__(self, triple_id: int, triple: TripleRecord) -> None:
        self._rows.pop(triple_id, None)
        self._made[triple_id] = triple

    def __delitem__(self, triple_id: int) -> None:
        if self._rows.pop(triple_id, None) is None:
            del self._made[triple_id]

    def __contains__(self, triple_id: object) -> bool:
        return triple_id in self._made or triple_id in self._rows

    def __iter__(self) -> Iterator[int]:
        yield from list(self._made)
        yield from list(self._rows)

    def __len__(self) -> int:
        return len(self._made) + len(self._rows)


@dataclass(frozen=True)
class _Links:
    """A concept's links in short: its best solved triple one link away (rank, id, cause),
    the links whose cause has no solution, and each solved cause's best, best first."""

    best: tuple[int, int, str] | None
    unsolved: tuple[int, ...]
    ordered: tuple[tuple[int, int, str], ...]


@dataclass(frozen=True)
class Contenders:
    """What a staged retrieval hands the solver, and its best candidates' ids, best first."""

    triples: tuple[TripleRecord, ...]
    ranked: tuple[int, ...]


class Reasoner:
    """Answers "what should this person do?" with clingo over the relevant triples."""

    def __init__(self, book: RuleBook, exposure: Exposure) -> None:
        self.book = book
        self.static = exposure_facts(exposure)

    def relevant(self, situation: Situation) -> list[TripleRecord]:
        """Every triple a query may ground (explanations, and the check of a staged answer)."""
        return self.book.relevant(self._keys(situation))

    def program(self, situation: Situation | None = None) -> str:
        """The program text: for a situation what is solved first (the contenders), else all
        knowledge."""
        triples = (list(self._contenders(situation).triples) if situation is not None
                   else list(self.book.triples.values()))
        return program_text(triples, self.static, situation)

    def reason(self, situation: Situation, explain: bool = False) -> Reasoning:
        """Solve one query: the suggestion and unsolved problems, as ASP decides, and with
        `explain` the chain it followed (the encoding's `explain` part, grounded only then).

        Without `explain`, the solver first gets only the contenders (retrieval in stages);
        when its choice is not the retrieval's best, it solves again over every relevant
        triple, so the answer is always the encoding's over all that was reachable.
        """
        if explain:
            return self._solve(situation, self.relevant(situation), explain=True)
        found = self._contenders(situation)
        if not found.triples:
            return Reasoning(suggestion=None)
        reasoning = self._solve(situation, found.triples)
        chosen = reasoning.suggestion.triple.id if reasoning.suggestion else None
        if found.ranked and chosen != found.ranked[0]:
            # Not expected (the test of retrieval compares both ways on random knowledge); the
            # encoding's answer over all that is reachable is the one that counts.
            reachable = self.relevant(situation)
            log.warning("retrieval's best %s was not chosen (%s): solving over all %d "
                        "reachable", found.ranked[0], chosen, len(reachable))
            if len(reachable) <= CHECK_LIMIT:
                return self._solve(situation, reachable)
        return reasoning

    def _solve(self, situation: Situation, triples: Sequence[TripleRecord],
               explain: bool = False) -> Reasoning:
        if not triples:
            return Reasoning(suggestion=None)
        facts: list[Symbol] = [*self.static, *situation_facts(replace(situation, person=ASKER))]
        # The encoding only compares supports: given as ranks, a confirmation that changes no
        # order leaves the program as it was, and its answer is kept (see `solve`).
        ranks = {n: rank for rank, n in enumerate(sorted({max(t.support, 1) for t in triples}),
                                                  start=1)}
        for triple in triples:
            facts.extend(triple_facts(triple, ranks[max(triple.support, 1)]))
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

    def _contenders(self, situation: Situation) -> Contenders:
        stated = [k for k, positive in situation.said if positive]
        return self.book.contenders(self._faced(situation, stated), stated, situation.rejected)

    def _faced(self, situation: Situation, stated: list[str]) -> list[str]:
        """What the person faces: what they state and, as the encoding decides from exposure,
        the situations that matter to them (a small solve, only when a situation holds)."""
        if not situation.world:
            return stated
        asked = replace(situation, person=ASKER)
        shown = solve([*self.static, *situation_facts(asked)], only="faces")
        faced = [s.arguments[1].string for s in shown if s.match("faces", 2)]
        return list(dict.fromkeys([*stated, *faced]))

    @staticmethod
    def _keys(situation: Situation) -> list[str]:
        keys = [k for k, positive in situation.said if positive]
        return keys + [k for _, k in situation.world]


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


def solve(facts: Iterable[Symbol], explain: bool = False,
          only: str | None = None) -> list[Symbol]:
    """Ground and solve the encoding with some facts; the shown atoms of its one answer set.

    The same facts always give the same answer: a program solved before (up to
    `KEPT_ANSWERS` of them) is answered from memory. Knowledge that changes changes the facts
    (ids, support, contexts), so a kept answer is never stale.

    Args:
        facts: the instance and the knowledge.
        explain: also ground the encoding's `explain` part (the chain).
        only: ground only the rules this predicate depends on, and show it alone (the
            encoding's answer for that predicate, at a fraction of the grounding).

    Raises:
        RuleError: clingo failed, or the program has no answer set.
    """
    program = list(facts)
    key = (frozenset(program), explain, only) if len(program) <= SYNC_FACTS else None
    if key is not None:
        with _kept_lock:
            kept = _kept.get(key)
            if kept is not None:
                _kept.move_to_end(key)
                return list(kept)
    shown = _ground_and_solve(program, explain, only)
    if key is not None:
        with _kept_lock:
            _kept[key] = tuple(shown)
            while len(_kept) > KEPT_ANSWERS:
                _kept.popitem(last=False)
    return shown


_kept: OrderedDict[tuple[frozenset[Symbol], bool, str | None], tuple[Symbol, ...]] = OrderedDict()
_kept_lock = threading.Lock()


def _ground_and_solve(facts: list[Symbol], explain: bool, only: str | None) -> list[Symbol]:
    """One fresh clingo `Control`: the encoding (or the part `only` needs), the facts, one
    solve, timed when the program is big."""
    try:
        control = clingo.Control(["--warn=none"], logger=_clingo_log)
        with clingo.ast.ProgramBuilder(control) as builder:
            for statement in _encoding(explain) if only is None else _encoding_of(only):
                builder.add(statement)
        with control.backend() as backend:
            for fact in facts:
                backend.add_rule([backend.add_atom(fact)])
        control.ground([("base", []), *([("explain", [])] if explain else [])])
        shown: list[Symbol] = []

        def on_model(model: clingo.Model) -> None:
            # A Model is valid only inside this callback: copy the symbols out.
            shown.extend(model.symbols(shown=True))

        if len(facts) <= SYNC_FACTS:  # a small program solves in microseconds: no thread
            result = control.solve(on_model=on_model)
        else:
            with control.solve(on_model=on_model, async_=True) as handle:
                if not handle.wait(SOLVE_SECONDS):
                    handle.cancel()
                    raise RuleError("the reasoner took too long")
                result = handle.get()
    except RuntimeError as exc:
        raise RuleError(f"the reasoner failed: {exc}") from exc
    if not result.satisfiable:
        raise RuleError("the knowledge program has no answer set")
    return shown


@functools.cache
def _encoding(explain: bool) -> tuple[clingo.ast.AST, ...]:
    """The encoding, parsed once per process (adding parsed statements is cheaper); without
    `explain`, its `explain` part is left out (each rule added costs a turn time)."""
    statements: list[clingo.ast.AST] = []
    part = ["base"]

    def keep(statement: clingo.ast.AST) -> None:
        if statement.ast_type == clingo.ast.ASTType.Program:
            part[0] = statement.name
        if explain or part[0] != "explain":
            statements.append(statement)

    clingo.ast.parse_files([str(ENCODING)], keep)
    return tuple(statements)


@functools.cache
def _encoding_of(predicate: str) -> tuple[clingo.ast.AST, ...]:
    """The encoding's rules that `predicate` depends on (its `base` part), showing `predicate`
    alone: what a person faces is answered without grounding the ranking."""
    statements = _encoding(False)
    rules: dict[str, list[clingo.ast.AST]] = defaultdict(list)
    for statement in statements:
        if statement.ast_type == clingo.ast.ASTType.Rule:
            rules[statement.head.atom.symbol.name].append(statement)
    needed, frontier = {predicate}, [predicate]
    while frontier:
        for rule in rules.get(frontier.pop(), ()):
            for name in _Predicates.of(rule.body) - needed:
                needed.add(name)
                frontier.append(name)
    kept = (clingo.ast.ASTType.Program, clingo.ast.ASTType.Definition, clingo.ast.ASTType.Defined)
    return tuple(s for s in statements if s.ast_type in kept
                 or (s.ast_type == clingo.ast.ASTType.Rule
                     and s.head.atom.symbol.name in needed)
                 or (s.ast_type == clingo.ast.ASTType.ShowSignature and s.name == predicate))


class _Predicates(clingo.ast.Transformer):
    """Collects the names of the predicates some statements' atoms use."""

    def __init__(self) -> None:
        self.names: set[str] = set()

    @classmethod
    def of(cls, body: Iterable[clingo.ast.AST]) -> set[str]:
        """The predicate names in a rule body."""
        found = cls()
        for literal in body:
            found(literal)
        return found.names

    def visit_SymbolicAtom(self, atom: clingo.ast.AST) -> clingo.ast.AST:  # noqa: N802
        if atom.symbol.ast_type == clingo.ast.ASTType.Function:
            self.names.add(atom.symbol.name)
        return atom


def _clingo_log(code: clingo.MessageCode, message: str) -> None:
    log.warning("clingo %s: %s", code.name, message.strip())
