"""Golden tests for the mall planner on small instances (sorted plan dumps)."""

from __future__ import annotations

import pytest
from clingo import Function, Number, Symbol

from apprentice.rules.mall import MallPlanner, NoPlan, Plan
from apprentice.rules.mall import schema as S
from apprentice.rules.mall.mallmap import load_map

TINA = S.person("Tina")
R = S.ROBOT


@pytest.fixture(scope="module")
def planner() -> MallPlanner:
    return MallPlanner(load_map())


def at(loc: str) -> Symbol:
    return Function("at", [R, S.const(loc)])


def person_at(loc: str, who: Symbol = TINA) -> Symbol:
    return Function("personAt", [who, S.const(loc)])


def fluent(name: str, *args: Symbol) -> Symbol:
    return Function(name, list(args))


def people(n: int) -> Symbol:
    return Function("detectedPeople", [R, Number(n)])


def dump(result: Plan | NoPlan) -> list[str]:
    assert isinstance(result, Plan), result
    return result.dump()


def test_walks_to_the_person_then_faces_before_speaking(planner: MallPlanner) -> None:
    plan = planner.plan([at("entrance_hall"), person_at("exit_hall"), people(1)],
                        [S.deliver("Tina", 1)])
    assert dump(plan) == [
        'occurs(approach("Tina"),3)',
        'occurs(face("Tina"),4)',
        "occurs(goto(corridor_a),1)",
        "occurs(goto(junction),2)",
        'occurs(say("Tina",m(1)),5)',
    ]


def test_tell_where_points_at_the_shop_after_the_suggestion(planner: MallPlanner) -> None:
    fluents = [at("exit_hall"), person_at("exit_hall"), fluent("inSocialRange", R, TINA),
               fluent("humanFacingRobot", R, TINA)]
    plan = planner.plan(fluents, [S.deliver("Tina", 1), S.tell_where("Tina", "rain_gear_shop")])
    assert dump(plan) == [
        'occurs(face("Tina"),1)',
        'occurs(point("Tina",rain_gear_shop),3)',
        'occurs(say("Tina",m(1)),2)',
        'occurs(say("Tina",where(rain_gear_shop)),4)',
    ]


def test_blocked_corridor_is_planned_around(planner: MallPlanner) -> None:
    fluents = [at("entrance_hall"), person_at("exit_hall"), S.blocked("corridor_a", "junction")]
    plan = planner.plan(fluents, [S.deliver("Tina", 1)])
    assert "occurs(goto(corridor_b),1)" in dump(plan)
    assert not any("corridor_a" in line for line in dump(plan))


def test_both_corridors_blocked_means_no_plan(planner: MallPlanner) -> None:
    fluents = [at("entrance_hall"), person_at("exit_hall"),
               S.blocked("corridor_a", "junction"), S.blocked("entrance_hall", "corridor_b")]
    assert isinstance(planner.plan(fluents, [S.deliver("Tina", 1)]), NoPlan)


def test_guide_walks_the_person_along_the_shortest_route(planner: MallPlanner) -> None:
    fluents = [at("junction"), person_at("junction"), fluent("inSocialRange", R, TINA)]
    plan = planner.plan(fluents, [S.guide("Tina", "rain_gear_shop")])
    assert dump(plan) == [
        'occurs(guide("Tina",corridor_a),1)',
        'occurs(guide("Tina",entrance_hall),2)',
        'occurs(guide("Tina",rain_gear_shop),3)',
    ]


def test_crowded_robot_does_not_move_to_someone_far_away(planner: MallPlanner) -> None:
    fluents = [at("entrance_hall"), person_at("junction"), people(8)]
    assert isinstance(planner.plan(fluents, [S.deliver("Tina", 1)]), NoPlan)


def test_crowded_robot_still_speaks_to_someone_who_comes_to_it(planner: MallPlanner) -> None:
    fluents = [at("entrance_hall"), person_at("entrance_hall"), people(8),
               fluent("going", TINA, R)]
    plan = planner.plan(fluents, [S.deliver("Tina", 1)])
    assert dump(plan) == ['occurs(face("Tina"),2)', 'occurs(say("Tina",m(1)),3)', "occurs(wait,1)"]
    assert isinstance(plan, Plan) and plan.speed == "crowd"


def test_busy_hall_means_crowd_speed(planner: MallPlanner) -> None:
    plan = planner.plan([at("entrance_hall"), person_at("corridor_a"), people(3)],
                        [S.deliver("Tina", 1)])
    assert isinstance(plan, Plan) and plan.speed == "crowd"


def test_never_approaches_someone_already_in_personal_zone(planner: MallPlanner) -> None:
    fluents = [at("junction"), person_at("junction"), fluent("zone", TINA, S.const("personal"))]
    plan = planner.plan(fluents, [S.deliver("Tina", 1)])
    # Not in social range, too close to approach, not allowed to drive off: nothing to do.
    assert isinstance(plan, NoPlan)


def test_does_not_speak_to_someone_out_of_social_range(planner: MallPlanner) -> None:
    fluents = [at("junction"), person_at("junction"), fluent("humanFacingRobot", R, TINA),
               fluent("robotFacing", R, TINA)]
    plan = dump(planner.plan(fluents, [S.deliver("Tina", 1)]))
    assert plan[0] == 'occurs(approach("Tina"),1)'


def test_person_names_are_strings_not_code(planner: MallPlanner) -> None:
    name = 'x). :- a. b("'
    fluents = [at("junction"), person_at("junction", S.person(name))]
    plan = planner.plan(fluents, [S.deliver(name, 1)])
    assert isinstance(plan, Plan) and len(plan.actions) == 3
