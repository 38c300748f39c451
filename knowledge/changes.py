"""Did anything change since I looked? A cheap answer, for robots sharing one knowledge base.

`ChangeFeed.open(engine)` gives the feed for a knowledge base's engine. `changed()` answers
without reading a table, so a robot can ask every turn:

- **PostgreSQL**: the feed LISTENs on its own connection; a transaction that changes knowledge
  NOTIFYs in the same transaction (`knowledge.db`), so the note arrives once it is committed,
  from any robot, `kb forget` or `kb import`. A lost connection is opened again at the next
  question, and then the answer is yes (a note may have been missed meanwhile).
- **SQLite**: `PRAGMA data_version` on a connection of its own changes whenever another
  connection (another process, another engine) commits to the file. It counts every commit, the
  log's too; given the store's marks of knowledge (`KnowledgeBase.change_feed`), the feed then
  reads them on its own connection and says yes only when they moved, so a turn's own log entry
  is no news. A yes means "look", and the reader compares what it finds (`catch_up`).
- anything else: always yes (the reader then looks each time).
"""

from __future__ import annotations

import logging
import sqlite3
import time
from typing import Any

from sqlalchemy import Engine

from apprentice.knowledge.db import CHANNEL

log = logging.getLogger(__name__)
RECONNECT_SECONDS = 1.0  # how often a feed whose connection was lost tries to open it again


class ChangeFeed:
    """Answers `changed()`: whether the knowledge may have changed since the last call."""

    @staticmethod
    def open(engine: Engine, marks: str | None = None) -> ChangeFeed:
        """The feed for a knowledge base's engine; `marks`, a query of one row that changes
        whenever knowledge does (SQLite only), filters out commits that change nothing else."""
        backend = engine.url.get_backend_name()
        if backend == "postgresql":
            return PostgresFeed(engine)
        database = engine.url.database
        if backend == "sqlite" and database and database != ":memory:":
            return SqliteFeed(database, marks)
        return ChangeFeed()

    def changed(self) -> bool:
        """True if something may have changed since the previous call (or since opening)."""
        return True

    def close(self) -> None:
        """Release the feed's connection."""


class SqliteFeed(ChangeFeed):
    """`PRAGMA data_version` on a dedicated connection, then the marks of knowledge."""

    def __init__(self, path: str, marks: str | None = None) -> None:
        # Its own connection: data_version only moves for commits by *other* connections.
        self._connection = sqlite3.connect(path, check_same_thread=False, isolation_level=None)
        self._marks_query = marks
        self._version = self._read()
        self._marks = self._read_marks()

    def _read(self) -> int:
        return int(self._connection.execute("PRAGMA data_version").fetchone()[0])

    def _read_marks(self) -> tuple[Any, ...] | None:
        if self._marks_query is None:
            return None
        return tuple(self._connection.execute(self._marks_query).fetchone())

    def changed(self) -> bool:
        try:
            version = self._read()
            if version == self._version:
                return False
            self._version = version
            marks = self._read_marks()
        except sqlite3.Error:
            log.warning("cannot read the knowledge base's data_version", exc_info=True)
            return True
        changed = marks is None or marks != self._marks
        self._marks = marks
        return changed

    def close(self) -> None:
        self._connection.close()


class PostgresFeed(ChangeFeed):
    """LISTEN on a dedicated connection; a NOTIFY on `knowledge.db.CHANNEL` means a change."""

    def __init__(self, engine: Engine) -> None:
        url = engine.url.set(drivername="postgresql")
        self._conninfo = url.render_as_string(hide_password=False)
        self._connection: Any = None
        self._retry_at = 0.0
        self._connect()

    def _connect(self) -> bool:
        import psycopg

        try:
            self._connection = psycopg.connect(self._conninfo, autocommit=True,
                                               connect_timeout=5)
            self._connection.execute(f"LISTEN {CHANNEL}")
        except psycopg.Error as exc:
            self._drop()
            self._retry_at = time.monotonic() + RECONNECT_SECONDS
            log.warning("cannot listen for knowledge changes: %s", str(exc).strip())
            return False
        return True

    def _drop(self) -> None:
        if self._connection is not None:
            try:
                self._connection.close()
            except Exception:  # noqa: BLE001 - a broken connection may fail to close
                pass
        self._connection = None

    def changed(self) -> bool:
        import psycopg

        if self._connection is None:
            if time.monotonic() < self._retry_at:
                return False  # the database is away: nothing new can be read from it either
            return self._connect()  # listening again: a note may have been missed meanwhile
        try:
            return len(list(self._connection.notifies(timeout=0))) > 0  # read them all
        except psycopg.Error:
            log.warning("lost the connection that listens for knowledge changes")
            self._drop()
            return self._connect()

    def close(self) -> None:
        self._drop()
