"""Builds the MuJoCo scene (MJCF) from the semantic map: floor, walls, shops, exit, people.

The robot itself is ``sim/assets/robot.xml``; this module adds the mall around it, one mocap
body per person, one site per map location (so the scene and the planner share coordinates)
and an orthographic top-down camera over the whole floor.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from apprentice.rules.mall.mallmap import MallMap

__all__ = ["PersonBody", "ROBOT_XML", "build_scene", "person_body_name", "TOP_CAMERA"]

ROBOT_XML = Path(__file__).resolve().parent / "assets" / "robot.xml"
TOP_CAMERA = "top"
_PALETTE = (
    (0.85, 0.2, 0.25, 1), (0.55, 0.3, 0.75, 1), (0.95, 0.65, 0.1, 1), (0.15, 0.6, 0.55, 1),
    (0.4, 0.4, 0.4, 1), (0.7, 0.5, 0.3, 1), (0.2, 0.3, 0.6, 1), (0.9, 0.4, 0.6, 1),
)


@dataclass(frozen=True)
class PersonBody:
    """Where a person's body starts."""

    name: str
    x: float
    y: float
    yaw: float = 0.0


def person_body_name(name: str) -> str:
    """Return the MJCF body name of a person."""
    return f"person_{name}"


def _fmt(*values: float) -> str:
    return " ".join(f"{v:.4g}" for v in values)


def _add(parent: ET.Element, tag: str, **attrs: str) -> ET.Element:
    return ET.SubElement(parent, tag, {k.rstrip("_"): v for k, v in attrs.items()})


def _bounds(mall: MallMap) -> tuple[float, float, float, float]:
    xs = [w[i] for w in mall.walls for i in (0, 2)] + [lo.x for lo in mall.locations.values()]
    ys = [w[i] for w in mall.walls for i in (1, 3)] + [lo.y for lo in mall.locations.values()]
    return min(xs), min(ys), max(xs), max(ys)


def _add_mall(world: ET.Element, mall: MallMap) -> None:
    x0, y0, x1, y1 = _bounds(mall)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    _add(world, "light", name="sun", pos=_fmt(cx, cy, 30), dir="0 0 -1", directional="true",
         castshadow="false", diffuse="0.45 0.45 0.45")
    _add(world, "geom", name="floor", type="plane", pos=_fmt(cx, cy, 0), material="matte",
         size=_fmt((x1 - x0) / 2 + 1, (y1 - y0) / 2 + 1, 0.1), rgba="0.72 0.7 0.66 1")
    for i, (ax, ay, bx, by) in enumerate(mall.walls):
        length = math.hypot(bx - ax, by - ay)
        _add(world, "geom", name=f"wall_{i}", type="box",
             pos=_fmt((ax + bx) / 2, (ay + by) / 2, 0.6),
             size=_fmt(length / 2, 0.08, 0.6), euler=_fmt(0, 0, math.atan2(by - ay, bx - ax)),
             rgba="0.45 0.45 0.5 1")
    for shop in mall.shops.values():
        sx, sy = mall.xy(shop.name)
        _add(world, "geom", name=f"shop_{shop.name}", type="box", pos=_fmt(sx, sy, 0.01),
             size="1.6 1.3 0.01", rgba=_fmt(*shop.rgba))
        _add(world, "geom", name=f"counter_{shop.name}", type="box", pos=_fmt(sx, sy + 1.1, 0.45),
             size="1.2 0.2 0.45", rgba=_fmt(*(0.7 * c for c in shop.rgba[:3]), 1))
    ex, ey = mall.xy(mall.exit)
    _add(world, "geom", name="exit_mat", type="box", pos=_fmt(ex, ey, 0.01), size="1.0 1.8 0.01",
         rgba="0.1 0.75 0.2 1")
    for loc in mall.locations.values():
        _add(world, "site", name=f"loc_{loc.name}", pos=_fmt(loc.x, loc.y, 0.02), size="0.15",
             rgba="0.2 0.2 0.2 0.35")
    # Orthographic: fovy is the visible height in metres, so pixels map linearly to the floor.
    extent = max(y1 - y0, (x1 - x0) / 1.6) + 1.5
    _add(world, "camera", name=TOP_CAMERA, pos=_fmt(cx, cy, 40), projection="orthographic",
         fovy=_fmt(extent))


def _add_person(world: ET.Element, person: PersonBody, index: int) -> None:
    rgba = _fmt(*_PALETTE[index % len(_PALETTE)])
    body = _add(world, "body", name=person_body_name(person.name), mocap="true",
                pos=_fmt(person.x, person.y, 0), euler=_fmt(0, 0, person.yaw))
    _add(body, "geom", name=f"{person.name}_legs", type="capsule", size="0.16 0.4",
         pos="0 0 0.55", rgba=rgba)
    _add(body, "geom", name=f"{person.name}_torso", type="capsule", size="0.22 0.25",
         pos="0 0 1.2", rgba=rgba)
    _add(body, "geom", name=f"{person.name}_head", type="sphere", size="0.13", pos="0 0 1.68",
         rgba="0.95 0.8 0.65 1")
    # The nose shows which way the person faces (their body's +x).
    _add(body, "geom", name=f"{person.name}_nose", type="box", size="0.1 0.05 0.04",
         pos="0.16 0 1.68", rgba="0.2 0.1 0.05 1")


def build_scene(mall: MallMap, people: Sequence[PersonBody] = ()) -> str:
    """Return the MJCF text of the mall with the robot and the given people in it.

    Args:
        mall: The semantic map.
        people: People to add as mocap bodies, at their starting places.
    """
    root = ET.parse(ROBOT_XML).getroot()
    root.set("model", "apprentice_mall")
    world = root.find("worldbody")
    assert world is not None, "robot.xml has no worldbody"
    _add_mall(world, mall)
    for index, person in enumerate(people):
        _add_person(world, person, index)
    return ET.tostring(root, encoding="unicode")
