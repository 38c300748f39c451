"""Every shipped scenario passes its own checks against the real mind (its knowledge taught into
a knowledge base, people's words answered by the learning dialogue), and the social rules hold in
all of them; a fleet scenario's robots each run on a mind of their own, on one knowledge base."""

from __future__ import annotations

import re
from datetime import datetime
from pathlib import Path
from typing import Any

import pytest
import yaml

from apprentice.actors.body_link import preteach, run_fleet_on_mind, run_on_mind
from apprentice.cli import main as sim_main
from apprentice.knowledge.entries import ScenarioKnowledge
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.rules.mall.mallmap import DEFAULT_MAP
from apprentice.sim.checks import evaluate
from apprentice.sim.scenario import SCENARIO_DIR, RunResult, load_fleet, shipped_scenarios

SCENARIOS = shipped_scenarios()
_RUNS: dict[Path, tuple[RunResult, ...]] = {}


def runs(path: Path) -> tuple[RunResult, ...]:
    """Run each scenario once per session (several tests look at the same run): one result
    per robot."""
    if path not in _RUNS:
        fleet = len(load_fleet(path)) > 1
        _RUNS[path] = run_fleet_on_mind(path).runs if fleet else (run_on_mind(path),)
    return _RUNS[path]


def run(path: Path) -> RunResult:
    """The run of a one-robot scenario."""
    [result] = runs(path)
    return result


def test_the_seven_scenarios_are_shipped() -> None:
    names = {p.stem for p in SCENARIOS}
    assert {"rainy_exit", "sunny_exit", "crowded_mall", "blocked_corridor", "walks_away",
            "freezing_talk", "two_robots"} <= names


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_scenario_passes_its_checks(path: Path) -> None:
    for result in runs(path):
        assert result.checks, "a scenario without checks proves nothing"
        assert result.passed, result.report()


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_social_rules_hold_in_every_scenario(path: Path) -> None:
    rules: list[dict[str, Any]] = [
        {"never_entered_zone": "personal"}, {"never_entered_zone": "intimate"},
        {"did_not_move_while_crowded": True}]
    for result in runs(path):
        for check in evaluate(rules, result.timeline, result.samples,
                              result.scenario.mall.distances):
            assert check.passed, str(check)


def test_rainy_exit_timeline_tells_the_story_in_order() -> None:
    result = run(next(p for p in SCENARIOS if p.stem == "rainy_exit"))
    kinds = [(e.kind, e.text) for e in result.timeline]
    order = [
        next(i for i, (k, t) in enumerate(kinds) if k == "started" and t.startswith("approach")),
        next(i for i, (k, t) in enumerate(kinds) if k == "started" and t.startswith("face")),
        next(i for i, (k, t) in enumerate(kinds) if k == "said" and "umbrella" in t),
        next(i for i, (k, t) in enumerate(kinds) if k == "said" and "Rain Gear" in t),
    ]
    assert order == sorted(order)


def test_sunny_exit_has_no_goal_at_all() -> None:
    result = run(next(p for p in SCENARIOS if p.stem == "sunny_exit"))
    assert not [e for e in result.timeline if e.kind in ("goal", "planned", "said")]


def _untaught_rainy_exit(tmp_path: Path) -> Path:
    raw = yaml.safe_load((SCENARIO_DIR / "rainy_exit.yaml").read_text())
    raw.update(map=str(DEFAULT_MAP), knowledge=[], checks=[], duration=15)
    path = tmp_path / "untaught.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_the_goals_come_from_the_knowledge_base(tmp_path: Path) -> None:
    path = _untaught_rainy_exit(tmp_path)
    untaught = run_on_mind(path)  # nothing pre-taught, empty knowledge base: nothing to say
    assert untaught.triples == () and not [e for e in untaught.timeline if e.kind == "goal"]
    db = str(tmp_path / "kb.sqlite")
    rain = ScenarioKnowledge(problem="It is raining.", cause="I will get wet.",
                             solution="Take an umbrella.", context=("weather",), taught_by="Anna")
    preteach(db, [rain], Normaliser(load_pipeline()), datetime(2025, 3, 1))
    taught = run_on_mind(path, db=db)  # the same scenario on a knowledge base that knows
    goals = [e.text for e in taught.timeline if e.kind == "goal"]
    assert goals and goals[0].startswith("suggest: take an umbrella")
    assert [t.taught_by for t in taught.triples] == ["Anna"]


def test_sim_command_teaches_the_given_db_once(tmp_path: Path, capsys) -> None:
    db = tmp_path / "kb.sqlite"
    credits = []
    for _ in range(2):
        assert sim_main(["sim", str(SCENARIO_DIR / "sunny_exit.yaml"), "--db", str(db)]) == 0
        kb = KnowledgeBase(str(db))
        try:
            [triple] = kb.triples()
        finally:
            kb.close()
        credits.append(len(triple.credits))
    assert "1 triple(s)" in capsys.readouterr().out
    assert triple.problem.key == "rain" and credits[0] == credits[1]  # taught once, not twice


def test_two_robots_learn_at_the_entrance_and_use_it_at_the_exit() -> None:
    entrance, exit_ = runs(SCENARIO_DIR / "two_robots.yaml")
    taught = next(e.time for e in entrance.timeline if "good to know" in e.text)
    used = next(e for e in exit_.timeline if e.kind == "said" and "wear a coat" in e.text)
    assert used.time > taught and not [e for e in entrance.timeline if e.person == "Tina"]
    [triple] = exit_.triples  # one knowledge base: the exit robot's thanks confirmed it
    robots = {(c.part, c.person): c.robot for c in triple.credits}
    assert robots[("solution", "Max")] == "entrance"
    assert robots[("confirmation", "Tina")] == "exit"


def test_sim_command_runs_a_fleet_and_labels_each_robot(capsys) -> None:
    assert sim_main(["sim", str(SCENARIO_DIR / "two_robots.yaml")]) == 0
    out = capsys.readouterr().out
    assert re.search(r'^exit +\d+\.\d+s  said +to Tina: "Max told my colleague at the '
                     r'entrance', out, re.MULTILINE), out
    assert re.search(r"^entrance +\d+\.\d+s  said +to Max: .OK, good to know", out, re.MULTILINE)
    assert "robot entrance:\n  checks (7/7 passed)" in out and "robot exit:" in out
    assert sim_main(["sim", str(SCENARIO_DIR / "two_robots.yaml"), "--render", "out"]) == 2
    assert "--render is for a scenario of one robot" in capsys.readouterr().err
