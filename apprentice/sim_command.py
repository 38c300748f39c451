"""``apprentice sim SCENARIO``: run a scenario headless, print its timeline, check it.

``register(subparsers)`` adds the ``sim`` subcommand to the command tree. The scenario's
knowledge is taught into the knowledge base given with ``--db`` (a temporary one without it)
and the mind runs on it.
"""

from __future__ import annotations

import argparse
import os
import sys

__all__ = ["register", "run_cli"]


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add the ``sim`` subcommand (its handler is ``run_cli``) to a CLI's subparsers."""
    parser = subparsers.add_parser("sim", help="run a mall scenario in the MuJoCo simulation")
    _arguments(parser)
    parser.set_defaults(run=run_cli)


def _arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scenario", help="scenario YAML file, e.g. data/scenarios/rainy_exit.yaml")
    parser.add_argument("--db", metavar="PATH_OR_URL",
                        help="knowledge base to teach the scenario's knowledge into and run the "
                        "mind on (default: a temporary SQLite file)")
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
    from apprentice.actors.body_link import run_on_mind
    from apprentice.knowledge.errors import SimError

    if args.viewer:
        return _view(args.scenario, args.db)
    try:
        result = run_on_mind(args.scenario, db=args.db, realtime=args.realtime,
                              render_dir=args.render, video=args.video,
                              on_entry=lambda e: print(e, flush=True))
    except SimError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(result.summary())
    return 0 if result.passed else 1


def _view(path: str, db: str | None) -> int:
    """Run the scenario in real time inside MuJoCo's passive viewer."""
    if not os.environ.get("DISPLAY") and sys.platform.startswith("linux"):
        print("error: --viewer needs a display (DISPLAY is not set)", file=sys.stderr)
        return 2
    import time

    import mujoco.viewer

    from apprentice.actors.body_link import scenario_mind
    from apprentice.sim.scenario import TICK, ScenarioSession, load_scenario

    scenario = load_scenario(path)
    with scenario_mind(scenario, db) as link:
        session = ScenarioSession(scenario, link.source, link.conversation, link)
        session.executive.listeners.append(lambda e: print(e, flush=True))
        world = session.world
        with mujoco.viewer.launch_passive(world.model, world.data) as viewer:
            while viewer.is_running() and not session.finished:
                session.advance(TICK)
                viewer.sync()
                time.sleep(TICK)
    return 0
