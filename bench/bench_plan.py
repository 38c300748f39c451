"""Benchmark: planning time for plans of 3 to 10 steps, and its growth with the number of people.

Each instance is a percept-like set of fluents on the shipped map: the robot somewhere, the
target person somewhere else, N - 1 bystanders spread over the map (each with their own zone,
facing and walking fluents, as perception produces them). Prints the median over repeats.

    .venv/bin/python bench/bench_plan.py
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from clingo import Function, Number, Symbol  # noqa: E402

from apprentice.rules.mall import MallPlanner, Plan  # noqa: E402
from apprentice.rules.mall import schema as S  # noqa: E402
from apprentice.rules.mall.mallmap import load_map  # noqa: E402

REPEATS = 15
R = S.ROBOT
# (name, robot at, target at, extra facts, goals builder)
CASES = [
    ("guide 3 steps", "junction", "junction", True, lambda: [S.guide("Tina", "rain_gear_shop")]),
    ("suggest, near", "junction", "junction", False,
     lambda: [S.deliver("Tina", 1), S.tell_where("Tina", "rain_gear_shop")]),
    ("suggest, 2 corridors", "entrance_hall", "exit_hall", False,
     lambda: [S.deliver("Tina", 1), S.tell_where("Tina", "rain_gear_shop")]),
    ("suggest, far (9 steps)", "rain_gear_shop", "exit", False,
     lambda: [S.deliver("Tina", 1), S.tell_where("Tina", "rain_gear_shop")]),
    ("far, blocked (9 steps)", "rain_gear_shop", "exit", False,
     lambda: [S.deliver("Tina", 1), S.tell_where("Tina", "rain_gear_shop")]),
]


def instance(robot_at: str, target_at: str, near: bool, people: int, blocked: bool,
             locations: list[str]) -> list[Symbol]:
    """Fluents for one planning call with ``people`` people in view (Tina included)."""
    facts = [Function("at", [R, S.const(robot_at)]), Function("weather", [S.const("rain")]),
             Function("detectedPeople", [R, Number(1)])]
    if blocked:
        facts.append(S.blocked("corridor_a", "junction"))
    names = ["Tina"] + [f"P{i}" for i in range(1, people)]
    for i, name in enumerate(names):
        who = S.person(name)
        where = target_at if i == 0 else locations[i % len(locations)]
        facts.append(Function("personAt", [who, S.const(where)]))
        zone = "social" if (i == 0 and near) else "public"
        facts.append(Function("zone", [who, S.const(zone)]))
        if zone == "social":
            facts.append(Function("inSocialRange", [R, who]))
        if i % 2:
            facts.append(Function("going", [who, S.const("exit")]))
        else:
            facts.append(Function("standing", [who]))
    return facts


def main() -> None:
    """Print median planning times per case and people count."""
    mall = load_map()
    planner = MallPlanner(mall)
    locations = list(mall.locations)
    counts = (1, 5, 10, 20, 40)
    print(f"median planning time (ms) over {REPEATS} runs; columns: people in view")
    print(f"{'case':<24}{'steps':>6}" + "".join(f"{n:>8}" for n in counts))
    all_medians = []
    for label, robot_at, target_at, near, goals in CASES:
        row, steps = [], 0
        for n in counts:
            facts = instance(robot_at, target_at, near, n, "blocked" in label, locations)
            times = []
            for _ in range(REPEATS):
                started = time.perf_counter()
                result = planner.plan(facts, goals())
                times.append((time.perf_counter() - started) * 1000)
            assert isinstance(result, Plan), (label, n)
            steps = len(result.actions)
            row.append(statistics.median(times))
            if n <= 10:
                all_medians.extend(times)
        print(f"{label:<24}{steps:>6}" + "".join(f"{t:8.1f}" for t in row))
    print(f"median over all plans of 3-10 steps with up to 10 people: "
          f"{statistics.median(all_medians):.1f} ms (goal <= 50 ms); "
          f"worst {max(all_medians):.1f} ms")


if __name__ == "__main__":
    main()
