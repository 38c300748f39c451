"""Every shipped scenario passes its own checks, and the social rules hold in all of them."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.checks import evaluate
from sim.scenario import RunResult, run_scenario, shipped_scenarios

SCENARIOS = shipped_scenarios()
_RUNS: dict[Path, RunResult] = {}


def run(path: Path) -> RunResult:
    """Run each scenario once per session; several tests look at the same run."""
    if path not in _RUNS:
        _RUNS[path] = run_scenario(path)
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
