"""Controllers for the robot's body: plain classes that read MjData and write actuator ctrl.

They never write ``qpos``: every motion is the physics answering the actuators. Parts are found
by name (``drive_x``, ``base_yaw``, ``head_pan``...) so a tiny test model with only those parts
works as well as the full mall.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["BaseController", "HeadController", "ArmController", "RobotBody", "wrap_angle"]


def wrap_angle(angle: float) -> float:
    """Wrap an angle to [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


@dataclass
class _Goal:
    x: float
    y: float
    speed: float
    tolerance: float


class BaseController:
    """Drives the mobile base to floor points within a speed limit.

    Args:
        model: The compiled model; must have joints ``base_x``, ``base_y``, ``base_yaw`` and
            velocity actuators ``drive_x``, ``drive_y``, ``drive_yaw``.
        data: The simulation state the controller reads and writes.
        gain: Proportional gain (1/s) from position error to commanded speed, so the base
            slows down smoothly over the last metre instead of overshooting.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, gain: float = 1.5) -> None:
        self.model, self.data, self.gain = model, data, gain
        self._qx = model.joint("base_x").qposadr[0]
        self._qy = model.joint("base_y").qposadr[0]
        self._qyaw = model.joint("base_yaw").qposadr[0]
        self._vx = model.joint("base_x").dofadr[0]
        self._vy = model.joint("base_y").dofadr[0]
        self._ax, self._ay = model.actuator("drive_x").id, model.actuator("drive_y").id
        self._ayaw = model.actuator("drive_yaw").id
        self.turn_speed = float(model.actuator_ctrlrange[self._ayaw][1])
        self._goal: _Goal | None = None
        self._heading: float | None = None

    def pose(self) -> tuple[float, float, float]:
        """Return (x, y, yaw) of the base in the world."""
        q = self.data.qpos
        return float(q[self._qx]), float(q[self._qy]), float(q[self._qyaw])

    def velocity(self) -> tuple[float, float]:
        """Return the base's planar velocity (m/s)."""
        v = self.data.qvel
        return float(v[self._vx]), float(v[self._vy])

    def go_to(self, x: float, y: float, speed: float, tolerance: float = 0.25) -> None:
        """Start driving to (x, y), never faster than ``speed`` m/s."""
        self._goal = _Goal(x, y, speed, tolerance)

    def face(self, yaw: float | None) -> None:
        """Turn the base to a world heading (None: face the direction of travel)."""
        self._heading = yaw

    def stop(self) -> None:
        """Stop translating (the heading keeps being held)."""
        self._goal = None

    def distance_to_goal(self) -> float:
        """Return the distance to the current goal (0 without one)."""
        if self._goal is None:
            return 0.0
        x, y, _ = self.pose()
        return math.hypot(self._goal.x - x, self._goal.y - y)

    def reached(self) -> bool:
        """True when there is no goal or the base is within its tolerance."""
        return self._goal is None or self.distance_to_goal() <= self._goal.tolerance

    def heading_error(self) -> float:
        """Return how far (rad) the base is from the heading it was told to face."""
        if self._heading is None:
            return 0.0
        return abs(wrap_angle(self._heading - self.pose()[2]))

    def update(self) -> None:
        """Write the actuator commands for this control period."""
        x, y, yaw = self.pose()
        vx = vy = 0.0
        heading = self._heading
        if self._goal is not None and not self.reached():
            dx, dy = self._goal.x - x, self._goal.y - y
            dist = math.hypot(dx, dy)
            speed = min(self._goal.speed, self.gain * dist)
            vx, vy = dx / dist * speed, dy / dist * speed
            if heading is None:
                heading = math.atan2(dy, dx)
        ctrl = self.data.ctrl
        ctrl[self._ax], ctrl[self._ay] = vx, vy
        turn = 0.0 if heading is None else 3.0 * wrap_angle(heading - yaw)
        ctrl[self._ayaw] = float(np.clip(turn, -self.turn_speed, self.turn_speed))


class HeadController:
    """Pans the head (position servo ``head_pan``) to look at a floor point."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, base: BaseController) -> None:
        self.data, self.base = data, base
        self._act = model.actuator("head_pan").id
        self._q = model.joint("head_pan").qposadr[0]
        self._low, self._high = model.actuator_ctrlrange[self._act]
        self.target: tuple[float, float] | None = None

    def look_at(self, target: tuple[float, float] | None) -> None:
        """Keep looking at a floor point (None: look straight ahead)."""
        self.target = target

    def desired_pan(self) -> float:
        """Return the pan angle that would look at the target, within the joint's range."""
        if self.target is None:
            return 0.0
        x, y, yaw = self.base.pose()
        bearing = math.atan2(self.target[1] - y, self.target[0] - x)
        return float(np.clip(wrap_angle(bearing - yaw), self._low, self._high))

    def world_yaw(self) -> float:
        """Return where the head looks, as a world heading."""
        return wrap_angle(self.base.pose()[2] + float(self.data.qpos[self._q]))

    def error(self) -> float:
        """Return how far (rad) the head still is from looking at the target."""
        return abs(wrap_angle(self.desired_pan() - float(self.data.qpos[self._q])))

    def update(self) -> None:
        """Write the pan command."""
        self.data.ctrl[self._act] = self.desired_pan()


class ArmController:
    """Swings (``arm_yaw``) and lifts (``arm_lift``) the arm to point at a floor point."""

    RAISED = math.pi / 2

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, base: BaseController) -> None:
        self.data, self.base = data, base
        self._yaw_act, self._lift_act = model.actuator("arm_yaw").id, model.actuator("arm_lift").id
        self._yaw_q = model.joint("arm_yaw").qposadr[0]
        self._lift_q = model.joint("arm_lift").qposadr[0]
        self._low, self._high = model.actuator_ctrlrange[self._yaw_act]
        self.target: tuple[float, float] | None = None

    def point_at(self, target: tuple[float, float] | None) -> None:
        """Point at a floor point (None: let the arm hang at rest)."""
        self.target = target

    def desired(self) -> tuple[float, float]:
        """Return the (yaw, lift) joint angles for the current target."""
        if self.target is None:
            return 0.0, 0.0
        x, y, yaw = self.base.pose()
        bearing = math.atan2(self.target[1] - y, self.target[0] - x)
        return float(np.clip(wrap_angle(bearing - yaw), self._low, self._high)), self.RAISED

    def pointing_yaw(self) -> float:
        """Return the world heading the (raised) arm points along."""
        return wrap_angle(self.base.pose()[2] + float(self.data.qpos[self._yaw_q]))

    def error(self) -> float:
        """Return the largest joint error (rad) from the pointing pose."""
        yaw, lift = self.desired()
        q = self.data.qpos
        return max(abs(wrap_angle(yaw - float(q[self._yaw_q]))), abs(lift - float(q[self._lift_q])))

    def update(self) -> None:
        """Write the arm commands."""
        yaw, lift = self.desired()
        self.data.ctrl[self._yaw_act], self.data.ctrl[self._lift_act] = yaw, lift


class RobotBody:
    """The robot's three controllers, updated together once per control period."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.base = BaseController(model, data)
        self.head = HeadController(model, data, self.base)
        self.arm = ArmController(model, data, self.base)

    def update(self) -> None:
        """Write every actuator command."""
        self.base.update()
        self.head.update()
        self.arm.update()
