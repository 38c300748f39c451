"""``apprentice sim SCENARIO``: run a scenario headless, print its timeline, check it.

The arguments are in the command tree (:mod:`apprentice.cli`). The scenario's knowledge is
taught into the knowledge base given with ``--db`` or ``$APPRENTICE_DB`` (a temporary one
without either) and the mind runs on it. A fleet scenario (``robots:``) runs one mind per
robot, each named as its robot, all on that one knowledge base.
"""

from __future__ import annotations

import argparse
import os
import sys

from apprentice.cli import UsageError

__all__ = ["run_cli"]


def run_cli(args: argparse.Namespace) -> int:
    """Run the scenario named in ``args``; return 0 when every check passed, else 1."""
    if args.render or args.video:
        # Offscreen rendering without a GPU: Mesa's EGL software renderer.
        os.environ.setdefault("MUJOCO_GL", "egl")
    from apprentice.actors.body_link import run_on_mind
    from apprentice.sim.scenario import load_fleet

    fleet = load_fleet(args.scenario)  # a file that cannot be loaded: SimError, one line
    if len(fleet) > 1:
        return _run_fleet(args, [s.robot_name or "" for s in fleet])
    if args.viewer:
        return _view(args.scenario, args.db)
    # A scenario that cannot be loaded or run raises SimError: one line, exit 1.
    result = run_on_mind(args.scenario, db=args.db, robot=args.robot, realtime=args.realtime,
                         render_dir=args.render, video=args.video,
                         on_entry=lambda e: print(e, flush=True))
    print(result.summary())
    return 0 if result.passed else 1


def _run_fleet(args: argparse.Namespace, robots: list[str]) -> int:
    """Run a fleet scenario: every robot's timeline, labelled with its name, then the checks."""
    for option in ("render", "video", "viewer"):  # --robot: the file names its robots
        if getattr(args, option):
            raise UsageError(f"--{option} is for a scenario of one robot; this one is a fleet "
                             f"({', '.join(robots)})")
    from apprentice.actors.body_link import run_fleet_on_mind

    width = max(len(name) for name in robots)
    result = run_fleet_on_mind(args.scenario, db=args.db, realtime=args.realtime,
                               on_entry=lambda robot, e: print(f"{robot:<{width}} {e}",
                                                               flush=True))
    print(result.summary())
    return 0 if result.passed else 1


def _view(path: str, db: str | None) -> int:
    """Run the scenario in real time inside MuJoCo's passive viewer."""
    if not os.environ.get("DISPLAY") and sys.platform.startswith("linux"):
        raise UsageError("--viewer needs a display (DISPLAY is not set)")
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
