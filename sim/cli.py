"""``apprentice sim SCENARIO``: run a scenario headless, print its timeline, check it.

``register(subparsers)`` adds the ``sim`` subcommand to the main CLI; until that is wired in,
run ``python -m sim.cli SCENARIO``.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

__all__ = ["register", "run_cli", "main"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``sim`` subcommand (its handler is ``run_cli``) to a CLI's subparsers."""
    parser = subparsers.add_parser("sim", help="run a mall scenario in the MuJoCo simulation")
    _arguments(parser)
    parser.set_defaults(func=run_cli)


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scenario", help="scenario YAML file, e.g. data/scenarios/rainy_exit.yaml")
    parser.add_argument("--db", help="knowledge database (not used until the knowledge "
                        "reasoner is wired in; the scenario's pre-taught knowledge is used)")
    parser.add_argument("--render", metavar="DIR", help="save PNG frames at key moments here")
    parser.add_argument("--video", metavar="FILE", help="save a .gif (or .mp4) of the run")
    parser.add_argument("--realtime", action="store_true", help="run at wall-clock speed")
    parser.add_argument("--viewer", action="store_true",
                        help="open MuJoCo's interactive viewer (needs a display)")


def run_cli(args: argparse.Namespace) -> int:
    """Run the scenario named in ``args``; return 0 when every check passed, else 1."""
    if args.render or args.video:
        # Offscreen rendering without a GPU: Mesa's EGL software renderer.
        os.environ.setdefault("MUJOCO_GL", "egl")
    from sim.errors import SimError
    from sim.scenario import run_scenario

    if args.db:
        print(f"note: --db {args.db} is not used yet; using the scenario's pre-taught knowledge")
    if args.viewer:
        return _view(args.scenario)
    try:
        result = run_scenario(args.scenario, realtime=args.realtime, render_dir=args.render,
                              video=args.video, on_entry=lambda e: print(e, flush=True))
    except SimError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(result.summary())
    return 0 if result.passed else 1


def _view(path: str) -> int:
    """Run the scenario in real time inside MuJoCo's passive viewer."""
    if not os.environ.get("DISPLAY") and sys.platform.startswith("linux"):
        print("error: --viewer needs a display (DISPLAY is not set)", file=sys.stderr)
        return 2
    import time

    import mujoco.viewer

    from rules.mall import MallPlanner
    from sim.executive import Executive
    from sim.goals import GoalChooser
    from sim.scenario import TICK, load_scenario
    from sim.suggestions import ScenarioKnowledge
    from sim.world import World

    scenario = load_scenario(path)
    world = World(scenario.mall, scenario.people, scenario.robot, scenario.weather).setup()
    knowledge = ScenarioKnowledge(scenario.knowledge)
    executive = Executive(world, MallPlanner(scenario.mall),
                          GoalChooser(scenario.mall, knowledge, knowledge, scenario.day))
    executive.listeners.append(lambda e: print(e, flush=True))
    with mujoco.viewer.launch_passive(world.model, world.data) as viewer:
        while viewer.is_running() and world.time < scenario.duration:
            world.step(TICK)
            executive.tick(world.perceive())
            viewer.sync()
            time.sleep(TICK)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point: ``python -m sim.cli SCENARIO [options]``."""
    parser = argparse.ArgumentParser(prog="apprentice sim", description=__doc__)
    _arguments(parser)
    return run_cli(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
