"""The common shell of our actors: dispatch by message type, tracing, and safe events."""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable
from typing import Any, ClassVar, TypeVar, cast

import pykka

from apprentice.actors.messages import Event, Ping, Request

log = logging.getLogger(__name__)


R = TypeVar("R")

ASK_TIMEOUT = 30.0  # seconds; a component that takes longer has failed


def request(ref: pykka.ActorRef[Any], message: Request[R], timeout: float = ASK_TIMEOUT) -> R:
    """Ask an actor below us and wait for the answer (re-raising its exception)."""
    return cast(R, ref.ask(message, block=True, timeout=timeout))


class Tracer:
    """Prints messages as they reach actors (`--trace`); off unless enabled."""

    enabled: ClassVar[bool] = False
    stream: ClassVar[Any] = sys.stderr

    @classmethod
    def show(cls, actor: str, message: object) -> None:
        """Print one delivery when tracing is on."""
        if cls.enabled:
            print(f"[trace] → {actor}: {message!r}"[:400], file=cls.stream, flush=True)


class Shell(pykka.ThreadingActor):
    """An actor that hands each message type to one method of a plain object.

    Subclasses fill `handlers` in `__init__`. An exception while handling a request reaches
    the asker through its future; an exception while handling an event is logged, because an
    exception in a `tell` handler would stop a Pykka actor.
    """

    name: ClassVar[str] = "actor"

    def __init__(self) -> None:
        super().__init__()
        self.handlers: dict[type, Callable[[Any], Any]] = {}

    def on_receive(self, message: Any) -> Any:
        """Dispatch a message to its handler."""
        Tracer.show(self.name, message)
        if isinstance(message, Ping):
            return True
        handler = self.handlers.get(type(message))
        if handler is None:
            log.warning("%s got an unknown message %r", self.name, message)
            return None
        if isinstance(message, Event):
            try:
                handler(message)
            except Exception:  # noqa: BLE001 - a listener must survive any event
                log.exception("%s failed on %r", self.name, message)
            return None
        return handler(message)
