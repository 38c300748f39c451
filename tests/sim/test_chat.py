"""`apprentice chat --sim`: the console attached to the simulated mall."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from datetime import datetime
from pathlib import Path

from examples import MAX_LINES, MAX_REPLIES, TINA_REPLY

from apprentice.actors.body_link import scenario_mind
from apprentice.actors.embodiment import EmbodimentActor
from apprentice.actors.messages import BodyTimeline
from apprentice.console import Console
from apprentice.knowledge.records import Concept, Credit, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.lexicon import context_lexicon
from apprentice.rules.planner import Planner
from apprentice.sim.scenario import SCENARIO_DIR, ScenarioSession, load_scenario
from apprentice.sim.suggestions import LearnedSuggestions, SimClock, planner_reasoner
from apprentice.sim_chat import SimConsole

APPRENTICE = [sys.executable, "-m", "apprentice.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1", "MUJOCO_GL": "egl"}
FREEZING = SCENARIO_DIR / "freezing_talk.yaml"
TINA_RAIN = "In order to avoid getting wet, you should take an umbrella."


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


def test_a_console_suggestion_is_shown_where_to_buy_and_the_way_is_guided() -> None:
    """The body's side of chat --sim, without threads: say, point, tell where, guide."""
    at = datetime(2025, 3, 2, 20, 0)
    rain = TripleRecord(1, Concept("rain", "rain"), Concept("get wet", "get wet"),
                        Concept("take umbrella", "take an umbrella"), ("weather",), at,
                        (Credit("Anna", "solution", at),))
    scenario = load_scenario(SCENARIO_DIR / "rainy_exit.yaml")
    planner = Planner([rain], context_lexicon().exposure)
    source = LearnedSuggestions(planner_reasoner(planner), scenario.mall, SimClock())
    session = ScenarioSession(scenario, source, None, scripted_speech=False)
    executive = session.executive
    assert executive.console_heard("Tina", "I am going out.") is None  # for the dialogue
    executive.console_said("Tina", TINA_RAIN, "umbrella", suggests=True)
    session.advance(20.0)
    said = [e.text for e in executive.timeline if e.kind == "said"]
    assert said[0] == f'to Tina: "{TINA_RAIN}"'
    assert 'to Tina: "You can buy one at the Rain Gear shop."' in said
    assert not [e for e in executive.timeline if e.kind == "goal" and "suggest" in e.text]
    assert executive.console_heard("Tina", "Where is that?") == "Please follow me."
    session.advance(1.0)
    assert any(e.kind == "planned" and e.text.startswith('guide("Tina"')
               for e in executive.timeline)


def test_chat_in_the_mall_follows_the_trust_policy_given_with_trust(tmp_path: Path) -> None:
    db = tmp_path / "mall.sqlite"
    policy = tmp_path / "policy.yaml"
    policy.write_text("banned: [Max]\n", encoding="utf-8")
    run = subprocess.run([*APPRENTICE, "chat", "--sim", str(FREEZING), "--db", str(db),
                          "--trust", str(policy)],
                         input="".join(f"{line}\n" for line in MAX_LINES), capture_output=True,
                         text=True, timeout=120, env=ENV)
    assert run.returncode == 0, run.stderr
    assert "Robot: I am sorry, I cannot learn from you." in run.stdout.splitlines()
    kb = KnowledgeBase(str(db))
    try:
        assert kb.count() == 0
    finally:
        kb.close()
