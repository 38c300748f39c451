"""Robots have identities: what one robot learned, another explains as its colleague's."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from examples import MAX_LINES, TINA_REPLY

APPRENTICE = [sys.executable, "-m", "apprentice.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}


@pytest.fixture(params=["sqlite", "postgresql"])
def shared_db(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    if request.param == "sqlite":
        return str(tmp_path / "shared.sqlite")
    return str(request.getfixturevalue("pg_url"))


def chat(db: str, robot: str, user: str, *lines: str) -> list[str]:
    run = subprocess.run([*APPRENTICE, "chat", "--user", user, "--robot", robot, "--db", db],
                         input="".join(f"{line}\n" for line in lines), capture_output=True,
                         text=True, timeout=120, env=ENV)
    assert run.returncode == 0, run.stderr
    return run.stdout.splitlines()


def test_the_robot_at_the_exit_explains_what_its_colleague_at_the_entrance_learned(
        shared_db: str) -> None:
    assert chat(shared_db, "entrance", "Max", *MAX_LINES)[-1] == "Robot: OK, good to know."
    tina = chat(shared_db, "exit", "Tina", "I am freezing.", "Why?")
    assert tina[0] == f"Robot: {TINA_REPLY}"
    assert re.match(r"Robot: Max told my colleague at the entrance on \d+ \w+ \d{4} that "
                    r"freezing can make you get cold", tina[1]), tina[1]
    anna = chat(shared_db, "entrance", "Anna", "I am freezing.", "Why?")
    assert anna[1].startswith("Robot: Max told me on "), anna[1]
    show = subprocess.run([*APPRENTICE, "kb", "show", "1", "--db", shared_db],
                          capture_output=True, text=True, timeout=120, env=ENV)
    assert re.search(r"solution: +Max, .*robot entrance", show.stdout), show.stdout
    assert re.search(r"confirmed: +Tina, .*robot exit", show.stdout) is None  # no thanks said


def test_without_robot_the_host_name_is_recorded(tmp_path: Path) -> None:
    import socket

    db = str(tmp_path / "host.sqlite")
    env = {k: v for k, v in ENV.items() if k != "APPRENTICE_ROBOT"}
    run = subprocess.run([*APPRENTICE, "chat", "--user", "Max", "--db", db],
                         input="".join(f"{line}\n" for line in MAX_LINES), capture_output=True,
                         text=True, timeout=120, env=env)
    assert run.stdout.splitlines()[-1] == "Robot: OK, good to know."
    show = subprocess.run([*APPRENTICE, "kb", "show", "1", "--db", db], capture_output=True,
                          text=True, timeout=120, env=env)
    host = socket.gethostname().split(".")[0]
    assert "Max, " in show.stdout and f"robot {host}" in show.stdout, show.stdout
