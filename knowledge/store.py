"""The knowledge base: one place that reads and writes people, the log and triples.

Every public write is one transaction; when a method returns, its change is committed (and, with
SQLite's synchronous=FULL, on disk). Callers acknowledge knowledge to people only after that.
"""

from __future__ import annotations

from collections.abc import Iterable
from collections.abc import Set as AbstractSet
from datetime import datetime

from sqlalchemy import Engine, func, select
from sqlalchemy.exc import SQLAlchemyError
from sqlalchemy.orm import Session, selectinload, sessionmaker

from apprentice.knowledge import models as m
from apprentice.knowledge.db import open_engine
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.records import Concept, Credit, Teaching, TripleRecord

__all__ = ["KnowledgeBase", "KnowledgeError"]


class KnowledgeBase:
    """Problem -> cause -> solution knowledge with provenance, over any SQLAlchemy URL."""

    def __init__(self, path_or_url: str) -> None:
        self.url = path_or_url
        self.engine: Engine = open_engine(path_or_url)
        self._sessions = sessionmaker(self.engine, expire_on_commit=False)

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

    def teach(self, teaching: Teaching) -> TripleRecord:
        """Commit a problem with its cause (and solution, if given) taught by one person.

        An existing triple with the same problem and cause is reused: a missing solution is
        filled in, the same solution gains support, and a different solution makes a new triple
        sharing problem and cause.
        """
        with self._write() as session:
            return self._teach_in(session, teaching)

    def _teach_in(self, session: Session, teaching: Teaching) -> TripleRecord:
        """Teach inside an open session (see `teach`)."""
        problem = _concept(session, teaching.problem, teaching, "problem")
        cause = _concept(session, teaching.cause, teaching, "cause")
        solution = (_concept(session, teaching.solution, teaching, "solution")
                    if teaching.solution else None)
        siblings = _siblings(session, problem, cause)
        triple = _matching_triple(siblings, solution)
        if triple is None:
            triple = m.Triple(problem=problem, cause=cause, solution=solution,
                              created_at=teaching.at)
            session.add(triple)
            if siblings:  # a new solution for a known problem keeps who taught the problem
                triple.provenance.extend(
                    m.Provenance(part=p.part, person=p.person, at=p.at,
                                 log_entry_id=p.log_entry_id)
                    for p in siblings[0].provenance if p.part in ("problem", "cause"))
        elif triple.solution is None and solution is not None:
            triple.solution = solution
        known = {c.tag for c in triple.contexts}
        triple.contexts.extend(m.TripleContext(tag=t) for t in teaching.contexts
                               if t not in known)
        _credit(session, triple, teaching)
        session.flush()
        return _record(triple)


    def teach_many(self, teachings: Iterable[Teaching]) -> int:
        """Commit many teachings in one transaction (suites, imports, benchmarks)."""
        count = 0
        with self._write() as session:
            for teaching in teachings:
                self._teach_in(session, teaching)
                count += 1
        return count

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
            return Concept(row.key, row.phrase, row.kind, row.subject) if row else None

    def forms(self, key: str) -> list[str]:
        """The surface forms people used for a concept."""
        with self._read() as session:
            query = select(m.ConceptForm.surface).join(m.Concept).where(m.Concept.key == key)
            return list(session.scalars(query.order_by(m.ConceptForm.id)))

    def log_entry(self, entry_id: int) -> tuple[str, str, datetime] | None:
        """(speaker, text, time) of one log entry."""
        with self._read() as session:
            entry = session.get(m.LogEntry, entry_id)
            return (entry.speaker, entry.text, entry.at) if entry else None

    def conversation_log(self, conversation_id: int) -> list[tuple[str, str, str, datetime]]:
        """(speaker, text, acts, time) of every entry of one conversation, in order."""
        with self._read() as session:
            query = select(m.LogEntry).where(m.LogEntry.conversation_id == conversation_id)
            return [(e.speaker, e.text, e.acts, e.at)
                    for e in session.scalars(query.order_by(m.LogEntry.id))]

    # -- sessions ---------------------------------------------------------------------------

    def _write(self) -> _Transaction:
        return _Transaction(self._sessions, write=True)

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


def _concept(session: Session, concept: Concept, teaching: Teaching, part: str) -> m.Concept:
    row = session.scalar(select(m.Concept).where(m.Concept.key == concept.key))
    if row is None:
        row = m.Concept(key=concept.key, phrase=concept.phrase, kind=concept.kind,
                        subject=concept.subject)
        session.add(row)
    seen = {f.surface for f in row.forms}
    for surface in (text for p, text in teaching.surfaces if p == part):
        if surface not in seen:
            row.forms.append(m.ConceptForm(surface=surface))
            seen.add(surface)
    return row


def _siblings(session: Session, problem: m.Concept, cause: m.Concept) -> list[m.Triple]:
    if problem.id is None or cause.id is None:
        return []
    return list(session.scalars(_triple_query().where(
        m.Triple.problem_id == problem.id, m.Triple.cause_id == cause.id,
        m.Triple.retracted_at.is_(None)).order_by(m.Triple.id)))


def _matching_triple(candidates: list[m.Triple], solution: m.Concept | None) -> m.Triple | None:
    if solution is None:
        return candidates[0] if candidates else None
    same = [t for t in candidates if t.solution_id is not None and t.solution_id == solution.id]
    open_ = [t for t in candidates if t.solution_id is None]
    found = same or open_
    return found[0] if found else None


def _credit(session: Session, triple: m.Triple, teaching: Teaching) -> None:
    person = _person(session, teaching.person, teaching.at)
    said = dict(teaching.said)
    credited = {(p.person.name, p.part) for p in triple.provenance}
    for part in teaching.supplied():
        if (teaching.person, part) in credited:
            continue
        triple.provenance.append(m.Provenance(part=part, person=person, at=teaching.at,
                                              log_entry_id=said.get(part)))


def _record(triple: m.Triple) -> TripleRecord:
    def concept(row: m.Concept | None) -> Concept | None:
        return Concept(row.key, row.phrase, row.kind, row.subject) if row is not None else None

    problem, cause = concept(triple.problem), concept(triple.cause)
    assert problem is not None and cause is not None
    credits = tuple(
        Credit(person=p.person.name, part=p.part, at=p.at,
               said=p.log_entry.text if p.log_entry is not None else None)
        for p in triple.provenance)
    return TripleRecord(
        id=triple.id, problem=problem, cause=cause, solution=concept(triple.solution),
        contexts=tuple(sorted(c.tag for c in triple.contexts)), created_at=triple.created_at,
        credits=credits, retracted_at=triple.retracted_at,
        retracted_reason=triple.retracted_reason)
