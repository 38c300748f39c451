"""Perception fluents read off a real MjData."""

from __future__ import annotations

import math

import pytest

from apprentice.rules.mall.mallmap import load_map
from apprentice.sim.people import Leg, PersonScript
from apprentice.sim.world import World


@pytest.fixture()
def world() -> World:
    # Robot at the junction looking east (yaw 0). Tina stands 2 m east facing it; Ben walks
    # east towards the exit 6 m away; Cy stands 0.8 m north of the robot, looking away.
    people = [
        PersonScript("Tina", 14.0, 0.0, yaw=math.pi),
        PersonScript("Ben", 12.0, -6.0, yaw=0.0, legs=(Leg(22.0, -6.0, 1.0),)),
        PersonScript("Cy", 12.0, 0.8, yaw=math.pi / 2),
    ]
    return World(load_map(), people, (12.0, 0.0, 0.0), weather="rain").setup()


def test_fluents_for_zones_facing_walking_and_weather(world: World) -> None:
    for _ in range(10):  # walking speeds are estimated from a short history of percepts
        world.step(0.1)
        world.perceive()
    facts = {str(f) for f in world.perceive().fluents()}
    assert {
        "at(r,junction)",
        "weather(rain)",
        'zone("Tina",social)',
        'inSocialRange(r,"Tina")',
        'humanFacingRobot(r,"Tina")',
        'robotFacing(r,"Tina")',
        'standing("Tina")',
        'zone("Cy",personal)',
        'standing("Cy")',
        'zone("Ben",public)',
        'going("Ben",exit)',
        "detectedPeople(r,2)",
    } <= facts
    assert 'humanFacingRobot(r,"Cy")' not in facts  # Cy looks away
    assert 'inSocialRange(r,"Cy")' not in facts  # closer than social
    assert 'standing("Ben")' not in facts
    assert 'robotFacing(r,"Ben")' not in facts


def test_intimate_zone_and_nearest_location(world: World) -> None:
    world.people["Cy"].y = 0.3
    world.step(0.1)
    percept = world.perceive()
    assert percept.people["Cy"].zone == "intimate"
    assert percept.people["Ben"].location == "cafe"


def test_crowded_above_the_threshold_in_the_map() -> None:
    mall = load_map()
    crowd = [PersonScript(f"P{i}", 2.0 * math.cos(i), 2.0 * math.sin(i)) for i in range(6)]
    world = World(mall, crowd, (0.0, 0.0, 0.0)).setup()
    world.step(0.1)
    percept = world.perceive()
    assert percept.detected == 6 > mall.crowd["crowded_above"]
    assert percept.crowded and percept.busy
    world.people["P0"].x = 10.0
    world.step(0.1)
    assert not world.perceive().crowded


def test_people_who_left_the_mall_are_not_perceived() -> None:
    leaving = PersonScript("Ann", 21.0, 0.0, legs=(Leg(22.0, 0.0, 1.0, leaves=True),),
                           stops_for_robot=False)
    world = World(load_map(), [leaving], (18.0, 0.0, 0.0)).setup()
    world.step(0.5)
    assert "Ann" in world.perceive().people
    world.step(1.5)
    assert "Ann" not in world.perceive().people
