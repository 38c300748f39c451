"""Retrieval in stages hands clingo only the triples that can win; the answer must always be the
one the encoding gives over everything reachable (random knowledge with chains, ties, rejected
solutions, situations and exposure)."""

from __future__ import annotations

import random
from dataclasses import replace
from datetime import datetime, timedelta
from pathlib import Path

import pytest

from apprentice.knowledge.records import (
    CONSEQUENCE,
    ORIGIN,
    Concept,
    Credit,
    Lesson,
    Teaching,
    TripleRecord,
)
from apprentice.knowledge.store import KnowledgeBase
from apprentice.rules.reasoner import Reasoner, Reasoning, RuleBook, solve
from apprentice.rules.schema import (
    Exposure,
    Situation,
    exposure_facts,
    read_answer,
    situation_facts,
    triple_facts,
)

AT = datetime(2026, 12, 14, 9)
WORDS = [f"c{i}" for i in range(14)]
SOLUTIONS = [f"s{i}" for i in range(6)]
UNSAFE = "s5"  # a solution the safety screen flags


def _knowledge(rng: random.Random, size: int) -> list[TripleRecord]:
    triples = []
    for tid in range(1, size + 1):
        problem, cause = rng.sample(WORDS, 2)
        solution = rng.choice(SOLUTIONS) if rng.random() < 0.6 else None
        credits = tuple(Credit(f"p{n}", "solution" if solution else "cause",
                               AT + timedelta(minutes=n)) for n in range(rng.randint(1, 3)))
        flag = "danger" if solution == UNSAFE else ""  # the screen's verdict is per concept
        triples.append(TripleRecord(tid, Concept(problem, problem), Concept(cause, cause),
                                    Concept(solution, solution, unsafe=flag) if solution else None,
                                    ("weather",) if rng.random() < 0.2 else (), AT, credits))
    return triples


def _situation(rng: random.Random) -> Situation:
    said = tuple((w, rng.random() < 0.85) for w in rng.sample(WORDS, rng.randint(0, 2)))
    world = (("weather", rng.choice(WORDS)),) if rng.random() < 0.4 else ()
    return Situation("Tina", said=said, world=world,
                     activities=("going_out",) if rng.random() < 0.5 else (),
                     rejected=tuple(rng.sample(SOLUTIONS, rng.randint(0, 2))))


def test_the_staged_answer_is_the_encodings_answer_over_everything_reachable(
        caplog: pytest.LogCaptureFixture) -> None:
    rng = random.Random(11)
    checked = 0
    for _ in range(12):
        reasoner = Reasoner(RuleBook(_knowledge(rng, rng.randint(5, 60))),
                            Exposure((("weather", "going_out"),)))
        for _ in range(25):
            situation = _situation(rng)
            staged = reasoner.reason(situation)
            full = reasoner._solve(situation, reasoner.relevant(situation))
            assert (staged.suggestion and staged.suggestion.triple.id) == (
                full.suggestion and full.suggestion.triple.id), situation
            assert [t.id for t in staged.unsolved] == [t.id for t in full.unsolved], situation
            checked += 1
    assert checked == 300
    # ...and it was the staged answer: retrieval's best was chosen every time, no fallback.
    assert "was not chosen" not in caplog.text


def test_a_popular_problem_grounds_a_handful_of_triples_not_all_it_reaches() -> None:
    # One problem with 400 causes, each with 3 solutions: 1,200 reachable triples.
    triples, tid = [], 0
    for c in range(400):
        for s in range(3):
            tid += 1
            credits = tuple(Credit(f"p{n}", "solution", AT) for n in range(1 + (tid % 4)))
            triples.append(TripleRecord(tid, Concept("freeze", "freeze"),
                                        Concept(f"harm{c}", f"harm{c}"),
                                        Concept(f"fix{c}x{s}", f"fix{c}x{s}"), (), AT, credits))
    book = RuleBook(triples)
    situation = Situation("Tina", said=(("freeze", True),))
    found = book.contenders(["freeze"], ["freeze"], ())
    assert len(book.relevant(["freeze"])) == 1200
    assert len(found.triples) <= 6  # the 3 best and a link leading to each
    answer = Reasoner(book, Exposure()).reason(situation)
    best = min(triples, key=lambda t: (-t.support, t.id))
    assert answer.suggestion is not None and answer.suggestion.triple.id == best.id


def test_what_a_person_faces_is_the_full_encodings_answer() -> None:
    # `_faced` grounds only the rules `faces` depends on (`solve(..., only="faces")`).
    rng = random.Random(5)
    static = exposure_facts(Exposure((("weather", "going_out"),), ("noise",)))
    for _ in range(60):
        situation = _situation(rng)
        if rng.random() < 0.3:
            situation = replace(situation, world=(*situation.world, ("noise", "loud")))
        facts = [*static, *situation_facts(situation)]
        full = sorted(str(s) for s in solve(facts) if s.match("faces", 2))
        assert sorted(map(str, solve(facts, only="faces"))) == full, situation


def test_a_book_indexed_from_the_stores_rows_answers_as_one_from_full_records(
        tmp_path: Path) -> None:
    # Start-up indexes rows and makes records only when asked for; the answers must not change,
    # before or after knowledge changes (a retraction, a new triple, a confirmation).
    rng = random.Random(5)
    kb = KnowledgeBase(str(tmp_path / "rows.sqlite"))
    try:
        kb.merge(Lesson(t.problem, t.cause, t.solution, t.created_at, t.contexts, t.credits)
                 for t in _knowledge(rng, 60))
        from_rows, from_records = RuleBook(kb.rule_table()), RuleBook(kb.triples())
        exposure, suggested = Exposure((("weather", "going_out"),)), 0
        for step in range(3):
            for _ in range(100):
                situation = _situation(rng)
                answer = _ids(Reasoner(from_rows, exposure).reason(situation, explain=True))
                assert answer == _ids(Reasoner(from_records, exposure).reason(situation, True))
                suggested += answer[0] is not None
            changed = [kb.retract(kb.triples()[step].id, AT),
                       kb.teach(Teaching("Eve", Concept("c1", "c1"), Concept("c9", "c9"),
                                         Concept("s2", "s2"), AT)),
                       kb.confirm(kb.triples()[-1 - step].id, f"fan{step}", AT)]
            for triple in changed:
                from_rows.update(triple)
                from_records.update(triple)
        assert suggested >= 50  # most situations reach a solution
        assert sorted(map(_parts, from_rows.triples.values())) == sorted(
            map(_parts, from_records.triples.values()))
    finally:
        kb.close()


def _ids(answer: Reasoning) -> tuple[object, ...]:
    """An answer by triple ids (a book's records may be slim: no credits)."""
    suggestion = answer.suggestion
    return ((suggestion.triple.id, suggestion.depth) if suggestion else None,
            [t.id for t in answer.unsolved],
            [(link.triple.id, link.depth, link.under, link.link) for link in answer.chain])


def _parts(triple: TripleRecord) -> tuple[object, ...]:
    return (triple.id, triple.problem, triple.cause, triple.solution, triple.contexts,
            triple.created_at, triple.support)


def test_a_book_kept_up_to_date_answers_as_one_built_afresh() -> None:
    # Confirmations patch the summaries of problems one link away instead of dropping them;
    # after every change (more support, a retraction, a new link, a solution given later, an
    # origin) the warmed book must answer every query as a book built from the same triples.
    rng = random.Random(23)
    triples = {t.id: t for t in _knowledge(rng, 50)}
    book = RuleBook(triples.values())
    exposure = Exposure((("weather", "going_out"),))
    situations = [_situation(rng) for _ in range(40)]
    changed = 0
    for step in range(120):
        for situation in situations[step % 4::4]:  # summaries in use when the change comes
            Reasoner(book, exposure).reason(situation)
        tid = rng.choice(sorted(triples))
        old, kind = triples[tid], rng.random()
        if kind < 0.5:  # confirmed: one more supporter
            new = replace(old, credits=(*old.credits, Credit(f"fan{step}", "solution", AT)))
        elif kind < 0.65:
            new = replace(old, retracted_at=AT)
        elif kind < 0.8:  # a new triple, possibly an origin
            problem, cause = rng.sample(WORDS, 2)
            solution = rng.choice(SOLUTIONS[:5]) if rng.random() < 0.7 else None
            tid = max(triples) + 1
            new = TripleRecord(tid, Concept(problem, problem), Concept(cause, cause),
                               Concept(solution, solution) if solution else None, (), AT,
                               (Credit("Eve", "cause", AT),),
                               relation=ORIGIN if rng.random() < 0.3 else CONSEQUENCE)
        else:  # a solution given later, or changed
            solution = rng.choice(SOLUTIONS[:5])
            new = replace(old, solution=Concept(solution, solution))
        triples[tid] = new
        book.update(new)
        changed += 1
        fresh = RuleBook([t for t in triples.values() if t.active])
        for situation in situations:
            stated = [k for k, positive in situation.said if positive]
            sources = Reasoner(fresh, exposure)._faced(situation, stated)
            kept = book.contenders(sources, stated, situation.rejected)
            built = fresh.contenders(sources, stated, situation.rejected)
            assert kept.ranked == built.ranked, (step, situation)
            assert [t.id for t in kept.triples] == [t.id for t in built.triples], (step, situation)
    assert changed == 120


def test_a_question_asked_again_is_answered_from_memory_but_never_stale(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import apprentice.rules.reasoner as reasoner_module

    grounded: list[int] = []
    real = reasoner_module._ground_and_solve

    def counted(*args: object) -> object:
        grounded.append(1)
        return real(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(reasoner_module, "_ground_and_solve", counted)
    monkeypatch.setattr(reasoner_module, "_kept", reasoner_module.OrderedDict())
    cold, freeze = Concept("cold get", "get cold"), Concept("freeze", "be freezing")
    coat = TripleRecord(1, freeze, cold, Concept("coat wear", "wear a coat"), (), AT,
                        (Credit("Max", "solution", AT),))
    tea = TripleRecord(2, freeze, cold, Concept("tea drink", "drink tea"), (), AT,
                       (Credit("Ann", "solution", AT),))
    book = RuleBook([coat, tea])
    reasoner = Reasoner(book, Exposure())

    def suggested(person: str) -> int | None:
        answer = reasoner.reason(Situation(person, said=(("freeze", True),)))
        assert answer.suggestion is None or answer.suggestion.person == person
        return answer.suggestion.triple.id if answer.suggestion else None

    assert suggested("Tina") == 1  # a tie: the oldest
    solved = len(grounded)
    assert suggested("Bob") == 1 and len(grounded) == solved  # the same program: no solve
    book.update(replace(tea, credits=(*tea.credits, Credit("Eve", "solution", AT))))
    assert suggested("Tina") == 2  # more support changed the facts: solved again
    assert len(grounded) > solved


def test_supports_given_as_ranks_give_the_answer_of_the_supports_themselves() -> None:
    # The reasoner hands clingo each support as its rank among the program's triples (so a
    # confirmation that changes no order keeps the program, and its kept answer, the same).
    rng = random.Random(31)
    exposure = Exposure((("weather", "going_out"),))
    static = exposure_facts(exposure)
    compared = 0
    for _ in range(10):
        triples = [replace(t, credits=t.credits * rng.randint(1, 4)) if rng.random() < 0.5
                   else t for t in _knowledge(rng, rng.randint(5, 40))]
        reasoner = Reasoner(RuleBook(triples), exposure)
        for _ in range(20):
            situation = _situation(rng)
            relevant = reasoner.relevant(situation)
            facts = [*static, *situation_facts(replace(situation, person="asker"))]
            for triple in relevant:
                facts.extend(triple_facts(triple))
            shown = solve(facts, explain=True)
            plain = read_answer(shown)
            ranked = reasoner._solve(situation, relevant, explain=True)
            assert [t for _, t, _ in plain.suggested] == (
                [ranked.suggestion.triple.id] if ranked.suggestion else []), situation
            assert [t for _, t in plain.unsolved] == [t.id for t in ranked.unsolved]
            assert [(a.triple, a.depth) for a in plain.chain] == [
                (link.triple.id, link.depth) for link in ranked.chain]
            compared += 1
    assert compared == 200
