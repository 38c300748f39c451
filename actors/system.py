"""Starting and stopping the actor system: the one place that knows the start-up order."""

from __future__ import annotations

import gc
import logging
import signal
import sys
import threading
import time
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import contextmanager
from datetime import datetime
from typing import Any

import pykka
import pykka.debug

from apprentice.actors.analysers import SemanticAnalyserActor
from apprentice.actors.dialogue import DialogueActor
from apprentice.actors.kb import Follower, KnowledgeUpdaterActor, LogActor
from apprentice.actors.messages import (
    Adopt,
    CatchUp,
    Everything,
    ExplainLast,
    Hear,
    KnownIds,
    ListTriples,
    Perceive,
    Ping,
    Program,
    Subscribe,
    WorldNow,
)
from apprentice.actors.planner import PlannerActor
from apprentice.actors.shell import ASK_TIMEOUT, Tracer, request, stop_actor, stop_every_actor
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.records import RuleTable, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.text import clean_name, clean_utterance
from apprentice.knowledge.trust import TrustPolicy, default_policy
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.normaliser import Normaliser
from apprentice.nlp.pipeline import load_pipeline
from apprentice.nlp.replies import Reply
from apprentice.nlp.safety import rescreen
from apprentice.rules.reasoner import RuleBook

log = logging.getLogger(__name__)


class Conversation:
    """One person's open conversation with the mind: its own dialogue actor.

    Conversations are independent: many can be heard at once from different threads (the
    mall), and each reply belongs to the conversation that asked. Get one from
    :meth:`Mind.talk`; :meth:`end` stops its actor.
    """

    def __init__(self, person: str, ref: pykka.ActorRef[Any]) -> None:
        self.person, self._ref = person, ref
        self.last_heard = time.monotonic()

    @property
    def open(self) -> bool:
        """False once the conversation has ended."""
        return self._ref.is_alive()

    def hear(self, text: str, at: datetime | None = None) -> Reply:
        """The person says something; returns the robot's reply."""
        self.last_heard = time.monotonic()
        return request(self._ref, Hear(clean_utterance(text), at or datetime.now()),
                       ASK_TIMEOUT * 3)

    def explain_last(self) -> Reply:
        """Explain this conversation's last suggestion."""
        return request(self._ref, ExplainLast(), ASK_TIMEOUT)

    def suggested(self, triple_id: int, at: datetime) -> bool:
        """The body suggested a triple to this person (see `DialogueActor.adopt`)."""
        return request(self._ref, Adopt(triple_id, at))

    def end(self) -> None:
        """End the conversation and stop its dialogue actor (its thread)."""
        if self._ref.is_alive():
            stop_actor(self._ref, "dialogue")


class Mind:
    """The running robot mind: analysers, KB updater, planner, and one dialogue per person.

    Use as a context manager, so every actor is stopped even when something fails. Talk to it
    through :meth:`talk` (one :class:`Conversation` per person, safe from many threads), or
    through :meth:`meet` and :meth:`hear`, which keep one current person (the console).

    Args:
        db: The knowledge base, a path or an SQLAlchemy URL.
        trace: Print every message as it reaches an actor.
        idle_seconds: A conversation not heard from for this long is ended when another
            person steps up (its actor stopped), so visitors who walk away cost nothing.
        max_open: At most this many conversations stay open; the longest idle ends first.
        robot: Which robot of a fleet this is (`chat --robot`): recorded with what it learns,
            and said when another robot explains it ("Max told my colleague at the ...").
        channel: The source everything learned here counts as in support, when not its
            person: `apprentice chat` names its console session, so names typed with /user
            are one source; None (suites, the body in the mall) lets each person count.
        trust: The trust policy for what is learned in conversation (knowledge/trust.py);
            default: the shipped one (data/trust.yaml).
    """

    def __init__(self, db: str, trace: bool = False, idle_seconds: float = 600.0,
                 max_open: int = 200, robot: str | None = None, channel: str | None = None,
                 trust: TrustPolicy | None = None) -> None:
        self.db = db
        self.robot = clean_name(robot) if robot else None
        self.channel, self.trust = channel, trust
        Tracer.enabled = trace
        self.idle_seconds, self.max_open = idle_seconds, max_open
        self.refs: dict[str, pykka.ActorRef[Any]] = {}
        self._open: dict[str, Conversation] = {}  # one conversation per person
        self._lock = threading.Lock()
        self._current: Conversation | None = None
        self._indexer: ThreadPoolExecutor | None = None

    @property
    def person(self) -> str | None:
        """Who is talking in the current conversation (see :meth:`meet`)."""
        return self._current.person if self._current else None

    def start(self) -> Mind:
        """Start every actor in dependency order and check that each answers."""
        if hasattr(signal, "SIGUSR1"):
            try:  # a hang can be diagnosed with `kill -USR1 <pid>`
                signal.signal(signal.SIGUSR1, pykka.debug.log_thread_tracebacks)
            except ValueError:
                pass  # not the main thread (e.g. under a test runner's worker)
        collecting = gc.isenabled()
        # The model, the triples and the planner's index are built without the cycle
        # collector, which would scan their hundreds of thousands of objects again and again
        # (a third of the load's time), then frozen (`gc.freeze`): no later collection scans
        # them during a turn (`Mind.stop` unfreezes them). The index is built once the mind
        # answers (the planner waits for it when a turn first needs it): the collector comes
        # back when it is done.
        gc.disable()
        indexing: Future[RuleBook] = Future()
        try:
            kb = KnowledgeBase(self.db, robot=self.robot, channel=self.channel,
                               trust=self.trust or default_policy())
            self.kb_url = kb.url
            table = self._knowledge(kb)
            self.refs["planner"] = PlannerActor.start(indexing)
            self.follower = follower = Follower(kb, [self.refs["planner"]])
            self.refs["kb"] = KnowledgeUpdaterActor.start(kb, follower)
            self.refs["log"] = LogActor.start(kb, follower)
            for ref in self.refs.values():
                ref.ask(Ping(), timeout=ASK_TIMEOUT)
            self._indexer = ThreadPoolExecutor(1, thread_name_prefix="knowledge-index")
            self._indexer.submit(_index, table, indexing, collecting)
        except Exception:
            indexing.cancel()
            _settle(collecting)
            self.stop()
            raise
        return self

    def _knowledge(self, kb: KnowledgeBase) -> RuleTable:
        """Read the rows of the triples the planner reasons with (records are made when a
        query needs them, credits read when explained) and start the language actor. One
        analyser serves the language actor and the normaliser of what the sensors report.

        The rows are read first, with no other thread busy: the database driver lets go of
        the interpreter for every row, and a thread that does so beside a busy one waits a
        switch interval (5 ms) each time to get it back (100,000 rows read in 1 s alone took
        minutes beside a busy loop).
        """
        table = kb.rule_table()
        unscreened = kb.unscreened()  # learned before the safety screen existed
        nlp = load_pipeline()
        analyser = SemanticAnalyser(nlp)
        self.normaliser = Normaliser(nlp, analyser)
        self.refs["analyser"] = SemanticAnalyserActor.start(nlp, analyser)
        if unscreened:  # the verdicts are read again once the screen gave them
            rescreen(kb, analyser.screen, unscreened)
            table = kb.rule_table()
        return table

    def __enter__(self) -> Mind:
        return self.start()

    def __exit__(self, *_exc: object) -> None:
        self.stop()

    def stop(self) -> None:
        """Stop every actor, in reverse start-up order, and make sure none is left."""
        try:
            with self._lock:
                conversations, self._open = list(self._open.values()), {}
            for conversation in conversations:
                conversation.end()
            for name in reversed(list(self.refs)):
                stop_actor(self.refs[name], name)
        finally:
            self.refs.clear()
            self._current = None
            stop_every_actor()
            if self._indexer is not None:
                self._indexer.shutdown(wait=True)  # an index being built ends start-up
            gc.unfreeze()  # what start-up froze may be garbage now

    # -- talking ---------------------------------------------------------------------------

    def talk(self, person: str, resume: bool = True) -> Conversation:
        """The conversation with ``person``: theirs if open (with ``resume``), else a new one.

        A new conversation starts from what the knowledge base holds now, also when another
        process (a second console, `apprentice kb forget`) changed it.
        """
        person = clean_name(person)
        try:
            request(self.refs["log"], CatchUp())
        except KnowledgeError as exc:  # the database is away: talk from what is in memory
            log.warning("cannot catch up with the knowledge base: %s", exc)
        with self._lock:
            self._end_idle()
            old = self._open.get(person)
            if resume and old is not None and old.open:
                return old
            if old is not None:
                old.end()
            ref = DialogueActor.start(person, dict(self.refs), self.follower.meanings,
                                      self.robot)
            self._open[person] = conversation = Conversation(person, ref)
            return conversation

    def end(self, person: str) -> None:
        """End ``person``'s conversation, if one is open."""
        with self._lock:
            conversation = self._open.pop(clean_name(person), None)
        if conversation is not None:
            conversation.end()

    @property
    def open_conversations(self) -> int:
        """How many conversations (and dialogue actors) are open."""
        return len(self._open)

    def _end_idle(self) -> None:
        """End conversations idle too long, and the longest idle beyond ``max_open``."""
        now = time.monotonic()
        by_idle = sorted(self._open.values(), key=lambda c: c.last_heard)
        surplus = len(by_idle) - self.max_open + 1
        for index, conversation in enumerate(by_idle):
            if index < surplus or now - conversation.last_heard > self.idle_seconds:
                if conversation is not self._current:
                    del self._open[conversation.person]
                    conversation.end()

    def meet(self, person: str, resume: bool = False) -> None:
        """A person steps up and becomes the current speaker (see :meth:`talk`).

        With `resume`, a person who already has a conversation open goes on with it, where it
        was: in the mall two visitors may take turns talking to the robot.
        """
        self._current = None  # the person stepping away may be ended if idle
        self._current = self.talk(person, resume)

    def _speaking(self) -> Conversation:
        if self._current is None:
            raise RuntimeError("nobody is talking: call meet(person) first")
        return self._current

    def hear(self, text: str, at: datetime | None = None) -> Reply:
        """The current person says something; returns the robot's reply."""
        return self._speaking().hear(text, at)

    def explain_last(self) -> Reply:
        """Explain the current conversation's last suggestion."""
        return self._speaking().explain_last()

    def suggested(self, triple_id: int, at: datetime) -> bool:
        """The body suggested a triple to the current person (see `DialogueActor.adopt`)."""
        return self._speaking().suggested(triple_id, at)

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

    def known(self) -> tuple[TripleRecord, ...]:
        """The active triples the planner reasons with (in memory: no database read)."""
        return request(self.refs["planner"], Everything(), ASK_TIMEOUT)

    def known_ids(self) -> frozenset[int]:
        """The ids of the triples :meth:`known` returns, without making their records."""
        return request(self.refs["planner"], KnownIds(), ASK_TIMEOUT)

    def triples(self) -> tuple[TripleRecord, ...]:
        """The knowledge base's active triples (read from the database)."""
        return request(self.refs["kb"], ListTriples(), ASK_TIMEOUT)

    def program(self) -> str:
        """The ASP program of all knowledge."""
        return request(self.refs["planner"], Program(), ASK_TIMEOUT)


def _index(table: RuleTable, indexing: Future[RuleBook], collecting: bool) -> None:
    """Build the planner's index of the rows (on the indexer's thread), then end start-up:
    the switch interval and the collector are back before the planner gets the index."""
    book: RuleBook | None = None
    error: Exception | None = None
    if indexing.set_running_or_notify_cancel():  # else the mind stopped before
        try:
            with _yielding():
                book = RuleBook(table)
        except Exception as exc:  # noqa: BLE001 - the planner raises it when asked
            error = exc
    _settle(collecting)
    if error is not None:
        indexing.set_exception(error)
    elif book is not None:
        indexing.set_result(book)


_yielders = 0
_yielders_lock = threading.Lock()
_interval = sys.getswitchinterval()
YIELD_SECONDS = 0.0002


@contextmanager
def _yielding() -> Iterator[None]:
    """While an index is built beside the turns, the interpreter changes threads 25 times as
    often: a turn's threads let go of it at every hand-off and database call, and each time
    waited up to a switch interval (5 ms) behind the index to get it back."""
    global _yielders
    with _yielders_lock:
        _yielders += 1
        sys.setswitchinterval(YIELD_SECONDS)
    try:
        yield
    finally:
        with _yielders_lock:
            _yielders -= 1
            if not _yielders:
                sys.setswitchinterval(_interval)


def _settle(collecting: bool) -> None:
    """Start-up is over (the planner's index too): freeze what it built, and let the cycle
    collector run again if it ran before."""
    gc.freeze()
    if collecting:
        gc.enable()
