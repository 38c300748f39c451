"""Faults in words: a read-only, full, locked, damaged or vanished knowledge base, a bad URL and
impossible output options each get a specific reason, and a non-zero exit where a command
cannot do its job.

Real parts only: real SQLite files made read-only, garbage, locked by a second connection,
filled (``PRAGMA max_page_count``), deleted while open; real processes for the commands. As
root, permission bits bind only without the capabilities that override them, so the commands
on read-only files run under ``setpriv`` there.
"""

from __future__ import annotations

import os
import shutil
import sqlite3
import subprocess
import sys
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path

import psycopg.errors
import pytest
from sqlalchemy import event
from sqlalchemy.exc import OperationalError

from apprentice import cli
from apprentice.knowledge import db
from apprentice.knowledge.errors import KnowledgeFault
from apprentice.knowledge.faults import fault_of
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase

APPRENTICE = [sys.executable, "-m", "apprentice"]
SCENARIO = Path(__file__).resolve().parent.parent / "data" / "scenarios" / "freezing_talk.yaml"
AT = datetime(2026, 12, 14, 9, 0)
HUNGRY = "I am hungry\nBecause I did not eat\n"


def teaching(problem: str = "hungry", cause: str = "eat not") -> Teaching:
    return Teaching("Ann", Concept(problem, problem, "state"), Concept(cause, cause), None, AT)


def unprivileged() -> list[str]:
    """A command prefix under which permission bits bind (root overrides them otherwise)."""
    if os.geteuid() != 0:
        return []
    if shutil.which("setpriv") is None:
        pytest.skip("running as root without setpriv: a read-only file is writable")
    dropped = "-dac_override,-dac_read_search"
    return ["setpriv", f"--bounding-set={dropped}", f"--inh-caps={dropped}"]


def run(*argv: str, stdin: str = "", prefix: tuple[str, ...] = ()
        ) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*prefix, *APPRENTICE, *argv], input=stdin, capture_output=True,
                          text=True, timeout=300, env={**os.environ, "PYTHONUNBUFFERED": "1"})


def one_line(stderr: str) -> str:
    lines = [line for line in stderr.splitlines() if line.startswith("apprentice:")]
    assert "Traceback" not in stderr and len(lines) == 1, stderr
    return lines[0]


@pytest.fixture
def taught(tmp_path: Path) -> Path:
    """A knowledge base file holding one triple, closed."""
    path = tmp_path / "kb.sqlite"
    kb = KnowledgeBase(str(path))
    kb.teach(teaching("freezing", "cold"))
    kb.close()
    return path


# -- read-only -------------------------------------------------------------------------------

def test_chat_on_a_read_only_file_says_so_in_the_reply_and_exits_1(taught: Path) -> None:
    taught.chmod(0o444)
    done = run("chat", "--db", str(taught), stdin=HUNGRY, prefix=tuple(unprivileged()))
    assert "I cannot remember new things right now: my memory is read-only" in done.stdout
    assert "OperationalError" not in done.stdout
    assert done.returncode == 1
    assert "could not save" in one_line(done.stderr.split("/help lists commands.")[-1])


def test_forget_on_a_read_only_file_says_read_only_and_exits_1(taught: Path) -> None:
    taught.chmod(0o444)
    done = run("kb", "forget", "1", "--yes", "--db", str(taught), prefix=tuple(unprivileged()))
    assert done.returncode == 1
    assert one_line(done.stderr) == ("apprentice: the knowledge base is read-only "
                                     "(attempt to write a readonly database)")


def test_a_read_only_folder_is_named_as_the_reason(taught: Path) -> None:
    taught.parent.chmod(0o555)
    try:
        done = run("kb", "list", "--db", str(taught), prefix=tuple(unprivileged()))
    finally:
        taught.parent.chmod(0o755)
    assert done.returncode == 1
    assert "it is read-only" in one_line(done.stderr)


# -- damaged, locked, full, gone ---------------------------------------------------------------

def test_a_file_of_garbage_is_called_damaged(tmp_path: Path) -> None:
    garbage = tmp_path / "garbage.sqlite"
    garbage.write_bytes(bytes(range(256)) * 80)
    listed = run("kb", "list", "--db", str(garbage))
    assert listed.returncode == 1
    assert "it is damaged, or is not a knowledge base" in one_line(listed.stderr)
    chat = run("chat", "--db", str(garbage), stdin="hello\n")
    assert chat.returncode == 1 and "damaged" in one_line(chat.stderr)
    assert garbage.read_bytes() == bytes(range(256)) * 80  # nothing was written over it


def assert_fault(kb: KnowledgeBase, talk, fault: str, written: str,  # type: ignore[no-untyped-def]
                 spoken: str) -> None:
    """Teaching fails with this fault, and the robot says its reason when taught."""
    with pytest.raises(KnowledgeFault, match=written) as raised:
        kb.teach(teaching())
    assert raised.value.fault == fault
    talk.meet("Ann")
    replies = talk.script("I am hungry", "Because I did not eat")
    assert f"I cannot remember new things right now: {spoken}" in replies[-1].text


@pytest.fixture
def held(db_path: str, monkeypatch: pytest.MonkeyPatch) -> Iterator[sqlite3.Connection]:
    """Another connection holding the knowledge base's write lock (BEGIN EXCLUSIVE); the store
    waits a fifth of a second for it instead of five."""
    KnowledgeBase(db_path).close()
    monkeypatch.setattr(db, "BUSY_TIMEOUT_MS", 200)
    other = sqlite3.connect(db_path, isolation_level=None)
    other.execute("BEGIN EXCLUSIVE")
    yield other
    other.rollback()
    other.close()


def test_a_locked_knowledge_base_is_named_and_the_dialogue_says_so(
        held: sqlite3.Connection, kb: KnowledgeBase, talk) -> None:  # type: ignore[no-untyped-def]
    assert_fault(kb, talk, "locked", "is locked by another program",
                 "another program is holding my memory")
    held.rollback()
    assert kb.teach(teaching()).id == 1  # the lock gone, it works again


def test_a_full_disk_is_named_and_nothing_learned_is_lost(
        kb: KnowledgeBase, talk) -> None:  # type: ignore[no-untyped-def]
    kb.teach(teaching("freezing", "cold"))

    @event.listens_for(kb.engine, "connect")
    def no_room(dbapi_connection, _record):  # type: ignore[no-untyped-def]
        pages = dbapi_connection.execute("PRAGMA page_count").fetchone()[0]
        dbapi_connection.execute(f"PRAGMA max_page_count={pages}")

    kb.engine.dispose()
    learned = ["freezing"]
    with pytest.raises(KnowledgeFault, match="is on a full disk") as raised:
        for i in range(2_000):  # fill the room left in the pages there are
            kb.teach(teaching(f"problem {i}", f"cause {i}"))
            learned.append(f"problem {i}")
    assert raised.value.fault == "full"
    talk.meet("Ann")
    talk.say("I am hungry")
    reply = talk.say("Because I did not eat")
    assert "I cannot remember new things right now: my memory is full" in reply.text
    event.remove(kb.engine, "connect", no_room)
    kb.engine.dispose()
    assert [t.problem.key for t in kb.triples()] == learned


def test_a_knowledge_base_deleted_while_open_is_not_written_to(
        db_path: str, kb: KnowledgeBase, talk) -> None:  # type: ignore[no-untyped-def]
    kb.teach(teaching("freezing", "cold"))
    for suffix in ("", "-wal", "-shm"):
        Path(db_path + suffix).unlink(missing_ok=True)
    assert_fault(kb, talk, "gone", "was deleted or replaced", "my memory has gone missing")
    assert not Path(db_path).exists()  # no empty knowledge base was made in its place


def test_postgresql_errors_are_classified_by_their_sqlstate() -> None:
    def wrapped(error: Exception) -> OperationalError:
        return OperationalError("INSERT ...", {}, error)

    assert fault_of(wrapped(psycopg.errors.DiskFull("no space"))) == "full"
    assert fault_of(wrapped(psycopg.errors.ReadOnlySqlTransaction("standby"))) == "read_only"
    assert fault_of(wrapped(psycopg.errors.AdminShutdown("bye"))) == "unreachable"
    assert fault_of(wrapped(psycopg.OperationalError("connection refused"))) == "unreachable"


# -- bad URLs and impossible options -------------------------------------------------------------

@pytest.mark.parametrize("argv", [["kb", "list"], ["graph"], ["kb", "stats"]])
def test_a_bad_url_is_one_line_and_exit_1(argv: list[str]) -> None:
    done = run(*argv, "--db", "nosuch://x")
    assert done.returncode == 1
    assert one_line(done.stderr).startswith("apprentice: cannot open the knowledge base nosuch://x")


@pytest.mark.parametrize(("argv", "said"), [
    (["test", "tests/data", "--junit-xml", "/proc/x.xml"], "--junit-xml /proc/x.xml: cannot write"),
    (["sim", str(SCENARIO), "--render", "/proc/x"], "--render /proc/x: cannot write"),
    (["sim", str(SCENARIO), "--video", "/proc/x.gif"], "--video /proc/x.gif: cannot write"),
    (["graph", "--out", "/proc/x.json", "--format", "json"], "--out /proc/x.json: cannot write"),
])
def test_an_unwritable_output_is_refused_before_any_work(
        argv: list[str], said: str, capsys: pytest.CaptureFixture[str],
        tmp_path: Path) -> None:
    assert cli.main([*argv, *(["--db", str(tmp_path / "kb.sqlite")] if argv[0] == "graph"
                              else [])]) == cli.USAGE
    captured = capsys.readouterr()
    assert said in captured.err
    assert captured.out == ""  # no suite ran, no timeline was printed
    assert not (tmp_path / "kb.sqlite").exists()


def test_an_mp4_without_its_encoder_is_refused_before_the_simulation(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    import importlib.util

    if importlib.util.find_spec("imageio_ffmpeg") or importlib.util.find_spec("av"):
        pytest.skip("an MP4 encoder is installed here")
    assert cli.main(["sim", str(SCENARIO), "--video", str(tmp_path / "x.mp4")]) == cli.USAGE
    captured = capsys.readouterr()
    assert "needs imageio[ffmpeg]" in captured.err and captured.out == ""


def test_the_console_says_in_words_that_its_knowledge_base_vanished(
        taught: Path, nlp) -> None:  # type: ignore[no-untyped-def]
    from apprentice.actors.system import Mind
    from apprentice.console import Console

    with Mind(str(taught)) as mind:
        console = Console(mind, "Ann", clock=lambda: AT)
        assert "freezing" in " ".join(console.handle("/kb").lines)
        for suffix in ("", "-wal", "-shm"):
            Path(f"{taught}{suffix}").unlink(missing_ok=True)
        [line] = console.handle("/kb").lines
        assert line.startswith("(Cannot read the knowledge base: the knowledge base was deleted")
        console.handle("I am hungry")
        reply = console.handle("Because I did not eat").lines[-1]
        assert "I cannot remember new things right now: my memory has gone missing" in reply
    assert not taught.exists()
