"""A throwaway PostgreSQL server for tests and benchmarks, started from the installed binaries.

`PostgresServer` runs `initdb` into a temporary folder and `pg_ctl start`s a cluster listening on
127.0.0.1 at a free port and on a Unix socket in that folder, with trust authentication for the
superuser `postgres`. PostgreSQL refuses to run as root: as root (CI), every server command runs
as the `postgres` user that Debian's package creates (`runuser`), and the folder is handed to it.

The binaries are found on PATH (`initdb`), else in Debian's /usr/lib/postgresql/<version>/bin;
`find_binaries()` returns None when there are none (the fleet tests then skip, outside CI).
"""

from __future__ import annotations

import contextlib
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path

ENABLE = ("install PostgreSQL and the driver to run them: apt-get install postgresql && "
          ".venv/bin/pip install -e '.[postgres]'")


def find_binaries() -> Path | None:
    """The folder holding initdb, pg_ctl and postgres, if PostgreSQL is installed."""
    on_path = shutil.which("initdb")
    if on_path and shutil.which("pg_ctl"):
        return Path(on_path).parent
    versions = sorted(Path("/usr/lib/postgresql").glob("*/bin/initdb"),
                      key=lambda p: int(p.parent.parent.name) if p.parent.parent.name.isdigit()
                      else 0)
    return versions[-1].parent if versions else None


def missing() -> str | None:
    """Why a server cannot be started here (None if it can)."""
    if find_binaries() is None:
        return "PostgreSQL is not installed"
    try:
        import psycopg  # noqa: F401
    except ImportError:
        return "the PostgreSQL driver (psycopg) is not installed"
    if os.geteuid() == 0:
        try:
            pwd.getpwnam("postgres")
        except KeyError:
            return "running as root, and there is no 'postgres' user to run the server as"
    return None


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


class PostgresServer:
    """One temporary cluster; `start()`/`stop()` may be called again (a fault test)."""

    def __init__(self, root: Path | None = None) -> None:
        binaries = find_binaries()
        if binaries is None:
            raise RuntimeError("PostgreSQL is not installed")
        self.bin = binaries
        self.root = Path(root or tempfile.mkdtemp(prefix="apprentice-pg-"))
        self.data = self.root / "data"
        self.port = _free_port()
        self._as_postgres = os.geteuid() == 0
        self._databases = 0
        if self._as_postgres:
            entry = pwd.getpwnam("postgres")
            os.chown(self.root, entry.pw_uid, entry.pw_gid)
        self._run("initdb", "-D", str(self.data), "-U", "postgres", "--auth=trust",
                  "-E", "UTF8", "--locale=C", "--no-sync")

    def _run(self, tool: str, *args: str) -> None:
        command: Sequence[str] = [str(self.bin / tool), *args]
        if self._as_postgres:
            command = ["runuser", "-u", "postgres", "--", *command]
        done = subprocess.run(command, capture_output=True, text=True, cwd=self.root,
                              stdin=subprocess.DEVNULL, timeout=120)
        if done.returncode != 0:
            raise RuntimeError(f"{tool} failed ({done.returncode}): {done.stderr.strip()}"
                               f"{self._log_tail()}")

    def _log_tail(self) -> str:
        log = self.root / "server.log"
        with contextlib.suppress(OSError):
            return "\n" + "\n".join(log.read_text(errors="replace").splitlines()[-10:])
        return ""

    def start(self) -> PostgresServer:
        """Start the server (and wait until it accepts connections)."""
        options = (f"-c listen_addresses=127.0.0.1 -c port={self.port} "
                   f"-c unix_socket_directories={self.root} -c max_connections=300 "
                   "-c fsync=off -c full_page_writes=off")
        self._run("pg_ctl", "start", "-w", "-t", "60", "-D", str(self.data),
                  "-l", str(self.root / "server.log"), "-o", options)
        return self

    def stop(self, mode: str = "fast") -> None:
        """Stop the server (`mode`: smart, fast or immediate)."""
        self._run("pg_ctl", "stop", "-w", "-t", "60", "-m", mode, "-D", str(self.data))

    @property
    def running(self) -> bool:
        return (self.data / "postmaster.pid").exists()

    def url(self, database: str = "postgres") -> str:
        """The SQLAlchemy URL of one of the server's databases."""
        return f"postgresql+psycopg://postgres@127.0.0.1:{self.port}/{database}"

    def create_database(self, name: str | None = None) -> str:
        """A new, empty database; returns its URL."""
        import psycopg

        self._databases += 1
        name = name or f"test{self._databases}"
        with psycopg.connect(host="127.0.0.1", port=self.port, user="postgres",
                             dbname="postgres", autocommit=True) as connection:
            connection.execute(f'DROP DATABASE IF EXISTS "{name}"')
            connection.execute(f'CREATE DATABASE "{name}"')
        return self.url(name)

    def close(self) -> None:
        """Stop the server if it runs, and delete its folder."""
        with contextlib.suppress(RuntimeError):
            if self.running:
                self.stop("immediate")
        shutil.rmtree(self.root, ignore_errors=True)
