"""The knowledge-dialogue actor: one per conversation, a shell over `LearningDialogue`."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any, TypeVar, cast

import pykka

from apprentice.actors.memory import ActorMemory
from apprentice.actors.messages import (
    Adopt,
    ExplainLast,
    Hear,
    Log,
    LogReply,
    Request,
    StartConversation,
    TripleOf,
    Understand,
)
from apprentice.actors.shell import ASK_TIMEOUT, Shell, request
from apprentice.knowledge.errors import KnowledgeError
from apprentice.nlp.dialogue import LearningDialogue
from apprentice.nlp.meaning import Meanings
from apprentice.nlp.replies import Reply
from apprentice.nlp.safety import redact
from apprentice.rules.reasoner import Suggestion

log = logging.getLogger(__name__)
R = TypeVar("R")


class DialogueActor(Shell):
    """Hears one person's utterances and answers them; never lets an error end the talk."""

    name = "dialogue"

    def __init__(self, person: str, refs: dict[str, pykka.ActorRef[Any]], meanings: Meanings,
                 robot: str | None = None) -> None:
        super().__init__()
        self.person = person
        self.refs = refs
        memory = ActorMemory(refs["kb"], refs["planner"], meanings)
        self.dialogue = LearningDialogue(person, memory, robot=robot)
        self.conversation: int | None = None
        self.handlers = {Hear: self.hear, ExplainLast: lambda m: self.dialogue.explain_last(),
                         Adopt: self.adopt}

    def _ask(self, ref: str, message: Request[R]) -> R:
        return request(self.refs[ref], message)

    def hear(self, message: Hear) -> Reply:
        """Log the utterance, analyse it, answer it, log the answer."""
        try:
            logging_it = self._log(message)  # committed while the utterance is parsed
            analysis, reading = self._ask("analyser", Understand(message.text))
            reply = self.dialogue.respond(analysis, reading, message.at, logging_it())
            # Told, not asked: the log entry need not delay the answer (a failure is logged).
            if self.conversation is not None:
                self.refs["log"].tell(LogReply(self.conversation, reply.text, reply.acts,
                                              message.at))
        except Exception as exc:  # noqa: BLE001 - the person gets words, the log the traceback
            log.exception("the dialogue failed on %r", message.text[:200])
            text, act = self.dialogue.script.prompt("failed", reason=_reason(exc))
            return Reply(text, (act,))
        return reply


    def _log(self, message: Hear) -> Callable[[], int | None]:
        """Start logging the utterance; the function returned waits for its entry id, or
        gives None while the database is away.

        Without the log the robot keeps talking from what it holds in memory (suggestions,
        explanations); what it would learn gets an apology when it cannot be saved.
        """
        def failed(exc: KnowledgeError) -> Callable[[], None]:
            log.warning("cannot log %r: %s", message.text[:200], exc)
            return lambda: None

        try:
            if self.conversation is None:
                self.conversation = self._ask("log", StartConversation(self.person, message.at))
        except KnowledgeError as exc:
            return failed(exc)
        # The log keeps what was said, with any personal data blanked out (nlp/safety.py).
        entry = Log(self.conversation, self.person, redact(message.text), (), message.at)
        future = self.refs["log"].ask(entry, block=False)

        def said() -> int | None:
            try:
                return cast(int, future.get(timeout=ASK_TIMEOUT))
            except KnowledgeError as exc:
                return failed(exc)()
        return said

    def adopt(self, message: Adopt) -> bool:
        """Take the body's suggestion of a triple as the dialogue's own; False if unknown."""
        triple = self._ask("planner", TripleOf(message.triple_id))
        if triple is None or triple.solution is None:
            return False
        self.dialogue.adopt(Suggestion(self.person, triple, triple.cause, triple.solution, 1))
        return True


def _reason(exc: Exception) -> str:
    text = getattr(exc, "spoken", None) or str(exc).strip() or exc.__class__.__name__
    return text if len(text) < 120 else text[:117] + "..."
