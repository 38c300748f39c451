"""`apprentice chat` and `apprentice rules` as a person runs them: real processes, real files."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import clingo
from examples import MAX_LINES, MAX_REPLIES, RAIN_LINES, TINA_REPLY

from apprentice.knowledge.store import KnowledgeBase

APPRENTICE = [sys.executable, "-m", "apprentice.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}


def chat(db: Path, user: str, *lines: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*APPRENTICE, "chat", "--user", user, "--db", str(db)],
                          input="".join(f"{line}\n" for line in lines), capture_output=True,
                          text=True, timeout=120, env=ENV)


def test_piped_example_conversations_print_exactly_the_robot_lines(tmp_path: Path) -> None:
    db = tmp_path / "x.sqlite"
    max_run = chat(db, "Max", *MAX_LINES)
    assert max_run.returncode == 0, max_run.stderr
    assert max_run.stdout.splitlines() == [f"Robot: {line}" for line in MAX_REPLIES]
    assert "0 triples" in max_run.stderr
    tina = chat(db, "Tina", "I am freezing.")
    assert tina.stdout.splitlines() == [f"Robot: {TINA_REPLY}"]
    assert "1 triple" in tina.stderr


def test_rain_scenario_from_the_console(tmp_path: Path) -> None:
    db = tmp_path / "rain.sqlite"
    chat(db, "Anna", *RAIN_LINES)
    rainy = chat(db, "Tina", "/world weather=rain", "I am going out.")
    assert rainy.stdout.splitlines()[-1] == (
        "Robot: In order to avoid getting wet, you should take an umbrella.")
    sunny = chat(db, "Tom", "/world weather=sun", "I am going out.")
    assert "umbrella" not in sunny.stdout and sunny.stdout.splitlines()[-1].startswith("Robot:")


def test_bad_input_gets_words_and_nothing_is_lost(tmp_path: Path) -> None:
    db = tmp_path / "bad.sqlite"
    bad = ["", "   ", "!!!???", "x" * 10_000, "It is " + "freezing " * 2000, "\x00\x1b[31m\x07",
           "'; DROP TABLE triple; --", 'freezing"). #show. x :- y.',
           ":- not a. #include \"/etc/passwd\".",
           "SELECT * FROM person;", '"""', "{}[]<>|\\"]
    run = chat(db, "Max", *MAX_LINES[:3], *bad, *MAX_LINES[3:])
    assert run.returncode == 0
    assert "Traceback" not in run.stdout + run.stderr
    robot = [line for line in run.stdout.splitlines() if line.startswith("Robot: ")]
    assert len(robot) == len(MAX_LINES) + len(bad)
    assert "only the first 500 characters" in run.stdout
    assert robot[-1] == "Robot: OK, good to know."
    kb = KnowledgeBase(str(db))
    assert [t.solution and t.solution.key for t in kb.triples()] == ["coat wear"]


def test_killed_right_after_the_acknowledgement_keeps_the_triple(tmp_path: Path) -> None:
    db = tmp_path / "kill.sqlite"
    process = subprocess.Popen([*APPRENTICE, "chat", "--user", "Max", "--db", str(db)],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL, text=True, env=ENV)
    assert process.stdin and process.stdout
    for line in MAX_LINES:
        process.stdin.write(line + "\n")
        process.stdin.flush()
        answer = process.stdout.readline()
    assert answer.strip() == "Robot: OK, good to know."
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=30)
    tina = chat(db, "Tina", "I am freezing.")
    assert tina.stdout.strip() == f"Robot: {TINA_REPLY}"


def test_rules_command_prints_a_program_clingo_accepts(tmp_path: Path) -> None:
    db = tmp_path / "rules.sqlite"
    chat(db, "Max", *MAX_LINES)
    out = subprocess.run([*APPRENTICE, "rules", "--db", str(db)], capture_output=True,
                         text=True, timeout=120, env=ENV)
    assert out.returncode == 0
    assert "taught by Max" in out.stdout
    control = clingo.Control(["--warn=none"])
    control.add("base", [], out.stdout)
    control.ground([("base", [])])
    atoms: list[str] = []
    control.solve(on_model=lambda m: atoms.extend(str(s) for s in m.symbols(atoms=True)))
    assert 'solves(1,"cold get","coat wear")' in atoms
    query = subprocess.run([*APPRENTICE, "rules", "--db", str(db), "--say", "I am freezing",
                            "--user", "Tina"], capture_output=True, text=True, timeout=120,
                           env=ENV)
    assert 'said("Tina","freeze",pos).' in query.stdout


def test_saved_conversation_passes_as_a_suite(tmp_path: Path) -> None:
    db, saved = tmp_path / "rec.sqlite", tmp_path / "saved.yaml"
    chat(db, "Max", *MAX_LINES)  # knowledge from before the recording is pre-taught
    run = chat(db, "Anna", *RAIN_LINES, "/user Tina", "/world weather=raining", "I'm going out.",
               "Why?", "/kb", "/why", f"/save {saved}")
    assert "Robot: /kb" not in run.stdout and "freezing → get cold → wear a coat" in run.stdout
    assert run.stdout.count("Anna told me") == 2  # the reply to "Why?" and to /why
    suite = saved.read_text()
    assert "knowledge:" in suite and "weather: rain" in suite and "speaker: Tina" in suite
    out = subprocess.run([*APPRENTICE, "test", str(saved)], capture_output=True, text=True,
                         timeout=120, env=ENV)
    assert out.returncode == 0, out.stdout
    assert out.stdout.splitlines()[-1] == "1 passed, 0 failed"


def test_an_unreachable_knowledge_base_is_reported_in_words(tmp_path: Path) -> None:
    for db in ("postgresql+psycopg://nobody@127.0.0.1:1/none", str(tmp_path / "no/dir/x.sqlite")):
        run = subprocess.run([*APPRENTICE, "chat", "--db", db], input="Hello\n",
                             capture_output=True, text=True, timeout=120, env=ENV)
        assert run.returncode == 1
        assert run.stderr.startswith("apprentice: cannot open the knowledge base")
        assert "Traceback" not in run.stderr
