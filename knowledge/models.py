"""SQLAlchemy 2 models of the knowledge base.

The tables keep everything the robot ever heard and said (the log), the concepts it knows, the
problem -> cause -> solution triples built from them, and the provenance of every part of a triple
(who said it, when, in which utterance). Support is derived from provenance, never stored twice.
"""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import ForeignKey, Index, String, Text, UniqueConstraint
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship

ROBOT_OPTION = "apprentice_robot"  # the execution option naming the robot that writes


def writing_robot(context: Any) -> str | None:
    """The robot a connection writes for: its `ROBOT_OPTION` (see `knowledge.db.writer`)."""
    robot = context.execution_options.get(ROBOT_OPTION)
    return str(robot) if robot else None


class Base(DeclarativeBase):
    """Declarative base of all knowledge tables."""


class Person(Base):
    """Someone who talked to the robot (or `suite`, `import` for knowledge from files)."""

    __tablename__ = "person"
    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    first_seen: Mapped[datetime]


class Conversation(Base):
    """One session of one person talking with the robot."""

    __tablename__ = "conversation"
    id: Mapped[int] = mapped_column(primary_key=True)
    person_id: Mapped[int] = mapped_column(ForeignKey("person.id"))
    started_at: Mapped[datetime]
    person: Mapped[Person] = relationship()


class LogEntry(Base):
    """One utterance of a person or one reply of the robot, in order."""

    __tablename__ = "log_entry"
    id: Mapped[int] = mapped_column(primary_key=True)
    conversation_id: Mapped[int] = mapped_column(ForeignKey("conversation.id"), index=True)
    at: Mapped[datetime]
    speaker: Mapped[str] = mapped_column(String(200))  # a person's name, or "Robot"
    text: Mapped[str] = mapped_column(Text)
    acts: Mapped[str] = mapped_column(String(200), default="")  # space-separated act names


class Concept(Base):
    """A canonical concept: `key` is what matching uses, `phrase` and `kind` how it is said,
    `label` how it is named in lists."""

    __tablename__ = "concept"
    id: Mapped[int] = mapped_column(primary_key=True)
    key: Mapped[str] = mapped_column(String(500), unique=True)
    phrase: Mapped[str] = mapped_column(String(500))
    kind: Mapped[str] = mapped_column(String(10), default="verb")  # verb, state or thing
    # What the phrase is about when not the person ("my feet" hurt); added in migration 0002.
    subject: Mapped[str] = mapped_column(String(500), default="", server_default="")
    # How lists and graphs name it ("freezing"), made by the language floor; migration 0003.
    label: Mapped[str] = mapped_column(String(500), default="", server_default="")
    # Why the safety screen flags it ("danger"), "" if it does not, "unscreened" if it has not
    # looked at it yet (learned before migration 0004); a flagged concept is never suggested.
    unsafe: Mapped[str] = mapped_column(String(40), default="", server_default="")
    forms: Mapped[list[ConceptForm]] = relationship(
        back_populates="concept", cascade="all, delete-orphan"
    )


class ConceptForm(Base):
    """A surface form a person used for a concept ("It is freezing", "I am freezing")."""

    __tablename__ = "concept_form"
    __table_args__ = (UniqueConstraint("concept_id", "surface"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    concept_id: Mapped[int] = mapped_column(ForeignKey("concept.id"), index=True)
    surface: Mapped[str] = mapped_column(String(500))
    concept: Mapped[Concept] = relationship(back_populates="forms")


class Triple(Base):
    """Problem -> cause -> solution; the solution may still be unknown."""

    __tablename__ = "triple"
    __table_args__ = (Index("ix_triple_problem_cause", "problem_id", "cause_id"),)
    id: Mapped[int] = mapped_column(primary_key=True)
    problem_id: Mapped[int] = mapped_column(ForeignKey("concept.id"))
    cause_id: Mapped[int] = mapped_column(ForeignKey("concept.id"))
    solution_id: Mapped[int | None] = mapped_column(ForeignKey("concept.id"), nullable=True)
    created_at: Mapped[datetime]
    # Indexed (migration 0006): the knowledge's version counts the retracted ones.
    retracted_at: Mapped[datetime | None] = mapped_column(nullable=True, index=True)
    retracted_reason: Mapped[str | None] = mapped_column(Text, nullable=True)
    # An operator's review (`kb approve`, migration 0007); None while unreviewed.
    approved_at: Mapped[datetime | None] = mapped_column(nullable=True)
    approved_by: Mapped[str | None] = mapped_column(String(200), nullable=True)
    # What the cause is to the problem (migration 0009): "consequence", what it leads to ("I
    # will get cold"), or "origin", where it came from ("I carried heavy bags").
    relation: Mapped[str] = mapped_column(String(20), default="consequence",
                                          server_default="consequence")
    # How many independent sources support it (`TripleRecord.support`, migration 0010): the
    # store counts it again whenever it writes the triple's provenance.
    support: Mapped[int] = mapped_column(default=0, server_default="0")
    problem: Mapped[Concept] = relationship(foreign_keys=[problem_id])
    cause: Mapped[Concept] = relationship(foreign_keys=[cause_id])
    solution: Mapped[Concept | None] = relationship(foreign_keys=[solution_id])
    contexts: Mapped[list[TripleContext]] = relationship(cascade="all, delete-orphan")
    provenance: Mapped[list[Provenance]] = relationship(
        cascade="all, delete-orphan", order_by="Provenance.id"
    )


class TripleContext(Base):
    """A context tag of a triple (weather, temperature, going_out...)."""

    __tablename__ = "triple_context"
    triple_id: Mapped[int] = mapped_column(ForeignKey("triple.id"), primary_key=True)
    tag: Mapped[str] = mapped_column(String(100), primary_key=True)


class Provenance(Base):
    """Who supplied which part of a triple, when, and in which logged utterance.

    `part` is one of problem, cause, solution (teaching) or confirmation (thanks after a
    suggestion). Support is the number of distinct sources over the rows that count (see
    `knowledge.records.TripleRecord.support`): a row's `channel`, else its person.
    """

    __tablename__ = "provenance"
    id: Mapped[int] = mapped_column(primary_key=True)
    triple_id: Mapped[int] = mapped_column(ForeignKey("triple.id"), index=True)
    part: Mapped[str] = mapped_column(String(20))
    person_id: Mapped[int] = mapped_column(ForeignKey("person.id"))
    at: Mapped[datetime]
    log_entry_id: Mapped[int | None] = mapped_column(ForeignKey("log_entry.id"), nullable=True)
    # Which robot of a fleet learned it (`chat --robot`); None when no robot was named (an
    # import, or knowledge from before migration 0005). Stamped on every row its writer
    # inserts (see `writing_robot`).
    robot: Mapped[str | None] = mapped_column(String(200), nullable=True,
                                              default=writing_robot)
    # The source the row counts as (migration 0007): one console session of `apprentice chat`
    # ("console entrance 3f2a9c1e"), one import ("import robot-a.json"); None when the person
    # is the source (a suite's people, someone the body sees, rows from before 0007).
    channel: Mapped[str | None] = mapped_column(String(200), nullable=True)
    person: Mapped[Person] = relationship()
    log_entry: Mapped[LogEntry | None] = relationship()


class ConceptEquivalence(Base):
    """A phrase a person said that means a known concept ("parky" means being cold): learned
    when the robot asked "Do you mean like being cold?" and the person said yes (migration
    0007). The key is the phrase's canonical key; every later phrase with it meets the concept.
    """

    __tablename__ = "concept_equivalence"
    id: Mapped[int] = mapped_column(primary_key=True)
    phrase_key: Mapped[str] = mapped_column(String(500), unique=True)
    phrase: Mapped[str] = mapped_column(String(500))  # how it was said ("being parky")
    concept_id: Mapped[int] = mapped_column(ForeignKey("concept.id"))
    person_id: Mapped[int] = mapped_column(ForeignKey("person.id"))
    at: Mapped[datetime]
    robot: Mapped[str | None] = mapped_column(String(200), nullable=True,
                                              default=writing_robot)
    concept: Mapped[Concept] = relationship()
    person: Mapped[Person] = relationship()
