"""Moving learned knowledge between robots: export to JSON and import with provenance.

The file keeps everything that makes knowledge trustworthy: who taught each part, when, and in
which words, and who confirmed it. Import merges into what the robot already knows, in one
transaction, without duplicating: a triple it knows gains the credits and contexts it lacked,
a new one is added with its original people and times, and the rest is skipped with a reason.
Import writes through the models directly because the public `teach` would stamp every credit
with one person and one time.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from apprentice.knowledge import models as m
from apprentice.knowledge.documents import Limits, read_document, validate
from apprentice.knowledge.entries import EXPORT_FORMAT, EXPORT_VERSION, ExportFile
from apprentice.knowledge.errors import ExportFileError
from apprentice.knowledge.graph import concept_forms
from apprentice.knowledge.records import Concept, TripleRecord
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError

FORMAT = EXPORT_FORMAT
VERSION = EXPORT_VERSION
# An export holds every triple a robot learned: larger than a hand-written file may be.
IMPORT_LIMITS = Limits(max_bytes=64_000_000, max_depth=20, max_values=4_000_000)


def _concept(concept: Concept | None, forms: dict[str, list[str]]) -> dict[str, Any] | None:
    if concept is None:
        return None
    return {"key": concept.key, "phrase": concept.phrase, "kind": concept.kind,
            "subject": concept.subject, "forms": forms.get(concept.key, [])}


def _triple(t: TripleRecord, forms: dict[str, list[str]]) -> dict[str, Any]:
    return {
        "id": t.id, "problem": _concept(t.problem, forms), "cause": _concept(t.cause, forms),
        "solution": _concept(t.solution, forms), "contexts": list(t.contexts),
        "created_at": t.created_at.isoformat(),
        "retracted_at": t.retracted_at.isoformat() if t.retracted_at else None,
        "retracted_reason": t.retracted_reason,
        "credits": [{"person": c.person, "part": c.part, "at": c.at.isoformat(), "said": c.said}
                    for c in t.credits]}


def export_knowledge(kb: KnowledgeBase, at: datetime) -> dict[str, Any]:
    """All triples (retracted ones marked as such) with their provenance, as JSON-ready data."""
    forms = concept_forms(kb)
    with Session(kb.engine) as session:
        people = [{"name": p.name, "first_seen": p.first_seen.isoformat()}
                  for p in session.scalars(select(m.Person).order_by(m.Person.id))]
    return {"format": FORMAT, "version": VERSION, "exported_at": at.isoformat(),
            "people": people,
            "triples": [_triple(t, forms) for t in kb.triples(include_retracted=True)]}


def export_file(kb: KnowledgeBase, path: Path, at: datetime) -> int:
    """Write the knowledge to a JSON file; returns how many triples it holds."""
    data = export_knowledge(kb, at)
    path.write_text(json.dumps(data, ensure_ascii=False, indent=2) + "\n", encoding="utf-8")
    return len(data["triples"])


@dataclass
class ImportReport:
    """What an import did, one line per triple of the file."""

    added: list[str] = field(default_factory=list)
    merged: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    def text(self) -> str:
        """The report a person reads."""
        out = [f"added {len(self.added)}, merged {len(self.merged)}, "
               f"skipped {len(self.skipped)}"]
        out += [f"  added    {line}" for line in self.added]
        out += [f"  merged   {line}" for line in self.merged]
        out += [f"  skipped  {line}" for line in self.skipped]
        return "\n".join(out) + "\n"


def import_file(kb: KnowledgeBase, path: Path) -> ImportReport:
    """Merge a file written by `export_file` into a knowledge base, in one transaction.

    Raises:
        KnowledgeError: (an ExportFileError, one line with the key path) the file cannot be
            read or is not a valid exported knowledge file; nothing is changed then.
    """
    data = read_document(path, IMPORT_LIMITS, error=ExportFileError, json_only=True)
    try:
        return import_knowledge(kb, data)
    except ExportFileError as exc:  # checked there, before anything is written: name the file
        raise ExportFileError(str(path), exc.path, exc.why, exc.hint) from None


def import_knowledge(kb: KnowledgeBase, data: Any) -> ImportReport:
    """Merge exported knowledge (the data of an export file) into a knowledge base."""
    items = _validated(data)
    report = ImportReport()
    first_seen = {p["name"]: _time(p["first_seen"]) for p in data.get("people", [])
                  if isinstance(p, dict) and "name" in p and "first_seen" in p}
    with Session(kb.engine) as session, session.begin():
        target = _Target(session, first_seen)
        for item in items:
            outcome, line = _merge(target, item)
            getattr(report, outcome).append(line)
    return report


def _time(text: str) -> datetime:
    try:
        return datetime.fromisoformat(text)
    except (TypeError, ValueError) as exc:
        raise KnowledgeError(f"not a time: {text!r}") from exc


def _validated(data: Any, file: str = "the exported knowledge") -> list[dict[str, Any]]:
    """The triples of exported knowledge, checked against the export schema, as plain data.

    Raises:
        ExportFileError: (a KnowledgeError) for the first problem, with its key path.
    """
    export = validate(ExportFile, data, file, error=ExportFileError, quote_hint=False)
    return [triple.model_dump() for triple in export.triples]


class _Target:
    """The receiving database inside the import's transaction, with its lookups."""

    def __init__(self, session: Session, first_seen: dict[str, datetime]) -> None:
        self.session = session
        self.first_seen = first_seen
        self.conversations: dict[str, m.Conversation] = {}

    def person(self, name: str, at: datetime) -> m.Person:
        row = self.session.scalar(select(m.Person).where(m.Person.name == name))
        if row is None:
            row = m.Person(name=name, first_seen=min(self.first_seen.get(name, at), at))
            self.session.add(row)
        return row

    def concept(self, data: dict[str, Any] | None) -> m.Concept | None:
        if data is None:
            return None
        row = self.session.scalar(select(m.Concept).where(m.Concept.key == data["key"]))
        if row is None:  # a concept known here keeps its own phrase; only forms are added
            row = m.Concept(key=data["key"], phrase=data["phrase"],
                            kind=data.get("kind", "verb"), subject=data.get("subject", ""))
            self.session.add(row)
        known = {f.surface for f in row.forms}
        row.forms.extend(m.ConceptForm(surface=s) for s in dict.fromkeys(data.get("forms", []))
                         if s not in known)
        return row

    def said(self, person: m.Person, text: str | None, at: datetime) -> m.LogEntry | None:
        """A log entry for an imported utterance, so `kb show` can quote it."""
        if not text:
            return None
        conversation = self.conversations.get(person.name)
        if conversation is None:  # one conversation per person holds what an import quotes
            conversation = m.Conversation(person=person, started_at=at)
            self.session.add(conversation)
            self.session.flush()
            self.conversations[person.name] = conversation
        entry = m.LogEntry(conversation_id=conversation.id, speaker=person.name, text=text,
                           acts="imported", at=at)
        self.session.add(entry)
        return entry

    def siblings(self, problem: m.Concept, cause: m.Concept) -> list[m.Triple]:
        """Triples here with this problem and cause, retracted ones too, oldest first."""
        if problem.id is None or cause.id is None:
            return []
        return list(self.session.scalars(select(m.Triple).where(
            m.Triple.problem_id == problem.id, m.Triple.cause_id == cause.id)
            .order_by(m.Triple.id)))


def _describe(item: dict[str, Any]) -> str:
    def label(part: dict[str, Any]) -> str:
        return Concept(part["key"], part["phrase"], part.get("kind", "verb"),
                       part.get("subject", "")).label

    solution = label(item["solution"]) if item["solution"] else "?"
    return f"{label(item['problem'])} → {label(item['cause'])} → {solution}"


def _merge(target: _Target, item: dict[str, Any]) -> tuple[str, str]:
    """Merge one triple of the file; returns (added|merged|skipped, report line)."""
    problem, cause = target.concept(item["problem"]), target.concept(item["cause"])
    solution = target.concept(item["solution"])
    assert problem is not None and cause is not None
    target.session.flush()  # concepts get ids, so siblings can be looked up
    siblings = target.siblings(problem, cause)
    same = [t for t in siblings if t.solution_id == (solution.id if solution else None)]
    what = _describe(item)
    if item.get("retracted_at"):
        return "skipped", f"{what} (retracted where it came from)"
    if same and all(t.retracted_at is not None for t in same):
        # Someone here decided this was wrong; another robot's copy does not overrule that.
        return "skipped", f"#{same[0].id} {what} (retracted here)"
    same = [t for t in same if t.retracted_at is None]
    # As `teach` does: an unsolved triple here takes the solution; an unsolved one from the
    # file adds its credits to the first triple here with that problem and cause.
    open_ = [t for t in siblings if t.solution_id is None and t.retracted_at is None]
    active = [t for t in siblings if t.retracted_at is None]
    candidates = same or (open_ if solution else active)
    triple = candidates[0] if candidates else None
    if triple is None:
        triple = m.Triple(problem=problem, cause=cause, solution=solution,
                          created_at=_time(item["created_at"]))
        target.session.add(triple)
        _add_details(target, triple, item)
        target.session.flush()
        return "added", f"#{triple.id} {what}"
    changes = _add_details(target, triple, item)
    if triple.solution_id is None and solution is not None:
        triple.solution = solution
        changes.insert(0, "its solution")
    target.session.flush()
    if not changes:
        return "skipped", f"#{triple.id} {what} (already known)"
    return "merged", f"#{triple.id} {what} (+ {', '.join(changes)})"


def _add_details(target: _Target, triple: m.Triple, item: dict[str, Any]) -> list[str]:
    """Add the contexts and credits of a file triple that this triple lacks; say which."""
    changes = []
    known = {c.tag for c in triple.contexts}
    new_tags = [t for t in dict.fromkeys(item.get("contexts", [])) if t not in known]
    triple.contexts.extend(m.TripleContext(tag=t) for t in new_tags)
    changes += [f"context {t}" for t in new_tags]
    have = {(p.person.name, p.part, p.at) for p in triple.provenance}
    taught = {(p.person.name, p.part) for p in triple.provenance if p.part != "confirmation"}
    for credit in item["credits"]:
        at, who, part = _time(credit["at"]), credit["person"], credit["part"]
        # A person is credited once per part taught (as `teach` does); confirmations are
        # events, told apart by their time.
        if (who, part, at) in have or (part != "confirmation" and (who, part) in taught):
            continue
        person = target.person(who, at)
        triple.provenance.append(m.Provenance(
            part=part, person=person, at=at, log_entry=target.said(person, credit.get("said"), at)))
        have.add((who, part, at))
        taught.add((who, part))
        changes.append(f"{part} by {who}")
    return changes
