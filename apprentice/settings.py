"""Where a command's knowledge base and log file are: options, environment variables, defaults.

Every command resolves its knowledge base with :func:`resolve_db` and sets up logging with
:func:`setup_logging`, so the rules are the same everywhere:

``APPRENTICE_DB``
    The knowledge base (a SQLite file path or any SQLAlchemy URL) when ``--db`` is not given.
    Without either, ``chat``, ``rules``, ``graph`` and ``kb`` use
    ``knowledge.sqlite`` in the user's data directory; ``sim`` and ``chat --sim`` use a temporary
    knowledge base that holds only the scenario's knowledge.
``APPRENTICE_LOG_DIR``
    The folder of the log file ``apprentice.log`` (default: the user's log directory, e.g.
    ``~/.local/state/apprentice/log``). The file rotates at 1 MB and keeps 3 old ones.
``APPRENTICE_USER``
    Who is talking in ``apprentice chat`` when ``--user`` is not given (default: Visitor).
``APPRENTICE_ROBOT``
    Which robot of a fleet this is (``chat``/``sim`` ``--robot``; default: the host name),
    recorded with everything it learns.
``APPRENTICE_LOG_RETENTION``
    How many days the utterance log keeps what was said (``--log-retention``; default 30;
    ``forever`` keeps it all). ``chat`` deletes older entries when it starts, ``kb prune-log``
    on demand.
``APPRENTICE_TRUST``
    The trust policy file (``chat`` and ``kb review`` ``--trust``; default: the shipped
    ``data/trust.yaml``): the teaching rate per source, trusted and banned people.

Nothing here imports a floor at module level: the command tree imports this module and must
answer ``--help`` at once.
"""

from __future__ import annotations

import logging
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from apprentice.knowledge.trust import TrustPolicy

DB_VARIABLE = "APPRENTICE_DB"
LOG_DIR_VARIABLE = "APPRENTICE_LOG_DIR"
USER_VARIABLE = "APPRENTICE_USER"
ROBOT_VARIABLE = "APPRENTICE_ROBOT"
TRUST_VARIABLE = "APPRENTICE_TRUST"
RETENTION_VARIABLE = "APPRENTICE_LOG_RETENTION"
DEFAULT_RETENTION = "30"  # days the utterance log keeps what was said
FOREVER = "forever"
LOG_FILE = "apprentice.log"
LOG_BYTES = 1_000_000  # one file's size before it rotates
LOG_BACKUPS = 3  # rotated files kept: apprentice.log.1 ... .3

__all__ = ["DB_VARIABLE", "LOG_DIR_VARIABLE", "RETENTION_VARIABLE", "ROBOT_VARIABLE",
           "TRUST_VARIABLE", "USER_VARIABLE", "default_retention", "default_robot", "default_user",
           "log_dir", "resolve_trust", "retention_days",
           "resolve_db", "setup_logging", "shown_url"]


def default_user() -> str:
    """Who talks in ``chat`` without ``--user``: ``$APPRENTICE_USER``, else Visitor."""
    return os.environ.get(USER_VARIABLE) or "Visitor"


def default_robot() -> str:
    """Which robot this is without ``--robot``: ``$APPRENTICE_ROBOT``, else the host name."""
    import socket

    return os.environ.get(ROBOT_VARIABLE) or socket.gethostname().split(".")[0] or "robot"


def resolve_trust(option: str | Path | None) -> TrustPolicy:
    """The trust policy: ``--trust``, else ``$APPRENTICE_TRUST``, else the shipped one.

    Raises:
        KnowledgeError: (a TrustFileError) the file is missing or not valid, in one line.
    """
    from apprentice.knowledge.trust import default_policy, load_policy

    chosen = option or os.environ.get(TRUST_VARIABLE)
    return load_policy(Path(chosen).expanduser()) if chosen else default_policy()


def default_retention() -> str:
    """The log retention without ``--log-retention``: ``$APPRENTICE_LOG_RETENTION``, else 30."""
    return os.environ.get(RETENTION_VARIABLE) or DEFAULT_RETENTION


def retention_days(text: str) -> int | None:
    """A retention setting as days (None: forever); the option's type, so a bad value, also
    in the environment variable, is a usage error.

    Raises:
        ValueError: not a whole number of days from 1 up, nor ``forever``.
    """
    if text.strip().lower() == FOREVER:
        return None
    days = int(text)
    if days < 1:
        raise ValueError(f"{days} days")
    return days


retention_days.__name__ = "number of days (or 'forever')"  # how argparse names a bad value


def resolve_db(option: str | None, *, temporary: bool = False) -> str | None:
    """The knowledge base a command opens, as an SQLAlchemy URL.

    Args:
        option: The ``--db`` value (a file path or a URL), if given.
        temporary: The command's default is a temporary knowledge base (``sim``): without
            ``--db`` and ``$APPRENTICE_DB`` the answer is None, and the command makes one.

    Returns:
        ``--db``, else ``$APPRENTICE_DB``, else the user's data directory's
        ``knowledge.sqlite`` (or None when ``temporary``); a plain path becomes a SQLite URL.
    """
    from apprentice.knowledge.db import as_url, default_url

    chosen = option or os.environ.get(DB_VARIABLE)
    if chosen:
        return as_url(chosen)
    return None if temporary else default_url()


def shown_url(url: str) -> str:
    """A URL fit to print: passwords hidden."""
    from sqlalchemy.engine import make_url

    return make_url(url).render_as_string(hide_password=True)


def log_dir() -> Path:
    """The folder of the log file: ``$APPRENTICE_LOG_DIR``, else the user's log directory."""
    chosen = os.environ.get(LOG_DIR_VARIABLE)
    if chosen:
        return Path(chosen).expanduser()
    import platformdirs

    return Path(platformdirs.user_log_dir("apprentice"))


def setup_logging(verbose: bool) -> Path | None:
    """Log to the rotating log file; with ``verbose``, to stderr as well.

    Tracebacks go to the file: a person at the console gets words, not a stack.

    Returns:
        The log file, or None when its folder cannot be written (then only ``verbose`` logs,
        to stderr).
    """
    import logging.handlers

    handlers: list[logging.Handler] = []
    folder = log_dir()
    path: Path | None = folder / LOG_FILE
    try:
        folder.mkdir(parents=True, exist_ok=True)
        if not os.access(folder, os.W_OK):
            raise PermissionError(f"cannot write to {folder}")
        handlers.append(logging.handlers.RotatingFileHandler(
            folder / LOG_FILE, maxBytes=LOG_BYTES, backupCount=LOG_BACKUPS, encoding="utf-8",
            delay=True))
    except OSError:
        path = None
    if verbose:
        handlers.append(logging.StreamHandler(sys.stderr))
    if not handlers:
        handlers.append(logging.NullHandler())
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, handlers=handlers,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s", force=True)
    return path
