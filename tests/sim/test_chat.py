"""`apprentice chat --sim`: the console attached to the simulated mall."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY

from actors.console import Console
from actors.embodiment import EmbodimentActor
from actors.messages import BodyTimeline
from knowledge.store import KnowledgeBase
from sim.chat import SimConsole
from sim.mind_link import scenario_mind
from sim.scenario import SCENARIO_DIR, load_scenario

APPRENTICE = [sys.executable, "-m", "actors.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1", "MUJOCO_GL": "egl"}
FREEZING = SCENARIO_DIR / "freezing_talk.yaml"


def said(stderr: str) -> list[tuple[str, str]]:
    """(person, words) of every `said` entry of the timeline the body printed."""
    return re.findall(r'^\[sim\].* said +to (\w+): "(.*)"$', stderr, re.MULTILINE)


def test_piped_chat_in_the_mall_is_the_learning_dialogue_said_by_the_body(
        tmp_path: Path) -> None:
    db = tmp_path / "mall.sqlite"
    lines = [*MAX_LINES, "What are you doing?", "/user Tina", "I am freezing."]
    run = subprocess.run([*APPRENTICE, "chat", "--sim", str(FREEZING), "--db", str(db)],
                         input="".join(f"{line}\n" for line in lines), capture_output=True,
                         text=True, timeout=120, env=ENV)
    assert run.returncode == 0, run.stderr
    assert "Traceback" not in run.stderr
    # stdout: what the plain console prints for the same lines (robot lines, command output).
    robot = run.stdout.splitlines()
    assert robot[:6] == [f"Robot: {line}" for line in MAX_REPLIES]
    assert robot[6].startswith("Robot: I am ")  # the body narrates what it is doing
    assert robot[7:] == ["(Tina steps up to the robot.)", f"Robot: {TINA_REPLY}"]
    # The robot faces Max at the start, so the typed lines were his; the body said each reply.
    assert "(Max steps up to the robot.)" in run.stderr
    assert f'heard      Max: "{MAX_LINES[0]}"' in run.stderr
    spoken = said(run.stderr)
    assert [w for p, w in spoken if p == "Max"][:6] == list(MAX_REPLIES)
    assert ("Tina", TINA_REPLY) in spoken
    # What Max taught is in the knowledge base given with --db.
    kb = KnowledgeBase(str(db))
    try:
        [triple] = kb.triples()
    finally:
        kb.close()
    assert (triple.taught_by, triple.solution and triple.solution.phrase) == ("Max", "wear a coat")


def test_nobody_faced_the_user_speaks_and_commands_work_as_in_the_console() -> None:
    path = SCENARIO_DIR / "sunny_exit.yaml"  # Tina is out of hearing at the start
    scenario = load_scenario(path)
    with scenario_mind(scenario, converse=False) as link:
        body = EmbodimentActor.start(path, link, console=True)
        try:
            chat = SimConsole(Console(link.mind, "Visitor"), body, scenario.mall, "Visitor")
            first = chat.handle("Hello")
            assert first.notes == () and first.lines == ("Robot: Hello! How can I help you?",)
            assert chat.handle("/kb").lines[0].startswith("id")  # the console's own table
            timeline = body.ask(BodyTimeline(), timeout=10)
        finally:
            body.stop()
    assert [(e.kind, e.text) for e in timeline if e.kind in ("heard", "said")] == [
        ("heard", 'Visitor: "Hello"'), ("said", 'to Visitor: "Hello! How can I help you?"')]
