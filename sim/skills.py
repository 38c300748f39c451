"""Skills: one per planner action, started by the executive and advanced every tick.

A skill never blocks: ``start`` sets the controllers' targets, ``tick`` looks at the latest
percept and returns RUNNING, SUCCEEDED or FAILED with a :class:`Failure` saying why. The physics
does the moving in between.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from clingo import Symbol

from apprentice.sim.controllers import wrap_angle
from apprentice.sim.events import Failure, SkillStatus
from apprentice.sim.perception import Percept, PersonView
from apprentice.sim.world import World

__all__ = ["SkillContext", "Skill", "make_skill", "KEEP_CLEAR"]

KEEP_CLEAR = 2.0  # m: stop rather than drive towards anyone closer than this (personal + margin)
_PATIENCE = 3.0  # s: how long the base waits for someone in its way before calling it blocked


@dataclass
class SkillContext:
    """What skills may use: the world, the plan's speed and a way to speak."""

    world: World
    speed: float
    messages: Mapping[int, str]
    say: Callable[[str | None, str], None]
    origin: str = ""
    followers: set[str] = field(default_factory=set)


class Skill:
    """Base class: a running action. Subclasses override ``start`` and ``tick``."""

    def __init__(self, action: Symbol, ctx: SkillContext) -> None:
        self.action, self.ctx = action, ctx
        self.started = ctx.world.time

    @property
    def elapsed(self) -> float:
        """Seconds since the skill started."""
        return self.ctx.world.time - self.started

    def start(self) -> None:
        """Set the controllers going."""

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        """Advance by looking at the latest percept."""
        raise NotImplementedError

    def stop(self) -> None:
        """Leave the body still (called when the skill ends, however it ends)."""
        self.ctx.world.body.base.stop()


def _person(action: Symbol) -> str:
    return action.arguments[0].string


def _someone_in_the_way(percept: Percept, heading: tuple[float, float],
                        ignore: set[str]) -> PersonView | None:
    """Return a person too close ahead of the base (moving on would close in on them)."""
    rx, ry, _ = percept.robot
    for view in percept.people.values():
        if view.name in ignore or view.distance > KEEP_CLEAR:
            continue
        if (view.x - rx) * heading[0] + (view.y - ry) * heading[1] > 0:
            return view
    return None


class _Drive(Skill):
    """Drive to a map location, stopping for people in the way (goto and guide)."""

    near_enough = 2.5  # m: stopped by people this close to the goal counts as arrived

    def __init__(self, action: Symbol, ctx: SkillContext, location: str) -> None:
        super().__init__(action, ctx)
        self.location = location
        self.target = ctx.world.mall.xy(location)
        self.waiting_since: float | None = None

    def start(self) -> None:
        body = self.ctx.world.body
        body.base.face(None)
        body.head.look_at(None)
        body.arm.point_at(None)
        body.base.go_to(*self.target, speed=self.ctx.speed, tolerance=0.4)

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        base = self.ctx.world.body.base
        if percept.crowded:
            return SkillStatus.FAILED, Failure("crowded")
        rx, ry, _ = percept.robot
        dist = math.hypot(self.target[0] - rx, self.target[1] - ry)
        if dist <= 0.4:  # judged here, not by base.reached(): a stopped base has no goal
            return SkillStatus.SUCCEEDED, None
        heading = ((self.target[0] - rx) / dist, (self.target[1] - ry) / dist)
        if _someone_in_the_way(percept, heading, self.ctx.followers) is None:
            self.waiting_since = None
            speed = min(self.ctx.speed, self.ctx.world.mall.speed["crowd"]) if percept.busy \
                else self.ctx.speed
            base.go_to(*self.target, speed=speed, tolerance=0.4)
        else:
            base.stop()
            if dist < self.near_enough:
                return SkillStatus.SUCCEEDED, None
            if self.waiting_since is None:
                self.waiting_since = self.ctx.world.time
            elif self.ctx.world.time - self.waiting_since > _PATIENCE:
                return SkillStatus.FAILED, Failure("blocked", (self.ctx.origin, self.location))
        if self.elapsed > 2 * dist / max(self.ctx.speed, 0.1) + 20:
            return SkillStatus.FAILED, Failure("timeout", (self.location,))
        return SkillStatus.RUNNING, None


class GoTo(_Drive):
    """goto(L)."""

    def __init__(self, action: Symbol, ctx: SkillContext) -> None:
        super().__init__(action, ctx, action.arguments[0].name)


class Guide(_Drive):
    """guide(P,L): drive one connection with P following, waiting for them if they lag."""

    def __init__(self, action: Symbol, ctx: SkillContext) -> None:
        super().__init__(action, ctx, action.arguments[1].name)
        self.person = _person(action)
        ctx.speed = min(ctx.speed, 0.8)
        self.lagging_since: float | None = None

    def start(self) -> None:
        self.ctx.followers.add(self.person)
        self.ctx.world.guide(self.person, True)
        super().start()

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        view = percept.people.get(self.person)
        if view is None:
            return SkillStatus.FAILED, Failure("lost", (self.person,))
        if view.distance > 4.0:
            self.ctx.world.body.base.stop()
            self.lagging_since = self.lagging_since or self.ctx.world.time
            if self.ctx.world.time - self.lagging_since > 8.0:
                return SkillStatus.FAILED, Failure("walked_away", (self.person,))
            return SkillStatus.RUNNING, None
        self.lagging_since = None
        return super().tick(percept)


class Approach(Skill):
    """approach(P): walk up to P and stop in their social zone, tracking them as they move."""

    stop_at = 2.0  # m: the middle of the social zone

    def start(self) -> None:
        self.person = _person(self.action)
        self.ctx.world.body.arm.point_at(None)
        self.closest = math.inf
        self.waiting_since: float | None = None

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        body = self.ctx.world.body
        view = percept.people.get(self.person)
        if view is None:
            return SkillStatus.FAILED, Failure("lost", (self.person,))
        if percept.crowded:
            return SkillStatus.FAILED, Failure("crowded")
        body.head.look_at((view.x, view.y))
        rx, ry, _ = percept.robot
        self.closest = min(self.closest, view.distance)
        if view.distance <= 2.6:
            return SkillStatus.SUCCEEDED, None
        if view.distance > self.closest + 3.0 or self.elapsed > 25.0:
            return SkillStatus.FAILED, Failure("walked_away", (self.person,))
        ux, uy = (rx - view.x) / view.distance, (ry - view.y) / view.distance
        if _someone_in_the_way(percept, (-ux, -uy), {self.person}) is not None:
            body.base.stop()
            self.waiting_since = self.waiting_since or self.ctx.world.time
            if self.ctx.world.time - self.waiting_since > _PATIENCE:
                if view.location != self.ctx.origin:
                    return SkillStatus.FAILED, Failure("blocked", (self.ctx.origin, view.location))
                return SkillStatus.FAILED, Failure("timeout", (self.person,))
            return SkillStatus.RUNNING, None
        self.waiting_since = None
        speed = self.ctx.world.mall.speed["crowd"] if percept.busy else self.ctx.speed
        body.base.face(None)
        body.base.go_to(view.x + ux * self.stop_at, view.y + uy * self.stop_at, speed, 0.3)
        return SkillStatus.RUNNING, None


class Face(Skill):
    """face(P): turn base and head towards P."""

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        view = percept.people.get(_person(self.action))
        if view is None:
            return SkillStatus.FAILED, Failure("lost", (_person(self.action),))
        body = self.ctx.world.body
        rx, ry, _ = percept.robot
        body.base.face(math.atan2(view.y - ry, view.x - rx))
        body.head.look_at((view.x, view.y))
        if body.head.error() < 0.1 and body.base.heading_error() < 0.35:
            return SkillStatus.SUCCEEDED, None
        if self.elapsed > 6.0:
            return SkillStatus.FAILED, Failure("timeout", (_person(self.action),))
        return SkillStatus.RUNNING, None


class Point(Skill):
    """point(P,S): raise the arm towards shop S, still looking at P.

    The base turns to halfway between P and the shop, so that both the head (on P) and the arm
    (on the shop) stay well inside their joint ranges even when the shop is behind the robot.
    """

    def start(self) -> None:
        self.shop = self.ctx.world.mall.xy(self.action.arguments[1].name)
        self.ctx.world.body.arm.point_at(self.shop)

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        view = percept.people.get(_person(self.action))
        if view is None:
            return SkillStatus.FAILED, Failure("lost", (_person(self.action),))
        body = self.ctx.world.body
        rx, ry, _ = percept.robot
        to_person = math.atan2(view.y - ry, view.x - rx)
        to_shop = math.atan2(self.shop[1] - ry, self.shop[0] - rx)
        body.base.face(to_person + wrap_angle(to_shop - to_person) / 2)
        body.head.look_at((view.x, view.y))
        if body.arm.error() < 0.1 and body.base.heading_error() < 0.1:
            return SkillStatus.SUCCEEDED, None
        if self.elapsed > 6.0:
            return SkillStatus.FAILED, Failure("timeout", (_person(self.action),))
        return SkillStatus.RUNNING, None

    def stop(self) -> None:
        """Keep pointing: the arm comes down when the next motion starts."""


class Say(Skill):
    """say(P,M): wait until P, in social range, faces the robot; then speak M."""

    def start(self) -> None:
        self.person = _person(self.action)
        msg = self.action.arguments[1]
        if msg.name == "where":
            shop = self.ctx.world.mall.label(msg.arguments[0].name)
            self.text = f"You can buy one at the {shop}."
        else:
            self.text = self.ctx.messages[msg.arguments[0].number]
        self.speaking_since: float | None = None

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        view = percept.people.get(self.person)
        if view is None:
            return SkillStatus.FAILED, Failure("lost", (self.person,))
        self.ctx.world.body.head.look_at((view.x, view.y))
        social = self.ctx.world.mall.distances["social"]
        if self.speaking_since is None:
            if view.distance < social and view.facing_robot:
                self.speaking_since = self.ctx.world.time
                self.ctx.say(self.person, self.text)
            elif self.elapsed > 4.0:
                reason = "walked_away" if view.distance >= social else "not_attending"
                return SkillStatus.FAILED, Failure(reason, (self.person,))
            return SkillStatus.RUNNING, None
        if view.distance > social + 1.0:
            return SkillStatus.FAILED, Failure("walked_away", (self.person,))
        if self.ctx.world.time - self.speaking_since >= 0.6 + 0.3 * len(self.text.split()):
            self.ctx.world.speak_to(self.person, self.text)
            return SkillStatus.SUCCEEDED, None
        return SkillStatus.RUNNING, None


class Wait(Skill):
    """wait: stand still until someone walking at the robot is in social range, facing it."""

    def tick(self, percept: Percept) -> tuple[SkillStatus, Failure | None]:
        social = self.ctx.world.mall.distances["social"]
        for view in percept.people.values():
            if view.distance < social and view.facing_robot:
                return SkillStatus.SUCCEEDED, None
        if self.elapsed > 15.0:
            return SkillStatus.FAILED, Failure("timeout", ())
        return SkillStatus.RUNNING, None


_SKILLS: dict[str, type[Skill]] = {
    "goto": GoTo, "guide": Guide, "approach": Approach, "face": Face, "point": Point,
    "say": Say, "wait": Wait,
}


def make_skill(action: Symbol, ctx: SkillContext) -> Skill:
    """Return the skill that carries out a planner action."""
    return _SKILLS[action.name](action, ctx)
