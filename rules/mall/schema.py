"""The Python <-> ASP contract for the mall planner: builders for every symbol we pass in.

All values reach clingo as ``clingo.Symbol`` objects built here. Person names are strings
(``String("Tina")``), so whatever a scenario or a visitor calls themselves cannot change the
program; map names are constants checked to be plain identifiers.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable

from clingo import Function, Number, String, Symbol

from apprentice.rules.mall.mallmap import MallMap

__all__ = [
    "ROBOT",
    "const",
    "person",
    "map_facts",
    "deliver",
    "tell_where",
    "guide",
    "blocked",
    "message",
]

ROBOT = Function("r")
_IDENT = re.compile(r"^[a-z][a-z0-9_]*$")


def const(name: str) -> Symbol:
    """Return the constant for a map name (location, shop, item, zone, weather).

    Raises:
        ValueError: If ``name`` is not a lower-case identifier; map data must be.
    """
    if not _IDENT.match(name):
        raise ValueError(f"not an ASP identifier: {name!r}")
    return Function(name)


def person(name: str) -> Symbol:
    """Return the symbol for a person: always a string, never parsed."""
    return String(name)


def message(key: int) -> Symbol:
    """Return the term for message number ``key`` (its words stay in Python)."""
    return Function("m", [Number(key)])


def deliver(name: str, key: int) -> Symbol:
    """Goal: say message ``key`` to the person."""
    return Function("deliver", [person(name), message(key)])


def tell_where(name: str, shop: str) -> Symbol:
    """Goal: point at the shop and tell the person they can buy it there."""
    return Function("tell_where", [person(name), const(shop)])


def guide(name: str, location: str) -> Symbol:
    """Goal: walk the person to a location."""
    return Function("guide", [person(name), const(location)])


def blocked(a: str, b: str) -> Symbol:
    """Instance fact: the connection between two locations is blocked."""
    return Function("blocked", [const(a), const(b)])


def map_facts(mall: MallMap) -> list[Symbol]:
    """Return the map as facts: locations, connections, distances, shops, thresholds."""
    facts: list[Symbol] = [Function("location", [const(n)]) for n in mall.locations]
    for a, b in mall.connections:
        (ax, ay), (bx, by) = mall.xy(a), mall.xy(b)
        decimetres = round(math.hypot(bx - ax, by - ay) * 10)
        facts.append(Function("conn", [const(a), const(b)]))
        facts.append(Function("dist", [const(a), const(b), Number(decimetres)]))
    for shop in mall.shops.values():
        facts.append(Function("shop", [const(shop.name)]))
        facts.extend(Function("sells", [const(shop.name), const(i)]) for i in shop.sells)
    facts.append(Function("exit", [const(mall.exit)]))
    for kind in ("busy", "crowded"):
        threshold = int(mall.crowd[f"{kind}_above"])
        facts.append(Function("threshold", [Function(kind), Number(threshold)]))
    return facts


def goal_facts(goals: Iterable[Symbol]) -> list[Symbol]:
    """Wrap goal terms as ``goal(G)`` facts."""
    return [Function("goal", [g]) for g in goals]
