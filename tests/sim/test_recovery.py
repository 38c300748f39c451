"""Failure, replanning and giving up; goals once a day; narration; the CLI's exit status."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import yaml

from apprentice.actors.body_link import run_on_mind
from apprentice.cli import main as sim_main
from apprentice.knowledge.records import Concept, Credit, TripleRecord
from apprentice.nlp.lexicon import context_lexicon
from apprentice.rules.mall.mallmap import DEFAULT_MAP, load_map
from apprentice.rules.planner import Planner
from apprentice.sim.goals import GoalChooser
from apprentice.sim.narration import describe_plan
from apprentice.sim.perception import Percept, PersonView
from apprentice.sim.scenario import SCENARIO_DIR
from apprentice.sim.suggestions import LearnedSuggestions, SimClock, planner_reasoner

TAUGHT = datetime(2025, 3, 2, 20, 0)
RAIN = TripleRecord(1, Concept("rain", "rain"), Concept("get wet", "get wet"),
                    Concept("take umbrella", "take an umbrella"), ("weather",), TAUGHT,
                    (Credit("Anna", "problem", TAUGHT), Credit("Anna", "solution", TAUGHT)))


def learned_rain() -> LearnedSuggestions:
    """The rain knowledge, reasoned by the plain planner core in this thread."""
    planner = Planner([RAIN], context_lexicon().exposure)
    return LearnedSuggestions(planner_reasoner(planner), load_map(), SimClock())


def write_scenario(tmp_path: Path, **changes: object) -> Path:
    """Write a variant of blocked_corridor.yaml, pointing at the shipped map."""
    raw = yaml.safe_load((SCENARIO_DIR / "blocked_corridor.yaml").read_text())
    raw["map"] = str(DEFAULT_MAP)
    raw.update(changes)
    path = tmp_path / "variant.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_both_corridors_blocked_robot_gives_up_after_three_recoveries(tmp_path: Path) -> None:
    raw = yaml.safe_load((SCENARIO_DIR / "blocked_corridor.yaml").read_text())
    south = [{"name": n, "start": xy, "stops_for_robot": False}
             for n, xy in (("Dan", [8.6, -2.6]), ("Eve", [8.6, -4.4]), ("Fin", [9.4, -3.5]))]
    path = write_scenario(tmp_path, people=raw["people"] + south, checks=[], duration=90)
    result = run_on_mind(path)
    kinds = [e.kind for e in result.timeline]
    failed = [e.text for e in result.timeline if e.kind == "failed"]
    assert any("blocked(corridor_a,junction)" in t for t in failed)
    assert any("blocked(corridor_b,junction)" in t for t in failed)
    assert kinds.count("replanned") == 3
    assert "gave_up" in kinds
    said = [e.text for e in result.timeline if e.kind == "said"]
    assert said == ['"I could not reach Tina because the south corridor is blocked."']


def test_failing_check_makes_the_cli_exit_non_zero(tmp_path: Path, capsys) -> None:
    path = write_scenario(tmp_path, duration=5,
                          checks=[{"said_to": "Tina", "matches": "umbrella"}])
    assert sim_main(["sim", str(path)]) == 1
    out = capsys.readouterr().out
    assert "checks (0/1 passed)" in out and "[FAIL]" in out


def test_passing_scenario_makes_the_cli_exit_zero(capsys) -> None:
    assert sim_main(["sim", str(SCENARIO_DIR / "sunny_exit.yaml")]) == 0
    assert "5/5 passed" in capsys.readouterr().out


def _percept(time: float, going: frozenset[str]) -> Percept:
    tina = PersonView("Tina", 14.0, 0.0, 2.0, "social", True, True, going, "junction")
    return Percept(time, (12.0, 0.0, 0.0), "junction", {"Tina": tina}, frozenset(), 1, False,
                   False, "rain")


def test_a_suggestion_at_most_once_per_person_per_day() -> None:
    chooser = GoalChooser(load_map(), learned_rain())
    first = chooser.choose(_percept(10.0, frozenset({"exit"})))
    assert first is not None and [str(g) for g in first.goals] == [
        'deliver("Tina",m(1))', 'tell_where("Tina",rain_gear_shop)']
    assert first.messages[1] == "In order to avoid getting wet, you should take an umbrella."
    assert chooser.choose(_percept(20.0, frozenset({"exit"}))) is None
    assert chooser.choose(_percept(86_400.0 + 20.0, frozenset({"exit"}))) is not None


def test_no_suggestion_for_someone_not_going_out() -> None:
    assert GoalChooser(load_map(), learned_rain()).choose(_percept(1.0, frozenset())) is None


def test_narration_of_a_plan() -> None:
    from clingo import parse_term

    plan = [parse_term(t) for t in ("goto(corridor_b)", 'approach("Tina")', 'face("Tina")',
                                    'say("Tina",m(1))')]
    text = describe_plan(plan, load_map().label, {1: "Take an umbrella."})
    assert text == ('I am going to the south corridor. Then I will walk up to Tina, turn to '
                    'Tina and tell Tina: "Take an umbrella."')
    asked_by_tina = describe_plan(plan, load_map().label, {1: "Take an umbrella."}, "Tina")
    assert asked_by_tina.endswith('walk up to you, turn to you and tell you: "Take an umbrella."')
