"""The mall's semantic map, loaded and validated from ``data/mall.yaml`` (schema: MapFile).

The same :class:`MallMap` feeds the ASP planner (as facts) and the MuJoCo scene (as geoms and
sites), so the two can never disagree about where a shop is.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated

from pydantic import AfterValidator, Field, model_validator

from apprentice.knowledge.documents import Invalid, Many, Schema, load
from apprentice.knowledge.errors import ScenarioFileError

__all__ = ["Location", "Shop", "MallMap", "MapFile", "MapName", "load_map", "DEFAULT_MAP"]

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


# --- the file (data/mall.yaml) -----------------------------------------------------------------

def _identifier(text: str) -> str:
    if not _IDENTIFIER.match(text):
        raise Invalid(f"{text!r} is not a map name: lower-case letters, digits and _, starting "
                      "with a letter (the planner uses it as an ASP constant)")
    return text


_IDENTIFIER = re.compile(r"^[a-z][a-z0-9_]{0,63}$")
MapName = Annotated[str, AfterValidator(_identifier)]
"""A name on the map (location, shop, item, weather): an ASP constant."""
Positive = Annotated[float, Field(gt=0)]
Share = Annotated[float, Field(ge=0, le=1)]


class _LocationFile(Schema):
    x: float
    y: float
    label: str | None = None


class _ShopFile(Schema):
    sells: Annotated[Many[MapName], Field(min_length=1)]
    rgba: Many[Share] = (0.6, 0.6, 0.6, 1.0)

    @model_validator(mode="after")
    def _four_channels(self) -> _ShopFile:
        if len(self.rgba) != 4:
            raise Invalid(f"expected 4 numbers (red, green, blue, alpha), got {len(self.rgba)}",
                          "rgba")
        return self


class _Distances(Schema):
    intimate: Positive
    personal: Positive
    social: Positive

    @model_validator(mode="after")
    def _growing(self) -> _Distances:
        if not self.intimate < self.personal < self.social:
            raise Invalid("the zones grow outwards: intimate < personal < social")
        return self


class _Crowd(Schema):
    near_radius: Positive
    busy_above: Annotated[int, Field(ge=0)]
    crowded_above: Annotated[int, Field(ge=0)]


class _Speed(Schema):
    normal: Positive
    crowd: Positive
    turn: Positive


class _Perception(Schema):
    range: Positive
    hearing: Positive
    facing_angle: Annotated[float, Field(gt=0, le=180)]
    walking_speed: Positive
    heading_speed: Positive


class MapFile(Schema):
    """The schema of a semantic map file (``data/mall.yaml``)."""

    name: str | None = None
    locations: Annotated[dict[MapName, _LocationFile], Field(min_length=1)]
    connections: Many[Annotated[Many[MapName], Field(min_length=2, max_length=2)]]
    shops: dict[MapName, _ShopFile]
    exit: MapName
    walls: Many[Annotated[Many[float], Field(min_length=4, max_length=4)]] = ()
    distances: _Distances
    crowd: _Crowd
    speed: _Speed
    perception: _Perception

    @model_validator(mode="after")
    def _known_places(self) -> MapFile:
        for i, pair in enumerate(self.connections):
            for j, name in enumerate(pair):
                self._known(name, "connections", i, j)
        for name in self.shops:
            self._known(name, "shops", name)
        self._known(self.exit, "exit")
        return self

    def _known(self, name: str, *at: str | int) -> None:
        if name not in self.locations:
            raise Invalid(f"unknown location {name!r} (locations: "
                          f"{', '.join(self.locations)})", *at)


def load_map(path: str | Path = DEFAULT_MAP) -> MallMap:
    """Load and validate a semantic map.

    Args:
        path: YAML file in the format of ``data/mall.yaml``.

    Returns:
        The validated map.

    Raises:
        ScenarioFileError: (a SimError) If the file cannot be read or is not a valid map: one
            line with the key path.
    """
    path = Path(path)
    raw = load(MapFile, path, error=ScenarioFileError)
    return MallMap(
        name=raw.name or path.stem,
        locations={name: Location(name, v.x, v.y, v.label or name)
                   for name, v in raw.locations.items()},
        connections=tuple((a, b) for a, b in raw.connections),
        shops={name: Shop(name, v.sells, (v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]))
               for name, v in raw.shops.items()},
        exit=raw.exit,
        walls=tuple((w[0], w[1], w[2], w[3]) for w in raw.walls),
        distances=raw.distances.model_dump(),
        crowd={k: float(v) for k, v in raw.crowd.model_dump().items()},
        speed=raw.speed.model_dump(),
        perception=raw.perception.model_dump(),
    )
