"""The mall's semantic map, loaded and validated from ``data/mall.yaml``.

The same :class:`MallMap` feeds the ASP planner (as facts) and the MuJoCo scene (as geoms and
sites), so the two can never disagree about where a shop is.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from apprentice.knowledge.errors import SimError

__all__ = ["Location", "Shop", "MallMap", "load_map", "DEFAULT_MAP"]

DEFAULT_MAP = Path(str(resources.files("apprentice.data"))) / "mall.yaml"


@dataclass(frozen=True)
class Location:
    """A named place on the floor plan.

    Attributes:
        name: Identifier used in ASP (lower-case, e.g. ``corridor_a``).
        x: East coordinate in metres.
        y: North coordinate in metres.
        label: Words the robot says for it ("Rain Gear shop").
    """

    name: str
    x: float
    y: float
    label: str


@dataclass(frozen=True)
class Shop:
    """A location that sells items."""

    name: str
    sells: tuple[str, ...]
    rgba: tuple[float, float, float, float]


@dataclass(frozen=True)
class MallMap:
    """Everything the robot knows about the mall's layout and its social thresholds."""

    name: str
    locations: Mapping[str, Location]
    connections: tuple[tuple[str, str], ...]
    shops: Mapping[str, Shop]
    exit: str
    walls: tuple[tuple[float, float, float, float], ...]
    distances: Mapping[str, float]
    crowd: Mapping[str, float]
    speed: Mapping[str, float]
    perception: Mapping[str, float]

    def xy(self, location: str) -> tuple[float, float]:
        """Return the floor coordinates of a location."""
        loc = self.locations[location]
        return loc.x, loc.y

    def nearest(self, x: float, y: float) -> str:
        """Return the name of the location closest to a floor point."""
        return min(self.locations.values(), key=lambda lo: math.hypot(lo.x - x, lo.y - y)).name

    def shop_selling(self, item: str) -> str | None:
        """Return the first shop (in map order) that sells ``item``, or None."""
        for shop in self.shops.values():
            if item in shop.sells:
                return shop.name
        return None

    def label(self, location: str) -> str:
        """Return the spoken name of a location."""
        return self.locations[location].label

    def zone_of(self, distance: float) -> str:
        """Classify a distance by Hall's proxemic zones."""
        for zone in ("intimate", "personal", "social"):
            if distance < self.distances[zone]:
                return zone
        return "public"


def _require(raw: Mapping[str, Any], key: str, path: Path) -> Any:
    if key not in raw:
        raise SimError(f"{path}: missing key {key!r}")
    return raw[key]


def load_map(path: str | Path = DEFAULT_MAP) -> MallMap:
    """Load and validate a semantic map.

    Args:
        path: YAML file in the format of ``data/mall.yaml``.

    Returns:
        The validated map.

    Raises:
        SimError: If the file is missing a section or refers to an unknown location.
    """
    path = Path(path)
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    locations = {
        name: Location(name, float(v["x"]), float(v["y"]), str(v.get("label", name)))
        for name, v in _require(raw, "locations", path).items()
    }
    connections = tuple((str(a), str(b)) for a, b in _require(raw, "connections", path))
    shops = {
        name: Shop(name, tuple(v["sells"]), tuple(v.get("rgba", (0.6, 0.6, 0.6, 1))))
        for name, v in _require(raw, "shops", path).items()
    }
    exit_name = str(_require(raw, "exit", path))
    named = [n for pair in connections for n in pair] + list(shops) + [exit_name]
    unknown = sorted(set(named) - set(locations))
    if unknown:
        raise SimError(f"{path}: unknown locations {unknown}")
    return MallMap(
        name=str(raw.get("name", path.stem)),
        locations=locations,
        connections=connections,
        shops=shops,
        exit=exit_name,
        walls=tuple(tuple(float(c) for c in w) for w in raw.get("walls", ())),  # type: ignore[misc]
        distances={k: float(v) for k, v in _require(raw, "distances", path).items()},
        crowd={k: float(v) for k, v in _require(raw, "crowd", path).items()},
        speed={k: float(v) for k, v in _require(raw, "speed", path).items()},
        perception={k: float(v) for k, v in _require(raw, "perception", path).items()},
    )
