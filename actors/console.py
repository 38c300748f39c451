"""The text console: commands and utterances in, printable lines out.

`Console` is plain: it turns one input line into output lines, using a running `Mind`.
`ConsoleFrontend` is the actor shell the `apprentice chat` loop talks to.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from datetime import datetime

from actors.shell import Shell
from actors.system import Mind
from nlp.replies import Reply

HELP = """Commands:
  /user NAME        another person steps up to the robot
  /world KEY=VALUE  what the robot perceives, e.g. /world weather=rain (KEY= clears it)
  /world            show what holds now
  /kb               what the robot knows
  /why              explain the last suggestion
  /save FILE        save this conversation as a dialogue suite
  /help             this text
  /quit             leave (Ctrl-D works too)
Anything else is said to the robot."""


@dataclass(frozen=True)
class Line:
    """One line typed at the console; answered with the lines to print."""

    text: str


@dataclass(frozen=True)
class Output:
    """What the console prints for one input line."""

    lines: tuple[str, ...]
    done: bool = False
    reply: Reply | None = None


class Console:
    """Reads commands and utterances; talks through the mind; keeps a transcript."""

    def __init__(self, mind: Mind, person: str, clock: Callable[[], datetime] = datetime.now,
                 recorder: object | None = None) -> None:
        self.mind = mind
        self.clock = clock
        self.recorder = recorder
        self.mind.meet(person)
        self.commands: dict[str, Callable[[str], Output]] = {
            "/user": self._user, "/world": self._world, "/kb": self._kb, "/why": self._why,
            "/help": lambda _: Output(tuple(HELP.splitlines())),
            "/quit": lambda _: Output((), done=True), "/exit": lambda _: Output((), done=True),
            "/save": self._save,
        }

    @property
    def person(self) -> str:
        """Who is talking to the robot now."""
        return self.mind.person or "Someone"

    def handle(self, text: str) -> Output:
        """One input line: a command, or something said to the robot."""
        stripped = text.strip()
        if stripped.startswith("/") and stripped.split()[0].lower() in self.commands:
            name, _, rest = stripped.partition(" ")
            return self.commands[name.lower()](rest.strip())
        at = self.clock()
        reply = self.mind.hear(text, at)
        if self.recorder is not None:
            self.recorder.said(self.person, text, reply, at)  # type: ignore[attr-defined]
        return Output((f"Robot: {reply.text}",), reply=reply)

    def _user(self, name: str) -> Output:
        name = " ".join(name.split())[:100]
        if not name:
            return Output((f"You are talking as {self.person}. Use /user NAME to change.",))
        self.mind.meet(name)
        return Output((f"({name} steps up to the robot.)",))

    def _world(self, rest: str) -> Output:
        if not rest:
            facts = self.mind.world(self.clock())
            shown = ", ".join(f"{k}={v}" for k, v in facts) or "nothing in particular"
            return Output((f"The robot perceives: {shown}.",))
        lines = []
        for item in rest.split():
            key, sep, value = item.partition("=")
            if not sep or not key:
                lines.append(f"Not understood: {item!r}. Use /world KEY=VALUE, e.g. weather=rain.")
                continue
            value = value.strip().lower() or None  # type: ignore[assignment]
            self.mind.perceive(key.lower(), value)
            if self.recorder is not None:
                self.recorder.world(key.lower(), value)  # type: ignore[attr-defined]
            lines.append(f"(The robot now perceives {key.lower()}={value}.)" if value
                         else f"(The robot no longer perceives {key.lower()}.)")
        return Output(tuple(lines))

    def _kb(self, _rest: str) -> Output:
        triples = self.mind.triples()
        if not triples:
            return Output(("The robot knows nothing yet.",))
        lines = [f"The robot knows {len(triples)} triple(s):"]
        for t in triples:
            solution = t.solution.phrase if t.solution else "?"
            lines.append(f"  #{t.id} {t.problem.phrase} → {t.cause.phrase} → {solution}"
                         f"   ({t.taught_by}, {t.created_at:%Y-%m-%d}; support {t.support})")
        return Output(tuple(lines))

    def _why(self, _rest: str) -> Output:
        reply = self.mind.explain_last()
        return Output((f"Robot: {reply.text}",), reply=reply)

    def _save(self, path: str) -> Output:
        if self.recorder is None:
            return Output(("Recording is not available.",))
        if not path:
            return Output(("Use /save FILE, e.g. /save my_dialogue.yaml",))
        try:
            written = self.recorder.save(path)  # type: ignore[attr-defined]
        except OSError as exc:
            return Output((f"Could not save {path}: {exc.strerror or exc}.",))
        return Output((f"(Saved the conversation as a dialogue suite: {written})",))


class ConsoleFrontend(Shell):
    """The console actor: the chat loop asks it with `Line` messages."""

    name = "console"

    def __init__(self, console: Console) -> None:
        super().__init__()
        self.console = console
        self.handlers = {Line: lambda m: self.console.handle(m.text)}
