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

APOLOGY = "apologize"  # the act of the replies to a failure (data/dialogue.yaml)


def console_channel(robot: str | None) -> str:
    """The source this console session counts as (README "Safety and trust"): everyone who
    speaks at it, whatever name is typed with /user, is one source of support."""
    return f"{CONSOLE}{robot or 'robot'} {uuid.uuid4().hex[:8]}"


def run_chat(args: argparse.Namespace) -> int:
    """Run the console until /quit or end of input; 1 if the robot had to apologise for a
    failure (a read-only or full knowledge base ...), else 0.

    Args:
        args: The ``chat`` arguments; ``args.db`` is the resolved knowledge base URL.

    Raises:
        KeyboardInterrupt: on Ctrl-C, after every actor stopped (the command exits 130).
    """
    from apprentice.kb_command import prune_at_start
    from apprentice.recorder import Recorder, known_now
    from apprentice.settings import resolve_trust, shown_url

    prune_at_start(args.db, args.log_retention)  # what is older than the retention goes

    interactive = sys.stdin.isatty()
    # Piped output is only the robot's lines; the banner goes to stderr there.
    info = sys.stdout if interactive else sys.stderr
    trust = resolve_trust(args.trust)
    with Mind(args.db, trace=args.trace, robot=args.robot, channel=console_channel(args.robot),
              trust=trust) as mind:
        known = mind.known_ids()  # the banner's count and the recorder's start: one question
        triples = len(known)
        print(f"Apprentice: knowledge base {shown_url(mind.kb_url)} ({triples} triple"
              f"{'' if triples == 1 else 's'}). Talking as {args.user}. /help lists commands.",
              file=info, flush=True)
        console = Console(mind, args.user, recorder=Recorder(known_now(mind, known)))
        frontend = ConsoleFrontend.start(console)
        if interactive:
            line_history()
        unsaved = 0  # replies that apologise: what was said then is not kept
        try:
            for text in read_lines(interactive, lambda: f"{console.person}> ", sys.stdin):
                out: Output = request(frontend, Line(text), ASK_TIMEOUT * 4)
                for line in out.lines:
                    print(line, flush=True)
                unsaved += out.reply is not None and APOLOGY in out.reply.acts
                if out.done:
                    break
        except KeyboardInterrupt:
            if interactive:
                print(file=info)  # the shell's prompt starts on a line of its own
            raise
        finally:
            frontend.stop()
    if unsaved:
        print(f"apprentice: {unsaved} time{'' if unsaved == 1 else 's'} the robot could not "
              "save or answer what it heard (its replies say why; the log file has details)",
              file=sys.stderr)
        return 1
    return 0
