"""Scenario and map files against their schemas: key paths, places on the map, containment."""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any

import pytest
import yaml

from apprentice.knowledge.errors import ScenarioError, ScenarioFileError, SimError
from apprentice.rules.mall.mallmap import DEFAULT_MAP, load_map
from apprentice.sim.checks import evaluate
from apprentice.sim.scenario import SCENARIO_DIR, load_fleet, load_scenario

RAINY = yaml.safe_load((SCENARIO_DIR / "rainy_exit.yaml").read_text())
MALL = yaml.safe_load(DEFAULT_MAP.read_text())


def write(folder: Path, name: str, data: Any) -> Path:
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def scenario_error(tmp_path: Path, change: Any) -> ScenarioFileError:
    raw = copy.deepcopy(RAINY)
    raw["map"] = str(DEFAULT_MAP)
    change(raw)
    with pytest.raises(ScenarioFileError) as caught:
        load_scenario(write(tmp_path, "s.yaml", raw))
    assert caught.value.file == str(tmp_path / "s.yaml")
    return caught.value


def person(raw: Any) -> dict[str, Any]:
    tina: dict[str, Any] = raw["people"][0]
    return tina


@pytest.mark.parametrize(("change", "path", "why"), [
    (lambda r: person(r)["path"][1].update(to="exitt"), "people[0].path[1].to",
     "unknown location 'exitt'"),
    (lambda r: person(r).update(start=[1.0]), "people[0].start",
     "expected a location of the map or [x, y], got a list"),
    (lambda r: r["people"].append(dict(person(r))), "people[1].name",
     "a second person called 'Tina'"),
    (lambda r: person(r).update(replies="Thanks"), "people[0].replies",
     "expected a list, got a string"),
    (lambda r: person(r)["path"][0].update(speed=True), "people[0].path[0].speed",
     "expected a number, got a boolean"),
    (lambda r: r.update(duration=86_400), "duration", "expected at most 3600, got 86400"),
    (lambda r: r.update(weather="Rain!"), "weather", "'Rain!' is not a map name"),
    (lambda r: r.update(robot={"at": "roof"}), "robot.at", "unknown location 'roof'"),
    (lambda r: r["knowledge"][0].update(context={"weather": "rain"}), "knowledge[0].context",
     "context is a list of tags"),
    (lambda r: r["checks"].append({"said_to": "Tina"}), "checks[10].matches",
     "a said_to check needs matches"),
    (lambda r: r["checks"].append({"faced": "Tina", "matches": "x"}), "checks[10].matches",
     "not an option of a faced check (it takes within)"),
    (lambda r: r["checks"].append({"faced": "Tina", "said_to": "Tina", "matches": "x"}),
     "checks[10]", "a check is one of said_to, said, not_said_to, timeline, "),
    (lambda r: r["checks"].append({"knows": {"probelm": "rain"}}), "checks[10].knows.probelm",
     "unknown key"),
    (lambda r: r["checks"].append({"never_entered_zone": "personel"}),
     "checks[10].never_entered_zone", "expected 'intimate', 'personal' or 'social'"),
    (lambda r: r["checks"].append({"timeline": "said", "matches": "(("}),
     "checks[10].matches", "not a valid regular expression"),
    (lambda r: r["checks"].append({"did_not_move_while_crowded": False}),
     "checks[10].did_not_move_while_crowded", "expected True, got False"),
    (lambda r: r.update(robotz=[]), "robotz", "unknown key"),
    (lambda r: r.update(robots=[{"name": "exit", "people": ["Tina"]}]), "robot",
     "a scenario places one robot (robot) or a fleet (robots), not both"),
])
def test_a_bad_scenario_names_the_key_path(tmp_path: Path, change: Any, path: str,
                                           why: str) -> None:
    error = scenario_error(tmp_path, change)
    assert (error.path, error.why[:len(why)]) == (path, why), str(error)
    assert isinstance(error, ScenarioError) and isinstance(error, SimError)


TWO = yaml.safe_load((SCENARIO_DIR / "two_robots.yaml").read_text())


def robots(raw: Any) -> list[dict[str, Any]]:
    listed: list[dict[str, Any]] = raw["robots"]
    return listed


@pytest.mark.parametrize(("change", "path", "why"), [
    (lambda r: robots(r).pop(), "robots", "a fleet is two robots or more"),
    (lambda r: robots(r)[1].update(name="entrance"), "robots[1].name",
     "a second robot called 'entrance'"),
    (lambda r: robots(r)[1]["people"].append("Anna"), "robots[1].people[1]",
     "no person called 'Anna' in people"),
    (lambda r: robots(r)[1]["people"].append("Max"), "robots[1].people[1]",
     "'Max' is already with robot 'entrance'"),
    (lambda r: robots(r)[1].update(people=[]), "people[1].name",
     "'Tina' is in no robot's people"),
    (lambda r: robots(r)[0].update(at="roof"), "robots[0].at", "unknown location 'roof'"),
    (lambda r: robots(r)[1]["checks"].append({"faced": "Tina", "matches": "x"}),
     "robots[1].checks[8].matches", "not an option of a faced check"),
])
def test_a_bad_fleet_scenario_names_the_key_path(tmp_path: Path, change: Any, path: str,
                                                 why: str) -> None:
    raw = copy.deepcopy(TWO)
    raw["map"] = str(DEFAULT_MAP)
    change(raw)
    with pytest.raises(ScenarioFileError) as caught:
        load_fleet(write(tmp_path, "s.yaml", raw))
    assert (caught.value.path, caught.value.why[:len(why)]) == (path, why), str(caught.value)


def test_a_fleet_scenario_is_one_scenario_per_robot() -> None:
    entrance, exit_ = load_fleet(SCENARIO_DIR / "two_robots.yaml")
    assert (entrance.robot_name, exit_.robot_name) == ("entrance", "exit")
    assert [p.name for p in entrance.people] == ["Max"]
    assert [p.name for p in exit_.people] == ["Tina"]
    assert entrance.robot[:2] == load_map().xy("entrance_hall")
    # the file's checks hold for every body, each robot's own only for it
    assert entrance.checks[:2] == exit_.checks[:2] == tuple(TWO["checks"])
    assert entrance.checks[2:] == tuple(TWO["robots"][0]["checks"])
    with pytest.raises(ScenarioFileError, match="a fleet of 2 robots"):
        load_scenario(SCENARIO_DIR / "two_robots.yaml")  # one body only: chat --sim, --viewer


def test_checks_handed_to_evaluate_are_checked_too() -> None:
    with pytest.raises(ScenarioFileError, match=r"checks\[1\].within: expected at least 0"):
        evaluate([{"stayed_within": 1.0}, {"faced": "Tina", "within": -1}], [], [], {})


def test_the_map_must_be_next_to_the_scenario_or_shipped(tmp_path: Path) -> None:
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    write(outside, "secret.yaml", MALL)
    folder = tmp_path / "scenarios"
    folder.mkdir()
    for name in ("../elsewhere/secret.yaml", str(outside / "secret.yaml"), "/etc/passwd"):
        path = write(folder, "s.yaml", {**RAINY, "map": name})
        with pytest.raises(ScenarioFileError, match="map: .* is outside the scenario's folder"):
            load_scenario(path)
    os.symlink(outside / "secret.yaml", folder / "linked.yaml")
    with pytest.raises(ScenarioFileError, match="outside the scenario's folder"):
        load_scenario(write(folder, "s.yaml", {**RAINY, "map": "linked.yaml"}))
    write(folder, "mall.yaml", MALL)  # next to it: fine; so is the shipped map
    assert load_scenario(write(folder, "s.yaml", {**RAINY, "map": "mall.yaml"})).mall.exit == "exit"
    shipped = load_scenario(write(folder, "s.yaml", {**RAINY, "map": str(DEFAULT_MAP)}))
    assert shipped.mall == load_map()


def map_error(tmp_path: Path, change: Any) -> ScenarioFileError:
    raw = copy.deepcopy(MALL)
    change(raw)
    with pytest.raises(ScenarioFileError) as caught:
        load_map(write(tmp_path, "m.yaml", raw))
    return caught.value


@pytest.mark.parametrize(("change", "path", "why"), [
    (lambda m: m["connections"][2].__setitem__(1, "corridor_c"), "connections[2][1]",
     "unknown location 'corridor_c'"),
    (lambda m: m["shops"]["cafe"].update(sells=["Hot Tea"]), "shops.cafe.sells[0]",
     "'Hot Tea' is not a map name"),
    (lambda m: m["shops"]["cafe"].update(rgba=[0.3, 0.7]), "shops.cafe.rgba",
     "expected 4 numbers"),
    (lambda m: m["distances"].update(personal=5.0), "distances",
     "the zones grow outwards"),
    (lambda m: m["crowd"].update(busy_above="2"), "crowd.busy_above",
     "expected a whole number, got a string"),
    (lambda m: m.update(exit="door"), "exit", "unknown location 'door'"),
    (lambda m: m["walls"].append([1.0, 2.0]), "walls[9]", "expected at least 4 item(s), got 2"),
    (lambda m: m.pop("perception"), "perception", "required, but missing"),
    (lambda m: m["locations"].update(atrium={"x": 1.0}), "locations.atrium.y",
     "required, but missing"),
])
def test_a_bad_map_names_the_key_path(tmp_path: Path, change: Any, path: str,
                                      why: str) -> None:
    error = map_error(tmp_path, change)
    assert (error.path, error.why[:len(why)]) == (path, why), str(error)


def test_a_scenario_names_the_bad_map_it_uses(tmp_path: Path) -> None:
    bad = copy.deepcopy(MALL)
    bad["exit"] = "door"
    write(tmp_path, "mall.yaml", bad)
    with pytest.raises(ScenarioFileError, match=r"mall.yaml: exit: unknown location 'door'"):
        load_scenario(write(tmp_path, "s.yaml", {**RAINY, "map": "mall.yaml"}))
