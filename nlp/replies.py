"""The robot's replies: text plus the dialogue acts it performs."""

from __future__ import annotations

from dataclasses import dataclass

from apprentice.knowledge.records import Concept
from apprentice.nlp.script import Script


@dataclass(frozen=True)
class Reply:
    """One reply of the robot.

    Attributes:
        text: what the robot says.
        acts: the dialogue acts the reply performs, in order.
        problem, cause, solution: the concepts a suggest/tell/explain reply used.
        triple_id: the triple those concepts come from.
    """

    text: str
    acts: tuple[str, ...]
    problem: Concept | None = None
    cause: Concept | None = None
    solution: Concept | None = None
    triple_id: int | None = None

    @property
    def silent(self) -> bool:
        """True when the robot says nothing."""
        return not self.text


class ReplyBuilder:
    """Collects the prompts of one reply."""

    def __init__(self, definition: Script) -> None:
        self.script = definition
        self.reset()

    def reset(self) -> None:
        """Start a new reply."""
        self._texts: list[str] = []
        self._acts: list[str] = []
        self._concepts: tuple[Concept | None, Concept | None, Concept | None, int | None] = (
            None, None, None, None)

    def say(self, prompt: str, **slots: str) -> None:
        """Add a prompt, its slots filled, and its act."""
        text, act = self.script.prompt(prompt, **slots)
        self._texts.append(text[:1].upper() + text[1:])
        if act not in self._acts:
            self._acts.append(act)

    def concepts(self, problem: Concept | None, cause: Concept | None,
                 solution: Concept | None, triple_id: int | None) -> None:
        """Record the concepts the reply is about."""
        self._concepts = (problem, cause, solution, triple_id)

    def build(self) -> Reply:
        """The reply collected so far."""
        problem, cause, solution, triple_id = self._concepts
        return Reply(" ".join(self._texts), tuple(self._acts), problem, cause, solution,
                     triple_id)
