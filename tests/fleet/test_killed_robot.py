"""A robot process killed in the middle of a teaching step leaves nothing half-written.

The robot is a real `python -m apprentice chat` process on a real PostgreSQL server, fed one
line at a time. To kill it *inside* the teaching transaction, not before or after it, the test
holds a lock on the provenance table (SHARE mode: reading goes on, inserting waits) while Max
gives the solution: the robot's transaction has already written what comes before the credits
(concepts, the solution on the triple) and waits on its INSERT INTO provenance, which the test
sees in pg_stat_activity; then the process is SIGKILLed and the lock released. The knowledge
tables must then be exactly as they were before that line; what was acknowledged before is
there; and the next robot opens the database, learns the rest and answers Tina correctly.
"""

from __future__ import annotations

import os
import queue
import subprocess
import sys
import threading
import time
from typing import TYPE_CHECKING, Any

import pytest
from examples import MAX_LINES, RAIN_LINES, TINA_REPLY

if TYPE_CHECKING:  # the driver is imported once the fixture found it (else the test skips)
    import psycopg

KNOWLEDGE = ("concept", "concept_form", "triple", "triple_context", "provenance")
ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}
WAIT = 120.0  # s: a reply (spaCy loads first) or a backend's state change takes at most this
ANSWERS = {"Is something bothering you?": "Yes.", "So what is the problem?": "It is freezing.",
           "Is it possible to solve this?": "Yes.", "How?": "By wearing a coat.",
           "why freezing is a problem": "I will get cold."}


class RobotProcess:
    """`apprentice chat` on a database, one utterance in, one `Robot: ...` line out."""

    def __init__(self, url: str, robot: str, user: str) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "apprentice", "chat", "--db", url, "--robot", robot,
             "--user", user], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL, text=True, env=ENV)
        self.lines: queue.Queue[str] = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            self.lines.put(line.rstrip("\n"))

    def send(self, text: str) -> None:
        assert self.process.stdin is not None
        self.process.stdin.write(text + "\n")
        self.process.stdin.flush()

    def say(self, text: str) -> str:
        self.send(text)
        line = self.lines.get(timeout=WAIT)
        assert line.startswith("Robot: ") or text.startswith("/"), line
        return line.removeprefix("Robot: ")

    def teach(self, answers: dict[str, str]) -> list[str]:
        """Answer what the robot asks until it asks nothing we have an answer for."""
        replies = [self.say("It is so Annoying.")]
        for _ in range(6):
            answer = next((a for q, a in answers.items() if q in replies[-1]), None)
            if answer is None:
                break
            replies.append(self.say(answer))
        return replies

    def close(self) -> None:
        if self.process.poll() is None:
            assert self.process.stdin is not None
            self.process.stdin.close()
            self.process.wait(timeout=WAIT)


def knowledge(connection: psycopg.Connection[Any]) -> dict[str, list[tuple[Any, ...]]]:
    """Every row of the knowledge tables (not the log), in id order."""
    return {table: connection.execute(f"SELECT * FROM {table} ORDER BY 1").fetchall()
            for table in KNOWLEDGE}


def until(connection: psycopg.Connection[Any], query: str, *args: Any) -> Any:
    """Poll `query` until it returns a row (the backends' state changes on its own)."""
    deadline = time.monotonic() + WAIT
    while time.monotonic() < deadline:
        row = connection.execute(query, args).fetchone()
        if row is not None:
            return row[0]
        time.sleep(0.05)
    pytest.fail(f"timed out waiting for: {query}")


def test_a_robot_killed_mid_teaching_leaves_nothing_half_written(pg_url: str) -> None:
    import psycopg

    watch = psycopg.connect(pg_url.replace("postgresql+psycopg://", "postgresql://"),
                            autocommit=True)
    entrance = RobotProcess(pg_url, "entrance", "Anna")
    try:
        assert [entrance.say(line) for line in RAIN_LINES][-1] == "OK, good to know."
        assert entrance.say("/user Max") == "(Max steps up to the robot.)"
        assert [entrance.say(line) for line in MAX_LINES[:-1]][-1] == "How?"
        before = knowledge(watch)
        with psycopg.connect(watch.info.dsn) as holder:  # a transaction, open until the kill
            holder.execute("LOCK TABLE provenance IN SHARE MODE")
            entrance.send(MAX_LINES[-1])  # "By wearing a coat.": the solution is taught
            backend = until(watch, "SELECT pid FROM pg_stat_activity WHERE wait_event_type = "
                            "'Lock' AND query ILIKE 'INSERT INTO provenance%%'")
            entrance.process.kill()  # SIGKILL: no handler, no rollback from the client
            entrance.process.wait(timeout=WAIT)
            holder.rollback()  # the killed robot's backend goes on, finds its client gone
        until(watch, "SELECT 1 WHERE NOT EXISTS (SELECT 1 FROM pg_stat_activity "
              "WHERE pid = %s)", backend)
        assert entrance.lines.empty()  # "OK, good to know." was never said
        assert knowledge(watch) == before  # not one row of the killed step
    finally:
        entrance.process.kill()
        entrance.process.wait(timeout=WAIT)

    exit_ = RobotProcess(pg_url, "exit", "Max")  # the next robot, on the same database
    try:
        replies = exit_.teach(ANSWERS)
        assert replies[-1] == "OK, good to know.", replies
        # what was committed before the kill is known: it asks only for the solution
        assert any(r.startswith("I know that freezing can make you get cold, but I do not "
                                "know how to avoid it.") for r in replies), replies
        assert exit_.say("/user Tina").startswith("(Tina")
        assert exit_.say("I am freezing.") == TINA_REPLY
    finally:
        exit_.close()
    uncredited = watch.execute(
        "SELECT t.id FROM triple t WHERE NOT EXISTS (SELECT 1 FROM provenance p WHERE "
        "p.triple_id = t.id AND p.part = 'problem') OR (t.solution_id IS NOT NULL AND NOT "
        "EXISTS (SELECT 1 FROM provenance p WHERE p.triple_id = t.id AND p.part = "
        "'solution'))").fetchall()
    solved = watch.execute(
        "SELECT c.key, person.name FROM triple t JOIN concept c ON c.id = t.solution_id "
        "JOIN provenance p ON p.triple_id = t.id AND p.part = 'solution' "
        "JOIN person ON person.id = p.person_id ORDER BY c.key").fetchall()
    watch.close()
    assert uncredited == []
    assert solved == [("coat wear", "Max"), ("take umbrella", "Anna")]  # Anna's is still there
