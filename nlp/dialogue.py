"""The knowledge-building dialogue: a state machine that follows data/dialogue.yaml.

`LearningDialogue` is a plain class: it holds the state of one conversation and talks to the
rest of the mind only through a `Memory` (teach, confirm, reason...). The dialogue actor gives it
one that asks other actors; tests give it one over a real knowledge base, without threads.

Everything it does is in the definition (nlp/script.py): an utterance is classified into the
first event whose recogniser holds (nlp/events.py), the state's transition for that event says
prompts and goes on, or runs an action (nlp/actions.py) whose outcome the definition maps to the
next transition. No state is named here.
"""

from __future__ import annotations

from collections.abc import Mapping
from datetime import datetime

from apprentice.nlp.actions import ACTIONS
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.context import ContextReading
from apprentice.nlp.events import ADOPTED, EXPLAIN_LAST, classify
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.replies import Reply, ReplyBuilder
from apprentice.nlp.script import Script, Transition, script
from apprentice.nlp.talk import Memory, Part, Slots, Talk, Turn
from apprentice.rules.reasoner import Suggestion

__all__ = ["LearningDialogue", "Memory", "Part", "Slots", "Turn"]


class LearningDialogue:
    """One conversation with one person, turning complaints into knowledge and back."""

    def __init__(self, person: str, memory: Memory, definition: Script | None = None,
                 robot: str | None = None) -> None:
        self.script = definition or script()
        self.talk = Talk(person, memory, robot)
        self.state = self.script.start
        self.out = ReplyBuilder(self.script)

    @property
    def person(self) -> str:
        """Who the robot is talking with."""
        return self.talk.person

    # -- entry points ----------------------------------------------------------------------

    def respond(self, analysis: Analysis, reading: ContextReading, at: datetime,
                said: int | None = None) -> Reply:
        """The robot's reply to one analysed utterance."""
        self.talk.begin(Turn(analysis, reading, at, said))
        self.out.reset()
        for context, value in reading.situation:
            self.talk.memory.observe(context, value, at)
        self._follow(self.script.transition(self.state, classify(analysis, self.script.events)))
        return self.out.build()

    def explain_last(self) -> Reply:
        """Explain the last suggestion (the console's /why): the signal `explain_last`."""
        self.out.reset()
        self._follow(self.script.transition(self.state, EXPLAIN_LAST))
        return self.out.build()

    def adopt(self, suggestion: Suggestion) -> None:
        """Another part of the robot (its body) made this suggestion: thanks now confirm it,
        "Why?" explains it and "No" rejects it, as if the dialogue had said it (the signal
        `adopted`; nothing is said)."""
        self.talk.adopt(suggestion)
        self._follow(self.script.transition(self.state, ADOPTED))
        self.out.reset()  # the next reply starts afresh

    # -- mechanics -------------------------------------------------------------------------

    def _follow(self, transition: Transition, words: Mapping[str, str] | None = None) -> None:
        """Run a transition: an action and what follows its outcomes, or prompts and a state."""
        if transition.do is not None:
            for outcome in ACTIONS[transition.do](self.talk):
                if outcome.about is not None:
                    self.out.concepts(*outcome.about)
                self._follow(self.script.outcome(transition, outcome.name), outcome.words)
            return
        for prompt in transition.say:
            self.out.say(prompt, **{**self._words(), **(words or {})})
        if transition.then is not None:
            self._enter(transition.then)
        if transition.reprompt:
            self._reprompt()

    def _enter(self, state: str) -> None:
        self.state = state
        if self.script.states[state].forgets:
            self.talk.forget()

    def _reprompt(self) -> None:
        """Ask the state's question again, if it asks one."""
        prompt = self.script.states[self.state].prompt
        if prompt is not None:
            self.out.say(prompt, **self._words())

    def _words(self) -> dict[str, str]:
        """Slot words any prompt may use: what was gathered, and the length limit."""
        return {**self.talk.words(), "limit": str(lexicon().max_chars)}
