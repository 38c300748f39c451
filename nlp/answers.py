"""Answering questions about what the robot knows ("What can I do when it is freezing?")."""

from __future__ import annotations

from datetime import datetime
from typing import TYPE_CHECKING

from apprentice.knowledge.records import TripleRecord
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.concepts import base, effect, gerund
from apprentice.nlp.replies import ReplyBuilder
from apprentice.rules.reasoner import Suggestion

if TYPE_CHECKING:
    from apprentice.nlp.dialogue import LearningDialogue

MAX_FACTS = 3


def fact(triple: TripleRecord) -> str:
    """One triple in words, with who taught it."""
    text = f"{gerund(triple.problem)} can {effect(triple.cause)}"
    if triple.solution is not None:
        text += f", and you can {base(triple.solution)} to avoid it"
    return f"{text} ({triple.taught_by} told me)"


def answer(dialogue: LearningDialogue, analysis: Analysis) -> None:
    """Say what the knowledge holds about the question's topic."""
    out, memory = dialogue.out, dialogue.memory
    if analysis.question == "ask_everything" or analysis.topic is None:
        known = memory.everything()
        if not known:
            out.say("tell_nothing")
            return
        count = f"{len(known)} thing" + ("s" if len(known) != 1 else "")
        out.say("tell_everything", count=count, facts=_facts(known))
        return
    topic = analysis.topic
    if analysis.question == "ask_solution":
        suggestion = dialogue.reason_about(topic.key).suggestion
        if suggestion is not None:
            triple = suggestion.triple
            words = {"cause_gerund": gerund(suggestion.cause),
                     "solution": base(suggestion.solution)}
            if suggestion.depth == 0:
                out.say("tell_avoid", **words)
            else:
                out.say("tell_solution", problem_cap=gerund(triple.problem),
                        effect=effect(suggestion.cause), **words)
            out.concepts(triple.problem, suggestion.cause, suggestion.solution, triple.id)
            return
    about = memory.about(topic.key) or _mentioning(memory.everything(), topic.key)
    if not about:
        out.say("tell_unknown", topic=gerund(topic) if topic.kind != "thing" else topic.phrase)
    elif analysis.question == "ask_solution":
        out.say("tell_unsolved", problem=gerund(about[0].problem),
                effect=effect(about[0].cause))
    else:
        out.say("tell_about", topic=topic.phrase, facts=_facts(about))
        first = about[0]
        out.concepts(first.problem, first.cause, first.solution, first.id)


def _mentioning(triples: list[TripleRecord], key: str) -> list[TripleRecord]:
    """Triples with a part whose key holds all the topic's words ("headache": "get headache")."""
    words = set(key.split())
    return [t for t in triples
            if any(part is not None and words <= set(part.key.split())
                   for part in (t.problem, t.cause, t.solution))]


def _facts(triples: list[TripleRecord]) -> str:
    facts = [fact(t) for t in triples[:MAX_FACTS]]
    if len(triples) > MAX_FACTS:
        facts.append(f"and {len(triples) - MAX_FACTS} more")
    return "; ".join(facts)


def explain_suggestion(out: ReplyBuilder, suggestion: Suggestion) -> None:
    """Say where a suggestion came from: who taught the problem and the solution, and when."""
    triple = suggestion.triple
    teacher = next((c for c in triple.credits if c.part in ("problem", "cause")), None)
    solver = triple.solution_by
    words = {"problem": gerund(triple.problem), "effect": effect(suggestion.cause),
             "solution": base(suggestion.solution),
             "teacher": teacher.person if teacher else "Someone",
             "date": _day(teacher.at) if teacher else "some day"}
    if solver is not None and teacher is not None and solver.person != teacher.person:
        out.say("explain_two", solver=solver.person, solver_date=_day(solver.at), **words)
    else:
        out.say("explain_one", **words)
    confirmed = {c.person for c in triple.credits if c.part == "confirmation"}
    if len(confirmed) == 1:
        out.say("explain_support_one")
    elif confirmed:
        out.say("explain_support", count=str(len(confirmed)))
    out.concepts(triple.problem, suggestion.cause, suggestion.solution, triple.id)


def _day(at: datetime) -> str:
    return f"{at.day} {at:%B %Y}"
