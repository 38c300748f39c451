"""Every shipped scenario passes its own checks against the real mind (its knowledge taught into
a knowledge base, people's words answered by the learning dialogue), and the social rules hold in
all of them."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import pytest
import yaml

from apprentice.actors.body_link import preteach, run_on_mind
from apprentice.cli import main as sim_main
from apprentice.knowledge.entries import ScenarioKnowledge
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.rules.mall.mallmap import DEFAULT_MAP
from apprentice.sim.checks import evaluate
from apprentice.sim.scenario import SCENARIO_DIR, RunResult, shipped_scenarios

SCENARIOS = shipped_scenarios()
_RUNS: dict[Path, RunResult] = {}


def run(path: Path) -> RunResult:
    """Run each scenario once per session; several tests look at the same run."""
    if path not in _RUNS:
        _RUNS[path] = run_on_mind(path)
    return _RUNS[path]


def test_the_six_scenarios_are_shipped() -> None:
    names = {p.stem for p in SCENARIOS}
    assert {"rainy_exit", "sunny_exit", "crowded_mall", "blocked_corridor", "walks_away",
            "freezing_talk"} <= names


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_scenario_passes_its_checks(path: Path) -> None:
    result = run(path)
    assert result.checks, "a scenario without checks proves nothing"
    assert result.passed, result.report()


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_social_rules_hold_in_every_scenario(path: Path) -> None:
    result = run(path)
    rules = [{"never_entered_zone": "personal"}, {"never_entered_zone": "intimate"},
             {"did_not_move_while_crowded": True}]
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
