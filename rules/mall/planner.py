"""Shortest plans for the mall robot, found by growing the horizon with multi-shot clingo.

The encoding lives in ``domain.lp``, ``map.lp`` and ``social.lp`` next to this module; Python only
loads it, adds the instance facts as symbols through the backend, grounds ``base`` once and then
``step(t)``/``check(t)`` for t = 1, 2, ... until the goal is reachable (clingo's incmode loop).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo
from clingo import Function, Number, Symbol

from apprentice.rules.mall.mallmap import MallMap
from apprentice.rules.mall.schema import goal_facts, map_facts

__all__ = ["Plan", "MallPlanner", "ENCODING", "NoPlan"]

log = logging.getLogger(__name__)

_HERE = Path(__file__).resolve().parent
ENCODING = (_HERE / "domain.lp", _HERE / "map.lp", _HERE / "social.lp")


@dataclass(frozen=True)
class Plan:
    """A plan found by the solver.

    Attributes:
        actions: Action terms in execution order (``goto(corridor_a)``, ``say("Tina",m(1))``).
        speed: ``normal`` or ``crowd``: how fast the executive may drive this plan.
        seconds: Wall-clock time the search took.
    """

    actions: tuple[Symbol, ...]
    speed: str = "normal"
    seconds: float = 0.0

    def dump(self) -> list[str]:
        """Return ``occurs(A,t)`` lines, sorted: the form golden tests compare."""
        return sorted(f"occurs({a},{t})" for t, a in enumerate(self.actions, start=1))


@dataclass(frozen=True)
class NoPlan:
    """The goals are unreachable within the horizon (e.g. both corridors are blocked)."""

    horizon: int
    seconds: float = 0.0


def _clingo_logger(code: clingo.MessageCode, message: str) -> None:
    """Route clingo's messages into our logging instead of stderr.

    "Atom undefined" notes are expected in multi-shot solving (``occurs/2`` only appears once
    ``step(1)`` is grounded), so they go to debug; anything else is a real warning.
    """
    level = logging.DEBUG if code == clingo.MessageCode.AtomUndefined else logging.WARNING
    log.log(level, "clingo %s: %s", code.name, message.strip())


class MallPlanner:
    """Plans on the mall map; one instance serves many planning calls.

    Args:
        mall: The semantic map; its facts are built once here.
        max_horizon: Longest plan searched for before giving up.
    """

    def __init__(self, mall: MallMap, max_horizon: int = 16) -> None:
        self.mall = mall
        self.max_horizon = max_horizon
        self._map_facts = map_facts(mall)

    def plan(self, fluents: Iterable[Symbol], goals: Sequence[Symbol]) -> Plan | NoPlan:
        """Find the shortest plan that achieves all goals from the sensed state.

        Args:
            fluents: Sensor and monitoring facts (``at(r,junction)``, ``blocked(a,b)``...).
            goals: Goal terms such as ``deliver("Tina",m(1))``.

        Returns:
            The shortest plan (ties broken by walking distance), or ``NoPlan``.
        """
        started = time.perf_counter()
        ctl = clingo.Control(["--opt-mode=opt"], logger=_clingo_logger, message_limit=20)
        for path in ENCODING:
            ctl.load(str(path))
        with ctl.backend() as backend:
            for sym in [*self._map_facts, *fluents, *goal_facts(goals)]:
                backend.add_rule([backend.add_atom(sym)])
        ctl.ground([("base", [])])
        for horizon in range(self.max_horizon + 1):
            parts = [("check", [Number(horizon)])]
            if horizon > 0:
                parts.append(("step", [Number(horizon)]))
                ctl.release_external(Function("query", [Number(horizon - 1)]))
            ctl.ground(parts)
            ctl.assign_external(Function("query", [Number(horizon)]), True)
            found: list[Symbol] = []

            def on_model(model: clingo.Model, found: list[Symbol] = found) -> None:
                # A Model is only valid inside this callback: copy the symbols out.
                found[:] = model.symbols(shown=True)

            result = ctl.solve(on_model=on_model)
            if result.satisfiable:
                return self._to_plan(found, time.perf_counter() - started)
        return NoPlan(self.max_horizon, time.perf_counter() - started)

    @staticmethod
    def _to_plan(symbols: Sequence[Symbol], seconds: float) -> Plan:
        steps = sorted(
            (s.arguments[1].number, s.arguments[0]) for s in symbols if s.name == "occurs"
        )
        speeds = [s.arguments[0].name for s in symbols if s.name == "speed"]
        return Plan(tuple(a for _, a in steps), speeds[0] if speeds else "normal", seconds)
