"""Moving learned knowledge between robots: export to JSON and import with provenance.

The file keeps everything that makes knowledge trustworthy: who taught each part, when, and in
which words, and who confirmed it. Import merges into what the robot already knows, in one
transaction, without duplicating: a triple it knows gains the credits and contexts it lacked,
a new one is added with its original people and times, and the rest is skipped with a reason.
Import merges through `KnowledgeBase.merge`, the same path by which the dialogue teaches, with
each credit's own person, time and words; this module reads and writes the database only through
the knowledge base. What comes from another robot is screened for safety by the language floor
(`apprentice kb import` hands its screen in as `vet`); without one, every concept is stored as
not screened yet, which counts as unsafe until the robot screens it.

A file is a claim, not a witness: every credit imported from one file counts as one source in
support (its channel is "import FILE"), however many people and confirmations it names, so an
edited export cannot outweigh what this robot's own visitors confirmed. An operator restoring
their own backup may vouch for it (`kb import --vouch`): then each credit keeps the source it
had where it was learned (its person, or its console session).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from pathlib import Path
from typing import Any

from apprentice.knowledge.documents import Limits, read_document, validate
from apprentice.knowledge.entries import EXPORT_FORMAT, EXPORT_VERSION, ExportFile
from apprentice.knowledge.errors import ExportFileError
from apprentice.knowledge.records import (
    CONSEQUENCE,
    IMPORTED,
    ORIGIN,
    UNSCREENED,
    Concept,
    Credit,
    Lesson,
    TripleRecord,
)
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError

FORMAT = EXPORT_FORMAT
VERSION = EXPORT_VERSION
# An export holds every triple a robot learned: larger than a hand-written file may be.
IMPORT_LIMITS = Limits(max_bytes=64_000_000, max_depth=20, max_values=4_000_000)


def _concept(concept: Concept | None, forms: dict[str, list[str]]) -> dict[str, Any] | None:
    if concept is None:
        return None
    return {"key": concept.key, "phrase": concept.phrase, "kind": concept.kind,
            "subject": concept.subject, "label": concept.label,
            "forms": forms.get(concept.key, [])}


def _triple(t: TripleRecord, forms: dict[str, list[str]]) -> dict[str, Any]:
    return {
        "id": t.id, "problem": _concept(t.problem, forms), "cause": _concept(t.cause, forms),
        "solution": _concept(t.solution, forms), "relation": t.relation,
        "contexts": list(t.contexts),
        "created_at": t.created_at.isoformat(),
        "retracted_at": t.retracted_at.isoformat() if t.retracted_at else None,
        "retracted_reason": t.retracted_reason,
        "credits": [{"person": c.person, "part": c.part, "at": c.at.isoformat(), "said": c.said,
                     "channel": c.channel} for c in t.credits]}


def export_knowledge(kb: KnowledgeBase, at: datetime) -> dict[str, Any]:
    """All triples (retracted ones marked as such) with their provenance, as JSON-ready data."""
    forms = kb.concept_forms()
    people = [{"name": name, "first_seen": since.isoformat()} for name, since in kb.people()]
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


Vet = Callable[[Sequence[Lesson]], list[Lesson]]
"""The safety screen over lessons: each concept flagged as it finds it (`nlp.safety.vet`)."""


def import_file(kb: KnowledgeBase, path: Path,
                progress: Callable[[int, int], None] | None = None,
                vet: Vet | None = None, vouched: bool = False) -> ImportReport:
    """Merge a file written by `export_file` into a knowledge base, in one transaction.

    `vet` screens the knowledge first; without it, it is stored as not screened yet. The
    file counts as one source named by its file name, unless `vouched` (see the module).

    Raises:
        KnowledgeError: (an ExportFileError, one line with the key path) the file cannot be
            read or is not a valid exported knowledge file; nothing is changed then.
    """
    data = read_document(path, IMPORT_LIMITS, error=ExportFileError, json_only=True)
    try:
        return import_knowledge(kb, data, progress, vet, None if vouched else path.name[:150])
    except ExportFileError as exc:  # checked there, before anything is written: name the file
        raise ExportFileError(str(path), exc.path, exc.why, exc.hint) from None


def import_knowledge(kb: KnowledgeBase, data: Any,
                     progress: Callable[[int, int], None] | None = None,
                     vet: Vet | None = None, source: str | None = "a file") -> ImportReport:
    """Merge exported knowledge (the data of an export file) into a knowledge base.

    Args:
        kb: Where it goes.
        data: What an export file holds.
        progress: Called with (merged so far, how many there are).
        vet: The safety screen; without it, the knowledge is stored as not screened yet.
        source: What every credit counts as in support ("import <source>"); None: each keeps
            the source the file says it had (an import an operator vouches for).
    """
    items = _validated(data)
    first_seen = {p["name"]: _time(p["first_seen"]) for p in data.get("people", [])
                  if isinstance(p, dict) and "name" in p and "first_seen" in p}
    # Knowledge retracted where it came from stays out; the rest merges in one transaction.
    channel = None if source is None else IMPORTED + source
    lessons = [_lesson(item, channel) for item in items if not item.get("retracted_at")]
    lessons = vet(lessons) if vet is not None else [_unscreened(lesson) for lesson in lessons]
    flagged = iter([_flag(lesson) for lesson in lessons])
    each = None if progress is None else (lambda done: progress(done, len(lessons)))
    merged = iter(kb.merge(lessons, first_seen=first_seen, keep_retractions=True,
                           progress=each))
    report = ImportReport()
    for item in items:
        what = _describe(item)
        if item.get("retracted_at"):
            report.skipped.append(f"{what} (retracted where it came from)")
            continue
        done, flag = next(merged), next(flagged)
        line = f"#{done.triple.id} {what}"
        if flag and flag != UNSCREENED:
            line += f" (never suggested: the safety screen flags it, {flag})"
        if done.outcome == "merged":
            line += f" (+ {', '.join(done.changes)})"
        elif done.outcome == "skipped":
            line += f" ({done.reason})"
        getattr(report, done.outcome).append(line)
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


def _describe(item: dict[str, Any]) -> str:
    solution = _concept_of(item["solution"]).label if item["solution"] else "?"
    arrow = "←" if item.get("relation") == ORIGIN else "→"
    return (f"{_concept_of(item['problem']).label} {arrow} {_concept_of(item['cause']).label} → "
            f"{solution}")


def _concept_of(part: dict[str, Any]) -> Concept:
    return Concept(part["key"], part["phrase"], part.get("kind", "verb"),
                   part.get("subject", ""), part.get("label") or "")


def _unscreened(lesson: Lesson) -> Lesson:
    """A lesson whose concepts the safety screen has not seen: unsafe until it has."""
    def mark(concept: Concept) -> Concept:
        return concept if concept.unsafe else replace(concept, unsafe=UNSCREENED)

    return replace(lesson, problem=mark(lesson.problem), cause=mark(lesson.cause),
                   solution=mark(lesson.solution) if lesson.solution else None)


def _flag(lesson: Lesson) -> str:
    parts = (lesson.problem, lesson.cause, lesson.solution)
    return next((c.unsafe for c in parts if c is not None and c.unsafe), "")


def _lesson(item: dict[str, Any], channel: str | None) -> Lesson:
    """One triple of the file as a lesson: its concepts, contexts and every credit as given,
    each counting as `channel` (else as the source the file gives it)."""
    parts = [item[p] for p in ("problem", "cause", "solution") if item[p] is not None]
    return Lesson(
        problem=_concept_of(item["problem"]), cause=_concept_of(item["cause"]),
        solution=_concept_of(item["solution"]) if item["solution"] else None,
        created_at=_time(item["created_at"]), contexts=tuple(item.get("contexts", [])),
        credits=tuple(Credit(c["person"], c["part"], _time(c["at"]), c.get("said"),
                             channel=channel or c.get("channel"))
                      for c in item["credits"]),
        forms=tuple((p["key"], f) for p in parts for f in p.get("forms", [])),
        relation=item.get("relation") or CONSEQUENCE)  # files from before 0009: consequences
