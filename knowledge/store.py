"""The knowledge base: one place that reads and writes people, the log and triples.

Every public write is one transaction; when a method returns, its change is committed (and, with
SQLite's synchronous=FULL, on disk). Callers acknowledge knowledge to people only after that.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from collections.abc import Set as AbstractSet
from datetime import datetime

from sqlalchemy import Engine, func, select
from sqlalchemy.exc import SQLAlchemyError
from sqlalchemy.orm import Session, selectinload, sessionmaker

from apprentice.knowledge import models as m
from apprentice.knowledge.db import open_engine, writer
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.records import (
    UNSCREENED,
    Concept,
    Credit,
    Lesson,
    Merged,
    Teaching,
    TripleRecord,
)

__all__ = ["KnowledgeBase", "KnowledgeError"]


class KnowledgeBase:
    """Problem -> cause -> solution knowledge with provenance, over any SQLAlchemy URL."""

    def __init__(self, path_or_url: str, robot: str | None = None) -> None:
        """Open a knowledge base; `robot` names the robot whose learning it records."""
        self.url, self.robot = path_or_url, robot
        self.engine: Engine = open_engine(path_or_url)
        self._sessions = sessionmaker(self.engine, expire_on_commit=False)
        self._writes = sessionmaker(writer(self.engine, robot), expire_on_commit=False)

    def close(self) -> None:
        """Release all database connections."""
        self.engine.dispose()

    # -- people, conversations, log ----------------------------------------------------------

    def start_conversation(self, person: str, at: datetime) -> int:
        """Open a conversation with a person (created on first sight); returns its id."""
        with self._write() as session:
            conversation = m.Conversation(person=_person(session, person, at), started_at=at)
            session.add(conversation)
            session.flush()
            return conversation.id

    def log(self, conversation_id: int, speaker: str, text: str, acts: Iterable[str],
            at: datetime) -> int:
        """Append an utterance or a reply to the log; returns the entry id."""
        with self._write() as session:
            entry = m.LogEntry(conversation_id=conversation_id, speaker=speaker, text=text,
                               acts=" ".join(acts), at=at)
            session.add(entry)
            session.flush()
            return entry.id

    # -- learning ---------------------------------------------------------------------------
    # Every way of learning goes through `merge`: the dialogue's teachings (`teach`), knowledge
    # pre-taught for suites and scenarios (`teach_many`) and imported knowledge.

    def teach(self, teaching: Teaching) -> TripleRecord:
        """Commit a problem with its cause (and solution, if given) taught by one person.

        An existing triple with the same problem and cause is reused: a missing solution is
        filled in, the same solution gains support, and a different solution makes a new triple
        sharing problem and cause (see `merge`).
        """
        [merged] = self.merge([teaching.lesson()])
        return merged.triple

    def teach_many(self, teachings: Iterable[Teaching]) -> list[Merged]:
        """Commit many teachings in one transaction (suites, scenarios, benchmarks)."""
        return self.merge(t.lesson() for t in teachings)

    def merge(self, lessons: Iterable[Lesson], *, first_seen: Mapping[str, datetime] = {},
              keep_retractions: bool = False,
              progress: Callable[[int], None] | None = None) -> list[Merged]:
        """Merge lessons into what the knowledge base knows, in one transaction.

        A lesson joins the oldest active triple with its problem, cause and solution; without
        one, an active triple with its problem and cause and no solution yet takes the solution
        (a lesson without a solution joins the first with its problem and cause). Otherwise it
        becomes a new triple, which keeps who taught that problem and cause here. A triple
        gains the contexts it lacked and the lesson's credits: a person is credited once per
        part taught; confirmations are events, told apart by their time.

        Args:
            lessons: what to merge, in order.
            first_seen: since when people were known where the lessons come from.
            keep_retractions: leave knowledge retracted here retracted (imports: another
                robot's copy does not overrule a decision made here). Otherwise retracted
                triples are not matched, and a person teaching it again makes a new one.
            progress: Called with how many lessons are merged so far (not yet committed).

        Returns:
            One outcome per lesson, in order.
        """
        with self._write() as session:
            merger = _Merger(session, first_seen, keep_retractions)
            done = []
            for lesson in lessons:
                done.append(merger.merge(lesson))
                if progress is not None:
                    progress(len(done))
            return done

    def confirm(self, triple_id: int, person: str, at: datetime,
                log_entry_id: int | None = None) -> TripleRecord:
        """Record that a person confirmed a triple (thanked the robot for its suggestion)."""
        with self._write() as session:
            triple = _get(session, triple_id)
            triple.provenance.append(m.Provenance(part="confirmation", at=at,
                                                  person=_person(session, person, at),
                                                  log_entry_id=log_entry_id))
            session.flush()
            return _record(triple)

    def retract(self, triple_id: int, at: datetime, reason: str = "") -> TripleRecord:
        """Retract a triple: it stays in the log as retracted and is no longer compiled."""
        with self._write() as session:
            triple = _get(session, triple_id)
            triple.retracted_at = at
            triple.retracted_reason = reason or "retracted"
            session.flush()
            return _record(triple)

    # -- reading ----------------------------------------------------------------------------

    def triples(self, include_retracted: bool = False) -> list[TripleRecord]:
        """All triples, oldest first."""
        with self._read() as session:
            query = _triple_query()
            if not include_retracted:
                query = query.where(m.Triple.retracted_at.is_(None))
            return [_record(t) for t in session.scalars(query.order_by(m.Triple.id))]

    def triple(self, triple_id: int) -> TripleRecord:
        """One triple by id (retracted ones included)."""
        with self._read() as session:
            return _record(_get(session, triple_id))

    def count(self) -> int:
        """The number of active triples."""
        with self._read() as session:
            query = select(func.count()).select_from(m.Triple)
            return int(session.scalar(query.where(m.Triple.retracted_at.is_(None))) or 0)

    def version(self) -> tuple[int, int]:
        """A cheap mark of the knowledge's state: (newest provenance id, retracted count).

        Every teaching and confirmation adds provenance and every retraction counts, so two
        equal versions mean nothing changed, whichever process wrote.
        """
        with self._read() as session:
            newest = session.scalar(select(func.max(m.Provenance.id))) or 0
            retracted = session.scalar(select(func.count()).select_from(m.Triple).where(
                m.Triple.retracted_at.is_not(None))) or 0
            return int(newest), int(retracted)

    def retracted_ids(self) -> set[int]:
        """The ids of every retracted triple."""
        with self._read() as session:
            return set(session.scalars(select(m.Triple.id).where(
                m.Triple.retracted_at.is_not(None))))

    def changed_since(self, newest_provenance: int, ids: AbstractSet[int] = frozenset(),
                      skip: AbstractSet[int] = frozenset()) -> list[TripleRecord]:
        """The triples with provenance newer than an id, plus `ids`, less `skip`."""
        with self._read() as session:
            found = set(session.scalars(select(m.Provenance.triple_id).where(
                m.Provenance.id > newest_provenance))) | set(ids)
            found -= set(skip)
            if not found:
                return []
            query = _triple_query().where(m.Triple.id.in_(found)).order_by(m.Triple.id)
            return [_record(t) for t in session.scalars(query)]

    def concept(self, key: str) -> Concept | None:
        """The stored concept with this canonical key, if any."""
        with self._read() as session:
            row = session.scalar(select(m.Concept).where(m.Concept.key == key))
            return _concept_record(row) if row else None

    def people(self) -> list[tuple[str, datetime]]:
        """Everyone the knowledge base knows, with when they were first seen, oldest first."""
        with self._read() as session:
            return [(p.name, p.first_seen)
                    for p in session.scalars(select(m.Person).order_by(m.Person.id))]

    def concept_forms(self) -> dict[str, list[str]]:
        """Every concept key with the surface forms people used for it, in one query."""
        with self._read() as session:
            rows = session.execute(select(m.Concept.key, m.ConceptForm.surface)
                                   .join(m.ConceptForm).order_by(m.ConceptForm.id))
            forms: dict[str, list[str]] = {}
            for key, surface in rows:
                forms.setdefault(key, []).append(surface)
            return forms

    def forms(self, key: str) -> list[str]:
        """The surface forms people used for a concept."""
        with self._read() as session:
            query = select(m.ConceptForm.surface).join(m.Concept).where(m.Concept.key == key)
            return list(session.scalars(query.order_by(m.ConceptForm.id)))

    # -- the safety screen's verdicts --------------------------------------------------------

    def unscreened(self) -> list[Concept]:
        """The concepts the safety screen has not seen yet (learned before it existed, or
        imported without it); they count as unsafe until `mark_screened`."""
        with self._read() as session:
            query = select(m.Concept).where(m.Concept.unsafe == UNSCREENED)
            return [_concept_record(row) for row in session.scalars(query.order_by(m.Concept.id))]

    def mark_screened(self, verdicts: Mapping[str, str]) -> None:
        """Store the safety screen's verdicts: concept key -> why it is flagged, "" if safe."""
        with self._write() as session:
            rows = session.scalars(select(m.Concept).where(m.Concept.key.in_(list(verdicts))))
            for row in rows:
                row.unsafe = verdicts[row.key]

    # -- sessions ---------------------------------------------------------------------------

    def _write(self) -> _Transaction:
        return _Transaction(self._writes, write=True)

    def _read(self) -> _Transaction:
        return _Transaction(self._sessions, write=False)


class _Transaction:
    """A session that commits on success and turns database errors into KnowledgeError."""

    def __init__(self, factory: sessionmaker[Session], write: bool) -> None:
        self._factory = factory
        self._write = write
        self._session: Session | None = None

    def __enter__(self) -> Session:
        self._session = self._factory()
        return self._session

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 _tb: object) -> None:
        session = self._session
        assert session is not None
        try:
            if kind is None and self._write:
                session.commit()
            elif kind is not None:
                session.rollback()
        except SQLAlchemyError as exc:
            session.rollback()
            raise KnowledgeError(f"the knowledge base could not save: {exc.__class__.__name__}") \
                from exc
        finally:
            session.close()
        if isinstance(error, SQLAlchemyError):
            raise KnowledgeError(f"the knowledge base failed: {error.__class__.__name__}") \
                from error


def _triple_query():  # type: ignore[no-untyped-def]
    return select(m.Triple).options(
        selectinload(m.Triple.problem), selectinload(m.Triple.cause),
        selectinload(m.Triple.solution), selectinload(m.Triple.contexts),
        selectinload(m.Triple.provenance).selectinload(m.Provenance.person),
        selectinload(m.Triple.provenance).selectinload(m.Provenance.log_entry),
    )


def _get(session: Session, triple_id: int) -> m.Triple:
    triple = session.scalar(_triple_query().where(m.Triple.id == triple_id))
    if triple is None:
        raise KnowledgeError(f"there is no triple with id {triple_id}")
    return triple


def _person(session: Session, name: str, at: datetime) -> m.Person:
    person = session.scalar(select(m.Person).where(m.Person.name == name))
    if person is None:
        person = m.Person(name=name, first_seen=at)
        session.add(person)
    return person


class _Merger:
    """Merges lessons inside one open transaction (see `KnowledgeBase.merge`)."""

    def __init__(self, session: Session, first_seen: Mapping[str, datetime],
                 keep_retractions: bool) -> None:
        self.session = session
        self.first_seen = first_seen
        self.keep_retractions = keep_retractions
        self.quoted: dict[str, m.Conversation] = {}  # per person: what lessons quote

    def merge(self, lesson: Lesson) -> Merged:
        forms: dict[str, list[str]] = {}
        for key, surface in lesson.forms:
            forms.setdefault(key, []).append(surface)
        problem = self.concept(lesson.problem, forms)
        cause = self.concept(lesson.cause, forms)
        solution = self.concept(lesson.solution, forms) if lesson.solution else None
        self.session.flush()  # concepts get ids, so triples with them can be looked up
        siblings = self.siblings(problem, cause)
        wanted = solution.id if solution is not None else None
        same = [t for t in siblings if t.solution_id == wanted]
        if self.keep_retractions and same and all(t.retracted_at is not None for t in same):
            return Merged("skipped", _record(same[0]), reason="retracted here")
        active = [t for t in siblings if t.retracted_at is None]
        same = [t for t in same if t.retracted_at is None]
        unsolved = [t for t in active if t.solution_id is None]
        found = same or (unsolved if solution is not None else active)
        if not found:
            triple = m.Triple(problem=problem, cause=cause, solution=solution,
                              created_at=lesson.created_at)
            self.session.add(triple)
            if active:  # a new solution for a known problem keeps who taught the problem
                triple.provenance.extend(
                    m.Provenance(part=p.part, person=p.person, at=p.at,
                                 log_entry_id=p.log_entry_id)
                    for p in active[0].provenance if p.part in ("problem", "cause"))
            self.details(triple, lesson)
            self.session.flush()
            return Merged("added", _record(triple))
        triple = found[0]
        changes = self.details(triple, lesson)
        if triple.solution is None and solution is not None:
            triple.solution = solution
            changes.insert(0, "its solution")
        self.session.flush()
        if not changes:
            return Merged("skipped", _record(triple), reason="already known")
        return Merged("merged", _record(triple), tuple(changes))

    def person(self, name: str, at: datetime) -> m.Person:
        return _person(self.session, name, min(self.first_seen.get(name, at), at))

    def concept(self, concept: Concept, forms: Mapping[str, Sequence[str]]) -> m.Concept:
        """The row of a concept: one known here keeps its phrase; forms are added."""
        row = self.session.scalar(select(m.Concept).where(m.Concept.key == concept.key))
        if row is None:
            row = m.Concept(key=concept.key, phrase=concept.phrase, kind=concept.kind,
                            subject=concept.subject, label=concept.label,
                            unsafe=concept.unsafe)
            self.session.add(row)
        elif concept.unsafe and row.unsafe != concept.unsafe:
            row.unsafe = concept.unsafe  # a flag is never lifted by knowledge merged later
        known = {f.surface for f in row.forms}
        for surface in dict.fromkeys(forms.get(concept.key, ())):
            if surface not in known:
                row.forms.append(m.ConceptForm(surface=surface))
                known.add(surface)
        return row

    def siblings(self, problem: m.Concept, cause: m.Concept) -> list[m.Triple]:
        """The triples with this problem and cause, retracted ones too, oldest first."""
        if problem.id is None or cause.id is None:
            return []
        return list(self.session.scalars(_triple_query().where(
            m.Triple.problem_id == problem.id, m.Triple.cause_id == cause.id)
            .order_by(m.Triple.id)))

    def details(self, triple: m.Triple, lesson: Lesson) -> list[str]:
        """Add the contexts and credits of a lesson that a triple lacks; say which."""
        changes = []
        known = {c.tag for c in triple.contexts}
        new_tags = [t for t in dict.fromkeys(lesson.contexts) if t not in known]
        triple.contexts.extend(m.TripleContext(tag=t) for t in new_tags)
        changes += [f"context {t}" for t in new_tags]
        have = {(p.person.name, p.part, p.at) for p in triple.provenance}
        taught = {(p.person.name, p.part) for p in triple.provenance if p.part != "confirmation"}
        logged = dict(lesson.logged)
        for credit in lesson.credits:
            who, part, at = credit.person, credit.part, credit.at
            if (who, part, at) in have or (part != "confirmation" and (who, part) in taught):
                continue
            person = self.person(who, at)
            provenance = m.Provenance(part=part, person=person, at=at)
            if part in logged:
                provenance.log_entry_id = logged[part]
            else:
                provenance.log_entry = self.said(person, credit.said, at)
            triple.provenance.append(provenance)
            have.add((who, part, at))
            taught.add((who, part))
            changes.append(f"{part} by {who}")
        return changes

    def said(self, person: m.Person, text: str | None, at: datetime) -> m.LogEntry | None:
        """A log entry for an utterance a lesson quotes, so `kb show` can quote it too."""
        if not text:
            return None
        conversation = self.quoted.get(person.name)
        if conversation is None:  # one conversation per person holds what is quoted
            conversation = m.Conversation(person=person, started_at=at)
            self.session.add(conversation)
            self.session.flush()
            self.quoted[person.name] = conversation
        entry = m.LogEntry(conversation_id=conversation.id, speaker=person.name, text=text,
                           acts="imported", at=at)
        self.session.add(entry)
        return entry


def _concept_record(row: m.Concept) -> Concept:
    return Concept(row.key, row.phrase, row.kind, row.subject, row.label, row.unsafe)


def _record(triple: m.Triple) -> TripleRecord:
    def concept(row: m.Concept | None) -> Concept | None:
        return _concept_record(row) if row is not None else None

    problem, cause = concept(triple.problem), concept(triple.cause)
    assert problem is not None and cause is not None
    credits = tuple(
        Credit(person=p.person.name, part=p.part, at=p.at,
               said=p.log_entry.text if p.log_entry is not None else None, robot=p.robot)
        for p in triple.provenance)
    return TripleRecord(
        id=triple.id, problem=problem, cause=cause, solution=concept(triple.solution),
        contexts=tuple(sorted(c.tag for c in triple.contexts)), created_at=triple.created_at,
        credits=credits, retracted_at=triple.retracted_at,
        retracted_reason=triple.retracted_reason)
