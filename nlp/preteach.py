"""Pre-teaching: knowledge written in a file, taught before anyone speaks.

A dialogue suite's ``knowledge:`` and a scenario's ``knowledge:`` are the same entries
(`knowledge.entries.KnowledgeEntry`); both are taught here, with the dialogue's own normaliser,
through the knowledge base's one way of learning (`KnowledgeBase.merge`, via `teach_many`).
Every part is screened first (nlp/safety.py), as written and as the robot would say it: what
the screen flags is stored flagged, and never suggested.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from datetime import datetime

from apprentice.knowledge.entries import KnowledgeEntry
from apprentice.knowledge.errors import LanguageError
from apprentice.knowledge.records import CONSEQUENCE, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.safety import flagged, flags, screen_for

__all__ = ["preteach"]


def preteach(db: str, entries: Iterable[KnowledgeEntry], normaliser: Normaliser,
             at: datetime) -> int:
    """Teach knowledge entries into a knowledge base, as their people; return how many triples
    are new.

    Knowledge the base already holds is merged as any teaching is: taught again by the same
    person it changes nothing, so running a suite or scenario again on the same knowledge base
    does not pile up credits.

    Args:
        db: the knowledge base (a path or URL).
        entries: what to teach, in order.
        normaliser: reads each phrase as a concept, as the dialogue does.
        at: when it is taught.

    Raises:
        LanguageError: a phrase cannot be read as a concept; nothing is taught then.
    """
    written = list(entries)
    teachings = _screened([_teaching(entry, normaliser, at) for entry in written], written,
                          normaliser)
    kb = KnowledgeBase(db)
    try:
        return sum(merged.outcome == "added" for merged in kb.teach_many(teachings))
    finally:
        kb.close()


def _screened(teachings: list[Teaching], entries: list[KnowledgeEntry],
              normaliser: Normaliser) -> list[Teaching]:
    """The teachings with each concept the safety screen flags marked so."""
    forms: dict[str, list[str]] = {}
    concepts = []
    for teaching, entry in zip(teachings, entries, strict=True):
        for concept, text in ((teaching.problem, entry.problem), (teaching.cause, entry.cause),
                              (teaching.solution, entry.solution)):
            if concept is not None:
                concepts.append(concept)
                forms.setdefault(concept.key, []).append(text or "")
    found = flags(screen_for(normaliser.nlp), concepts, forms)
    return [replace(t, problem=flagged(t.problem, found), cause=flagged(t.cause, found),
                    solution=flagged(t.solution, found) if t.solution else None)
            for t in teachings]


def _teaching(entry: KnowledgeEntry, normaliser: Normaliser, at: datetime) -> Teaching:
    problem, cause = normaliser.concept(entry.problem), normaliser.concept(entry.cause)
    solution = normaliser.concept(entry.solution) if entry.solution else None
    if problem is None or cause is None or (entry.solution and solution is None):
        written = ", ".join(f"{part}: {text}" for part, text in (
            ("problem", entry.problem), ("cause", entry.cause), ("solution", entry.solution))
            if text is not None)
        raise LanguageError(f"cannot read knowledge {{{written}}} as concepts")
    return Teaching(entry.taught_by, problem, cause, solution, at, tuple(entry.context),
                    relation=entry.relation or CONSEQUENCE)
