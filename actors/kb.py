"""The KB-updater actor, the only writer of knowledge, and the log actor beside it.

Both share one `KnowledgeBase` and one `Follower`, which keeps the planner told of every change.
"""

from __future__ import annotations

import logging
import threading
from typing import Any

import pykka

from apprentice.actors.messages import (
    CatchUp,
    Confirm,
    KnowledgeChanged,
    LearnMeaning,
    ListTriples,
    Log,
    LogReply,
    ReadTriple,
    Retract,
    StartConversation,
    Subscribe,
    Teach,
)
from apprentice.actors.shell import Shell
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.records import Equivalence, TripleRecord
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.meaning import Meanings

ROBOT = "Robot"  # the speaker of the robot's own lines in the log
log = logging.getLogger(__name__)


class Follower:
    """What this robot's listeners (the planner) were told of the knowledge base, kept up to
    date; safe from two actors at once (catch-ups run one at a time).

    The KB updater catches up through it after each of its own writes, the log actor before
    each turn, when the change feed says something changed. It keeps `meanings` (the learned
    phrases every dialogue looks up in memory) as fresh as the planner's triples.
    """

    def __init__(self, kb: KnowledgeBase, listeners: list[pykka.ActorRef[Any]]) -> None:
        self.kb = kb
        self.listeners = list(listeners)
        # Did another robot or process change it? Opened first: a change made while the rest
        # is read is news once more, never missed.
        self.feed = kb.change_feed()
        self.version = kb.version()  # what this process has told its listeners about
        self.retracted = kb.retracted_ids()
        self.meanings_mark = kb.meanings_mark()
        self.meanings = Meanings(kb.equivalences())
        self.behind = False  # a catch-up failed: look again at the next turn
        self._lock = threading.RLock()

    def subscribe(self, listener: pykka.ActorRef[Any]) -> None:
        """Tell `listener` every change from now on, too."""
        with self._lock:
            self.listeners.append(listener)

    def follow(self) -> int:
        """Catch up if the change feed says something changed; returns the triples told."""
        with self._lock:
            if not (self.feed.changed() or self.behind):
                return 0
            try:
                told = self.catch_up()
            except KnowledgeError as exc:  # the turn goes on with what the planner holds
                log.warning("cannot catch up with the knowledge base: %s", exc)
                self.behind = True
                return 0
            self.behind = False
            return told

    def catch_up(self, known: TripleRecord | None = None) -> int:
        """Another process (a second console, `apprentice kb forget`) may have changed the
        knowledge base: tell the listeners about every triple that changed since we looked.

        `known` is a triple this robot just wrote: it is told without being read again.
        """
        with self._lock:
            if known is not None:
                self._tell(known)
                if not known.active:
                    self.retracted.add(known.id)
            skip = {known.id} if known is not None else set()
            news = self.kb.news(self.version, self.meanings_mark, self.retracted, skip)
            if news.equivalences is not None:  # another process added or forgot a phrase
                self.meanings.load(news.equivalences)
            self.version, self.meanings_mark = news.version, news.meanings_mark
            if news.retracted is not None:
                self.retracted = news.retracted
            for triple in news.triples:
                self._tell(triple)
            return len(news.triples)

    def learned_meaning(self, equivalence: Equivalence) -> Equivalence:
        """This robot committed a learned phrase: every dialogue knows it from now on."""
        with self._lock:
            self.meanings.learned(equivalence)
            return equivalence

    def _tell(self, triple: TripleRecord) -> None:
        for listener in self.listeners:
            listener.tell(KnowledgeChanged(triple))

    def close(self) -> None:
        """Release the change feed's connection."""
        self.feed.close()


class LogActor(Shell):
    """Appends what is said to the log, first catching up if the knowledge changed.

    An actor of its own, beside the KB updater: a turn's log entry (every turn) never waits in
    a queue behind other conversations' teaching, which on a fleet waits for the other robots'
    (one writer at a time, `knowledge.db`). The log is not knowledge: it takes no write lock.
    """

    name = "log"

    def __init__(self, kb: KnowledgeBase, follower: Follower) -> None:
        super().__init__()
        self.kb, self.follower = kb, follower
        self.handlers = {
            StartConversation: lambda m: kb.start_conversation(m.person, m.at),
            Log: self.log,
            LogReply: lambda m: kb.log(m.conversation_id, ROBOT, m.text, m.acts, m.at),
            CatchUp: lambda m: follower.catch_up(),  # a new conversation, not behind teaching
        }

    def log(self, message: Log) -> int:
        """Log a person's utterance (every turn), first catching up if the knowledge changed.

        A conversation in progress thus uses what another robot committed, or `kb forget`
        retracted, from its next turn: the planner is told before the dialogue that asked
        gets its answer and reasons.
        """
        self.follower.follow()
        return self.kb.log(message.conversation_id, message.speaker, message.text,
                           message.acts, message.at)


class KnowledgeUpdaterActor(Shell):
    """Commits what dialogues learned, then tells listeners (the planner) what changed."""

    name = "kb-updater"

    def __init__(self, kb: KnowledgeBase, follower: Follower) -> None:
        super().__init__()
        self.kb, self.follower = kb, follower
        self.handlers = {
            Teach: lambda m: self._changed(kb.teach(m.teaching)),
            Confirm: lambda m: self._changed(kb.confirm(m.triple_id, m.person, m.at, m.said)),
            Retract: lambda m: self._changed(kb.retract(m.triple_id, m.at, m.reason)),
            ListTriples: lambda m: tuple(kb.triples(m.include_retracted)),
            ReadTriple: lambda m: kb.triple(m.triple_id),
            Subscribe: lambda m: follower.subscribe(m.listener),
            LearnMeaning: lambda m: follower.learned_meaning(kb.learn_meaning(
                m.phrase_key, m.phrase, m.concept_key, m.person, m.at)),
        }

    def _changed(self, triple: TripleRecord) -> TripleRecord:
        # Told before the asker gets its answer, so a planner query the asker sends next
        # is queued after this event and sees the change (with anything another process
        # wrote since we last looked).
        self.follower.catch_up(known=triple)
        return triple

    def on_stop(self) -> None:
        """Release the database (the log actor, stopped before, shares it)."""
        self.follower.close()
        self.kb.close()
