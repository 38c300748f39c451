"""Scripted people: mocap bodies that walk their scenario's path, stop for the robot, reply.

A person follows their legs in order (each leg waits for its departure time), stops and turns to
the robot when it faces them from their social zone (unless their script says they ignore
robots), follows it while being guided, answers each thing it says with their next scripted
reply, and leaves the simulation when they walk out of the exit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco

from apprentice.sim.controllers import wrap_angle
from apprentice.sim.scene import person_body_name

__all__ = ["Leg", "PersonScript", "Person", "Utterance", "GONE_Z"]

GONE_Z = -50.0  # people who left the mall are parked this far under the floor
_TURN_RATE = 4.0  # rad/s: how fast people turn round
_REPLY_DELAY = 1.0  # s: people think a moment before they answer


@dataclass(frozen=True)
class Leg:
    """One stretch of a person's path: walk to (x, y) at ``speed``, not before ``depart``."""

    x: float
    y: float
    speed: float = 0.8
    depart: float = 0.0
    leaves: bool = False  # walking out of the mall at the end of this leg


@dataclass(frozen=True)
class PersonScript:
    """What a scenario says about one person."""

    name: str
    x: float
    y: float
    yaw: float = 0.0
    pronoun: str = "they"
    legs: tuple[Leg, ...] = ()
    loop: bool = False
    says: tuple[tuple[float, str], ...] = ()
    replies: tuple[str | None, ...] = ()  # None: says nothing to that (the next is kept)
    stops_for_robot: bool = True
    attention: float = 8.0


@dataclass(frozen=True)
class Utterance:
    """Something a person said, where and when."""

    time: float
    speaker: str
    text: str
    x: float
    y: float


@dataclass
class Person:
    """A scripted person in the simulation, writing its pose to its mocap body."""

    script: PersonScript
    mocap: int
    x: float
    y: float
    yaw: float
    mode: str = "script"  # script | engaged | following | gone
    leg: int = 0
    engaged_until: float = 0.0
    _replies_used: int = 0
    _pending: list[tuple[float, str]] = field(default_factory=list)
    _said: int = 0

    @classmethod
    def create(cls, model: mujoco.MjModel, script: PersonScript) -> Person:
        """Bind a script to the person's mocap body in a compiled model."""
        body = model.body(person_body_name(script.name))
        return cls(script, int(model.body_mocapid[body.id]), script.x, script.y, script.yaw)

    @property
    def name(self) -> str:
        """The person's name."""
        return self.script.name

    def update(self, now: float, dt: float, robot: tuple[float, float], robot_looks: float,
               social: float) -> None:
        """Advance the person by ``dt`` seconds.

        Args:
            now: Simulated time at the end of the step.
            dt: Step length in seconds.
            robot: The robot's floor position.
            robot_looks: The world heading the robot's head looks along.
            social: Outer edge of the social zone (m): a robot this close that faces the
                person catches their attention.
        """
        if self.mode == "gone":
            return
        to_robot = math.atan2(robot[1] - self.y, robot[0] - self.x)
        distance = math.hypot(robot[0] - self.x, robot[1] - self.y)
        looked_at = abs(wrap_angle(robot_looks - to_robot - math.pi)) < math.radians(25)
        catches_eye = self.script.stops_for_robot and distance < social and looked_at
        if self.mode == "script" and catches_eye:
            self.mode, self.engaged_until = "engaged", now + self.script.attention
        if self.mode == "engaged":
            self._turn(to_robot, dt)
            if now >= self.engaged_until:
                self.mode = "script"
        elif self.mode == "following":
            self._walk_towards(robot, 1.2, dt, stop_at=1.8)
        else:
            self._follow_script(now, dt)

    def _follow_script(self, now: float, dt: float) -> None:
        legs = self.script.legs
        if self.leg >= len(legs):
            if not self.script.loop or not legs:
                return
            self.leg = 0
        leg = legs[self.leg]
        if now < leg.depart:
            return
        if self._walk_towards((leg.x, leg.y), leg.speed, dt):
            self.leg += 1
            if leg.leaves:
                self.mode = "gone"

    def _walk_towards(self, target: tuple[float, float], speed: float, dt: float,
                      stop_at: float = 0.0) -> bool:
        """Walk towards a point; return True on arrival (within ``stop_at`` of it)."""
        dx, dy = target[0] - self.x, target[1] - self.y
        dist = math.hypot(dx, dy)
        if dist <= stop_at + 1e-6:
            if dist > 1e-6:
                self._turn(math.atan2(dy, dx), dt)
            return True
        step = min(speed * dt, dist - stop_at)
        self.x += dx / dist * step
        self.y += dy / dist * step
        self._turn(math.atan2(dy, dx), dt)
        return dist - step <= stop_at + 1e-6

    def _turn(self, heading: float, dt: float) -> None:
        error = wrap_angle(heading - self.yaw)
        self.yaw = wrap_angle(self.yaw + max(-_TURN_RATE * dt, min(_TURN_RATE * dt, error)))

    def write(self, data: mujoco.MjData) -> None:
        """Write the pose to the mocap body (parked under the floor once gone)."""
        z = GONE_Z if self.mode == "gone" else 0.0
        data.mocap_pos[self.mocap] = (self.x, self.y, z)
        data.mocap_quat[self.mocap] = (math.cos(self.yaw / 2), 0.0, 0.0, math.sin(self.yaw / 2))

    # --- conversation ------------------------------------------------------------------------

    def hear(self, now: float, text: str) -> None:
        """The robot said something to this person: pay attention and queue the next reply."""
        if self.mode == "gone":
            return
        if self.mode == "engaged":
            self.engaged_until = now + self.script.attention
        if self._replies_used < len(self.script.replies):
            reply = self.script.replies[self._replies_used]
            self._replies_used += 1
            if reply is not None:
                self._pending.append((now + _REPLY_DELAY, reply))

    def utterances(self, now: float) -> Sequence[Utterance]:
        """Return what the person says up to ``now`` (scripted lines and replies), once each."""
        if self.mode == "gone":
            return ()
        out: list[Utterance] = []
        while self._said < len(self.script.says) and self.script.says[self._said][0] <= now:
            out.append(Utterance(now, self.name, self.script.says[self._said][1], self.x, self.y))
            self._said += 1
        due = [text for t, text in self._pending if t <= now]
        self._pending = [(t, text) for t, text in self._pending if t > now]
        out.extend(Utterance(now, self.name, text, self.x, self.y) for text in due)
        return out

    def follow(self, on: bool, now: float) -> None:
        """Start or stop following the robot (being guided); stopping ends their own walk."""
        if self.mode == "gone":
            return
        if on:
            self.mode = "following"
        else:
            self.mode, self.engaged_until = "engaged", now + self.script.attention
            self.leg = len(self.script.legs)  # they have arrived where they wanted to go
