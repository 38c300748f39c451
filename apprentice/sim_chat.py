"""``apprentice chat --sim SCENARIO``: the console attached to the simulated mall.

The scenario runs in the background in real time (the embodiment actor steps it); its people
walk their paths, but their scripted lines are muted: the person at the console speaks for the
person the robot is facing. Each typed line is

1. said by whoever the robot faces (nearest, within hearing); when that changes, the console
   switches to them (``/user NAME``, so the dialogue starts afresh), and when nobody is faced,
   to ``--user``; a ``/user`` typed by hand holds until the faced person changes;
2. logged by the body as heard; the body answers only what it alone knows ("What are you
   doing?" narrates its plan; asked the way to a shop it just named, it guides there);
3. otherwise handed to :class:`apprentice.console.Console`, exactly as in the plain console
   (commands included), and the dialogue's reply is said by the body, so it is in the timeline,
   and printed as ``Robot: <text>``. A reply suggesting something a shop sells makes the body
   point and tell where to buy it, as in a scenario.

The timeline (everything the body perceives, plans, does and says) goes to stderr, one entry a
line, prefixed ``[sim]``. With piped stdin, stdout holds only the ``Robot:`` lines, and the
console exits at the end of input. Proactive suggestions keep coming from the learned rules.

Without ``--db`` the knowledge base is a temporary one holding the scenario's knowledge only.
"""

from __future__ import annotations

import argparse
import sys
import threading
from dataclasses import dataclass
from datetime import datetime
from typing import Any, TextIO

import pykka

from apprentice.actors.embodiment import EmbodimentActor
from apprentice.actors.messages import (
    BodyEvent,
    BodySays,
    ConsoleHeard,
    FacedPerson,
    KnowledgeMayHaveChanged,
    ScenarioFinished,
)
from apprentice.actors.shell import ASK_TIMEOUT, interrupt_deferred, request
from apprentice.console import Console
from apprentice.lines import line_history, read_lines
from apprentice.rules.mall.mallmap import MallMap
from apprentice.sim.events import TimelineEntry
from apprentice.sim.suggestions import item_for

__all__ = ["run_sim_chat", "SimConsole", "SimOutput", "TimelinePrinter"]

_PRINTING = threading.Lock()  # the timeline printer and the console share stderr


def _print(line: str, stream: TextIO) -> None:
    """Write one whole line, never interleaved with another thread's."""
    with _PRINTING:
        stream.write(line + "\n")
        stream.flush()


@dataclass(frozen=True)
class SimOutput:
    """What one input line produced: notes (who steps up), robot lines, and whether to stop."""

    notes: tuple[str, ...] = ()
    lines: tuple[str, ...] = ()
    done: bool = False


class SimConsole:
    """The console in the mall: picks the speaker, lets the body or the dialogue answer.

    Plain (no thread of its own): it asks the embodiment actor, which never waits on it.

    Args:
        console: The plain console over the running mind.
        body: The embodiment actor (started with ``console=True``).
        mall: The scenario's map (which shop sells a suggested item).
        fallback: Who speaks when the robot faces nobody (``--user``).
    """

    def __init__(self, console: Console, body: pykka.ActorRef[Any], mall: MallMap,
                 fallback: str) -> None:
        self.console, self.body, self.mall, self.fallback = console, body, mall, fallback
        self._faced: str | None = None

    def _speaker(self) -> tuple[str, ...]:
        faced = request(self.body, FacedPerson())
        if faced == self._faced:
            return ()
        self._faced = faced
        who = faced or self.fallback
        if who == self.console.person:
            return ()
        return self.console.handle(f"/user {who}").lines

    def handle(self, text: str) -> SimOutput:
        """One input line: a command, or something said by the person the robot faces."""
        notes = self._speaker()
        words = text.split()
        if words and words[0].lower() in self.console.commands:
            out = self.console.handle(text)
            self.body.tell(KnowledgeMayHaveChanged())  # e.g. /world weather=sun
            return SimOutput(notes, out.lines, out.done)
        person = self.console.person
        own = request(self.body, ConsoleHeard(person, text), ASK_TIMEOUT)
        if own is not None:
            return SimOutput(notes, (f"Robot: {own}",))
        out = self.console.handle(text)
        reply = out.reply
        if reply is not None and not reply.silent:
            suggests = reply.solution is not None and "suggest" in reply.acts
            item = item_for(reply.solution, self.mall) if suggests and reply.solution else None
            request(self.body, BodySays(person, reply.text, item, suggests), ASK_TIMEOUT)
        return SimOutput(notes, out.lines, out.done)


class TimelinePrinter(pykka.ThreadingActor):
    """A listener of the body: prints each timeline entry as ``[sim] ...``."""

    def __init__(self, stream: TextIO) -> None:
        super().__init__()
        self.stream = stream

    def on_receive(self, message: Any) -> None:
        """Print body events; never fail (an exception would stop the actor)."""
        try:
            if isinstance(message, BodyEvent):
                entry = TimelineEntry(message.time, message.kind, message.text, message.person)
                _print(f"[sim] {entry}", self.stream)
            elif isinstance(message, ScenarioFinished):
                _print("[sim] the scenario's time is up; the mall stands still", self.stream)
        except Exception:  # noqa: BLE001, S110 - a closed stream must not stop the actor
            pass


def run_sim_chat(args: argparse.Namespace) -> int:
    """Run the console attached to a scenario until /quit or end of input.

    Args:
        args: The ``chat`` arguments (``.sim``, ``.user``, ``.db``, ``.trace``); ``.db`` is the
            resolved knowledge base, None for a temporary one.

    Raises:
        SimError: The scenario cannot be loaded (the command says so and exits 1).
        KeyboardInterrupt: On Ctrl-C, after the body and the mind stopped.
    """
    from apprentice.actors.body_link import scenario_mind
    from apprentice.chat import console_channel
    from apprentice.recorder import Recorder, known_now
    from apprentice.settings import resolve_trust, shown_url
    from apprentice.sim.scenario import load_scenario

    interactive = sys.stdin.isatty()
    info = sys.stdout if interactive else sys.stderr
    scenario = load_scenario(args.sim)
    if args.db:  # a temporary knowledge base has no old log
        from apprentice.kb_command import prune_at_start

        prune_at_start(args.db, args.log_retention)
    with scenario_mind(scenario, args.db, converse=False, trace=args.trace,
                       clock=lambda _now: datetime.now(), robot=args.robot,
                       channel=console_channel(args.robot),
                       trust=resolve_trust(args.trust)) as link:
        with interrupt_deferred():  # not a Shell: its start is kept whole here
            printer = TimelinePrinter.start(sys.stderr)
        body = EmbodimentActor.start(scenario.path, link, [printer], realtime=True,
                                     console=True)
        link.mind.subscribe(body)  # what the console teaches reaches the body's suggestions
        try:
            known = link.mind.known_ids()
            triples = len(known)
            where = shown_url(link.mind.kb_url) if args.db else "a temporary knowledge base"
            _print(f"Apprentice in the mall ({scenario.name}): {where} ({triples} triple"
                   f"{'' if triples == 1 else 's'}). You speak for the person the robot faces "
                   f"(else {args.user}). /help lists commands.", info)
            console = Console(link.mind, args.user, recorder=Recorder(known_now(link.mind, known)))
            chat = SimConsole(console, body, scenario.mall, args.user)
            if interactive:
                line_history()
            for text in read_lines(interactive, lambda: f"{console.person}> ", sys.stdin):
                out = chat.handle(text)
                for note in out.notes:
                    _print(note, info)
                for line in out.lines:
                    _print(line, sys.stdout)
                if out.done:
                    break
        except KeyboardInterrupt:
            if interactive:
                print(file=info)  # the shell's prompt starts on a line of its own
            raise
        finally:
            body.stop()
            printer.stop()
    return 0
