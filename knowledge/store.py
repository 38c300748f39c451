"""The knowledge base: one place that reads and writes people, the log and triples.

Every public write is one transaction; when a method returns, its change is committed (and, with
SQLite's synchronous=FULL, on disk). Callers acknowledge knowledge to people only after that.

The store speaks SQLAlchemy Core, not the ORM: the models (`knowledge.models`) define the
schema, and every read and write is a plain statement. A teaching step is a handful of
statements; merging many lessons reads what they touch once, into dicts, and writes with one
executemany per table; a confirmation inserts one row.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import replace
from datetime import datetime
from typing import Any, TypeVar

from sqlalchemy import (
    ColumnElement,
    Connection,
    Engine,
    Table,
    and_,
    bindparam,
    delete,
    distinct,
    exists,
    func,
    insert,
    or_,
    select,
    update,
)
from sqlalchemy.dialects import postgresql, sqlite
from sqlalchemy.exc import SQLAlchemyError

from apprentice.knowledge import models as m
from apprentice.knowledge.changes import ChangeFeed
from apprentice.knowledge.db import appender, open_engine, writer
from apprentice.knowledge.errors import Declined, KnowledgeError
from apprentice.knowledge.faults import FileWatch, knowledge_fault
from apprentice.knowledge.records import (
    CONSEQUENCE,
    UNSCREENED,
    Concept,
    Credit,
    Equivalence,
    Erasure,
    Lesson,
    Merged,
    News,
    RuleTable,
    Teaching,
    TripleRecord,
    support_of,
)
from apprentice.knowledge.text import bounded
from apprentice.knowledge.trust import WINDOW, TrustPolicy

__all__ = ["KnowledgeBase", "KnowledgeError"]

_TABLES = m.Base.metadata.tables
PERSON: Table = _TABLES["person"]
# The databases whose INSERT can skip a row that exists (ON CONFLICT DO NOTHING).
_UPSERTS: dict[str, Callable[[Table], Any]] = {"postgresql": postgresql.insert,
                                               "sqlite": sqlite.insert}
CONVERSATION: Table = _TABLES["conversation"]
LOG: Table = _TABLES["log_entry"]
CONCEPT: Table = _TABLES["concept"]
FORM: Table = _TABLES["concept_form"]
TRIPLE: Table = _TABLES["triple"]
CONTEXT: Table = _TABLES["triple_context"]
PROVENANCE: Table = _TABLES["provenance"]
EQUIVALENCE: Table = _TABLES["concept_equivalence"]
# What changes whenever knowledge changes, in one row: the newest provenance, the retracted
# count, the learned phrases' count and newest id (a log entry changes none of them).
MARKS = select(select(func.max(PROVENANCE.c.id)).scalar_subquery(),
               select(func.count()).select_from(TRIPLE).where(
                   TRIPLE.c.retracted_at.is_not(None)).scalar_subquery(),
               select(func.count()).select_from(EQUIVALENCE).scalar_subquery(),
               select(func.max(EQUIVALENCE.c.id)).scalar_subquery())
CHUNK = 400  # values per IN list (SQLite allows 32,766 bound parameters, old builds 999)

_T = TypeVar("_T")


class KnowledgeBase:
    """Problem -> cause -> solution knowledge with provenance, over any SQLAlchemy URL."""

    def __init__(self, path_or_url: str, robot: str | None = None, channel: str | None = None,
                 trust: TrustPolicy | None = None) -> None:
        """Open a knowledge base.

        Args:
            path_or_url: A SQLite file or any SQLAlchemy URL.
            robot: The robot whose learning it records.
            channel: The source everything taught or confirmed here counts as, when not its
                person (one console session: names typed at it are one source).
            trust: The trust policy `teach` and `confirm` apply (knowledge/trust.py); None
                applies none (suites' pre-teaching, imports and commands merge directly).
        """
        self.url, self.robot, self.channel, self.trust = path_or_url, robot, channel, trust
        self.engine: Engine = open_engine(path_or_url)
        self._writer = writer(self.engine, robot)
        self._appender = appender(self.engine)
        self._watch = FileWatch(self.engine)  # a file deleted while open is not written to

    def close(self) -> None:
        """Release all database connections."""
        self.engine.dispose()
        self._appender.dispose()

    # -- people, conversations, log ----------------------------------------------------------

    def start_conversation(self, person: str, at: datetime) -> int:
        """Open a conversation with a person (created on first sight); returns its id.

        Like the log, it takes no write lock: on a fleet a visitor's first turn never waits
        for the other robots' teaching (the person row is created race-free, `_person_id`).
        """
        with _Transaction(self._appender, write=True, watch=self._watch) as connection:
            person_id = _person_id(connection, person, at)
            return _inserted(connection, CONVERSATION,
                             [{"person_id": person_id, "started_at": at}])[0]

    def log(self, conversation_id: int, speaker: str, text: str, acts: Iterable[str],
            at: datetime) -> int:
        """Append an utterance or a reply to the log; returns the entry id.

        The commit does not wait for the disk (see `knowledge.db.appender`); the next commit of
        knowledge does, and makes the entry durable with it.
        """
        with _Transaction(self._appender, write=True, watch=self._watch) as connection:
            return _inserted(connection, LOG, [{
                "conversation_id": conversation_id, "speaker": speaker, "text": bounded(text),
                "acts": " ".join(acts), "at": at}])[0]

    # -- privacy: how long the log is kept, and forgetting a person ----------------------------

    def prune_log(self, before: datetime) -> int:
        """Delete the log entries older than `before` (the retention setting), and the
        conversations they leave empty; returns how many entries were deleted.

        Credits that quoted a deleted entry keep who and when, not the words.
        """
        with self._write() as connection:
            old = select(LOG.c.id).where(LOG.c.at < before)
            if connection.scalar(old.limit(1)) is None:
                return 0
            return _remove_entries(connection, LOG.c.at < before, CONVERSATION.c.started_at
                                   < before)

    def erase_person(self, name: str, dry_run: bool = False) -> Erasure | None:
        """Erase what a person said and their name; None if no one has that name.

        Their log entries and conversations (what they said, and the robot's replies to them)
        are deleted; their person row is renamed to an anonymous marker ("someone #4"), so
        the triples they taught or confirmed keep their support, credited to the marker.
        What they taught stays knowledge. With `dry_run`, nothing changes: the answer says
        what would be erased.
        """
        with (self._read() if dry_run else self._write()) as connection:
            person_id = connection.scalar(select(PERSON.c.id).where(PERSON.c.name == name))
            if person_id is None:
                return None
            theirs = select(CONVERSATION.c.id).where(CONVERSATION.c.person_id == person_id)
            said = LOG.c.conversation_id.in_(theirs)  # their words and the replies to them
            entries = int(connection.scalar(select(func.count()).where(said)) or 0)
            conversations = int(connection.scalar(
                select(func.count()).select_from(theirs.subquery())) or 0)
            triples = int(connection.scalar(select(func.count(distinct(PROVENANCE.c.triple_id)))
                                            .where(PROVENANCE.c.person_id == person_id)) or 0)
            marker = _marker(connection, person_id)
            if not dry_run:
                _remove_entries(connection, said, CONVERSATION.c.person_id == person_id)
                connection.execute(update(PERSON).where(PERSON.c.id == person_id)
                                   .values(name=marker))
            return Erasure(name, marker, entries, conversations, triples)

    # -- learning ---------------------------------------------------------------------------
    # Every way of learning goes through `merge`: the dialogue's teachings (`teach`), knowledge
    # pre-taught for suites and scenarios (`teach_many`) and imported knowledge.

    def teach(self, teaching: Teaching) -> TripleRecord:
        """Commit a problem with its cause (and solution, if given) taught by one person.

        An existing triple with the same problem and cause is reused: a missing solution is
        filled in, the same solution gains support, and a different solution makes a new triple
        sharing problem and cause (see `merge`).
        """
        lesson = teaching.lesson()
        with self._write() as connection:
            if self.trust is not None:
                self._admit(connection, teaching)
            [merged] = _Merger(connection, {}, False, self.robot, self.channel).run([lesson],
                                                                                    None)
            return merged.triple

    def _admit(self, connection: Connection, teaching: Teaching) -> None:
        """Raise `Declined` when the trust policy does not let this teaching be learned: a
        banned person, or a source that taught `teachings_per_hour` other triples in the last
        hour (completing a triple it is teaching now is never refused)."""
        policy, person = self.trust, teaching.person
        assert policy is not None
        if policy.is_banned(person):
            raise Declined("banned", person)
        if not policy.teachings_per_hour or policy.is_trusted(person):
            return
        p, t = PROVENANCE.c, TRIPLE.c
        source = (p.channel == self.channel if self.channel else and_(
            p.channel.is_(None), p.person_id == select(PERSON.c.id).where(
                PERSON.c.name == person).scalar_subquery()))
        recent = connection.execute(
            select(p.triple_id, t.problem_id, t.cause_id).distinct()
            .join(TRIPLE, TRIPLE.c.id == p.triple_id)
            .where(source, p.part.in_(("problem", "cause", "solution")),
                   p.at > teaching.at - WINDOW)).all()
        if len(recent) < policy.teachings_per_hour:
            return
        ids = dict(connection.execute(select(CONCEPT.c.key, CONCEPT.c.id).where(
            CONCEPT.c.key.in_((teaching.problem.key, teaching.cause.key)))).all())
        pair = (ids.get(teaching.problem.key), ids.get(teaching.cause.key))
        if pair not in {(problem, cause) for _, problem, cause in recent}:
            raise Declined("limited", person)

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

        One lesson or a hundred thousand cost about the same number of statements: what the
        lessons touch (their concepts, people, and the triples with their problem and cause)
        is read once, the lessons are merged in memory, in order, and the new rows are written
        with one executemany per table.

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
        with self._write() as connection:
            merger = _Merger(connection, first_seen, keep_retractions, self.robot,
                             self.channel)
            return merger.run(list(lessons), progress)

    def confirm(self, triple_id: int, person: str, at: datetime,
                log_entry_id: int | None = None) -> TripleRecord:
        """Record that a person confirmed a triple (thanked the robot for its suggestion)."""
        if self.trust is not None and self.trust.is_banned(person):
            raise Declined("banned", person)
        with self._write() as connection:
            triple = _get(connection, triple_id)
            person_id = _person_id(connection, person, at)
            connection.execute(insert(PROVENANCE), {
                "triple_id": triple_id, "part": "confirmation", "person_id": person_id,
                "at": at, "log_entry_id": log_entry_id, "channel": self.channel})
            said = None
            if log_entry_id is not None:
                said = connection.scalar(select(LOG.c.text).where(LOG.c.id == log_entry_id))
            credit = Credit(person=person, part="confirmation", at=at, said=said,
                            robot=self.robot, channel=self.channel)
            confirmed = replace(triple, credits=triple.credits + (credit,))
            if confirmed.support != triple.support:  # a source new to it: the kept count
                connection.execute(update(TRIPLE).where(TRIPLE.c.id == triple_id).values(
                    support=confirmed.support))
            return confirmed

    def approve(self, triple_id: int, by: str, at: datetime) -> TripleRecord:
        """Record that an operator reviewed a triple and approved it (`kb approve`)."""
        with self._write() as connection:
            triple = _get(connection, triple_id)
            connection.execute(update(TRIPLE).where(TRIPLE.c.id == triple_id).values(
                approved_at=at, approved_by=by))
            return replace(triple, approved_at=at, approved_by=by)

    def retract(self, triple_id: int, at: datetime, reason: str = "") -> TripleRecord:
        """Retract a triple: it stays in the log as retracted and is no longer compiled."""
        with self._write() as connection:
            triple = _get(connection, triple_id)
            reason = bounded(reason or "retracted", 500)
            connection.execute(update(TRIPLE).where(TRIPLE.c.id == triple_id).values(
                retracted_at=at, retracted_reason=reason))
            return replace(triple, retracted_at=at, retracted_reason=reason)

    # -- reading ----------------------------------------------------------------------------

    def triples(self, include_retracted: bool = False) -> list[TripleRecord]:
        """All triples, oldest first."""
        with self._read() as connection:
            where = None if include_retracted else TRIPLE.c.retracted_at.is_(None)
            return _triples(connection, where)

    def rule_rows(self) -> list[TripleRecord]:
        """Every active triple as the planner indexes it, oldest first, in a few statements.

        The records are slim: no credits, and `support_count` holds the support the store
        keeps (`triple.support`, counted by the rule of `TripleRecord.support` whenever the
        provenance changes), so `support` is right while `credits`, `taught_by` and
        `solution_by` are empty (read a triple with `triple(id)` when its credits are needed,
        for an explanation). Each concept is one object shared by every record that names it.
        """
        return list(self.rule_table())

    def rule_table(self) -> RuleTable:
        """What `rule_rows` reads, as columns: rows that become records when asked for (the
        planner's start-up indexes them without making 100,000 records)."""
        t = TRIPLE.c
        active = t.retracted_at.is_(None)
        with self._read() as connection:
            concepts = _concepts(connection, None)
            contexts = _contexts(connection, active)
            rows = connection.execute(
                select(t.id, t.problem_id, t.cause_id, t.solution_id, t.created_at, t.support,
                       t.relation)
                .where(active).order_by(t.id)).all()
            return RuleTable(tuple(rows), concepts, contexts)

    def triple(self, triple_id: int) -> TripleRecord:
        """One triple by id (retracted ones included)."""
        with self._read() as connection:
            return _get(connection, triple_id)

    def count(self) -> int:
        """The number of active triples."""
        with self._read() as connection:
            query = select(func.count()).select_from(TRIPLE)
            return int(connection.scalar(query.where(TRIPLE.c.retracted_at.is_(None))) or 0)

    def change_feed(self) -> ChangeFeed:
        """A feed that says when another connection or process may have changed knowledge
        (`knowledge.changes`); on SQLite, commits that change no knowledge (the log's) are
        not news."""
        return ChangeFeed.open(self.engine, str(MARKS.compile(dialect=self.engine.dialect)))

    def version(self) -> tuple[int, int]:
        """A cheap mark of the knowledge's state: (newest provenance id, retracted count).

        Every teaching and confirmation adds provenance and every retraction counts, so two
        equal versions mean nothing changed, whichever process wrote.
        """
        with self._read() as connection:
            newest, retracted, _, _ = connection.execute(MARKS).one()
            return int(newest or 0), int(retracted or 0)

    def retracted_ids(self) -> set[int]:
        """The ids of every retracted triple."""
        with self._read() as connection:
            return set(connection.scalars(select(TRIPLE.c.id).where(
                TRIPLE.c.retracted_at.is_not(None))))

    def news(self, version: tuple[int, int], meanings_mark: tuple[int, int],
             retracted: AbstractSet[int], skip: AbstractSet[int] = frozenset()) -> News:
        """What changed since `version` and `meanings_mark` were read, with `retracted` the
        retracted ids known then, in one read transaction: a robot catches up at every turn
        that follows a change anywhere in the fleet, so this is one checkout and a single
        statement when nothing it needs changed."""
        with self._read() as connection:
            newest, count, phrases, newest_phrase = connection.execute(MARKS).one()
            now = (int(newest or 0), int(count or 0))
            mark = (int(phrases or 0), int(newest_phrase or 0))
            all_retracted = None
            found: set[int] = set()
            if now[1] != len(retracted):
                all_retracted = set(connection.scalars(select(TRIPLE.c.id).where(
                    TRIPLE.c.retracted_at.is_not(None))))
                found |= all_retracted - set(retracted)
            if now[0] != version[0]:
                found |= set(connection.scalars(select(PROVENANCE.c.triple_id).where(
                    PROVENANCE.c.id > version[0])))
            found -= set(skip)
            triples = _triples_by_id(connection, sorted(found)) if found else []
            equivalences = _equivalences(connection, None) if mark != meanings_mark else None
            return News(now, mark, triples, all_retracted, equivalences)

    def concept(self, key: str) -> Concept | None:
        """The stored concept with this canonical key, if any."""
        with self._read() as connection:
            row = connection.execute(_CONCEPT_QUERY.where(CONCEPT.c.key == key)).first()
            return _concept(row) if row is not None else None

    def people(self) -> list[tuple[str, datetime]]:
        """Everyone the knowledge base knows, with when they were first seen, oldest first."""
        with self._read() as connection:
            rows = connection.execute(select(PERSON.c.name, PERSON.c.first_seen)
                                      .order_by(PERSON.c.id))
            return [(name, first_seen) for name, first_seen in rows]

    def concept_forms(self) -> dict[str, list[str]]:
        """Every concept key with the surface forms people used for it, in one query."""
        with self._read() as connection:
            rows = connection.execute(select(CONCEPT.c.key, FORM.c.surface)
                                      .join(FORM, FORM.c.concept_id == CONCEPT.c.id)
                                      .order_by(FORM.c.id))
            forms: dict[str, list[str]] = {}
            for key, surface in rows:
                forms.setdefault(key, []).append(surface)
            return forms

    def forms(self, key: str) -> list[str]:
        """The surface forms people used for a concept."""
        with self._read() as connection:
            query = (select(FORM.c.surface).join(CONCEPT, FORM.c.concept_id == CONCEPT.c.id)
                     .where(CONCEPT.c.key == key).order_by(FORM.c.id))
            return list(connection.scalars(query))

    # -- language learned from conversation: "Do you mean like being cold?" - "Yes." ---------

    def learn_meaning(self, phrase_key: str, phrase: str, concept_key: str, person: str,
                      at: datetime) -> Equivalence:
        """Store that a phrase means a known concept, as `person` said at `at`; a phrase
        already learned keeps what it meant first. Raises KnowledgeError for an unknown
        concept."""
        with self._write() as connection:
            known = _equivalences(connection, EQUIVALENCE.c.phrase_key == phrase_key)
            if known:
                return known[0]
            concept_id = connection.scalar(select(CONCEPT.c.id)
                                           .where(CONCEPT.c.key == concept_key))
            if concept_id is None:
                raise KnowledgeError(f"no concept {concept_key!r} is known")
            [id_] = _inserted(connection, EQUIVALENCE, [{
                "phrase_key": phrase_key, "phrase": bounded(phrase, 500),
                "concept_id": concept_id, "person_id": _person_id(connection, person, at),
                "at": at}])
            return _equivalences(connection, EQUIVALENCE.c.id == id_)[0]

    def meaning(self, phrase_key: str) -> Equivalence | None:
        """What a phrase was learned to mean, if it was."""
        with self._read() as connection:
            found = _equivalences(connection, EQUIVALENCE.c.phrase_key == phrase_key)
            return found[0] if found else None

    def equivalences(self) -> list[Equivalence]:
        """Every phrase learned to mean a known concept, oldest first."""
        with self._read() as connection:
            return _equivalences(connection, None)

    def meanings_mark(self) -> tuple[int, int]:
        """A cheap mark of the learned phrases: (how many, the newest id). Phrases are only
        added and deleted, so two equal marks mean the same phrases."""
        with self._read() as connection:
            count, newest = connection.execute(select(func.count(), func.max(EQUIVALENCE.c.id))
                                               .select_from(EQUIVALENCE)).one()
            return int(count), int(newest or 0)

    def forget_meaning(self, equivalence_id: int) -> Equivalence | None:
        """Remove a learned phrase; what it was, or None if there is no such id."""
        with self._write() as connection:
            found = _equivalences(connection, EQUIVALENCE.c.id == equivalence_id)
            if found:
                connection.execute(delete(EQUIVALENCE).where(EQUIVALENCE.c.id
                                                             == equivalence_id))
            return found[0] if found else None

    # -- the safety screen's verdicts --------------------------------------------------------

    def unscreened(self) -> list[Concept]:
        """The concepts the safety screen has not seen yet (learned before it existed, or
        imported without it); they count as unsafe until `mark_screened`."""
        with self._read() as connection:
            query = _CONCEPT_QUERY.where(CONCEPT.c.unsafe == UNSCREENED).order_by(CONCEPT.c.id)
            return [_concept(row) for row in connection.execute(query)]

    def mark_screened(self, verdicts: Mapping[str, str]) -> None:
        """Store the safety screen's verdicts: concept key -> why it is flagged, "" if safe."""
        with self._write() as connection:
            for key, unsafe in verdicts.items():
                connection.execute(update(CONCEPT).where(CONCEPT.c.key == key)
                                   .values(unsafe=unsafe))

    # -- transactions -----------------------------------------------------------------------

    def _write(self) -> _Transaction:
        return _Transaction(self._writer, write=True, watch=self._watch)

    def _read(self) -> _Transaction:
        return _Transaction(self.engine, write=False, watch=self._watch)


class _Transaction:
    """A connection in a transaction that commits on success (writes) and turns database
    errors into a KnowledgeFault that says what is wrong (read-only, full, locked ...)."""

    def __init__(self, engine: Engine, write: bool, watch: FileWatch) -> None:
        self._engine = engine
        self._write = write
        self._watch = watch
        self._connection: Connection | None = None

    def __enter__(self) -> Connection:
        self._watch.check()  # before connecting: SQLite would create an empty file
        try:
            self._connection = self._engine.connect()
            self._connection.begin()
        except SQLAlchemyError as exc:
            if self._connection is not None:
                self._connection.close()
            raise knowledge_fault(exc) from exc
        return self._connection

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 _tb: object) -> None:
        connection = self._connection
        assert connection is not None
        try:
            if kind is None and self._write:
                connection.commit()
            else:
                connection.rollback()
        except SQLAlchemyError as exc:
            connection.rollback()
            raise knowledge_fault(exc) from exc
        finally:
            connection.close()
        if isinstance(error, SQLAlchemyError):
            raise knowledge_fault(error) from error
        if kind is None and self._write:
            self._watch.check()  # committed into a file deleted meanwhile: that is not saved


# -- reading records ---------------------------------------------------------------------------

_CONCEPT_QUERY = select(CONCEPT.c.id, CONCEPT.c.key, CONCEPT.c.phrase, CONCEPT.c.kind,
                        CONCEPT.c.subject, CONCEPT.c.label, CONCEPT.c.unsafe)


def _chunks(items: Sequence[_T], size: int = CHUNK) -> Iterator[Sequence[_T]]:
    for start in range(0, len(items), size):
        yield items[start:start + size]


def _concept(row: Sequence[Any]) -> Concept:
    return Concept(*row[1:])  # _CONCEPT_QUERY selects the id, then Concept's fields in order


def _equivalences(connection: Connection, where: ColumnElement[bool] | None
                  ) -> list[Equivalence]:
    query = (select(EQUIVALENCE.c.id, EQUIVALENCE.c.phrase_key, EQUIVALENCE.c.phrase,
                    EQUIVALENCE.c.concept_id, PERSON.c.name, EQUIVALENCE.c.at,
                    EQUIVALENCE.c.robot)
             .join(PERSON, PERSON.c.id == EQUIVALENCE.c.person_id).order_by(EQUIVALENCE.c.id))
    rows = connection.execute(query if where is None else query.where(where)).all()
    concepts = _concepts(connection, {row.concept_id for row in rows})
    return [Equivalence(row.id, row.phrase_key, row.phrase, concepts[row.concept_id], row.name,
                        row.at, row.robot) for row in rows]


def _concepts(connection: Connection, ids: Iterable[int] | None) -> dict[int, Concept]:
    """Concepts by id: the given ones, or all (one shared object per concept)."""
    if ids is None:
        return {row[0]: Concept(*row[1:]) for row in connection.execute(_CONCEPT_QUERY).all()}
    wanted = sorted(set(ids))
    if not wanted:
        return {}
    if len(wanted) > CHUNK:  # most of them: one scan is cheaper than many lists
        return _concepts(connection, None)
    return {row.id: _concept(row)
            for row in connection.execute(_CONCEPT_QUERY.where(CONCEPT.c.id.in_(wanted))).all()}


def _contexts(connection: Connection, where: ColumnElement[bool] | None
              ) -> dict[int, tuple[str, ...]]:
    """The sorted context tags of the triples that match `where`, by triple id."""
    query = select(CONTEXT.c.triple_id, CONTEXT.c.tag)
    if where is not None:
        query = query.join(TRIPLE, TRIPLE.c.id == CONTEXT.c.triple_id).where(where)
    tags: dict[int, list[str]] = {}
    for triple_id, tag in connection.execute(query).all():
        tags.setdefault(triple_id, []).append(tag)
    return {triple_id: tuple(sorted(found)) for triple_id, found in tags.items()}


_CREDIT_QUERY = (
    select(PROVENANCE.c.triple_id, PERSON.c.name, PROVENANCE.c.part, PROVENANCE.c.at,
           LOG.c.text, PROVENANCE.c.person_id, PROVENANCE.c.log_entry_id, PROVENANCE.c.robot,
           PROVENANCE.c.channel)
    .join(PERSON, PERSON.c.id == PROVENANCE.c.person_id)
    .outerjoin(LOG, LOG.c.id == PROVENANCE.c.log_entry_id)
    .order_by(PROVENANCE.c.id))


def _credit_rows(connection: Connection, where: ColumnElement[bool] | None
                 ) -> Sequence[Any]:
    """Provenance rows (triple, name, part, at, text, person id, log entry id, robot,
    channel), in order."""
    query = _CREDIT_QUERY
    if where is not None:
        query = query.join(TRIPLE, TRIPLE.c.id == PROVENANCE.c.triple_id).where(where)
    return connection.execute(query).all()


def _triples(connection: Connection, where: ColumnElement[bool] | None) -> list[TripleRecord]:
    """The triples that match `where` (a condition on the triple table), oldest first."""
    t = TRIPLE.c
    query = select(t.id, t.problem_id, t.cause_id, t.solution_id, t.created_at,
                   t.retracted_at, t.retracted_reason, t.approved_at,
                   t.approved_by, t.relation).order_by(t.id)
    rows = connection.execute(query if where is None else query.where(where)).all()
    if not rows:
        return []
    concepts = _concepts(connection, (i for r in rows for i in r[1:4] if i is not None))
    contexts = _contexts(connection, where)
    credits: dict[int, list[Credit]] = {}
    for triple_id, name, part, at, said, _person, _entry, robot, channel in _credit_rows(
            connection, where):
        credits.setdefault(triple_id, []).append(Credit(name, part, at, said, robot, channel))
    return [TripleRecord(
        id=id_, problem=concepts[problem], cause=concepts[cause],
        solution=concepts[solution] if solution is not None else None,
        contexts=contexts.get(id_, ()), created_at=created_at,
        credits=tuple(credits.get(id_, ())), retracted_at=retracted_at,
        retracted_reason=retracted_reason, approved_at=approved_at, approved_by=approved_by,
        relation=relation)
        for (id_, problem, cause, solution, created_at, retracted_at, retracted_reason,
             approved_at, approved_by, relation) in rows]


def _triples_by_id(connection: Connection, ids: Sequence[int]) -> list[TripleRecord]:
    found: list[TripleRecord] = []
    for chunk in _chunks(sorted(ids)):
        found += _triples(connection, TRIPLE.c.id.in_(chunk))
    return found


def _get(connection: Connection, triple_id: int) -> TripleRecord:
    found = _triples(connection, TRIPLE.c.id == triple_id)
    if not found:
        raise KnowledgeError(f"there is no triple with id {triple_id}")
    return found[0]


# -- writing -----------------------------------------------------------------------------------

def _inserted(connection: Connection, table: Table, rows: list[dict[str, Any]]) -> list[int]:
    """Insert rows with one executemany; returns their new ids, in the rows' order."""
    if len(rows) > 3 and connection.dialect.name == "sqlite":
        # SQLAlchemy would insert one row at a time to return ids in order. SQLite gives a new
        # row the id after the largest (our tables have no AUTOINCREMENT), and a writing
        # transaction holds the write lock from its start (BEGIN IMMEDIATE), so the rows of one
        # executemany get the next ids in order.
        newest = select(func.max(table.c.id))
        before = connection.scalar(newest) or 0
        connection.execute(insert(table), rows)
        if (connection.scalar(newest) or 0) != before + len(rows):
            raise KnowledgeError(f"the knowledge base gave {table.name} rows unexpected ids")
        return list(range(before + 1, before + len(rows) + 1))
    if not rows:
        return []
    result = connection.execute(
        insert(table).returning(table.c.id, sort_by_parameter_order=True), rows)
    return [id_ for (id_,) in result]


def _remove_entries(connection: Connection, entries: ColumnElement[bool],
                    conversations: ColumnElement[bool]) -> int:
    """Delete the log entries that match, after unlinking the credits that quote them, and
    the matching conversations left without entries; returns how many entries went."""
    gone = select(LOG.c.id).where(entries)
    connection.execute(update(PROVENANCE).where(PROVENANCE.c.log_entry_id.in_(gone))
                       .values(log_entry_id=None))
    deleted = connection.execute(delete(LOG).where(entries)).rowcount
    connection.execute(delete(CONVERSATION).where(
        conversations, ~exists().where(LOG.c.conversation_id == CONVERSATION.c.id)))
    return int(deleted)


def _marker(connection: Connection, person_id: int) -> str:
    """An anonymous name for a person, unique: "someone #<id>"."""
    marker, again = f"someone #{person_id}", 1
    while connection.scalar(select(PERSON.c.id).where(PERSON.c.name == marker,
                                                      PERSON.c.id != person_id)) is not None:
        again += 1
        marker = f"someone #{person_id}.{again}"
    return marker


def _person_id(connection: Connection, name: str, at: datetime) -> int:
    """The id of a person, who is created on first sight (first seen `at`)."""
    by_name = select(PERSON.c.id).where(PERSON.c.name == name)
    found = connection.scalar(by_name)
    if found is not None:
        return int(found)
    upsert = _UPSERTS.get(connection.dialect.name)
    if upsert is None:  # another database: the write lock keeps it to one creator at a time
        return _inserted(connection, PERSON, [{"name": name, "first_seen": at}])[0]
    # Two robots (or a log and a teaching) may meet someone new at the same moment, one of
    # them without the write lock: the second insert does nothing, and both read the one row.
    created = connection.scalar(upsert(PERSON).values(name=name, first_seen=at)
                                .on_conflict_do_nothing(index_elements=[PERSON.c.name])
                                .returning(PERSON.c.id))
    return int(created if created is not None else connection.execute(by_name).scalar_one())


class _Ref:
    """A row being merged: known rows have their id; new ones get it when written."""

    __slots__ = ("id",)

    def __init__(self, id_: int | None = None) -> None:
        self.id = id_


class _Credit:
    """A provenance row of a triple being merged."""

    __slots__ = ("credit", "person", "entry")

    def __init__(self, credit: Credit, person: _Ref, entry: _Ref | None) -> None:
        self.credit = credit
        self.person = person
        self.entry = entry


class _Triple(_Ref):
    """A triple being merged, with what `merge` compares: contexts and credits."""

    __slots__ = ("problem", "cause", "solution", "created_at", "retracted_at",
                 "retracted_reason", "approved_at", "approved_by", "relation", "contexts",
                 "credits", "have", "taught")

    def __init__(self, id_: int | None, problem: int, cause: int, solution: int | None,
                 created_at: datetime, retracted_at: datetime | None = None,
                 retracted_reason: str | None = None, approved_at: datetime | None = None,
                 approved_by: str | None = None, relation: str = CONSEQUENCE) -> None:
        super().__init__(id_)
        self.relation = relation
        self.problem, self.cause, self.solution = problem, cause, solution
        self.created_at = created_at
        self.retracted_at, self.retracted_reason = retracted_at, retracted_reason
        self.approved_at, self.approved_by = approved_at, approved_by
        self.contexts: set[str] = set()
        self.credits: list[_Credit] = []
        self.have: set[tuple[str, str, datetime]] = set()  # (person, part, at)
        self.taught: set[tuple[str, str]] = set()  # (person, part) of taught parts

    def support(self) -> int:
        """Its support now, by the rule of `TripleRecord.support` (`support_of`)."""
        return support_of((c.credit for c in self.credits), self.solution is not None)

    def add(self, credit: _Credit) -> None:
        c = credit.credit
        self.credits.append(credit)
        self.have.add((c.person, c.part, c.at))
        if c.part != "confirmation":
            self.taught.add((c.person, c.part))


class _Merger:
    """Merges lessons inside one open transaction (see `KnowledgeBase.merge`).

    `run` reads what the lessons touch, merges them one by one in memory (the rules are in
    `merge` and `details`), writes the new rows and builds each lesson's record as it was
    right after that lesson.
    """

    def __init__(self, connection: Connection, first_seen: Mapping[str, datetime],
                 keep_retractions: bool, robot: str | None, channel: str | None = None) -> None:
        self.connection = connection
        self.first_seen = first_seen
        self.keep_retractions = keep_retractions
        self.robot = robot  # every provenance row this merge inserts names it (the writer's)
        self.channel = channel  # the source of credits that name none (the writer's)
        self.concept_ids: dict[str, int] = {}
        self.concepts: dict[int, Concept] = {}  # as stored: a known concept keeps its phrase
        self.known: set[int] = set()  # the concepts stored before these lessons
        # by (problem, cause, relation), by id
        self.siblings: dict[tuple[int, int, str], list[_Triple]] = {}
        self.people: dict[str, _Ref] = {}
        self.texts: dict[int, str] = {}  # log entry id -> text, for the entries lessons name
        self.quoted: dict[str, _Ref] = {}  # per person: the conversation lessons quote
        # What to write.
        self.new_people: list[tuple[str, datetime, _Ref]] = []
        self.new_conversations: list[tuple[_Ref, datetime, _Ref]] = []
        self.new_entries: list[tuple[_Ref, str, str, datetime, _Ref]] = []
        self.new_triples: list[_Triple] = []
        self.solved: dict[int, _Triple] = {}  # known triples that gained their solution
        self.new_contexts: list[tuple[_Triple, str]] = []
        self.new_credits: list[tuple[_Triple, _Credit]] = []

    def run(self, lessons: list[Lesson], progress: Callable[[int], None] | None
            ) -> list[Merged]:
        self.load_concepts(lessons)
        self.load_triples(lessons)
        self.load_people(lessons)
        snapshots = []
        for done, lesson in enumerate(lessons, 1):
            snapshots.append(self.merge(lesson))
            if progress is not None:
                progress(done)
        self.write()
        return [self.merged(*snapshot) for snapshot in snapshots]

    # -- reading what the lessons touch ----------------------------------------------------

    def load_concepts(self, lessons: Sequence[Lesson]) -> None:
        """Known concepts by key; new ones are inserted now, in the order lessons name them,
        and surface forms people used that are new for a concept are added."""
        given: dict[str, Concept] = {}
        for lesson in lessons:
            for concept in (lesson.problem, lesson.cause, lesson.solution):
                if concept is not None:
                    given.setdefault(concept.key, concept)
        keys = list(given)
        for chunk in _chunks(keys):
            for row in self.connection.execute(_CONCEPT_QUERY.where(CONCEPT.c.key.in_(chunk))):
                self.concept_ids[row.key] = row.id
                self.concepts[row.id] = _concept(row)
        known = self.known = set(self.concept_ids.values())
        new = [given[key] for key in keys if key not in self.concept_ids]
        # The safety screen's flag of a concept in any lesson; a flag is never lifted later.
        flags = {c.key: c.unsafe for lesson in lessons
                 for c in (lesson.problem, lesson.cause, lesson.solution)
                 if c is not None and c.unsafe}
        new = [replace(c, unsafe=flags[c.key]) if c.key in flags else c for c in new]
        ids = _inserted(self.connection, CONCEPT, [
            {"key": c.key, "phrase": c.phrase, "kind": c.kind, "subject": c.subject,
             "label": c.label, "unsafe": c.unsafe} for c in new])
        for key, unsafe in flags.items():
            id_ = self.concept_ids.get(key)
            if id_ is not None and self.concepts[id_].unsafe != unsafe:
                self.connection.execute(update(CONCEPT).where(CONCEPT.c.id == id_)
                                        .values(unsafe=unsafe))
                self.concepts[id_] = replace(self.concepts[id_], unsafe=unsafe)
        for concept, id_ in zip(new, ids, strict=True):
            self.concept_ids[concept.key] = id_
            self.concepts[id_] = concept
        self.add_forms(lessons, known)

    def add_forms(self, lessons: Sequence[Lesson], known: set[int]) -> None:
        wanted: list[tuple[int, str]] = []
        for lesson in lessons:
            if not lesson.forms:
                continue
            forms: dict[str, list[str]] = {}
            for key, surface in lesson.forms:
                forms.setdefault(key, []).append(surface)
            for concept in (lesson.problem, lesson.cause, lesson.solution):
                if concept is not None:
                    wanted += [(self.concept_ids[concept.key], surface)
                               for surface in forms.get(concept.key, ())]
        if not wanted:
            return
        have: set[tuple[int, str]] = set()
        for chunk in _chunks(sorted({id_ for id_, _ in wanted} & known)):
            have.update((id_, surface) for id_, surface in self.connection.execute(
                select(FORM.c.concept_id, FORM.c.surface).where(FORM.c.concept_id.in_(chunk))))
        new = [form for form in dict.fromkeys(wanted) if form not in have]
        if new:
            self.connection.execute(insert(FORM), [{"concept_id": id_, "surface": surface}
                                                   for id_, surface in new])

    def load_triples(self, lessons: Sequence[Lesson]) -> None:
        """The triples with a lesson's problem and cause, retracted ones too, with their
        contexts and credits (only concepts known before these lessons can have any)."""
        ids, known = self.concept_ids, self.known
        pairs = [pair for pair in dict.fromkeys((ids[lesson.problem.key], ids[lesson.cause.key])
                                                for lesson in lessons)
                 if pair[0] in known and pair[1] in known]
        t = TRIPLE.c
        found: dict[int, _Triple] = {}
        for some in _chunks(pairs, CHUNK // 2):
            query = select(t.id, t.problem_id, t.cause_id, t.solution_id, t.created_at,
                           t.retracted_at, t.retracted_reason, t.approved_at,
                           t.approved_by, t.relation).where(or_(
                               *(and_(t.problem_id == p, t.cause_id == c) for p, c in some)))
            for row in self.connection.execute(query):
                found[row.id] = _Triple(*row[:9], relation=row.relation)
        for id_ in sorted(found):
            triple = found[id_]
            self.siblings.setdefault((triple.problem, triple.cause, triple.relation),
                                     []).append(triple)
        # a known triple's solution may be a concept no lesson names
        missing = {t.solution for t in found.values()} - {None} - set(self.concepts)
        self.concepts.update(_concepts(self.connection, (id_ for id_ in missing if id_)))
        for chunk in _chunks(sorted(found)):
            where = t.id.in_(chunk)
            for id_, tags in _contexts(self.connection, where).items():
                found[id_].contexts.update(tags)
            for id_, name, part, at, said, person, entry, robot, channel in _credit_rows(
                    self.connection, where):
                found[id_].add(_Credit(Credit(name, part, at, said, robot, channel),
                                       self.person_ref(name, person),
                                       _Ref(entry) if entry is not None else None))

    def person_ref(self, name: str, id_: int) -> _Ref:
        ref = self.people.get(name)
        if ref is None:
            ref = self.people[name] = _Ref(id_)
        return ref

    def load_people(self, lessons: Sequence[Lesson]) -> None:
        """Everyone the lessons credit who is known here, and the log entries they name."""
        names = sorted({c.person for lesson in lessons for c in lesson.credits} - set(self.people))
        for named in _chunks(names):
            for id_, name in self.connection.execute(
                    select(PERSON.c.id, PERSON.c.name).where(PERSON.c.name.in_(named))):
                self.person_ref(name, id_)
        entries = sorted({id_ for lesson in lessons for _part, id_ in lesson.logged})
        for chunk in _chunks(entries):
            self.texts.update(self.connection.execute(  # type: ignore[arg-type]
                select(LOG.c.id, LOG.c.text).where(LOG.c.id.in_(chunk))).all())

    # -- merging, in memory ----------------------------------------------------------------

    def merge(self, lesson: Lesson) -> tuple[Any, ...]:
        """Merge one lesson; returns what its outcome will be made of (see `merged`)."""
        problem = self.concept_ids[lesson.problem.key]
        cause = self.concept_ids[lesson.cause.key]
        solution = self.concept_ids[lesson.solution.key] if lesson.solution else None
        # A consequence and an origin are different relations: never one triple.
        siblings = self.siblings.setdefault((problem, cause, lesson.relation), [])
        same = [t for t in siblings if t.solution == solution]
        if self.keep_retractions and same and all(t.retracted_at is not None for t in same):
            return self.snapshot("skipped", same[0], reason="retracted here")
        active = [t for t in siblings if t.retracted_at is None]
        same = [t for t in same if t.retracted_at is None]
        unsolved = [t for t in active if t.solution is None]
        found = same or (unsolved if solution is not None else active)
        if not found:
            triple = _Triple(None, problem, cause, solution, lesson.created_at,
                             relation=lesson.relation)
            siblings.append(triple)
            self.new_triples.append(triple)
            if active:  # a new solution for a known problem keeps who taught the problem
                for credit in active[0].credits:
                    if credit.credit.part in ("problem", "cause"):
                        c = credit.credit  # the copy is this robot's row (its writer's)
                        copied = _Credit(Credit(c.person, c.part, c.at, c.said, self.robot,
                                                c.channel),
                                         credit.person, credit.entry)
                        triple.add(copied)
                        self.new_credits.append((triple, copied))
            self.details(triple, lesson)
            return self.snapshot("added", triple)
        triple = found[0]
        changes = self.details(triple, lesson)
        if triple.solution is None and solution is not None:
            triple.solution = solution
            if triple.id is not None:
                self.solved[triple.id] = triple
            changes.insert(0, "its solution")
        if not changes:
            return self.snapshot("skipped", triple, reason="already known")
        return self.snapshot("merged", triple, tuple(changes))

    def details(self, triple: _Triple, lesson: Lesson) -> list[str]:
        """Add the contexts and credits of a lesson that a triple lacks; say which."""
        changes = []
        new_tags = [t for t in dict.fromkeys(lesson.contexts) if t not in triple.contexts]
        triple.contexts.update(new_tags)
        self.new_contexts += [(triple, tag) for tag in new_tags]
        changes += [f"context {t}" for t in new_tags]
        logged = dict(lesson.logged)
        for credit in lesson.credits:
            who, part, at = credit.person, credit.part, credit.at
            if (who, part, at) in triple.have or (
                    part != "confirmation" and (who, part) in triple.taught):
                continue
            person = self.person(who, at)
            if part in logged:
                entry: _Ref | None = _Ref(logged[part])
                said = self.texts.get(logged[part])
            else:
                entry = self.said(person, who, credit.said, at)
                said = credit.said if entry is not None else None
            added = _Credit(Credit(who, part, at, said, self.robot,
                                   credit.channel or self.channel), person, entry)
            triple.add(added)
            self.new_credits.append((triple, added))
            changes.append(f"{part} by {who}")
        return changes

    def person(self, name: str, at: datetime) -> _Ref:
        ref = self.people.get(name)
        if ref is None:
            ref = self.people[name] = _Ref()
            self.new_people.append((name, min(self.first_seen.get(name, at), at), ref))
        return ref

    def said(self, person: _Ref, name: str, text: str | None, at: datetime) -> _Ref | None:
        """A log entry for an utterance a lesson quotes, so `kb show` can quote it too."""
        if not text:
            return None
        conversation = self.quoted.get(name)
        if conversation is None:  # one conversation per person holds what is quoted
            conversation = self.quoted[name] = _Ref()
            self.new_conversations.append((person, at, conversation))
        entry = _Ref()
        self.new_entries.append((conversation, name, bounded(text), at, entry))
        return entry

    # -- writing and answering -------------------------------------------------------------

    def write(self) -> None:
        """Insert the new rows (each table with one executemany) and fill in their ids."""
        def assign(refs: Sequence[_Ref], table: Table, rows: list[dict[str, Any]]) -> None:
            for ref, id_ in zip(refs, _inserted(self.connection, table, rows), strict=True):
                ref.id = id_

        assign([ref for *_, ref in self.new_people], PERSON,
               [{"name": name, "first_seen": at} for name, at, _ in self.new_people])
        assign([ref for *_, ref in self.new_conversations], CONVERSATION,
               [{"person_id": person.id, "started_at": at}
                for person, at, _ in self.new_conversations])
        assign([ref for *_, ref in self.new_entries], LOG,
               [{"conversation_id": conversation.id, "speaker": name, "text": text,
                 "acts": "imported", "at": at}
                for conversation, name, text, at, _ in self.new_entries])
        assign(self.new_triples, TRIPLE, [
            {"problem_id": t.problem, "cause_id": t.cause, "solution_id": t.solution,
             "created_at": t.created_at, "retracted_at": None, "retracted_reason": None,
             "relation": t.relation, "support": t.support()}
            for t in self.new_triples])
        for triple in self.solved.values():
            self.connection.execute(update(TRIPLE).where(TRIPLE.c.id == triple.id).values(
                solution_id=triple.solution, support=triple.support()))
        new = {id(t) for t in self.new_triples}
        credited = {t.id: t for t, _ in self.new_credits
                    if id(t) not in new and t.id not in self.solved}
        if credited:  # known triples that gained credits: the support the store keeps
            self.connection.execute(
                update(TRIPLE).where(TRIPLE.c.id == bindparam("triple_id"))
                .values(support=bindparam("counted")),
                [{"triple_id": id_, "counted": t.support()} for id_, t in credited.items()])
        if self.new_contexts:
            self.connection.execute(insert(CONTEXT), [{"triple_id": t.id, "tag": tag}
                                                      for t, tag in self.new_contexts])
        if self.new_credits:
            self.connection.execute(insert(PROVENANCE), [
                {"triple_id": t.id, "part": c.credit.part, "person_id": c.person.id,
                 "at": c.credit.at, "log_entry_id": c.entry.id if c.entry else None,
                 "channel": c.credit.channel}
                for t, c in self.new_credits])

    def snapshot(self, outcome: str, triple: _Triple, changes: tuple[str, ...] = (),
                 reason: str = "") -> tuple[Any, ...]:
        """What a lesson's outcome shows: the triple as it is right now."""
        return (outcome, triple, triple.solution, tuple(sorted(triple.contexts)),
                len(triple.credits), changes, reason)

    def merged(self, outcome: str, triple: _Triple, solution: int | None,
               contexts: tuple[str, ...], credits: int, changes: tuple[str, ...],
               reason: str) -> Merged:
        assert triple.id is not None
        record = TripleRecord(
            id=triple.id, problem=self.concepts[triple.problem],
            cause=self.concepts[triple.cause],
            solution=self.concepts[solution] if solution is not None else None,
            contexts=contexts, created_at=triple.created_at,
            credits=tuple(c.credit for c in triple.credits[:credits]),
            retracted_at=triple.retracted_at, retracted_reason=triple.retracted_reason,
            approved_at=triple.approved_at, approved_by=triple.approved_by,
            relation=triple.relation)
        return Merged(outcome, record, changes, reason)
