"""Answering from knowledge: questions ("What can I do when it is freezing?") and "Why?".

Each function decides which outcome an answer is and the words it needs; data/dialogue.yaml maps
the outcomes of the actions `answer_question` and `explain` to the prompts that say them.
"""

from __future__ import annotations

from datetime import datetime

from apprentice.knowledge.records import TripleRecord
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.concepts import base, effect, gerund
from apprentice.nlp.talk import Memory, Outcome, Talk
from apprentice.rules.reasoner import Suggestion

MAX_FACTS = 3

ANSWERS = ("know_nothing", "everything", "avoid", "chain", "unknown", "unsolved", "about")
"""The outcomes of :func:`answer`."""

EXPLANATIONS = ("taught", "taught_and_solved", "confirmed_once", "confirmed")
"""The outcomes of :func:`explanation`."""


def fact(triple: TripleRecord) -> str:
    """One triple in words, with who taught it; an origin is said as one ("can come from")."""
    if triple.origin:
        text = f"{gerund(triple.problem)} can come from {gerund(triple.cause)}"
        if triple.solution is not None:
            text += f", and you can {base(triple.solution)} to keep that from happening"
        return f"{text} ({triple.taught_by} told me)"
    text = f"{gerund(triple.problem)} can {effect(triple.cause)}"
    if triple.solution is not None:
        text += f", and you can {base(triple.solution)} to avoid it"
    return f"{text} ({triple.taught_by} told me)"


def answer(talk: Talk, analysis: Analysis) -> Outcome:
    """What the knowledge holds about the question's topic.

    Outcomes: `know_nothing` and `everything` (for "What do you know?"), `avoid` (a solution to
    the topic itself) and `chain` (a solution through a chain of causes), `unknown`, `unsolved`
    (known, without a solution) and `about` (what is known about it).
    """
    memory = talk.memory
    if analysis.question == "ask_everything" or analysis.topic is None:
        known = _usable(memory.everything())
        if not known:
            return Outcome("know_nothing")
        count = f"{len(known)} thing" + ("s" if len(known) != 1 else "")
        return Outcome("everything", {"count": count, "facts": _facts(memory, known)})
    topic = analysis.topic
    if analysis.question == "ask_solution":
        suggestion = talk.reason_about(topic.key).suggestion
        if suggestion is not None:
            triple = suggestion.triple
            words = {"cause_gerund": gerund(suggestion.cause),
                     "solution": base(suggestion.solution), "relation": triple.relation}
            about = (triple.problem, suggestion.cause, suggestion.solution, triple.id)
            if suggestion.depth == 0 or (triple.origin and triple.problem.key == topic.key):
                return Outcome("avoid", words, about)  # "If it comes from ..., you should"
            return Outcome("chain", {"problem_cap": gerund(triple.problem),
                                     "effect": effect(suggestion.cause), **words}, about)
    known_about = _usable(memory.about(topic.key)) or _mentioning(
        _usable(memory.everything()), topic.key)
    if not known_about:
        return Outcome("unknown", {"topic": gerund(topic) if topic.kind != "thing"
                                   else topic.phrase})
    first = known_about[0]
    if analysis.question == "ask_solution":
        return Outcome("unsolved", {"problem": gerund(first.problem),
                                    "effect": effect(first.cause),
                                    "cause_gerund": gerund(first.cause),
                                    "relation": first.relation})
    return Outcome("about", {"topic": topic.phrase, "facts": _facts(memory, known_about)},
                   (first.problem, first.cause, first.solution, first.id))


def _usable(triples: list[TripleRecord]) -> list[TripleRecord]:
    """What may be said: never a triple the safety screen flags (the reasoner leaves them
    out too)."""
    return [t for t in triples if not t.unsafe]


def _mentioning(triples: list[TripleRecord], key: str) -> list[TripleRecord]:
    """Triples with a part whose key holds all the topic's words ("headache": "get headache")."""
    words = set(key.split())
    return [t for t in triples
            if any(part is not None and words <= set(part.key.split())
                   for part in (t.problem, t.cause, t.solution))]


def _facts(memory: Memory, triples: list[TripleRecord]) -> str:
    facts = [fact(memory.credited(t)) for t in triples[:MAX_FACTS]]
    if len(triples) > MAX_FACTS:
        facts.append(f"and {len(triples) - MAX_FACTS} more")
    return "; ".join(facts)


def explanation(suggestion: Suggestion, robot: str | None = None) -> tuple[Outcome, ...]:
    """Where a suggestion came from: who taught the problem and the solution, when, and to
    which robot: "Max told me", or, learned by another robot of the fleet than `robot`, "Max
    told my colleague at the entrance".

    Outcomes: `taught` (one person taught it all) or `taught_and_solved` (another person gave
    the solution), then `confirmed_once` or `confirmed` when people confirmed it.
    """
    triple = suggestion.triple
    teacher = next((c for c in triple.credits if c.part in ("problem", "cause")), None)
    solver = triple.solution_by
    words = {"problem": gerund(triple.problem), "effect": effect(suggestion.cause),
             "cause": gerund(suggestion.cause), "relation": triple.relation,
             "solution": base(suggestion.solution),
             "teacher": teacher.person if teacher else "Someone",
             "listener": _listener(teacher.robot if teacher else None, robot),
             "date": _day(teacher.at) if teacher else "some day"}
    about = (triple.problem, suggestion.cause, suggestion.solution, triple.id)
    if solver is not None and teacher is not None and solver.person != teacher.person:
        told = Outcome("taught_and_solved",
                       {"solver": solver.person, "solver_date": _day(solver.at),
                        "solver_listener": _listener(solver.robot, robot), **words}, about)
    else:
        told = Outcome("taught", words, about)
    # Counted as support is: names typed at one console are one confirmation (Credit.source).
    confirmed = {c.source for c in triple.credits if c.part == "confirmation"}
    if len(confirmed) == 1:
        return told, Outcome("confirmed_once")
    if confirmed:
        return told, Outcome("confirmed", {"count": str(len(confirmed))})
    return (told,)


def _listener(learned_by: str | None, robot: str | None) -> str:
    """Who was told: this robot ("me"), or a colleague named by its place or its name."""
    if not learned_by or learned_by == robot:
        return "me"
    if all(word.isalpha() and word.islower() for word in learned_by.split()):
        return f"my colleague at the {learned_by}"  # robots named by where they stand
    return f"my colleague {learned_by}"


def _day(at: datetime) -> str:
    return f"{at.day} {at:%B %Y}"
