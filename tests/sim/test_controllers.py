"""Controllers drive real MuJoCo physics to targets within tolerance and speed limits."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from apprentice.rules.mall.mallmap import load_map
from apprentice.sim.controllers import BaseController, RobotBody
from apprentice.sim.scene import build_scene

# A tiny robot: base on planar joints with velocity actuators, nothing else.
BASE_ONLY = """
<mujoco>
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="implicitfast"><flag contact="disable"/></option>
  <worldbody>
    <body name="robot">
      <joint name="base_x" type="slide" axis="1 0 0" damping="2"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="2"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="2"/>
      <geom type="cylinder" size="0.3 0.2" mass="30"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="drive_x" joint="base_x" kv="400" ctrlrange="-1 1"/>
    <velocity name="drive_y" joint="base_y" kv="400" ctrlrange="-1 1"/>
    <velocity name="drive_yaw" joint="base_yaw" kv="150" ctrlrange="-1.5 1.5"/>
  </actuator>
</mujoco>
"""


def run(model: mujoco.MjModel, data: mujoco.MjData, update, seconds: float) -> list[float]:
    """Step the physics with the controller at 20 Hz; return the planar speed every step."""
    speeds = []
    for _ in range(round(seconds / 0.05)):
        update()
        for _ in range(5):
            mujoco.mj_step(model, data)
            speeds.append(float(np.hypot(data.qvel[0], data.qvel[1])))
    return speeds


@pytest.mark.parametrize("speed", [1.0, 0.4])
def test_base_reaches_target_within_tolerance_and_speed_limit(speed: float) -> None:
    model = mujoco.MjModel.from_xml_string(BASE_ONLY)
    data = mujoco.MjData(model)
    base = BaseController(model, data)
    base.go_to(3.0, -2.0, speed=speed, tolerance=0.1)
    speeds = run(model, data, base.update, seconds=math.hypot(3, 2) / speed + 4)
    x, y, yaw = base.pose()
    assert math.hypot(x - 3.0, y + 2.0) <= 0.1
    assert max(speeds) <= speed * 1.02
    assert max(speeds) >= speed * 0.9  # it really drove at the limit, not crawled
    assert abs(yaw - math.atan2(-2.0, 3.0)) < 0.1  # faced the direction of travel


def test_diagonal_speed_is_limited_as_a_vector_not_per_axis() -> None:
    model = mujoco.MjModel.from_xml_string(BASE_ONLY)
    data = mujoco.MjData(model)
    base = BaseController(model, data)
    base.go_to(10.0, 10.0, speed=1.0)
    assert max(run(model, data, base.update, seconds=3)) <= 1.02


def test_base_turns_to_a_heading_within_turn_speed() -> None:
    model = mujoco.MjModel.from_xml_string(BASE_ONLY)
    data = mujoco.MjData(model)
    base = BaseController(model, data)
    base.face(2.5)
    turn_rates = []
    for _ in range(80):
        base.update()
        mujoco.mj_step(model, data, nstep=5)
        turn_rates.append(abs(float(data.qvel[2])))
    assert base.heading_error() < 0.05
    assert max(turn_rates) <= 1.5 * 1.02


@pytest.fixture()
def mall_robot() -> tuple[mujoco.MjModel, mujoco.MjData, RobotBody]:
    model = mujoco.MjModel.from_xml_string(build_scene(load_map()))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, RobotBody(model, data)


def test_head_pans_to_face_a_point_behind_and_to_the_left(mall_robot) -> None:
    model, data, body = mall_robot
    body.head.look_at((-1.0, 2.0))
    run(model, data, body.update, seconds=3)
    assert abs(body.head.world_yaw() - math.atan2(2.0, -1.0)) < 0.05
    assert math.hypot(*body.base.pose()[:2]) < 1e-3  # only the head moved


def test_arm_points_at_a_location(mall_robot) -> None:
    model, data, body = mall_robot
    body.arm.point_at((0.0, 6.5))
    run(model, data, body.update, seconds=3)
    assert body.arm.error() < 0.05
    hand = data.site("hand").xpos
    shoulder = data.body("arm").xpos
    direction = hand - shoulder
    assert direction[2] > -0.05  # raised, not hanging
    assert abs(math.atan2(direction[1], direction[0]) - math.pi / 2) < 0.1
