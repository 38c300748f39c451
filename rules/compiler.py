"""Compiling the knowledge base into ASP text a person can read and clingo accepts.

The text is made from the very symbols the reasoner adds to its solver, so `apprentice rules`
prints the program that is solved.
"""

from __future__ import annotations

from collections.abc import Iterable

from clingo import Symbol

from apprentice.knowledge.records import TripleRecord
from apprentice.rules.schema import ENCODING, Situation, situation_facts, triple_facts

__all__ = ["ENCODING", "facts_text", "program_text", "triple_rules"]


def _comment(text: str) -> str:
    # A comment ends at the line end, so a person's words cannot leave it.
    return " ".join(text.split())


def triple_rules(triple: TripleRecord) -> str:
    """The ASP block of one triple: a comment naming who taught it and when, then its facts."""
    when = triple.created_at.strftime("%Y-%m-%d %H:%M")
    solution = triple.solution.label if triple.solution else "(no solution yet)"
    arrow = "<-" if triple.origin else "->"  # an origin came before its problem
    head = _comment(f"% #{triple.id} {triple.problem.label} {arrow} {triple.cause.label} -> "
                    f"{solution}; taught by {triple.taught_by} on {when}; "
                    f"support {triple.support}")
    return "\n".join([head, *facts_text(triple_facts(triple))])


def facts_text(facts: Iterable[Symbol]) -> list[str]:
    """Facts as program lines; `str` of a symbol quotes and escapes its strings."""
    return [f"{fact}." for fact in facts]


def program_text(triples: Iterable[TripleRecord], static: Iterable[Symbol],
                 situation: Situation | None = None) -> str:
    """The whole program: encoding, static facts, every active triple, and an instance."""
    parts = [ENCODING.read_text(encoding="utf-8").rstrip(),
             "% --- static knowledge (data/contexts.yaml) ---", *facts_text(static),
             "% --- learned knowledge ---"]
    parts.extend(triple_rules(t) for t in triples if t.active)
    if situation is not None:
        parts.append("% --- instance ---")
        parts.extend(facts_text(situation_facts(situation)))
    return "\n".join(parts) + "\n"
