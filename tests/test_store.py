"""The knowledge base on a real SQLite file: transactions, pragmas, migrations, provenance."""

from __future__ import annotations

import sqlite3
import threading
from datetime import datetime
from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import text

from apprentice.knowledge.db import BUSY_TIMEOUT_MS, MIGRATIONS
from apprentice.knowledge.models import Base
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase, KnowledgeError

AT = datetime(2026, 12, 14, 9)
FREEZE, COLD, COAT = (Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                      Concept("coat wear", "wear a coat"))


def test_sqlite_runs_in_wal_with_full_sync_on_every_connection(kb: KnowledgeBase) -> None:
    for _ in range(2):
        with kb.engine.connect() as connection:
            assert connection.execute(text("PRAGMA journal_mode")).scalar() == "wal"
            assert connection.execute(text("PRAGMA synchronous")).scalar() == 2  # FULL
            assert connection.execute(text("PRAGMA busy_timeout")).scalar() == BUSY_TIMEOUT_MS


def test_migrations_build_exactly_the_models(kb: KnowledgeBase) -> None:
    with kb.engine.connect() as connection:
        diff = compare_metadata(MigrationContext.configure(connection), Base.metadata)
    assert diff == []


def test_reopening_keeps_knowledge_at_the_newest_schema(tmp_path: Path) -> None:
    path = tmp_path / "kept.sqlite"
    first = KnowledgeBase(str(path))
    first.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    first.close()
    head = ScriptDirectory(str(MIGRATIONS)).get_current_head()
    with sqlite3.connect(path) as raw:
        assert raw.execute("SELECT version_num FROM alembic_version").fetchall() == [(head,)]
    assert KnowledgeBase(str(path)).count() == 1


def test_partial_then_complete_then_confirmed(kb: KnowledgeBase) -> None:
    first = kb.teach(Teaching("Lena", FREEZE, COLD, None, AT, ("temperature",)))
    assert first.solution is None and first.support == 1
    done = kb.teach(Teaching("Omar", FREEZE, COLD, COAT, AT, parts=("solution",)))
    assert done.id == first.id and done.solution == COAT
    assert [(c.person, c.part) for c in done.credits] == [
        ("Lena", "problem"), ("Lena", "cause"), ("Omar", "solution")]
    confirmed = kb.confirm(done.id, "Tina", AT, None)
    assert confirmed.support == 2


def test_same_triple_from_another_person_adds_support(kb: KnowledgeBase) -> None:
    kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    again = kb.teach(Teaching("Tina", FREEZE, COLD, COAT, AT))
    assert kb.count() == 1 and again.support == 2


def test_retracted_triple_is_kept_but_not_active(kb: KnowledgeBase) -> None:
    t = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    kb.retract(t.id, AT, "wrong")
    assert kb.triples() == [] and kb.triple(t.id).retracted_reason == "wrong"
    assert [x.id for x in kb.triples(include_retracted=True)] == [t.id]


def test_errors_are_knowledge_errors_in_words(kb: KnowledgeBase) -> None:
    with pytest.raises(KnowledgeError, match="no triple with id 99"):
        kb.confirm(99, "Tina", AT, None)


def test_surface_forms_and_log(kb: KnowledgeBase) -> None:
    conversation = kb.start_conversation("Max", AT)
    said = kb.log(conversation, "Max", "It is freezing.", (), AT)
    kb.teach(Teaching("Max", FREEZE, COLD, None, AT, surfaces=(("problem", "It is freezing"),),
                      said=(("problem", said),)))
    kb.teach(Teaching("Tina", FREEZE, COLD, None, AT, surfaces=(("problem", "I am freezing"),)))
    assert kb.forms("freeze") == ["It is freezing", "I am freezing"]
    assert kb.triples()[0].credits[0].said == "It is freezing."


def test_a_knowledge_base_made_by_an_older_version_still_opens(tmp_path: Path) -> None:
    from alembic import command
    from alembic.config import Config
    from sqlalchemy import create_engine

    path = tmp_path / "old.sqlite"
    engine = create_engine(f"sqlite:///{path}")
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    with engine.begin() as connection:  # the schema as the first release made it
        config.attributes["connection"] = connection
        command.upgrade(config, "0001")
        connection.execute(text("INSERT INTO concept (key, phrase, kind) VALUES "
                                "('freeze', 'freeze', 'verb'), ('cold get', 'get cold', 'verb')"))
        connection.execute(text("INSERT INTO triple (problem_id, cause_id, created_at) "
                                "VALUES (1, 2, '2026-12-14 09:00:00')"))
    engine.dispose()
    kb = KnowledgeBase(str(path))
    [triple] = kb.triples()
    assert triple.problem == Concept("freeze", "freeze", "verb", "")
    # the name lists show is the one the concept was shown with before labels were kept
    assert (triple.problem.label, triple.cause.label) == ("freezing", "get cold")
    head = ScriptDirectory(str(MIGRATIONS)).get_current_head()
    with sqlite3.connect(path) as raw:
        assert raw.execute("SELECT version_num FROM alembic_version").fetchall() == [(head,)]


def test_merge_keeps_every_credit_as_given_and_each_person_once_per_part(
        kb: KnowledgeBase) -> None:
    from apprentice.knowledge.records import Credit, Lesson

    later = AT.replace(hour=12)
    lesson = Lesson(FREEZE, COLD, COAT, AT, ("temperature",), credits=(
        Credit("Max", "problem", AT, "It is freezing."), Credit("Max", "cause", AT),
        Credit("Lena", "solution", later, "Wear a coat."),
        Credit("Tina", "confirmation", later)))
    [added] = kb.merge([lesson])
    assert added.outcome == "added" and added.triple.support == 2
    assert [(c.person, c.part, c.at, c.said) for c in added.triple.credits] == [
        ("Max", "problem", AT, "It is freezing."), ("Max", "cause", AT, None),
        ("Lena", "solution", later, "Wear a coat."), ("Tina", "confirmation", later, None)]
    # Max telling it again in a conversation is the same merge: no second credit
    again = kb.teach(Teaching("Max", FREEZE, COLD, COAT, later, parts=("problem", "cause")))
    assert again.id == added.triple.id and again.credits == added.triple.credits
    [merged] = kb.merge([Lesson(FREEZE, COLD, COAT, later, ("body",), credits=(
        Credit("Tina", "confirmation", AT.replace(day=15)),))])
    assert (merged.outcome, merged.changes) == ("merged", ("context body",
                                                           "confirmation by Tina"))


def test_retracted_knowledge_is_taught_anew_but_not_merged_back(kb: KnowledgeBase) -> None:
    first = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    kb.retract(first.id, AT, "wrong")
    [kept] = kb.merge([Teaching("Lena", FREEZE, COLD, COAT, AT).lesson()],
                      keep_retractions=True)
    assert (kept.outcome, kept.reason, kept.triple.id) == ("skipped", "retracted here", first.id)
    assert kb.count() == 0
    anew = kb.teach(Teaching("Lena", FREEZE, COLD, COAT, AT))  # a person says it again
    assert anew.id != first.id and anew.active


def test_a_concept_keeps_the_label_it_was_made_with(kb: KnowledgeBase) -> None:
    from apprentice.nlp.inflection import concept

    freezing = concept("freeze", "freeze")
    assert freezing.label == "freezing" and freezing == FREEZE  # a name, not an identity
    kb.teach(Teaching("Max", freezing, COLD, COAT, AT))
    assert kb.triples()[0].problem.label == "freezing"
    assert kb.concept("freeze") == freezing and kb.concept("freeze").label == "freezing"


def test_teachers_on_separate_connections_teaching_at_once_make_one_triple(db_path: str) -> None:
    # Like consoles in separate processes: each has its own engine and connections.
    bases = [KnowledgeBase(db_path) for _ in range(6)]
    start = threading.Barrier(len(bases))
    errors: list[Exception] = []

    def teach(index: int) -> None:
        start.wait()
        try:
            bases[index].teach(Teaching(f"Max{index}", Concept("freeze", "freeze"),
                                        Concept("cold get", "get cold"),
                                        Concept("coat wear", "wear a coat"), AT))
        except Exception as exc:  # noqa: BLE001 - collected and asserted below
            errors.append(exc)

    threads = [threading.Thread(target=teach, args=(i,)) for i in range(len(bases))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert errors == []
    [triple] = bases[0].triples()
    assert triple.support == len(bases)
    for base in bases:
        base.close()
