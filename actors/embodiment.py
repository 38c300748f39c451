"""The embodiment actor: owns the MuJoCo mall and steps it; a thin shell over sim/.

The simulation advances in slices, each one a ``SimAdvance`` message the actor tells itself, so
no handler ever runs a long motion: between slices, questions ("What are you doing?") and
utterances are handled. Listeners get every timeline entry as a ``BodyEvent`` and skill
progress as ``SkillProgress``, always by ``tell``.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence
from pathlib import Path

import pykka

from actors.messages import (
    BodyEvent,
    BodyHears,
    BodyTimeline,
    ScenarioFinished,
    SimAdvance,
    SkillProgress,
    WhatAreYouDoing,
)
from actors.shell import Shell
from sim.events import TimelineEntry
from sim.scenario import ScenarioSession, load_scenario
from sim.suggestions import ConversationSource, SuggestionSource

__all__ = ["EmbodimentActor"]

_SKILL_STATUS = {"started": "running", "succeeded": "succeeded", "failed": "failed"}


class EmbodimentActor(Shell):
    """Runs one scenario's simulation.

    Args:
        scenario: Scenario YAML file.
        listeners: Actors told every ``BodyEvent``, ``SkillProgress`` and ``ScenarioFinished``.
        realtime: Pace the simulation to the wall clock (default: as fast as it goes).
        slice_seconds: Simulated time per ``SimAdvance``.
        source: Proactive suggestions (default: the scenario's pre-taught stand-in).
        conversation: Answers to what people say (default: the same stand-in).
    """

    name = "embodiment"

    def __init__(self, scenario: str | Path, listeners: Sequence[pykka.ActorRef] = (),
                 realtime: bool = False, slice_seconds: float = 0.5,
                 source: SuggestionSource | None = None,
                 conversation: ConversationSource | None = None) -> None:
        super().__init__()
        self.scenario_path = Path(scenario)
        self.listeners = tuple(listeners)
        self.realtime, self.slice_seconds = realtime, slice_seconds
        self._source, self._conversation = source, conversation
        self.session: ScenarioSession | None = None
        self.handlers = {
            SimAdvance: lambda m: self._advance(),
            BodyHears: lambda m: self._session().world.inject(m.speaker, m.text),
            WhatAreYouDoing: lambda m: self._session().executive.narrate(),
            BodyTimeline: lambda m: tuple(self._session().executive.timeline),
        }

    def on_start(self) -> None:
        """Load the scenario and build the simulation (fails early), then start stepping."""
        self.session = ScenarioSession(load_scenario(self.scenario_path), self._source,
                                       self._conversation)
        self.session.executive.listeners.append(self._publish)
        self._started = time.perf_counter()
        self.actor_ref.tell(SimAdvance())

    def _session(self) -> ScenarioSession:
        assert self.session is not None, "on_start has not run"
        return self.session

    def _advance(self) -> None:
        session = self._session()
        session.advance(self.slice_seconds)
        if session.finished:
            checks = session.checks()
            report = "\n".join(str(c) for c in checks)
            self._tell_all(ScenarioFinished(all(c.passed for c in checks), report))
            return
        ahead = session.world.time - (time.perf_counter() - self._started)
        if self.realtime and ahead > 0:
            # Come back later without blocking the mailbox in the meantime.
            threading.Timer(ahead, self._tell_self).start()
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
