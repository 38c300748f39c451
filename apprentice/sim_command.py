"""``apprentice sim SCENARIO``: run a scenario headless, print its timeline, check it.

The arguments are in the command tree (:mod:`apprentice.cli`). The scenario's knowledge is
taught into the knowledge base given with ``--db`` or ``$APPRENTICE_DB`` (a temporary one
without either) and the mind runs on it.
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

    if args.viewer:
        return _view(args.scenario, args.db)
    # A scenario that cannot be loaded or run raises SimError: one line, exit 1.
    result = run_on_mind(args.scenario, db=args.db, robot=args.robot, realtime=args.realtime,
                         render_dir=args.render, video=args.video,
                         on_entry=lambda e: print(e, flush=True))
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
