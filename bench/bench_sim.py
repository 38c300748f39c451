"""Benchmark: physics with the planner in the loop, the mall with ten people (goal: >= 50x).

Runs data/scenarios/bench/ten_people.yaml headless a few times against the real mind (its rain
knowledge taught into a temporary knowledge base; suggestions asked of the mind's planner actor)
and prints the real-time factor (simulated seconds per wall-clock second) and how the wall time
splits between physics, perception + executive (which includes every planning call and every
question to the mind), planning alone, and reasoning over the learned knowledge alone.

    .venv/bin/python bench/bench_sim.py
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from apprentice.actors.body_link import scenario_mind  # noqa: E402
from apprentice.sim.scenario import TICK, ScenarioSession, load_scenario  # noqa: E402

SCENARIO = Path(__file__).resolve().parent.parent / "data/scenarios/bench/ten_people.yaml"


def run_once() -> tuple[float, float, float, float, int, float, int]:
    """Run the scenario once; return (sim s, physics s, decisions s, planning s, plans,
    reasoning s, reasonings)."""
    scenario = load_scenario(SCENARIO)
    with scenario_mind(scenario) as link:
        session = ScenarioSession(scenario, link.source, link.conversation, link)
        planner = session.executive.planner
        planning = [0.0, 0]
        reasoning = [0.0, 0]
        plan, reason = planner.plan, link.source.reason

        def timed_plan(*args, **kwargs):  # type: ignore[no-untyped-def]
            started = time.perf_counter()
            try:
                return plan(*args, **kwargs)
            finally:
                planning[0] += time.perf_counter() - started
                planning[1] += 1

        def timed_reason(*args, **kwargs):  # type: ignore[no-untyped-def]
            started = time.perf_counter()
            try:
                return reason(*args, **kwargs)
            finally:
                reasoning[0] += time.perf_counter() - started
                reasoning[1] += 1

        planner.plan = timed_plan  # type: ignore[method-assign]
        link.source.reason = timed_reason
        physics = decisions = 0.0
        world = session.world
        while not session.finished:
            t0 = time.perf_counter()
            world.step(TICK)
            t1 = time.perf_counter()
            session.executive.tick(world.perceive())
            t2 = time.perf_counter()
            physics += t1 - t0
            decisions += t2 - t1
    return (world.time, physics, decisions, planning[0], int(planning[1]), reasoning[0],
            int(reasoning[1]))


def main() -> None:
    """Print the real-time factor over three runs."""
    factors = []
    for i in range(3):
        sim_s, physics, decisions, planning, plans, reasoning, asked = run_once()
        wall = physics + decisions
        factors.append(sim_s / wall)
        print(f"run {i + 1}: {sim_s:.0f} s simulated in {wall:.2f} s wall = {sim_s / wall:.0f}x "
              f"real time (physics+people {physics:.2f} s, perception+executive {decisions:.2f} s"
              f" of which planning {planning:.2f} s in {plans} calls, asking the mind's "
              f"planner {reasoning:.3f} s in {asked} calls)")
    print(f"median real-time factor, 10 people, planner and mind in the loop: "
          f"{statistics.median(factors):.0f}x (goal >= 50x)")


if __name__ == "__main__":
    main()
