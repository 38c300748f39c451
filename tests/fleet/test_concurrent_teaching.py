"""Robots teaching the same knowledge at the same moment on one PostgreSQL database.

Each `KnowledgeBase` has its own engine and connections, like robots in separate processes.
"""

from __future__ import annotations

import threading
from datetime import datetime

from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase

AT = datetime(2026, 12, 14, 9)
ROBOTS = 6
ROUNDS = 4


def _at_once(bases: list[KnowledgeBase], teach: object) -> list[Exception]:
    start = threading.Barrier(len(bases))
    errors: list[Exception] = []

    def run(index: int) -> None:
        start.wait()
        try:
            teach(index, bases[index])  # type: ignore[operator]
        except Exception as exc:  # noqa: BLE001 - collected and asserted
            errors.append(exc)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(bases))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert not any(thread.is_alive() for thread in threads)
    return errors


def test_robots_teaching_one_triple_at_once_make_one_triple_with_everyones_support(
        pg_url: str) -> None:
    bases = [KnowledgeBase(pg_url) for _ in range(ROBOTS)]
    try:
        for round_ in range(ROUNDS):  # new concepts each round: every insert races
            problem = Concept(f"freeze {round_}", f"freeze {round_}")
            cause, solution = (Concept(f"cold get {round_}", "get cold"),
                               Concept(f"coat wear {round_}", "wear a coat"))

            def teach(index: int, kb: KnowledgeBase, problem: Concept = problem,
                      cause: Concept = cause, solution: Concept = solution) -> None:
                kb.teach(Teaching(f"Max{index}", problem, cause, solution, AT))

            assert _at_once(bases, teach) == []
        triples = bases[0].triples()
        assert len(triples) == ROUNDS
        assert [t.support for t in triples] == [ROBOTS] * ROUNDS
        assert len({t.problem.key for t in triples}) == ROUNDS
    finally:
        for base in bases:
            base.close()


def test_a_solution_taught_at_once_to_a_known_cause_fills_it_in_once(pg_url: str) -> None:
    bases = [KnowledgeBase(pg_url) for _ in range(ROBOTS)]
    try:
        freeze, cold, coat = (Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                              Concept("coat wear", "wear a coat"))
        bases[0].teach(Teaching("Max", freeze, cold, None, AT))

        def teach(index: int, kb: KnowledgeBase) -> None:
            kb.teach(Teaching(f"Tina{index}", freeze, cold, coat, AT))

        assert _at_once(bases, teach) == []
        [triple] = bases[0].triples()
        assert triple.solution == coat
        assert triple.support == ROBOTS  # the solution's teachers; Max taught no solution
    finally:
        for base in bases:
            base.close()
