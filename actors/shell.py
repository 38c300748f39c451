"""The common shell of our actors: dispatch by message type, tracing, and safe events."""

from __future__ import annotations

import logging
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any, ClassVar, TypeVar, cast

import pykka

from apprentice.actors.messages import Event, Ping, Request

log = logging.getLogger(__name__)


R = TypeVar("R")

ASK_TIMEOUT = 30.0  # seconds; a component that takes longer has failed
STOP_SECONDS = 15.0  # an actor answers its stop once the message it handles is done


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


@contextmanager
def interrupt_deferred() -> Iterator[None]:
    """Hold a Ctrl-C that comes in the block until the block is done, then raise it.

    Pykka registers an actor before it starts the actor's thread: a KeyboardInterrupt between
    the two leaves an actor that can never answer, and stopping it would wait for ever. Signals
    are handled in the main thread only; elsewhere the block runs as it is.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[tuple[int, FrameType | None]] = []
    previous = signal.signal(signal.SIGINT, lambda number, frame: pending.append((number, frame)))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if pending and callable(previous):
            previous(*pending[0])


def stop_actor(ref: pykka.ActorRef[Any], name: str) -> bool:
    """Stop one actor, waiting at most `STOP_SECONDS`; False if it did not answer.

    One that does not answer has no thread to answer with (see `interrupt_deferred`), or is
    stuck: it is unregistered, so that nothing waits for it again.
    """
    try:
        ref.stop(timeout=STOP_SECONDS)
        return True
    except pykka.Timeout:
        log.warning("the %s actor did not answer its stop", name)
        pykka.ActorRegistry.unregister(ref)
        return False


def stop_every_actor() -> None:
    """Stop every actor still registered, newest first, each within `STOP_SECONDS`."""
    for ref in reversed(pykka.ActorRegistry.get_all()):
        stop_actor(ref, ref.actor_class.__name__)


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

    @classmethod
    def start(cls, *args: Any, **kwargs: Any) -> pykka.ActorRef[Any]:
        """Start the actor (see `pykka.Actor.start`), whole even if Ctrl-C comes meanwhile."""
        with interrupt_deferred():
            return super().start(*args, **kwargs)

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
