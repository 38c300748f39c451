"""The text console: commands and utterances in, printable lines out.

`Console` is plain: it turns one input line into output lines, using a running `Mind`.
`ConsoleFrontend` is the actor shell the `apprentice chat` loop talks to.
"""

from __future__ import annotations

from collections.abc import Callable
from datetime import datetime

from apprentice.actors.messages import Line, Output
from apprentice.actors.shell import Shell
from apprentice.actors.system import Mind
from apprentice.inspection import list_triples, why
from apprentice.kb_command import resolve_decider
from apprentice.knowledge.errors import KnowledgeError
from apprentice.knowledge.store import KnowledgeBase
from apprentice.recorder import Recorder

HELP = """Commands:
  /user NAME        another person steps up to the robot
  /world KEY=VALUE  what the robot perceives, e.g. /world weather=rain (KEY= clears it)
  /world            show what holds now
  /kb               what the robot knows (the same table as `apprentice kb list`)
  /why [TEXT]       explain the last suggestion, or why the robot would suggest
                    something for TEXT (the same as `apprentice kb why TEXT`)
  /save FILE        save this conversation as a dialogue suite
  /help             this text
  /quit             leave (Ctrl-D works too)
Anything else is said to the robot."""


class Console:
    """Reads commands and utterances; talks through the mind; keeps a transcript."""

    def __init__(self, mind: Mind, person: str, clock: Callable[[], datetime] = datetime.now,
                 recorder: Recorder | None = None) -> None:
        self.mind = mind
        self.clock = clock
        self.recorder = recorder
        self.mind.meet(person)
        self._kb_reader: KnowledgeBase | None = None
        self._suggested_for: str | None = None  # what the person said before a suggestion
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
            try:
                return self.commands[name.lower()](rest.strip())
            except KnowledgeError as exc:  # /kb, /why: the knowledge base is read-only, gone...
                return Output((f"(Cannot read the knowledge base: {exc}.)",))
        at = self.clock()
        reply = self.mind.hear(text, at)
        if "suggest" in reply.acts:
            self._suggested_for = text
        if self.recorder is not None:
            self.recorder.said(self.person, text, reply, at)
        return Output((f"Robot: {reply.text}",), reply=reply)

    def _user(self, name: str) -> Output:
        name = " ".join(name.split())[:100]
        if not name:
            return Output((f"You are talking as {self.person}. Use /user NAME to change.",))
        self.mind.meet(name)
        self._suggested_for = None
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
            seen = self.mind.perceive(key.lower(), value.strip().lower() or None)
            if self.recorder is not None:
                self.recorder.world(key.lower(), seen)
            lines.append(f"(The robot now perceives {key.lower()}={seen}.)" if seen
                         else f"(The robot no longer perceives {key.lower()}.)")
        return Output(tuple(lines))

    def _reader(self) -> KnowledgeBase:
        # A second, read-only view: WAL lets it read while the KB updater writes.
        if self._kb_reader is None:
            self._kb_reader = KnowledgeBase(self.mind.kb_url)
        return self._kb_reader

    def _kb(self, _rest: str) -> Output:
        return Output(tuple(list_triples(self._reader()).rstrip("\n").splitlines()))

    def _why(self, text: str) -> Output:
        if text:
            explained = why(self._reader(), text, self.mind.normaliser.key, resolve_decider())
            return Output(tuple(explained.rstrip("\n").splitlines()))
        reply = self.mind.explain_last()
        lines = [f"Robot: {reply.text}"]
        if self._suggested_for is not None and "explain" in reply.acts:
            explained = why(self._reader(), self._suggested_for, self.mind.normaliser.key,
                            resolve_decider())
            lines += explained.rstrip("\n").splitlines()
        return Output(tuple(lines), reply=reply)

    def _save(self, path: str) -> Output:
        if self.recorder is None:
            return Output(("Recording is not available.",))
        if not path:
            return Output(("Use /save FILE, e.g. /save my_dialogue.yaml",))
        try:
            written = self.recorder.save(path)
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
