"""Opening a knowledge base: engine, SQLite durability pragmas and schema migrations."""

from __future__ import annotations

import logging
import re
from pathlib import Path
from typing import Any

import platformdirs
from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import Connection, Engine, create_engine, event, text
from sqlalchemy.engine import make_url
from sqlalchemy.exc import ArgumentError, OperationalError, SQLAlchemyError

from apprentice.knowledge.faults import knowledge_fault
from apprentice.knowledge.models import ROBOT_OPTION

log = logging.getLogger(__name__)

MIGRATIONS = Path(__file__).with_name("migrations")
BUSY_TIMEOUT_MS = 5_000  # how long a process waits for another's write (or migration) to end
# Any number that identifies "the apprentice schema migration" to PostgreSQL's advisory locks.
MIGRATION_LOCK = 0x61707072
WRITE_OPTION = "apprentice_write"  # execution option of the engine that writes (see `writer`)
LOG_OPTION = "apprentice_log"  # execution option of the engine that appends to the log
# The advisory lock every writing transaction holds on PostgreSQL (see `_lock_before_reading`).
WRITE_LOCK = 0x61707077
# The channel a PostgreSQL transaction that changed knowledge NOTIFYs (knowledge.changes listens).
CHANNEL = "apprentice_knowledge"
# Statements that change knowledge (triples, their contexts and provenance, learned phrases),
# not the log.
_KNOWLEDGE_WRITE = re.compile(
    r'^\s*(?:INSERT\s+INTO|UPDATE|DELETE\s+FROM)\s+'
    r'"?(?:triple|triple_context|provenance|concept_equivalence)"?\b', re.IGNORECASE)
_LOG_APPEND = re.compile(r'^\s*INSERT\s+INTO\s+"?log_entry"?\b', re.IGNORECASE)


def default_url() -> str:
    """The default knowledge base: a SQLite file in the user's data directory."""
    folder = Path(platformdirs.user_data_dir("apprentice"))
    folder.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{folder / 'knowledge.sqlite'}"


def as_url(path_or_url: str) -> str:
    """Accept either an SQLAlchemy URL or a plain file path (taken as SQLite)."""
    if "://" in path_or_url:
        return path_or_url
    return f"sqlite:///{Path(path_or_url).expanduser().resolve()}"


def _sqlite_pragmas(dbapi_connection: Any, _record: Any, synchronous: str = "FULL") -> None:
    # WAL + synchronous=FULL: an acknowledged commit survives a killed process and a power loss,
    # and readers never block the writer. Set on every connection, since pragmas are per connection.
    # The busy timeout comes first: switching a new file to WAL needs a lock that another
    # process opening the same file at the same moment may hold.
    cursor = dbapi_connection.cursor()
    cursor.execute(f"PRAGMA busy_timeout={BUSY_TIMEOUT_MS}")
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute(f"PRAGMA synchronous={synchronous}")
    cursor.execute("PRAGMA foreign_keys=ON")
    cursor.close()
    # We delimit transactions ourselves (`_begin`): Python's sqlite3 would otherwise run
    # SELECTs outside any transaction and commit before DDL, so a read-then-insert could race
    # another process and a migration could stop half-way.
    dbapi_connection.isolation_level = None


def _begin(connection: Connection) -> None:
    # A writer takes the write lock before it reads what it will change: two processes teaching
    # the same concept at once then run one after the other (the second waits up to the busy
    # timeout) instead of both inserting it. Readers take a consistent snapshot.
    immediate = connection.get_execution_options().get(WRITE_OPTION, False)
    connection.exec_driver_sql("BEGIN IMMEDIATE" if immediate else "BEGIN")


def _begin_postgresql(connection: Connection) -> None:
    connection.info.pop(CHANNEL, None)
    connection.info.pop(WRITE_OPTION, None)
    if connection.get_execution_options().get(LOG_OPTION, False):
        # As on SQLite: a log entry's commit does not wait for the server's disk flush.
        connection.exec_driver_sql("SET LOCAL synchronous_commit TO OFF")


def _lock_before_reading(connection: Connection, cursor: Any, statement: str,
                         *_args: Any) -> None:
    # PostgreSQL's equivalent of BEGIN IMMEDIATE: a writer takes one transaction-scoped
    # advisory lock before its first statement that reads or changes knowledge, so robots
    # teaching the same concept at once run one after the other (READ COMMITTED: every
    # statement after the lock sees what the previous writer committed) instead of racing into
    # a unique-constraint violation. Appending to the log needs no lock, so a turn's log entries
    # never wait for another robot's teaching. The lock ends with the transaction, also when
    # the connection is lost. Readers take no lock.
    if WRITE_OPTION in connection.info or _LOG_APPEND.match(statement) or \
            not connection.get_execution_options().get(WRITE_OPTION, False):
        return
    connection.info[WRITE_OPTION] = True
    lock = cursor.connection.cursor()
    try:
        lock.execute(f"SELECT pg_advisory_xact_lock({WRITE_LOCK})")
    finally:
        lock.close()


def _notify_knowledge_change(connection: Connection, cursor: Any, statement: str,
                             *_args: Any) -> None:
    # A statement that changed knowledge queues one NOTIFY in the same transaction: PostgreSQL
    # delivers it to every listening robot when, and only if, the transaction commits (and
    # folds repeats within a transaction into one). Sent on a cursor of its own, so the
    # statement's results stay readable.
    if CHANNEL in connection.info or not _KNOWLEDGE_WRITE.match(statement):
        return
    connection.info[CHANNEL] = True
    notify = cursor.connection.cursor()
    try:
        notify.execute(f"NOTIFY {CHANNEL}")
    finally:
        notify.close()


def writer(engine: Engine, robot: str | None = None) -> Engine:
    """The engine for transactions that write: on SQLite they begin with the write lock held
    (on PostgreSQL with an advisory lock), and the provenance they insert names `robot`."""
    return engine.execution_options(**{WRITE_OPTION: True, ROBOT_OPTION: robot})


def appender(engine: Engine) -> Engine:
    """The engine for appending to the utterance log: its commits do not wait for the disk, so
    a turn costs at most one synced commit, and that one is for knowledge.

    What was said is a log, not knowledge. A killed process loses nothing either way; a power
    cut may lose the last lines, and the next knowledge commit's sync makes them durable too
    (SQLite's WAL and PostgreSQL's WAL are flushed in order). On SQLite the log has
    connections of its own (synchronous=NORMAL); on PostgreSQL each log transaction turns off
    `synchronous_commit` for itself.
    """
    if engine.dialect.name != "sqlite":
        return engine.execution_options(**{LOG_OPTION: True})
    if engine.url.database in (None, "", ":memory:"):
        return writer(engine)  # one database per connection pool: nothing to sync anyway
    log_engine = create_engine(engine.url)
    event.listen(log_engine, "connect",
                 lambda connection, record: _sqlite_pragmas(connection, record, "NORMAL"))
    event.listen(log_engine, "begin", _begin)
    return writer(log_engine)


def open_engine(path_or_url: str) -> Engine:
    """Create the engine for a knowledge base and bring its schema up to date.

    Raises:
        KnowledgeFault: the URL is not valid, or the database cannot be reached or migrated
            (the message says why: read-only, damaged, ...).
    """
    try:
        url = make_url(as_url(path_or_url))
        backend = url.get_backend_name()
        # Elsewhere a pooled connection is checked before use: a server that restarted (or a
        # network that dropped) costs one failed transaction at most, then robots reconnect.
        engine = create_engine(url, pool_pre_ping=backend != "sqlite")
        if backend == "sqlite":
            event.listen(engine, "connect", _sqlite_pragmas)
            event.listen(engine, "begin", _begin)
        elif backend == "postgresql":
            event.listen(engine, "begin", _begin_postgresql)
            event.listen(engine, "before_cursor_execute", _lock_before_reading)
            event.listen(engine, "after_cursor_execute", _notify_knowledge_change)
        migrate(engine)
    except (SQLAlchemyError, ArgumentError, ImportError, OSError) as exc:
        raise knowledge_fault(exc, opening=_shown(path_or_url)) from exc
    return engine


def _shown(path_or_url: str) -> str:
    try:
        return make_url(as_url(path_or_url)).render_as_string(hide_password=True)
    except ArgumentError:
        return repr(path_or_url)


def _alembic_config() -> Config:
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    return config


def migrate(engine: Engine) -> None:
    """Upgrade the schema to the newest migration (a no-op when it is current).

    The whole upgrade is one transaction, and one process migrates while others wait: on
    SQLite the transaction starts with ``BEGIN IMMEDIATE`` (the write lock, taken before the
    revision is read; see `_begin`), and DDL stays inside it; on PostgreSQL, whose DDL is
    transactional, an advisory lock serialises migrators. A process killed mid-way leaves the
    previous schema intact, and a process that waited finds the schema current.
    """
    config = _alembic_config()
    head = ScriptDirectory.from_config(config).get_current_head()
    for attempt in range(MIGRATION_ATTEMPTS):
        try:
            _migrate_once(engine, config, head)
            return
        except OperationalError as error:
            # Several robots opening one new SQLite file at once on a loaded machine: one
            # migrates, and a waiter can outlast the busy timeout. Nothing was changed by the
            # failed try (one transaction), so it tries again and then finds the schema current.
            if "locked" not in str(error) or attempt + 1 == MIGRATION_ATTEMPTS:
                raise
            log.warning("knowledge base busy while migrating; trying again")


# How often a process tries to open a knowledge base another process is migrating.
MIGRATION_ATTEMPTS = 3


def _migrate_once(engine: Engine, config: Config, head: str | None) -> None:
    with engine.connect() as connection:
        if _revision(connection) == head:
            return
    with writer(engine).connect() as connection, connection.begin():
        if connection.dialect.name == "postgresql":
            connection.execute(text("SELECT pg_advisory_xact_lock(:key)"),
                               {"key": MIGRATION_LOCK})
        current = _revision(connection)  # again, under the lock: another may have migrated
        if current == head:
            return
        log.info("migrating knowledge base from %s to %s", current, head)
        config.attributes["connection"] = connection
        command.upgrade(config, "head")


def _revision(connection: Connection) -> str | None:
    return MigrationContext.configure(connection).get_current_revision()
