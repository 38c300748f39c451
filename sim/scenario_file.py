"""The schema of a scenario file (``data/scenarios/*.yaml``), checked by knowledge.documents.

    name: rainy exit
    map: ../mall.yaml            # next to the scenario, or one of the shipped maps
    weather: rain
    day: 1
    duration: 75                 # simulated seconds, at most an hour
    robot: {at: junction, offset: [-1.0, -1.5], yaw: 90}
    knowledge: [{problem: it is raining, cause: I will get wet, solution: take an umbrella}]
    people:
      - name: Tina
        start: clothes_shop      # a location of the map, or [x, y]
        path: [{to: [13.0, 1.0], depart: 1.0, speed: 0.8}, {to: exit, leaves: true}]
        says: [{at: 12, text: "Hello!"}]
        replies: ["Oh, thank you!", null]
    checks: [{said_to: Tina, matches: umbrella, within: 30}]

Instead of ``robot``, a fleet scenario places two or more named robots, each a body of its own
in its own part of the mall, all on one knowledge base (``data/scenarios/two_robots.yaml``)::

    robots:
      - {name: entrance, at: entrance_hall, people: [Max], checks: [...]}
      - {name: exit, at: exit_hall, yaw: 180, people: [Tina]}

Each person is in exactly one robot's ``people``; a robot's ``checks`` are about that body, the
top-level ``checks`` hold for every body.

Whether the places it names are on the map is checked when the map is known
(``sim.scenario.load_scenario``).
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BeforeValidator, Field, model_validator

from apprentice.knowledge.documents import Invalid, Many, Schema, kind_of
from apprentice.knowledge.entries import ScenarioKnowledge, Tag
from apprentice.rules.mall.mallmap import MapName
from apprentice.sim.checks import CheckSpec

__all__ = ["ScenarioFile", "PersonFile", "LegFile", "LineFile", "RobotFile", "FleetRobotFile",
           "Place", "MAX_DURATION", "MAX_PEOPLE", "MAX_ROBOTS"]

MAX_DURATION = 3600.0  # s of simulated time: a scenario is a scene, not a day
MAX_PEOPLE = 100  # each person is a body in the MuJoCo model
MAX_ROBOTS = 8  # each robot is a MuJoCo model and a running mind


def _place(value: Any) -> Any:
    if isinstance(value, str):
        return value
    if (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
        return (float(value[0]), float(value[1]))
    raise Invalid(f"expected a location of the map or [x, y], got {kind_of(value)}")


Place = Annotated[str | tuple[float, float], BeforeValidator(_place)]
"""A location name of the map, or floor coordinates [x, y] in metres."""
Seconds = Annotated[float, Field(ge=0)]
Speed = Annotated[float, Field(gt=0, le=5)]


class LegFile(Schema):
    """One stretch of a person's path."""

    to: Place
    speed: Speed = 0.8
    depart: Seconds = 0.0
    leaves: bool = False


class LineFile(Schema):
    """Something a person says unprompted, at a time."""

    at: Seconds
    text: str


class PersonFile(Schema):
    """A scripted person; ``yaw`` in degrees, ``attention`` in seconds."""

    name: Tag
    start: Place
    yaw: float = 0.0
    pronoun: Tag = "they"
    path: Many[LegFile] = ()
    loop: bool = False
    says: Many[LineFile] = ()
    replies: Many[str | None] = ()
    stops_for_robot: bool = True
    attention: Seconds = 8.0


class RobotFile(Schema):
    """Where the robot starts: at a place (or x, y), moved by ``offset``, facing ``yaw``°."""

    at: Place | None = None
    x: float = 0.0
    y: float = 0.0
    offset: Annotated[Many[float], Field(min_length=2, max_length=2)] = (0.0, 0.0)
    yaw: float = 0.0


class FleetRobotFile(RobotFile):
    """One robot of a fleet scenario: its name (recorded with what it learns), where it
    starts, the people in its part of the mall, and the checks about this body."""

    name: Tag
    people: Many[Tag] = ()
    checks: Many[CheckSpec] = ()


class ScenarioFile(Schema):
    """A whole scenario file."""

    name: str | None = None
    map: str | None = None
    weather: MapName = "sun"
    day: Annotated[int, Field(ge=1)] = 1
    duration: Annotated[float, Field(gt=0, le=MAX_DURATION)] = 60.0
    robot: RobotFile = RobotFile()
    robots: Annotated[Many[FleetRobotFile], Field(max_length=MAX_ROBOTS)] = ()
    people: Annotated[Many[PersonFile], Field(max_length=MAX_PEOPLE)] = ()
    knowledge: Many[ScenarioKnowledge] = ()
    checks: Many[CheckSpec] = ()

    @model_validator(mode="after")
    def _people_differ(self) -> ScenarioFile:
        seen: set[str] = set()
        for index, person in enumerate(self.people):
            if person.name in seen:
                raise Invalid(f"a second person called {person.name!r} (names tell people "
                              "apart)", "people", index, "name")
            seen.add(person.name)
        return self._fleet_valid(seen)

    def _fleet_valid(self, people: set[str]) -> ScenarioFile:
        """A fleet: two robots or more, named apart, each person with exactly one of them."""
        if not self.robots:
            return self
        if "robot" in self.model_fields_set:
            raise Invalid("a scenario places one robot (robot) or a fleet (robots), not both",
                          "robot")
        if len(self.robots) < 2:
            raise Invalid("a fleet is two robots or more (one robot is `robot:`)", "robots")
        names: set[str] = set()
        placed: dict[str, str] = {}
        for index, robot in enumerate(self.robots):
            if robot.name in names:
                raise Invalid(f"a second robot called {robot.name!r}", "robots", index, "name")
            names.add(robot.name)
            for number, name in enumerate(robot.people):
                where = ("robots", index, "people", number)
                if name not in people:
                    raise Invalid(f"no person called {name!r} in people", *where)
                if name in placed:
                    raise Invalid(f"{name!r} is already with robot {placed[name]!r} (a "
                                  "person is in one robot's part of the mall)", *where)
                placed[name] = robot.name
        for index, person in enumerate(self.people):
            if person.name not in placed:
                raise Invalid(f"{person.name!r} is in no robot's people (each robot simulates "
                              "its own part of the mall)", "people", index, "name")
        return self
