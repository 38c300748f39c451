"""What is wrong when the database fails, in words: read-only, full, locked, damaged, gone.

`fault_of` reads the driver's error code (SQLite's result code, PostgreSQL's SQLSTATE) and
`knowledge_fault` turns a database error into a `KnowledgeFault` whose message tells an operator
what is wrong and whose `spoken` reason the robot says to a person ("I cannot remember new things
right now: my memory is read-only"). `FileWatch` notices a SQLite file deleted or replaced while
it is open, which SQLite itself does not (in WAL mode it would go on writing to the unlinked
file, and every lesson would be lost when the process ends).
"""

from __future__ import annotations

import os
from pathlib import Path

from sqlalchemy.engine import Engine

from apprentice.knowledge.errors import KnowledgeFault

__all__ = ["FAULTS", "FileWatch", "fault_of", "knowledge_fault"]

# fault -> (what the knowledge base is, for an operator; the robot's reason, for a person)
FAULTS: dict[str, tuple[str, str]] = {
    "read_only": ("is read-only", "my memory is read-only"),
    "full": ("is on a full disk", "my memory is full"),
    "locked": ("is locked by another program", "another program is holding my memory"),
    "corrupt": ("is damaged, or is not a knowledge base", "my memory is damaged"),
    "gone": ("was deleted or replaced while in use", "my memory has gone missing"),
    "io": ("cannot be read or written (a disk error)", "I cannot read or write my memory"),
    "cannot_open": ("cannot be opened (its file or folder is missing or not accessible)",
                    "I cannot open my memory"),
    "unreachable": ("cannot be reached", "I cannot reach my memory"),
    "failed": ("failed", "my memory failed"),
}
# SQLite's primary result codes (the low byte of the extended code).
_SQLITE = {5: "locked", 6: "locked", 8: "read_only", 10: "io", 11: "corrupt", 13: "full",
           14: "cannot_open", 26: "corrupt"}
# PostgreSQL's SQLSTATE classes and codes.
_POSTGRESQL = {"53100": "full", "25006": "read_only", "55P03": "locked", "XX001": "corrupt",
               "XX002": "corrupt", "3D000": "cannot_open", "57P01": "unreachable",
               "57P02": "unreachable", "57P03": "unreachable"}


def fault_of(exc: BaseException) -> str:
    """Which fault (a key of `FAULTS`) a database error shows; "failed" when none fits."""
    if isinstance(exc, KnowledgeFault):
        return exc.fault
    error = getattr(exc, "orig", None) or exc
    code = getattr(error, "sqlite_errorcode", None)
    if isinstance(code, int):
        found = _SQLITE.get(code & 0xFF)
        if found is None and str(error).startswith("no such table"):
            found = "gone"  # an empty file where the knowledge base was
        return found or "failed"
    state = getattr(error, "sqlstate", None)
    if isinstance(state, str):
        return _POSTGRESQL.get(state) or ("unreachable" if state.startswith("08") else "failed")
    if getattr(exc, "connection_invalidated", False) or type(error).__name__ == "OperationalError":
        return "unreachable"  # a server that is down or a network that dropped: no SQLSTATE
    return "failed"


def knowledge_fault(exc: BaseException, opening: str | None = None) -> KnowledgeFault:
    """A database error as a KnowledgeFault, one line; `opening` names the knowledge base
    being opened ("cannot open the knowledge base <url>: it is read-only (...)")."""
    fault = fault_of(exc)
    detail = _detail(exc)
    what, spoken = FAULTS[fault]
    if opening is not None:
        if fault == "failed":
            message = f"cannot open the knowledge base {opening}: {detail}"
        else:
            message = f"cannot open the knowledge base {opening}: it {what} ({detail})"
    else:
        message = f"the knowledge base {what} ({detail})"
    return KnowledgeFault(message, fault, spoken)


def _detail(exc: BaseException) -> str:
    error = getattr(exc, "orig", None) or exc
    lines = str(error).strip().splitlines()
    text = lines[0].strip() if lines else ""
    return (text or type(error).__name__)[:200]


class FileWatch:
    """Notices that a SQLite knowledge base's file was deleted or replaced since it was opened."""

    def __init__(self, engine: Engine) -> None:
        url = engine.url
        database = url.database or ""
        self.path: Path | None = None
        if url.get_backend_name() == "sqlite" and database and database != ":memory:" \
                and not database.startswith("file:"):
            self.path = Path(database)
        self.identity = self._identity()

    def _identity(self) -> tuple[int, int] | None:
        if self.path is None:
            return None
        try:
            found = os.stat(self.path)
        except OSError:
            return None
        return found.st_dev, found.st_ino

    def check(self) -> None:
        """Raise KnowledgeFault("gone") if the file is not the one opened."""
        if self.path is None or self.identity is None:
            return
        if self._identity() != self.identity:
            what, spoken = FAULTS["gone"]
            raise KnowledgeFault(f"the knowledge base {what} ({self.path})", "gone", spoken)
