"""The dialogue definition of data/dialogue.yaml, read and checked against the code.

The file holds everything the dialogue does: the events in the order they are tried, the
prompts and their dialogue acts, the states, every transition, and what follows each outcome of
each action. It is read with the project's one file reader (`knowledge.documents`), checked
against its schema, and then against the code that the data names (`Code`): the actions of
nlp/actions.py with their outcomes, the recognisers of nlp/events.py, the robot's signals and
the prompts other parts of the robot say. Every problem is one `DialogueFileError` (a
`DocumentError`, and a `LanguageError` as before) naming the file and the key path
(``states.ask_why.events.problem.do: unknown action 'learn_caus'``).
"""

from __future__ import annotations

import difflib
import functools
import string
from collections.abc import Collection, Iterator, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import Field, field_validator, model_validator

from apprentice.knowledge.documents import Schema, read_document, validate
from apprentice.knowledge.errors import DocumentError, LanguageError
from apprentice.knowledge.records import RELATIONS
from apprentice.nlp.actions import ACTIONS
from apprentice.nlp.events import RECOGNISERS, SIGNALS

QUOTE = "quote it: YAML reads a bare yes or no as true or false"

SAID_BY_CODE = ("failed", "suggest")
"""Prompts other parts of the robot say: the dialogue actor's apology, the body's suggestion."""


class DialogueFileError(DocumentError, LanguageError):
    """The dialogue definition is not valid (a file's error, and the language floor's)."""


class Transition(Schema):
    """What an event (or an action's outcome) does: say prompts and go on, or run an action.

    Attributes:
        say: The prompts said, in order (a single name is a list of one).
        then: The state that follows; without it the state stays.
        reprompt: After saying, ask the state's question again.
        do: The action that decides instead.
        outcomes: For this use of the action only, other transitions for some of its outcomes.
    """

    say: list[str] = Field(default_factory=list)
    then: str | None = None
    reprompt: bool = False
    do: str | None = None
    outcomes: dict[str, Transition] = Field(default_factory=dict)

    @field_validator("say", mode="before")
    @classmethod
    def _one_prompt(cls, value: Any) -> Any:
        if isinstance(value, str):
            return [value]
        if not isinstance(value, list):
            raise ValueError("expected a prompt's name or a list of them")
        return value

    @model_validator(mode="after")
    def _one_kind(self) -> Transition:
        if self.do is not None and (self.say or self.then is not None or self.reprompt):
            raise ValueError("a transition either says and goes on (say, then, reprompt) or "
                             "runs an action (do), not both")
        if self.do is None and self.outcomes:
            raise ValueError("outcomes belong to a transition that runs an action (do)")
        if self.do is None and not (self.say or self.then is not None or self.reprompt):
            raise ValueError("an empty transition: give say, then or reprompt, or do")
        return self


class State(Schema):
    """A state of the dialogue.

    Attributes:
        prompt: The question the state asks (said again on `reprompt`); a state with one looks
            events up in `asking` before `general`.
        forgets: Entering it forgets the half-learned parts (not the last suggestion).
        events: This state's own transitions, by event.
    """

    prompt: str | None = None
    forgets: bool = False
    events: dict[str, Transition] = Field(default_factory=dict)


class Script(Schema):
    """The whole dialogue definition (the schema of data/dialogue.yaml)."""

    start: str
    events: list[str]
    signals: list[str]
    prompts: dict[str, str]
    acts: dict[str, str]
    general: dict[str, Transition]
    asking: dict[str, Transition] = Field(default_factory=dict)
    states: dict[str, State]
    actions: dict[str, dict[str, Transition]] = Field(default_factory=dict)

    def transition(self, state: str, event: str) -> Transition:
        """The transition for an event in a state: its own, then `asking`, then `general`."""
        here = self.states[state]
        found = here.events.get(event)
        if found is None and here.prompt is not None:
            found = self.asking.get(event)
        return found or self.general[event]

    def outcome(self, transition: Transition, outcome: str) -> Transition:
        """What follows an outcome of the action a transition runs."""
        assert transition.do is not None
        return transition.outcomes.get(outcome) or self.actions[transition.do][outcome]

    def prompt(self, name: str, **slots: str) -> tuple[str, str]:
        """(text, act) of a prompt with its slots filled.

        A prompt may have a variant for knowledge of one relation, named after it
        (`suggest_origin`): said instead when the slot `relation` is that relation, so that
        what the robot says fits what it learned ("If it comes from carrying heavy bags, ...").
        """
        variant = f"{name}_{slots.get('relation')}"  # "suggest_origin" for an origin
        if variant in self.prompts:
            name = variant
        return self.prompts[name].format(**slots), self.acts[name]


@dataclass(frozen=True)
class Code:
    """What the code provides that the definition names.

    Attributes:
        actions: Each action's name and the outcomes it can return.
        recognisers: The events that have a recogniser.
        signals: The events the robot raises itself.
        prompts: Prompts that code outside the definition says.
    """

    actions: Mapping[str, frozenset[str]]
    recognisers: frozenset[str]
    signals: frozenset[str]
    prompts: frozenset[str]


def shipped_code() -> Code:
    """The registries of this program: nlp/actions.py, nlp/events.py."""
    return Code({name: a.outcomes for name, a in ACTIONS.items()}, frozenset(RECOGNISERS),
                frozenset(SIGNALS), frozenset(SAID_BY_CODE))


def load_script(path: str | Path, code: Code | None = None) -> Script:
    """Read a dialogue definition and check it against its schema and `code`.

    Raises:
        DialogueFileError: (a DocumentError) For the first problem, with the file and its key
            path.
    """
    file = str(path)
    try:
        definition = validate(Script, read_document(path), file, {"string_type": QUOTE})
    except DocumentError as error:
        raise DialogueFileError(error.file, error.path, error.why, error.hint) from None
    _Checker(definition, code or shipped_code(), file).check()
    return definition


@functools.cache
def script() -> Script:
    """The shipped dialogue definition (data/dialogue.yaml), checked against the code."""
    return load_script(Path(str(resources.files("apprentice.data"))) / "dialogue.yaml")


class _Checker:
    """The checks across the file and against the code, in the order a reader fixes them."""

    def __init__(self, definition: Script, code: Code, file: str) -> None:
        self.d, self.code, self.file = definition, code, file

    def fail(self, path: str, why: str, hint: str | None = None) -> DialogueFileError:
        return DialogueFileError(self.file, path, why, hint)

    def check(self) -> None:
        self._events()
        self._prompts()
        self._states()
        for path, transition in self._transitions():
            self._transition(path, transition)
        self._actions()
        self._used()

    def _events(self) -> None:
        d, code = self.d, self.code
        for key, names, known, unknown, missing in (
                ("events", d.events, code.recognisers, "has no recogniser in nlp/events.py",
                 "has a recogniser in nlp/events.py but is not listed"),
                ("signals", d.signals, code.signals, "is not a signal the robot raises",
                 "is raised by the robot but not listed")):
            seen: set[str] = set()
            for i, name in enumerate(names):
                if name in seen:
                    raise self.fail(f"{key}[{i}]", f"the event {name!r} is listed twice")
                if name not in known:
                    raise self.fail(f"{key}[{i}]", f"the event {name!r} {unknown}",
                                    _near(name, known))
                seen.add(name)
            for name in sorted(set(known) - seen):
                raise self.fail(key, f"the event {name!r} {missing}")
        for key, table in self._tables():
            for event in table:
                if event not in d.events and event not in d.signals:
                    raise self.fail(f"{key}.{event}", f"unknown event {event!r}",
                                    _near(event, [*d.events, *d.signals]))
        unhandled = [e for e in [*d.events, *d.signals] if e not in d.general]
        if unhandled:
            raise self.fail("general",
                            f"must handle every event; missing: {', '.join(unhandled)}")

    def _prompts(self) -> None:
        d = self.d
        for name, text in d.prompts.items():
            if name not in d.acts:
                raise self.fail(f"acts.{name}", "the prompt has no dialogue act")
            try:
                fields = [f for _, f, _, _ in string.Formatter().parse(text) if f is not None]
            except ValueError as exc:
                raise self.fail(f"prompts.{name}", f"a bad slot: {exc}") from None
            for slot in fields:
                if not slot.isidentifier():
                    raise self.fail(f"prompts.{name}", f"a bad slot {{{slot}}}",
                                    "a slot is a name in braces, like {problem}")
        for name in d.acts:
            if name not in d.prompts:
                raise self.fail(f"acts.{name}", f"unknown prompt {name!r}",
                                _near(name, d.prompts))
        for name in sorted(self.code.prompts - set(d.prompts)):
            raise self.fail("prompts", f"the prompt {name!r} is missing (the code says it)")

    def _states(self) -> None:
        d = self.d
        if d.start not in d.states:
            raise self.fail("start", f"unknown state {d.start!r}", _near(d.start, d.states))
        for name, state in d.states.items():
            if state.prompt is not None and state.prompt not in d.prompts:
                raise self.fail(f"states.{name}.prompt", f"unknown prompt {state.prompt!r}",
                                _near(state.prompt, d.prompts))

    def _transition(self, path: str, t: Transition) -> None:
        d, actions = self.d, self.code.actions
        for i, prompt in enumerate(t.say):
            if prompt not in d.prompts:
                raise self.fail(f"{path}.say" + (f"[{i}]" if len(t.say) > 1 else ""),
                                f"unknown prompt {prompt!r}", _near(prompt, d.prompts))
        if t.then is not None and t.then not in d.states:
            raise self.fail(f"{path}.then", f"unknown state {t.then!r}", _near(t.then, d.states))
        if t.do is not None and t.do not in actions:
            raise self.fail(f"{path}.do", f"unknown action {t.do!r}", _near(t.do, actions))
        for outcome in t.outcomes:
            assert t.do is not None
            if outcome not in actions[t.do]:
                raise self.fail(f"{path}.outcomes.{outcome}",
                                f"the action {t.do!r} has no outcome {outcome!r}",
                                _near(outcome, actions[t.do]))

    def _actions(self) -> None:
        actions = self.code.actions
        for name, table in self.d.actions.items():
            if name not in actions:
                raise self.fail(f"actions.{name}", f"unknown action {name!r}",
                                _near(name, actions))
            for outcome in table:
                if outcome not in actions[name]:
                    raise self.fail(f"actions.{name}.{outcome}",
                                    f"the action never returns {outcome!r}",
                                    f"it returns: {', '.join(sorted(actions[name]))}")
            for outcome in sorted(actions[name] - set(table)):
                raise self.fail(f"actions.{name}", f"no transition for the outcome {outcome!r}")
        self._no_loops()

    def _no_loops(self) -> None:
        """An action's outcomes may run other actions, but never lead back to it."""
        follows = {name: {t.do for _, t in _walk(f"actions.{name}", table) if t.do}
                   for name, table in self.d.actions.items()}
        for start in follows:
            stack, seen = [start], set()
            while stack:
                for nxt in follows.get(stack.pop(), ()):
                    if nxt == start:
                        raise self.fail(f"actions.{start}",
                                        f"its outcomes lead back to the action {start!r}")
                    if nxt not in seen:
                        seen.add(nxt)
                        stack.append(nxt)

    def _used(self) -> None:
        d = self.d
        every = [t for _, t in self._transitions()]
        run = {t.do for t in every if t.do}
        for name in self.code.actions:
            if name not in run:
                raise self.fail(f"actions.{name}" if name in d.actions else "actions",
                                f"the action {name!r} (nlp/actions.py) is run by no transition")
            if name not in d.actions:
                raise self.fail("actions", f"what follows the outcomes of {name!r} is missing")
        said = {p for t in every for p in t.say} | self.code.prompts
        said |= {s.prompt for s in d.states.values() if s.prompt}
        said |= {f"{p}_{relation}" for p in said for relation in RELATIONS}  # variants
        for name in d.prompts:
            if name not in said:
                raise self.fail(f"prompts.{name}", "no transition says this prompt")
        entered = {t.then for t in every if t.then} | {d.start}
        for name in d.states:
            if name not in entered:
                raise self.fail(f"states.{name}", "no transition goes to this state")

    def _tables(self) -> Iterator[tuple[str, Mapping[str, Transition]]]:
        yield "general", self.d.general
        yield "asking", self.d.asking
        for name, state in self.d.states.items():
            yield f"states.{name}.events", state.events

    def _transitions(self) -> Iterator[tuple[str, Transition]]:
        """Every transition with its key path, outcome tables and nested outcomes included."""
        for key, table in self._tables():
            yield from _walk(key, table)
        for name, table in self.d.actions.items():
            yield from _walk(f"actions.{name}", table)


def _walk(key: str, table: Mapping[str, Transition]) -> Iterator[tuple[str, Transition]]:
    for name, transition in table.items():
        yield f"{key}.{name}", transition
        yield from _walk(f"{key}.{name}.outcomes", transition.outcomes)


def _near(name: str, known: Collection[str]) -> str | None:
    close = difflib.get_close_matches(name, list(known), n=1)
    return f"did you mean {close[0]!r}?" if close else None
