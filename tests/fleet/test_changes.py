"""Changes reach every robot at once: a conversation in progress uses what another process
committed (or `kb forget` retracted) from its next turn, on SQLite and on PostgreSQL."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable
from datetime import datetime
from pathlib import Path

import pytest
from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY

from apprentice.knowledge.changes import ChangeFeed
from apprentice.knowledge.db import CHANNEL
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase

APPRENTICE = [sys.executable, "-m", "apprentice.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}
AT = datetime(2026, 12, 14, 9)


@pytest.fixture(params=["sqlite", "postgresql"])
def shared_db(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """One knowledge base that several processes open: a SQLite file or a PostgreSQL database."""
    if request.param == "sqlite":
        return str(tmp_path / "shared.sqlite")
    return str(request.getfixturevalue("pg_url"))


def eventually(check: Callable[[], bool], seconds: float = 10.0) -> bool:
    """Whether `check` comes true within a deadline (a note is delivered just after a commit)."""
    deadline = time.monotonic() + seconds
    while not check():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.01)
    return True


class Console:
    """A running `apprentice chat`, one line in, one reply out."""

    def __init__(self, db: str, user: str) -> None:
        self.process = subprocess.Popen([*APPRENTICE, "chat", "--user", user, "--db", db],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.DEVNULL, text=True, env=ENV)

    def say(self, line: str) -> str:
        assert self.process.stdin and self.process.stdout
        self.process.stdin.write(line + "\n")
        self.process.stdin.flush()
        return self.process.stdout.readline().strip()

    def close(self) -> None:
        assert self.process.stdin
        self.process.stdin.close()
        self.process.wait(timeout=60)


def test_a_running_console_uses_what_another_process_taught_or_forgot_from_its_next_turn(
        shared_db: str) -> None:
    KnowledgeBase(shared_db).close()  # the schema exists before anyone talks
    tom = Console(shared_db, "Tom")
    try:
        assert tom.say("Hello.").startswith("Robot: ")  # Tom's conversation is in progress
        max_ = subprocess.run([*APPRENTICE, "chat", "--user", "Max", "--db", shared_db],
                              input="".join(f"{line}\n" for line in MAX_LINES),
                              capture_output=True, text=True, timeout=120, env=ENV)
        assert max_.stdout.splitlines() == [f"Robot: {line}" for line in MAX_REPLIES]
        assert tom.say("I am freezing.") == f"Robot: {TINA_REPLY}"  # the very next turn
        tom.say("Thank you.")
        forget = subprocess.run([*APPRENTICE, "kb", "forget", "1", "--yes", "--db", shared_db],
                                capture_output=True, text=True, timeout=120, env=ENV)
        assert forget.returncode == 0, forget.stderr
        after = tom.say("I am freezing.")
        assert after.startswith("Robot: ") and "coat" not in after
    finally:
        tom.close()


def test_the_feed_says_changed_only_after_another_connection_commits(shared_db: str) -> None:
    robot, other = KnowledgeBase(shared_db), KnowledgeBase(shared_db)
    feed = robot.change_feed()
    # On SQLite, without the store's marks every commit is news (PostgreSQL: only knowledge
    # notifies, whichever way the feed is opened).
    bare = ChangeFeed.open(robot.engine)
    try:
        assert not feed.changed() and not bare.changed()
        conversation = other.start_conversation("Max", AT)
        other.log(conversation, "Max", "Hello.", (), AT)  # the log is no knowledge
        if robot.engine.url.get_backend_name() == "sqlite":
            assert bare.changed()  # data_version moves as soon as the other commits
        assert not feed.changed()
        other.teach(Teaching("Max", Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                             Concept("coat wear", "wear a coat"), AT))
        assert eventually(feed.changed)
        assert not feed.changed()  # told once
        other.retract(1, AT, "wrong")
        assert eventually(feed.changed)
        assert not feed.changed()
    finally:
        feed.close()
        bare.close()
        robot.close()
        other.close()


def test_on_postgresql_only_knowledge_notifies_and_only_once_committed(pg_url: str) -> None:
    import psycopg

    other = KnowledgeBase(pg_url)
    conninfo = other.engine.url.set(drivername="postgresql").render_as_string(False)
    listener = psycopg.connect(conninfo, autocommit=True)
    listener.execute(f"LISTEN {CHANNEL}")
    try:
        conversation = other.start_conversation("Max", AT)
        other.log(conversation, "Max", "Hello.", (), AT)  # the log is no knowledge
        with other.engine.connect() as connection:  # a change rolled back is never told
            transaction = connection.begin()
            connection.exec_driver_sql("UPDATE triple SET retracted_reason = 'x' WHERE id = -1")
            transaction.rollback()
        other.teach(Teaching("Max", Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                             Concept("coat wear", "wear a coat"), AT))  # one transaction
        with psycopg.connect(conninfo, autocommit=True) as sender:  # notes arrive in order
            sender.execute(f"NOTIFY {CHANNEL}, 'sentinel'")
        notes: list[str] = []
        for note in listener.notifies(timeout=10):
            notes.append(note.payload)
            if note.payload == "sentinel":
                break
        assert notes == ["", "sentinel"]
    finally:
        listener.close()
        other.close()


def test_a_feed_whose_server_restarted_listens_again(postgres_server: object) -> None:
    from pg_server import PostgresServer

    server = PostgresServer().start()  # its own server: the others' tests keep theirs
    try:
        url = server.create_database("restart")
        robot, other = KnowledgeBase(url), KnowledgeBase(url)
        feed = ChangeFeed.open(robot.engine)
        server.stop()
        server.start()
        feed.changed()  # notices the lost connection and listens again
        other.teach(Teaching("Max", Concept("freeze", "freeze"), Concept("cold get", "get cold"),
                             Concept("coat wear", "wear a coat"), AT))  # pre-ping: reconnects
        assert eventually(feed.changed)
        feed.close()
        robot.close()
        other.close()
    finally:
        server.close()
