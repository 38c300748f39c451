"""The `apprentice chat` loop: read lines, hand them to the console actor, print the answers."""

from __future__ import annotations

import argparse
import sys
import uuid

from apprentice.actors.messages import Line, Output
from apprentice.actors.shell import ASK_TIMEOUT, request
from apprentice.actors.system import Mind
from apprentice.console import Console, ConsoleFrontend
from apprentice.knowledge.records import CONSOLE
from apprentice.lines import line_history, read_lines


def console_channel(robot: str | None) -> str:
    """The source this console session counts as (README "Safety and trust"): everyone who
    speaks at it, whatever name is typed with /user, is one source of support."""
    return f"{CONSOLE}{robot or 'robot'} {uuid.uuid4().hex[:8]}"


def run_chat(args: argparse.Namespace) -> int:
    """Run the console until /quit or end of input.

    Args:
        args: The ``chat`` arguments; ``args.db`` is the resolved knowledge base URL.

    Raises:
        KeyboardInterrupt: on Ctrl-C, after every actor stopped (the command exits 130).
    """
    from apprentice.recorder import Recorder
    from apprentice.settings import resolve_trust, shown_url

    interactive = sys.stdin.isatty()
    # Piped output is only the robot's lines; the banner goes to stderr there.
    info = sys.stdout if interactive else sys.stderr
    trust = resolve_trust(args.trust)
    with Mind(args.db, trace=args.trace, robot=args.robot, channel=console_channel(args.robot),
              trust=trust) as mind:
        triples = len(mind.known())
        print(f"Apprentice: knowledge base {shown_url(mind.kb_url)} ({triples} triple"
              f"{'' if triples == 1 else 's'}). Talking as {args.user}. /help lists commands.",
              file=info, flush=True)
        console = Console(mind, args.user, recorder=Recorder(mind.known()))
        frontend = ConsoleFrontend.start(console)
        if interactive:
            line_history()
        try:
            for text in read_lines(interactive, lambda: f"{console.person}> ", sys.stdin):
                out: Output = request(frontend, Line(text), ASK_TIMEOUT * 4)
                for line in out.lines:
                    print(line, flush=True)
                if out.done:
                    break
        except KeyboardInterrupt:
            if interactive:
                print(file=info)  # the shell's prompt starts on a line of its own
            raise
        finally:
            frontend.stop()
    return 0
