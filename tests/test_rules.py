"""The ASP side: compiled programs clingo accepts, the reasoning rules, and injection safety."""

from __future__ import annotations

from datetime import datetime

import clingo
import clingo.ast
import pytest

from apprentice.knowledge.records import Concept, Credit, Teaching, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.lexicon import context_lexicon
from apprentice.rules.planner import Planner
from apprentice.rules.reasoner import Reasoner, RuleBook, follow_chains
from apprentice.rules.schema import MAX_DEPTH, Exposure, Situation, encoding_constant

AT = datetime(2026, 12, 14, 9)
EXPOSURE = {"weather": "going_out"}


def triple(tid: int, problem: str, cause: str, solution: str | None, *contexts: str,
           people: tuple[str, ...] = ("Max",)) -> TripleRecord:
    credits = tuple(Credit(p, "solution" if solution else "cause", AT) for p in people)
    return TripleRecord(tid, Concept(problem, problem), Concept(cause, cause),
                        Concept(solution, solution) if solution else None, contexts, AT, credits)


@pytest.fixture
def reasoner() -> Reasoner:
    book = RuleBook([
        triple(1, "freeze", "cold get", "coat wear", "temperature"),
        triple(2, "rain", "get wet", "take umbrella", "weather", people=("Anna",)),
        triple(3, "get wet", "catch cold", "drink tea"),
        triple(4, "hungry", "faint", None),
        triple(5, "freeze", "cold get", "scarf wear", people=("Lena", "Omar")),
    ])
    return Reasoner(book, Exposure(tuple(EXPOSURE.items()), ("noise",)))


def best(reasoner: Reasoner, **situation: object) -> int | None:
    s = reasoner.reason(Situation(person="Tina", **situation))  # type: ignore[arg-type]
    return s.suggestion.triple.id if s.suggestion else None


def shown_atoms(program: str) -> list[str]:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], program)
    control.ground([("base", [])])
    atoms: list[str] = []
    control.solve(on_model=lambda m: atoms.extend(str(s) for s in m.symbols(atoms=True)))
    return sorted(atoms)


def test_stated_problem_raises_its_cause_and_support_chooses(reasoner: Reasoner) -> None:
    assert best(reasoner, said=(("freeze", True),)) == 5  # scarf: two people vs one


def test_negated_statement_does_not_count(reasoner: Reasoner) -> None:
    assert best(reasoner, said=(("freeze", False),)) is None


def test_situation_matters_only_when_exposed(reasoner: Reasoner) -> None:
    rain = (("weather", "rain"),)
    assert best(reasoner, world=rain, activities=("going_out",)) == 2
    assert best(reasoner, world=rain) is None
    assert best(reasoner, world=(("weather", "sun"),), activities=("going_out",)) is None


def test_rejected_solution_is_skipped_and_chains_are_followed(reasoner: Reasoner) -> None:
    rain = (("weather", "rain"),)
    # umbrella rejected: getting wet leads to catching a cold, and tea helps with that
    assert best(reasoner, world=rain, activities=("going_out",),
                rejected=("take umbrella",)) == 3
    assert best(reasoner, said=(("freeze", True),), rejected=("scarf wear",)) == 1


def test_unsolved_problem_is_reported(reasoner: Reasoner) -> None:
    reasoning = reasoner.reason(Situation("Tina", said=(("hungry", True),)))
    assert reasoning.suggestion is None and [t.id for t in reasoning.unsolved] == [4]


def test_only_relevant_triples_are_grounded(reasoner: Reasoner) -> None:
    relevant = reasoner.relevant(Situation("Tina", said=(("freeze", True),)))
    assert sorted(t.id for t in relevant) == [1, 5]
    program = reasoner.program(Situation("Tina", said=(("freeze", True),)))
    assert "umbrella" not in program


def test_golden_fact_dump_of_a_query(reasoner: Reasoner) -> None:
    program = reasoner.program(Situation("Tina", said=(("freeze", True),), rejected=("x",)))
    atoms = [a for a in shown_atoms(program) if a.startswith(("suggest", "candidate", "risk"))]
    assert atoms == [
        'candidate("Tina",1,"cold get","coat wear",1,1)',
        'candidate("Tina",5,"cold get","scarf wear",1,2)',
        'risk("Tina","cold get",1)',
        'suggest("Tina",5,"cold get","scarf wear")',
    ]


def test_rules_program_is_accepted_and_names_the_teacher(kb: KnowledgeBase) -> None:
    kb.teach(Teaching("Max", Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                      Concept("coat wear", "wear a coat"), AT, ("temperature",)))
    program = Planner(kb.triples(), context_lexicon().exposure).program()
    assert "taught by Max on 2026-12-14 09:00" in program
    assert 'solves(1,"cold get","coat wear").' in program
    assert 'leads_to(1,"freeze","cold get")' in shown_atoms(program)


def non_facts(program: str) -> list[str]:
    """Every statement of a program that is not a plain fact: rules, directives, includes."""
    found: list[str] = []

    def keep(statement: clingo.ast.AST) -> None:
        is_fact = (statement.ast_type == clingo.ast.ASTType.Rule and not statement.body)
        skipped = (clingo.ast.ASTType.Program, getattr(clingo.ast.ASTType, "Comment", None))
        if not is_fact and statement.ast_type not in skipped:
            found.append(str(statement))

    clingo.ast.parse_string(program, keep)
    return sorted(found)


HOSTILE = 'freezing"). #show. x :- y. #include "/etc/passwd". %* '


def test_text_from_people_cannot_change_the_program(kb: KnowledgeBase) -> None:
    clean = Planner([], context_lexicon().exposure).program()
    kb.teach(Teaching("Mallory\n#show.", Concept(HOSTILE, HOSTILE), Concept("cold get", HOSTILE),
                      Concept("x :- y", "x :- y."), AT, ("weather",),
                      surfaces=(("problem", HOSTILE),)))
    planner = Planner(kb.triples(), context_lexicon().exposure)
    program = planner.program()
    atoms = shown_atoms(program)
    # The hostile text is one string term, and no rule or directive was added.
    assert f'leads_to(1,"{HOSTILE.replace(chr(34), chr(92) + chr(34))}","cold get")' in atoms
    assert non_facts(program) == non_facts(clean)
    # and the stored words still reason: stating it raises its cause
    reasoning = planner.reason(Situation("Tina", said=((HOSTILE, True),)))
    assert reasoning.suggestion and reasoning.suggestion.solution.key == "x :- y"


def chain_of(length: int, solved: tuple[int, ...]) -> list[TripleRecord]:
    """k0 -> k1 -> ... -> k<length>: triple n leads from k<n-1> to k<n>, solved when in `solved`."""
    return [triple(n, f"k{n - 1}", f"k{n}", f"s{n}" if n in solved else None)
            for n in range(1, length + 1)]


def test_the_depth_bound_is_the_encodings_and_retrieval_keeps_up_with_it() -> None:
    assert MAX_DEPTH == encoding_constant("max_depth")
    assert f"#const max_depth = {MAX_DEPTH}." in Planner([], Exposure()).program()
    # A solution at the deepest link the encoding follows is found: retrieval grounded it...
    deepest = Reasoner(RuleBook(chain_of(MAX_DEPTH, (MAX_DEPTH,))), Exposure())
    found = deepest.reason(Situation("Tina", said=(("k0", True),))).suggestion
    assert found is not None and (found.triple.id, found.depth) == (MAX_DEPTH, MAX_DEPTH)
    # ...and one link further is beyond the bound, though retrieval may ground it.
    beyond = Reasoner(RuleBook(chain_of(MAX_DEPTH + 1, (MAX_DEPTH + 1,))), Exposure())
    assert beyond.reason(Situation("Tina", said=(("k0", True),))).suggestion is None


def test_the_chain_is_what_the_encoding_followed() -> None:
    book = RuleBook(chain_of(MAX_DEPTH + 2, (2, MAX_DEPTH, MAX_DEPTH + 1)))
    reasoning = Reasoner(book, Exposure()).reason(Situation("Tina", said=(("k0", True),)),
                                                  explain=True)
    assert reasoning.suggestion is not None and reasoning.suggestion.triple.id == 2
    assert [(link.triple.id, link.depth, link.under) for link in reasoning.chain] == [
        (n, n, n - 1 or None) for n in range(1, MAX_DEPTH + 1)]
    # the same chain for bare links, as the graph's text tree asks for it
    links = [(t.id, t.problem.key, t.cause.key) for t in book.triples.values()]
    assert follow_chains(links, ["k0"])["k0"] == [
        (link.triple.id, link.depth, link.under) for link in reasoning.chain]


def test_the_chain_names_what_a_stated_cause_comes_from_and_what_answers_it(
        reasoner: Reasoner) -> None:
    chain = reasoner.reason(Situation("Tina", said=(("get wet", True),)), explain=True).chain
    assert reasoner.reason(Situation("Tina", said=(("get wet", True),))).chain == ()
    # get wet is the cause of #2 (its umbrella answers it at depth 0) and the problem of #3
    assert [(link.triple.id, link.depth, link.link) for link in chain] == [
        (2, 0, False), (3, 1, True)]
