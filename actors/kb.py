"""The KB-updater actor: the only writer of the knowledge base."""

from __future__ import annotations

import logging
from typing import Any

import pykka

from apprentice.actors.messages import (
    CatchUp,
    Confirm,
    KnowledgeChanged,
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
from apprentice.knowledge.changes import ChangeFeed
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.records import TripleRecord
from apprentice.knowledge.store import KnowledgeBase

ROBOT = "Robot"  # the speaker of the robot's own lines in the log
log = logging.getLogger(__name__)


class KnowledgeUpdaterActor(Shell):
    """Commits what dialogues learned, then tells listeners (the planner) what changed."""

    name = "kb-updater"

    def __init__(self, kb: KnowledgeBase, listeners: list[pykka.ActorRef[Any]]) -> None:
        super().__init__()
        self.kb = kb
        self.listeners = list(listeners)
        self.version = kb.version()  # what this process has told its listeners about
        self.retracted = kb.retracted_ids()
        self.feed = ChangeFeed.open(kb.engine)  # did another robot or process change it?
        self.behind = False  # a catch-up failed: look again at the next turn
        self.handlers = {
            StartConversation: lambda m: kb.start_conversation(m.person, m.at),
            Log: self.log,
            LogReply: lambda m: kb.log(m.conversation_id, ROBOT, m.text, m.acts, m.at),
            Teach: lambda m: self._changed(kb.teach(m.teaching)),
            Confirm: lambda m: self._changed(kb.confirm(m.triple_id, m.person, m.at, m.said)),
            Retract: lambda m: self._changed(kb.retract(m.triple_id, m.at, m.reason)),
            ListTriples: lambda m: tuple(kb.triples(m.include_retracted)),
            ReadTriple: lambda m: kb.triple(m.triple_id),
            Subscribe: lambda m: self.listeners.append(m.listener),
            CatchUp: lambda m: self.catch_up(),
        }

    def log(self, message: Log) -> int:
        """Log a person's utterance (every turn), first catching up if the knowledge changed.

        A conversation in progress thus uses what another robot committed, or `kb forget`
        retracted, from its next turn: the planner is told before the dialogue that asked
        gets its answer and reasons.
        """
        self.follow()
        return self.kb.log(message.conversation_id, message.speaker, message.text,
                           message.acts, message.at)

    def follow(self) -> int:
        """Catch up if the change feed says something changed; returns the triples told."""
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

        `known` is a triple this actor just wrote: it is told without being read again.
        """
        if known is not None:
            self._tell(known)
            if not known.active:
                self.retracted.add(known.id)
        version = self.kb.version()
        if version == self.version:
            return 0
        newly_retracted: set[int] = set()
        if version[1] != len(self.retracted):
            newly_retracted = self.kb.retracted_ids() - self.retracted
            self.retracted |= newly_retracted
        skip = {known.id} if known is not None else set()
        changed = self.kb.changed_since(self.version[0], newly_retracted, skip)
        self.version = version
        for triple in changed:
            self._tell(triple)
        return len(changed)

    def _changed(self, triple: TripleRecord) -> TripleRecord:
        # Told before the asker gets its answer, so a planner query the asker sends next
        # is queued after this event and sees the change (with anything another process
        # wrote since we last looked).
        self.catch_up(known=triple)
        return triple

    def _tell(self, triple: TripleRecord) -> None:
        for listener in self.listeners:
            listener.tell(KnowledgeChanged(triple))

    def on_stop(self) -> None:
        """Release the database."""
        self.feed.close()
        self.kb.close()
