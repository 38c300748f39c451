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

from apprentice.knowledge.db import BUSY_TIMEOUT_MS, MIGRATIONS, appender, writer
from apprentice.knowledge.models import Base
from apprentice.knowledge.records import Concept, Credit, Lesson, Teaching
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


# -- the fast paths: one merge for many lessons, few statements, the planner's slim read ------

def _lessons() -> list:  # type: ignore[type-arg]
    """Lessons that exercise every rule of `merge`: shared problems and causes, a second
    solution, unsolved then solved, taught twice, quoted and logged utterances, forms,
    confirmations and contexts."""
    import sys

    from apprentice.knowledge.records import Credit, Lesson

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
    from shape import teachings  # the benchmark's realistic knowledge

    lessons = [t.lesson() for t in teachings(300, seed=3, people=12)]
    later = AT.replace(hour=15)
    queue, bus = Concept("queue", "queue", "thing"), Concept("bus miss", "miss the bus")
    lessons += [
        Lesson(queue, bus, None, AT, ("temperature",), (
            Credit("Lena", "problem", AT, "It is freezing."), Credit("Lena", "cause", AT)),
            forms=(("queue", "The queue"), ("bus miss", "I miss the bus"))),
        Lesson(queue, bus, COAT, later, ("body",), (
            Credit("Omar", "solution", later, "Wear a coat."),
            Credit("Tina", "confirmation", later)), forms=(("queue", "This queue"),)),
        Lesson(queue, bus, Concept("scarf wear", "wear a scarf"), later, (), (
            Credit("Omar", "solution", later),)),
        Lesson(queue, bus, COAT, later, (), (Credit("Tina", "confirmation", later),
                                               Credit("Ann", "confirmation", later))),
        Lesson(queue, bus, None, later, ("temperature",), (Credit("Lena", "problem", later),)),
    ]
    return lessons


def test_many_lessons_merged_at_once_are_merged_as_one_by_one(tmp_path: Path) -> None:
    lessons = _lessons()
    at_once, one_by_one = (KnowledgeBase(str(tmp_path / f"{name}.sqlite"))
                           for name in ("batch", "single"))
    batch = at_once.merge(lessons)
    single = [merged for lesson in lessons for merged in one_by_one.merge([lesson])]
    assert [m.outcome for m in batch].count("added") > 200
    assert {m.outcome for m in batch} == {"added", "merged", "skipped"}
    assert batch == single  # each outcome shows the triple as it was right after its lesson
    assert at_once.triples(include_retracted=True) == one_by_one.triples(include_retracted=True)
    assert at_once.concept_forms() == one_by_one.concept_forms()
    assert at_once.people() == one_by_one.people()
    [scarf] = [t for t in at_once.triples() if t.solution and t.solution.key == "scarf wear"]
    assert [(c.person, c.part) for c in scarf.credits] == [  # who taught the problem, kept
        ("Lena", "problem"), ("Lena", "cause"), ("Omar", "solution")]
    for base in (at_once, one_by_one):
        base.close()


def _statements(kb: KnowledgeBase) -> list[str]:
    from sqlalchemy import event

    seen: list[str] = []
    event.listen(kb.engine, "before_cursor_execute",
                 lambda _c, _cur, statement, *_a: seen.append(statement))
    return seen


def test_a_teaching_step_is_a_handful_of_statements_and_a_batch_is_not_many_more(
        kb: KnowledgeBase) -> None:
    seen = _statements(kb)
    conversation = kb.start_conversation("Max", AT)
    said = kb.log(conversation, "Max", "It is freezing.", (), AT)
    seen.clear()
    first = kb.teach(Teaching("Max", FREEZE, COLD, None, AT, ("temperature",),
                              (("problem", "It is freezing"),), (("problem", said),)))
    assert len(seen) <= 10, seen
    seen.clear()
    done = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT, parts=("solution",)))
    assert len(seen) <= 12, seen
    assert done.id == first.id and done.credits[0].said == "It is freezing."
    seen.clear()
    kb.merge(_lessons())  # hundreds of lessons: one executemany per table
    assert len(seen) <= 30, len(seen)


def test_a_confirmation_costs_the_same_statements_however_many_came_before(
        kb: KnowledgeBase) -> None:
    triple = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    seen = _statements(kb)
    counts = []
    for i in range(40):
        seen.clear()
        confirmed = kb.confirm(triple.id, f"Visitor{i}", AT.replace(minute=i))
        counts.append(len(seen))
    # 9: reading the triple, the person, the row, and the support the store keeps
    assert set(counts) == {counts[0]} and counts[0] <= 9
    assert confirmed.support == 41 and kb.triple(triple.id) == confirmed


def test_the_planner_reads_every_active_triple_with_its_support_and_shared_concepts(
        kb: KnowledgeBase) -> None:
    kb.merge(_lessons())
    wrong = kb.teach(Teaching("Bob", FREEZE, Concept("hot get", "get hot"), COAT, AT))
    kb.retract(wrong.id, AT, "wrong")
    kb.confirm(kb.triples()[0].id, "Visitor", AT)
    dark, trip = Concept("dark", "dark", "state"), Concept("trip", "trip")
    for person in ("Bob", "Eve"):  # unsolved: everyone who taught it supports it
        unsolved = kb.teach(Teaching(person, dark, trip, None, AT, parts=("problem",)))
    full = kb.triples()
    slim = kb.rule_rows()
    assert [t.id for t in slim] == [t.id for t in full] and wrong.id not in {t.id for t in slim}
    for row, record in zip(slim, full, strict=True):
        assert (row.problem, row.cause, row.solution, row.contexts, row.created_at) == (
            record.problem, record.cause, record.solution, record.contexts, record.created_at)
        assert row.support == record.support and row.credits == ()
    assert [t.support for t in slim if t.id == unsolved.id] == [2]
    assert {t.support for t in slim} >= {1, 2}
    by_key: dict[str, Concept] = {}
    for row in slim:
        for concept in (row.problem, row.cause, row.solution):
            if concept is not None:
                assert by_key.setdefault(concept.key, concept) is concept  # one object each


def _kept_support(kb: KnowledgeBase) -> dict[int, int]:
    """The support the store keeps, checked against the records' own count (`support`)."""
    kept = {row.id: row.support for row in kb.rule_rows()}
    assert kept == {record.id: record.support for record in kb.triples()}
    return kept


def test_the_support_the_store_keeps_follows_every_write_that_changes_it(
        tmp_path: Path) -> None:
    kb = KnowledgeBase(str(tmp_path / "support.sqlite"))
    console = KnowledgeBase(kb.url, channel="console hall 1")
    try:
        first = kb.teach(Teaching("Lena", FREEZE, COLD, None, AT, ("temperature",)))
        kb.teach(Teaching("Omar", FREEZE, COLD, None, AT))
        assert _kept_support(kb) == {first.id: 2}  # unsolved: everyone who taught it
        kb.teach(Teaching("Tina", FREEZE, COLD, COAT, AT, parts=("solution",)))
        assert _kept_support(kb) == {first.id: 1}  # solved: who taught the solution
        kb.confirm(first.id, "Omar", AT)
        kb.confirm(first.id, "Omar", AT)  # the same person again: the same source
        assert _kept_support(kb) == {first.id: 2}
        for name in ("Ann", "Bea", "Cid"):  # names typed at one console: one source
            console.confirm(first.id, name, AT)
        assert _kept_support(kb) == {first.id: 3}
        kb.erase_person("Tina")  # the marker keeps her support
        kb.merge([Lesson(FREEZE, COLD, COAT, AT, credits=(
            Credit("Robot", "confirmation", AT, channel="import other.json"),))])
        second = kb.teach(Teaching("Max", FREEZE, COLD, Concept("tea drink", "drink tea"), AT))
        assert _kept_support(kb) == {first.id: 4, second.id: 1}
        kb.retract(second.id, AT, "wrong")
        assert _kept_support(kb) == {first.id: 4}
    finally:
        console.close()
        kb.close()


def test_only_knowledge_waits_for_the_disk_the_log_of_what_was_said_does_not(
        kb: KnowledgeBase) -> None:
    # A turn costs at most one synced commit: the log is appended with synchronous=NORMAL (a
    # killed process still loses nothing in WAL mode), knowledge is committed with FULL.
    def synchronous(engine: object) -> int:
        with engine.connect() as connection:  # type: ignore[attr-defined]
            return int(connection.exec_driver_sql("PRAGMA synchronous").scalar())

    assert synchronous(writer(kb.engine)) == 2  # FULL
    log = appender(kb.engine)
    assert synchronous(log) == 1  # NORMAL
    conversation = kb.start_conversation("Max", AT)
    said = kb.log(conversation, "Max", "It is freezing.", (), AT)
    triple = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT, parts=("problem",),
                               said=(("problem", said),)))
    assert triple.credits[0].said == "It is freezing."
    log.dispose()


def test_catching_up_reads_only_what_changed_in_one_statement_when_nothing_did(
        kb: KnowledgeBase) -> None:
    first = kb.teach(Teaching("Max", FREEZE, COLD, COAT, AT))
    version, mark, retracted = kb.version(), kb.meanings_mark(), kb.retracted_ids()
    seen = _statements(kb)
    calm = kb.news(version, mark, retracted)
    assert [s for s in seen if s != "BEGIN"] == seen[-1:]  # one statement, after BEGIN
    assert calm.triples == [] and calm.version == version
    assert calm.retracted is None and calm.equivalences is None
    second = kb.teach(Teaching("Tina", Concept("hot", "hot"), Concept("thirsty get",
                                "get thirsty"), Concept("water drink", "drink water"), AT))
    kb.retract(first.id, AT, "wrong")
    news = kb.news(version, mark, retracted)
    assert {t.id for t in news.triples} == {first.id, second.id}
    assert news.retracted == {first.id} and news.version == kb.version()
    assert [t.id for t in kb.news(version, mark, retracted, skip={second.id}).triples] == \
        [first.id]
