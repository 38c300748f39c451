"""Migrations are atomic and locked: a killed migration leaves the previous schema, and processes
opening one new file at the same moment all succeed (bench/bench_reliability.py runs more trials).
"""

from __future__ import annotations

import random
import signal
import sqlite3
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.script import ScriptDirectory
from sqlalchemy import create_engine, text

from apprentice.knowledge.db import MIGRATIONS
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase

HEAD = ScriptDirectory(str(MIGRATIONS)).get_current_head()
OPEN = ("import sys; from apprentice.knowledge.store import KnowledgeBase; "
        "print('ready', flush=True); KnowledgeBase(sys.argv[1]).close(); print('done')")


def _old_base(path: Path, concepts: int) -> None:
    """A knowledge base as the first release (0001) made it, with some knowledge in it."""
    engine = create_engine(f"sqlite:///{path}")
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.upgrade(config, "0001")
        connection.execute(text("INSERT INTO concept (key, phrase, kind) VALUES (:k, :k, 'verb')"),
                           [{"k": f"word{i}"} for i in range(concepts)])
        connection.execute(text("INSERT INTO triple (problem_id, cause_id, created_at) "
                                "VALUES (1, 2, '2026-12-14 09:00:00')"))
    engine.dispose()


def _kill_while_opening(path: Path, rng: random.Random, window: float) -> bool:
    """Start a process that opens ``path``; kill it at a random moment; True if it finished."""
    process = subprocess.Popen([sys.executable, "-c", OPEN, str(path)], stdout=subprocess.PIPE,
                               text=True)
    assert process.stdout is not None
    assert process.stdout.readline().strip() == "ready"
    time.sleep(rng.uniform(0, window))  # the kill lands before, during or after the migration
    process.send_signal(signal.SIGKILL)
    out, _ = process.communicate()
    return "done" in out


def _revision(path: Path) -> str:
    with sqlite3.connect(path) as raw:
        return str(raw.execute("SELECT version_num FROM alembic_version").fetchone()[0])


def test_a_migration_killed_on_a_new_file_leaves_a_file_that_opens(tmp_path: Path) -> None:
    rng = random.Random(8)
    for trial in range(8):
        path = tmp_path / f"new{trial}.sqlite"
        _kill_while_opening(path, rng, 0.15)
        KnowledgeBase(str(path)).close()  # must open (and finish the migration) every time
        assert _revision(path) == HEAD


def test_an_upgrade_killed_midway_keeps_the_old_schema_and_its_knowledge(tmp_path: Path) -> None:
    rng = random.Random(9)
    for trial in range(8):
        path = tmp_path / f"old{trial}.sqlite"
        _old_base(path, concepts=20_000)
        finished = _kill_while_opening(path, rng, 0.4)
        if not finished:
            assert _revision(path) in ("0001", HEAD)  # never a schema in between
        kb = KnowledgeBase(str(path))
        [triple] = kb.triples()
        assert triple.problem.key == "word0"
        kb.close()
        assert _revision(path) == HEAD


def test_four_processes_opening_one_new_file_at_once_all_succeed(tmp_path: Path) -> None:
    for trial in range(3):
        path = tmp_path / f"race{trial}.sqlite"
        processes = [subprocess.Popen([sys.executable, "-c", OPEN, str(path)],
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                     for _ in range(4)]
        results = [p.communicate(timeout=120) for p in processes]
        assert [p.returncode for p in processes] == [0, 0, 0, 0], [err for _, err in results]
        assert _revision(path) == HEAD


def test_0009_reads_every_older_triple_as_a_consequence_and_downgrades(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    _old_base(path, concepts=2)
    kb = KnowledgeBase(str(path))
    try:
        assert [t.relation for t in kb.triples()] == ["consequence"]
    finally:
        kb.close()
    engine = create_engine(f"sqlite:///{path}")
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.downgrade(config, "0008")
        columns = {row[1] for row in connection.execute(text("PRAGMA table_info(triple)"))}
        assert "relation" not in columns
        assert connection.execute(text("SELECT count(*) FROM triple")).scalar() == 1
    engine.dispose()
    assert _revision(path) == "0008"
    KnowledgeBase(str(path)).close()  # and up again, to the head
    assert _revision(path) == HEAD == "0010"


def test_the_support_revision_counts_what_existing_knowledge_has(tmp_path: Path) -> None:
    path = tmp_path / "before-support.sqlite"
    kb = KnowledgeBase(str(path))
    console = KnowledgeBase(kb.url, channel="console hall 1")
    at = datetime(2026, 12, 14, 9)
    freeze, cold = Concept("freeze", "freeze"), Concept("cold get", "get cold")
    kb.teach(Teaching("Lena", freeze, cold, None, at))
    kb.teach(Teaching("Omar", freeze, cold, None, at))
    solved = kb.teach(Teaching("Max", Concept("rain", "raining"), Concept("wet get", "get wet"),
                               Concept("umbrella take", "take an umbrella"), at))
    for name in ("Ann", "Bea"):
        console.confirm(solved.id, name, at)
    kb.confirm(solved.id, "Ann", at)
    expected = {record.id: record.support for record in kb.triples()}
    console.close()
    kb.close()
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    engine = create_engine(f"sqlite:///{path}")
    with engine.begin() as connection:
        config.attributes["connection"] = connection
        command.downgrade(config, "0009")
    engine.dispose()
    assert _revision(path) == "0009"
    reopened = KnowledgeBase(str(path))  # upgrades, counting the support of what it holds
    try:
        assert _revision(path) == HEAD
        assert {row.id: row.support for row in reopened.rule_rows()} == expected == {1: 2, 2: 3}
    finally:
        reopened.close()
