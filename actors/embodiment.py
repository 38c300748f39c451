"""The embodiment actor: owns the MuJoCo mall and steps it; a thin shell over sim/.

The simulation advances in slices, each one a ``SimAdvance`` message the actor tells itself, so
no handler ever runs a long motion: between slices, questions ("What are you doing?") and
utterances are handled. Listeners get every timeline entry as a ``BodyEvent`` and skill
progress as ``SkillProgress``, always by ``tell``.

The body reaches the mind through a :class:`actors.body_link.MindLink`: it asks the mind's planner
actor for proactive suggestions and (unless a console does the talking) the dialogue actor for
replies. Both sit below the body and never wait on it; the console asks the body
(``FacedPerson``, ``ConsoleHeard``, ``BodySays``) and the body never asks the console.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pykka

from apprentice.actors.body_link import MindLink
from apprentice.actors.messages import (
    BodyEvent,
    BodyHears,
    BodySays,
    BodyTimeline,
    ConsoleHeard,
    FacedPerson,
    KnowledgeChanged,
    KnowledgeMayHaveChanged,
    ScenarioFinished,
    SimAdvance,
    SkillProgress,
    WhatAreYouDoing,
)
from apprentice.actors.shell import Shell
from apprentice.sim.events import TimelineEntry
from apprentice.sim.scenario import ScenarioSession, load_scenario

__all__ = ["EmbodimentActor"]

_SKILL_STATUS = {"started": "running", "succeeded": "succeeded", "failed": "failed"}


class EmbodimentActor(Shell):
    """Runs one scenario's simulation against the mind.

    Args:
        scenario: Scenario YAML file.
        link: The running mind, linked (:func:`actors.body_link.scenario_mind`).
        listeners: Actors told every ``BodyEvent``, ``SkillProgress`` and ``ScenarioFinished``.
        realtime: Pace the simulation to the wall clock (default: as fast as it goes).
        slice_seconds: Simulated time per ``SimAdvance``.
        console: A console speaks for the person the robot faces: the people's scripted lines
            are muted and their words do not go to the dialogue from here.
    """

    name = "embodiment"

    def __init__(self, scenario: str | Path, link: MindLink,
                 listeners: Sequence[pykka.ActorRef[Any]] = (), realtime: bool = False,
                 slice_seconds: float = 0.5, console: bool = False) -> None:
        super().__init__()
        self.scenario_path = Path(scenario)
        self.link, self.console = link, console
        self.listeners = tuple(listeners)
        self.realtime, self.slice_seconds = realtime, slice_seconds
        self.session: ScenarioSession | None = None
        self.handlers = {
            SimAdvance: lambda m: self._advance(),
            BodyHears: lambda m: self._session().world.inject(m.speaker, m.text),
            WhatAreYouDoing: lambda m: self._session().executive.narrate(),
            BodyTimeline: lambda m: tuple(self._session().executive.timeline),
            FacedPerson: lambda m: self._session().faced(),
            ConsoleHeard: lambda m: self._session().executive.console_heard(m.speaker, m.text),
            BodySays: self._says,
            KnowledgeMayHaveChanged: lambda m: self.link.source.invalidate(),
            KnowledgeChanged: lambda m: self.link.source.invalidate(),
        }

    def on_start(self) -> None:
        """Load the scenario and build the simulation (fails early), then start stepping."""
        link = self.link
        conversation = None if self.console else link.conversation
        self.session = ScenarioSession(load_scenario(self.scenario_path), link.source,
                                       conversation, link, scripted_speech=not self.console)
        self.session.executive.listeners.append(self._publish)
        self._started = time.perf_counter()
        self.actor_ref.tell(SimAdvance())

    def _session(self) -> ScenarioSession:
        assert self.session is not None, "on_start has not run"
        return self.session

    def _says(self, message: BodySays) -> None:
        self.link.source.invalidate()  # the console's words may have taught something
        self._session().executive.console_said(message.person, message.text, message.item,
                                               message.suggests)

    def _advance(self) -> None:
        session = self._session()
        if session.finished:
            return
        session.advance(self.slice_seconds)
        if session.finished:
            checks = session.checks()
            report = "\n".join(str(c) for c in checks)
            self._tell_all(ScenarioFinished(all(c.passed for c in checks), report))
            return
        ahead = session.world.time - (time.perf_counter() - self._started)
        if self.realtime and ahead > 0:
            # Come back later without blocking the mailbox in the meantime.
            timer = threading.Timer(ahead, self._tell_self)
            timer.daemon = True
            timer.start()
        else:
            self.actor_ref.tell(SimAdvance())

    def _tell_self(self) -> None:
        if self.actor_ref.is_alive():
            self.actor_ref.tell(SimAdvance())

    def _publish(self, entry: TimelineEntry) -> None:
        self._tell_all(BodyEvent(entry.time, entry.kind, entry.text, entry.person))
        if entry.kind in _SKILL_STATUS:
            action, _, reason = entry.text.partition(" because ")
            self._tell_all(SkillProgress(entry.time, action, _SKILL_STATUS[entry.kind],
                                         reason or None))

    def _tell_all(self, message: object) -> None:
        for listener in self.listeners:
            if listener.is_alive():
                listener.tell(message)
