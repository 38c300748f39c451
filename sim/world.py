"""The simulated mall: MuJoCo model and data, the robot's body and the scripted people.

``World`` is a plain class: tests and the scenario runner step it directly; the embodiment
actor owns one and steps it from its own loop.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco

from apprentice.knowledge.errors import SimError
from apprentice.rules.mall.mallmap import MallMap
from apprentice.sim.controllers import RobotBody
from apprentice.sim.people import Person, PersonScript, Utterance
from apprentice.sim.perception import Percept, Perception
from apprentice.sim.scene import PersonBody, build_scene

__all__ = ["World", "CONTROL_DT"]

CONTROL_DT = 0.05  # s: controllers and people update at 20 Hz; physics runs at the model's dt


class World:
    """The mall with the robot and people in it.

    Args:
        mall: The semantic map.
        people: The scenario's scripted people.
        robot_start: The robot's starting (x, y, yaw).
        weather: The scenario's weather, reported by perception.
    """

    def __init__(self, mall: MallMap, people: Sequence[PersonScript],
                 robot_start: tuple[float, float, float], weather: str = "sun") -> None:
        self.mall = mall
        self.scripts = tuple(people)
        self.robot_start = robot_start
        self.weather = weather
        self.model: mujoco.MjModel | None = None

    def setup(self) -> World:
        """Build and compile the scene, place the robot; fails early on a bad scene.

        Returns:
            self, so ``World(...).setup()`` reads naturally.

        Raises:
            SimError: If MuJoCo rejects the generated scene.
        """
        bodies = [PersonBody(s.name, s.x, s.y, s.yaw) for s in self.scripts]
        try:
            self.model = mujoco.MjModel.from_xml_string(build_scene(self.mall, bodies))
        except ValueError as error:
            raise SimError(f"the mall scene does not compile: {error}") from error
        self.data = mujoco.MjData(self.model)
        x, y, yaw = self.robot_start
        # Initial state only: once running, the robot moves solely through its actuators.
        for joint, value in (("base_x", x), ("base_y", y), ("base_yaw", yaw)):
            self.data.joint(joint).qpos = value
        self.body = RobotBody(self.model, self.data)
        self.body.base.face(yaw)
        self.people = {s.name: Person.create(self.model, s) for s in self.scripts}
        for p in self.people.values():
            p.write(self.data)
        mujoco.mj_forward(self.model, self.data)
        self.perception = Perception(self.model, self.mall, list(self.people), self.weather)
        self._substeps = max(1, round(CONTROL_DT / self.model.opt.timestep))
        self._heard: list[Utterance] = []
        return self

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return float(self.data.time)

    def step(self, seconds: float) -> None:
        """Advance the simulation by (about) ``seconds``, in control periods."""
        if self.model is None:
            raise SimError("World.setup() was not called")
        for _ in range(max(1, round(seconds / CONTROL_DT))):
            self._control_period()

    def _control_period(self) -> None:
        assert self.model is not None
        now = self.time + CONTROL_DT
        rx, ry, _ = self.body.base.pose()
        looks = self.body.head.world_yaw()
        social = self.mall.distances["social"]
        for p in self.people.values():
            p.update(now, CONTROL_DT, (rx, ry), looks, social)
            p.write(self.data)
            self._heard.extend(p.utterances(now))
        self.body.update()
        mujoco.mj_step(self.model, self.data, nstep=self._substeps)

    def perceive(self) -> Percept:
        """Return what the robot perceives now."""
        return self.perception.perceive(self.data)

    def speak_to(self, name: str, text: str) -> None:
        """The robot has finished saying ``text`` to ``name``; they hear it and may reply."""
        if name in self.people:
            self.people[name].hear(self.time, text)

    def heard(self) -> list[Utterance]:
        """Return (and forget) what people said within the robot's hearing since last asked."""
        rx, ry, _ = self.body.base.pose()
        reach = self.mall.perception["hearing"]
        out = [u for u in self._heard if math.hypot(u.x - rx, u.y - ry) <= reach]
        self._heard.clear()
        return out

    def inject(self, speaker: str, text: str) -> None:
        """Make ``speaker`` say ``text`` now (a console user speaking as that person)."""
        person = self.people.get(speaker)
        x, y = (person.x, person.y) if person else self.body.base.pose()[:2]
        self._heard.append(Utterance(self.time, speaker, text, x, y))

    def guide(self, name: str, on: bool) -> None:
        """Have a person follow the robot (being guided) or stop following."""
        if name in self.people:
            self.people[name].follow(on, self.time)
