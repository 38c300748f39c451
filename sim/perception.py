"""Perception: fluents for the planner, read off the simulation state (MjData).

Positions and headings come from the bodies' world poses (``xpos``/``xmat``); speeds come from
the positions' change over a short window, as a tracker on a real robot would estimate them.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from clingo import Function, Number, Symbol

from apprentice.rules.mall.mallmap import MallMap
from apprentice.rules.mall.schema import ROBOT, const, person
from apprentice.sim.controllers import wrap_angle
from apprentice.sim.scene import person_body_name

__all__ = ["PersonView", "Percept", "Perception"]

_WINDOW = 0.5  # s of position history used to estimate walking velocity


@dataclass(frozen=True)
class PersonView:
    """What the robot perceives about one person."""

    name: str
    x: float
    y: float
    distance: float
    zone: str
    facing_robot: bool
    walking: bool
    going: frozenset[str]
    location: str


@dataclass(frozen=True)
class Percept:
    """One perception snapshot."""

    time: float
    robot: tuple[float, float, float]
    location: str
    people: Mapping[str, PersonView]
    robot_facing: frozenset[str]
    detected: int
    busy: bool
    crowded: bool
    weather: str

    def fluents(self) -> list[Symbol]:
        """Return the snapshot as planner facts (``inSocialRange(r,"Tina")``...)."""
        facts = [
            Function("at", [ROBOT, const(self.location)]),
            Function("detectedPeople", [ROBOT, Number(self.detected)]),
            Function("weather", [const(self.weather)]),
        ]
        for view in self.people.values():
            who = person(view.name)
            facts.append(Function("personAt", [who, const(view.location)]))
            facts.append(Function("zone", [who, const(view.zone)]))
            if view.zone == "social":
                facts.append(Function("inSocialRange", [ROBOT, who]))
            if view.facing_robot:
                facts.append(Function("humanFacingRobot", [ROBOT, who]))
            if view.name in self.robot_facing:
                facts.append(Function("robotFacing", [ROBOT, who]))
            if not view.walking:
                facts.append(Function("standing", [who]))
            for place in sorted(view.going):
                facts.append(Function("going", [who, ROBOT if place == "r" else const(place)]))
        return facts


class Perception:
    """Turns MjData into :class:`Percept` snapshots.

    Args:
        model: The compiled mall model.
        mall: The semantic map (thresholds, locations, the exit).
        names: The people who may appear.
        weather: The scenario's weather (``rain``, ``sun``...).
    """

    def __init__(self, model: mujoco.MjModel, mall: MallMap, names: Sequence[str],
                 weather: str) -> None:
        self.mall, self.weather = mall, weather
        self.names = tuple(names)
        self._bodies = np.array([model.body(person_body_name(n)).id for n in names], dtype=int)
        self._robot = model.body("robot").id
        self._head = model.body("head").id
        self._history: deque[tuple[float, np.ndarray]] = deque()

    def _velocities(self, now: float, xy: np.ndarray) -> np.ndarray:
        """Estimate each person's planar velocity from positions ``_WINDOW`` seconds ago."""
        self._history.append((now, xy.copy()))
        while len(self._history) > 2 and now - self._history[1][0] >= _WINDOW:
            self._history.popleft()
        then, old = self._history[0]
        if now - then <= 1e-9:
            return np.zeros_like(xy)
        return (xy - old) / (now - then)

    def perceive(self, data: mujoco.MjData) -> Percept:
        """Take a snapshot of the current simulation state."""
        mall, p = self.mall, self.mall.perception
        rx, ry = (float(v) for v in data.xpos[self._robot][:2])
        ryaw = math.atan2(data.xmat[self._robot][3], data.xmat[self._robot][0])
        head_yaw = math.atan2(data.xmat[self._head][3], data.xmat[self._head][0])
        xy = data.xpos[self._bodies][:, :2] if len(self._bodies) else np.zeros((0, 2))
        here = data.xpos[self._bodies][:, 2] > -1.0 if len(self._bodies) else np.zeros(0, bool)
        velocity = self._velocities(data.time, np.asarray(xy))
        exit_xy = mall.xy(mall.exit)
        people: dict[str, PersonView] = {}
        facing: set[str] = set()
        for i, name in enumerate(self.names):
            x, y = float(xy[i][0]), float(xy[i][1])
            distance = math.hypot(x - rx, y - ry)
            if not here[i] or distance > p["range"]:
                continue
            mat = data.xmat[self._bodies[i]]
            yaw = math.atan2(mat[3], mat[0])
            to_robot = math.atan2(ry - y, rx - x)
            vx, vy = float(velocity[i][0]), float(velocity[i][1])
            going = {
                place
                for place, (tx, ty) in (("exit", exit_xy), ("r", (rx, ry)))
                if _closing_speed(x, y, vx, vy, tx, ty) > p["heading_speed"]
            }
            people[name] = PersonView(
                name=name, x=x, y=y, distance=distance, zone=mall.zone_of(distance),
                facing_robot=abs(wrap_angle(yaw - to_robot)) < math.radians(p["facing_angle"]),
                walking=math.hypot(vx, vy) > p["walking_speed"], going=frozenset(going),
                location=mall.nearest(x, y),
            )
            if abs(wrap_angle(head_yaw - to_robot - math.pi)) < math.radians(20):
                facing.add(name)
        detected = sum(v.distance < mall.crowd["near_radius"] for v in people.values())
        return Percept(
            time=float(data.time), robot=(rx, ry, ryaw), location=mall.nearest(rx, ry),
            people=people, robot_facing=frozenset(facing), detected=detected,
            busy=detected > mall.crowd["busy_above"],
            crowded=detected > mall.crowd["crowded_above"],
            weather=self.weather,
        )


def _closing_speed(x: float, y: float, vx: float, vy: float, tx: float, ty: float) -> float:
    """Return how fast a walker at (x, y) with velocity (vx, vy) closes in on (tx, ty)."""
    dist = math.hypot(tx - x, ty - y)
    if dist < 1e-6:
        return 0.0
    return (vx * (tx - x) + vy * (ty - y)) / dist
