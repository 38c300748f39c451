"""Starting and stopping the actor system: the one place that knows the start-up order."""

from __future__ import annotations

import logging
import signal
from datetime import datetime
from typing import Any

import pykka
import pykka.debug

from apprentice.actors.analysers import ContextExtractorActor, SemanticAnalyserActor
from apprentice.actors.dialogue import DialogueActor
from apprentice.actors.kb import KnowledgeUpdaterActor
from apprentice.actors.messages import (
    Adopt,
    CatchUp,
    ExplainLast,
    Hear,
    ListTriples,
    Perceive,
    Ping,
    Program,
    Subscribe,
    WorldNow,
)
from apprentice.actors.planner import PlannerActor
from apprentice.actors.shell import ASK_TIMEOUT, Tracer, request
from apprentice.knowledge.records import TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.nlp.replies import Reply

log = logging.getLogger(__name__)


class Mind:
    """The running robot mind: analysers, KB updater, planner, and one dialogue per person.

    Use as a context manager, so every actor is stopped even when something fails.
    """

    def __init__(self, db: str, trace: bool = False) -> None:
        self.db = db
        Tracer.enabled = trace
        self.refs: dict[str, pykka.ActorRef[Any]] = {}
        self._dialogue: pykka.ActorRef[Any] | None = None
        self._open: dict[str, pykka.ActorRef[Any]] = {}  # one conversation per person
        self.person: str | None = None

    def start(self) -> Mind:
        """Start every actor in dependency order and check that each answers."""
        if hasattr(signal, "SIGUSR1"):
            try:  # a hang can be diagnosed with `kill -USR1 <pid>`
                signal.signal(signal.SIGUSR1, pykka.debug.log_thread_tracebacks)
            except ValueError:
                pass  # not the main thread (e.g. under a test runner's worker)
        try:
            nlp = load_pipeline()
            self.normaliser = Normaliser(nlp)
            kb = KnowledgeBase(self.db)
            self.kb_url = kb.url
            triples = tuple(kb.triples())
            self.refs["analyser"] = SemanticAnalyserActor.start(nlp)
            self.refs["context"] = ContextExtractorActor.start(nlp)
            self.refs["planner"] = PlannerActor.start(triples)
            self.refs["kb"] = KnowledgeUpdaterActor.start(kb, [self.refs["planner"]])
            for ref in self.refs.values():
                ref.ask(Ping(), timeout=ASK_TIMEOUT)
        except Exception:
            self.stop()
            raise
        return self

    def __enter__(self) -> Mind:
        return self.start()

    def __exit__(self, *_exc: object) -> None:
        self.stop()

    def stop(self) -> None:
        """Stop every actor, in reverse start-up order, and make sure none is left."""
        try:
            for dialogue in self._open.values():
                dialogue.stop()
            for name in reversed(list(self.refs)):
                self.refs[name].stop()
        finally:
            self.refs.clear()
            self._dialogue = None
            self._open.clear()
            pykka.ActorRegistry.stop_all()

    # -- talking ---------------------------------------------------------------------------

    def meet(self, person: str, resume: bool = False) -> None:
        """A person steps up: a new conversation (and dialogue actor) begins.

        With `resume`, a person who already has a conversation open goes on with it, where it
        was: in the mall two visitors may take turns talking to the robot.
        """
        self.person = person
        # A new conversation starts from what the knowledge base holds now, also when another
        # process (a second console, `apprentice kb forget`) changed it.
        request(self.refs["kb"], CatchUp())
        if resume and person in self._open:
            self._dialogue = self._open[person]
            return
        old = self._open.pop(person, None)
        if old is not None:
            old.stop()
        self._dialogue = self._open[person] = DialogueActor.start(person, dict(self.refs))

    def hear(self, text: str, at: datetime | None = None) -> Reply:
        """The current person says something; returns the robot's reply."""
        if self._dialogue is None:
            raise RuntimeError("nobody is talking: call meet(person) first")
        return request(self._dialogue, Hear(text, at or datetime.now()), ASK_TIMEOUT * 3)

    def explain_last(self) -> Reply:
        """Explain the current conversation's last suggestion."""
        if self._dialogue is None:
            raise RuntimeError("nobody is talking")
        return request(self._dialogue, ExplainLast(), ASK_TIMEOUT)

    def suggested(self, triple_id: int, at: datetime) -> bool:
        """The body suggested a triple to the current person (see `DialogueActor.adopt`)."""
        if self._dialogue is None:
            raise RuntimeError("nobody is talking")
        return bool(request(self._dialogue, Adopt(triple_id, at)))

    def subscribe(self, listener: pykka.ActorRef[Any]) -> None:
        """Have `KnowledgeChanged` events told to another actor too (e.g. the body)."""
        request(self.refs["kb"], Subscribe(listener))

    def perceive(self, context: str, value: str | None) -> str | None:
        """What the sensors (or the console's /world) report; returns the canonical value."""
        if value is not None:
            value = self.normaliser.situation_value(context, value)
        self.refs["planner"].tell(Perceive(context, value))
        return value

    def world(self, at: datetime | None = None) -> tuple[tuple[str, str], ...]:
        """What holds now."""
        return request(self.refs["planner"], WorldNow(at or datetime.now()), ASK_TIMEOUT)

    def triples(self) -> tuple[TripleRecord, ...]:
        """The knowledge base's active triples."""
        return request(self.refs["kb"], ListTriples(), ASK_TIMEOUT)

    def program(self) -> str:
        """The ASP program of all knowledge."""
        return request(self.refs["planner"], Program(), ASK_TIMEOUT)
