"""Opening a knowledge base: engine, SQLite durability pragmas and schema migrations."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import platformdirs
from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import Engine, create_engine, event
from sqlalchemy.engine import make_url
from sqlalchemy.exc import ArgumentError, SQLAlchemyError

from apprentice.knowledge.errors import KnowledgeError

log = logging.getLogger(__name__)

MIGRATIONS = Path(__file__).with_name("migrations")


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


def _sqlite_pragmas(dbapi_connection: Any, _record: Any) -> None:
    # WAL + synchronous=FULL: an acknowledged commit survives a killed process and a power loss,
    # and readers never block the writer. Set on every connection, since pragmas are per connection.
    cursor = dbapi_connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=FULL")
    cursor.execute("PRAGMA busy_timeout=5000")
    cursor.execute("PRAGMA foreign_keys=ON")
    cursor.close()


def open_engine(path_or_url: str) -> Engine:
    """Create the engine for a knowledge base and bring its schema up to date.

    Raises:
        KnowledgeError: the URL is not valid, or the database cannot be reached or migrated.
    """
    try:
        url = make_url(as_url(path_or_url))
        engine = create_engine(url)
        if url.get_backend_name() == "sqlite":
            event.listen(engine, "connect", _sqlite_pragmas)
        migrate(engine)
    except (SQLAlchemyError, ArgumentError, ImportError, OSError) as exc:
        reason = str(getattr(exc, "orig", None) or exc).strip().splitlines()[0]
        raise KnowledgeError(f"cannot open the knowledge base {_shown(path_or_url)}: "
                             f"{reason}") from exc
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
    """Upgrade the schema to the newest migration (a no-op when it is current)."""
    config = _alembic_config()
    head = ScriptDirectory.from_config(config).get_current_head()
    with engine.begin() as connection:
        current = MigrationContext.configure(connection).get_current_revision()
        if current == head:
            return
        log.info("migrating knowledge base from %s to %s", current, head)
        config.attributes["connection"] = connection
        command.upgrade(config, "head")
