"""The dialogue definition of data/dialogue.yaml: prompts, their acts, states and transitions."""

from __future__ import annotations

import functools
import string
from dataclasses import dataclass
from typing import Any

from apprentice.nlp.lexicon import LexiconError, _load_yaml

EVENTS = ("unclear", "empty", "thanks", "greeting", "goodbye", "why", "how_are_you",
          "who_are_you", "help", "status", "ask_solution", "ask_about", "ask_everything",
          "yes", "no", "dont_know", "complaint", "problem", "advice", "lack", "negated",
          "content", "other")


@dataclass(frozen=True)
class Transition:
    """What an event does in a state: say a prompt and go to a state, or run an action."""

    say: str | None = None
    then: str | None = None
    do: str | None = None
    reprompt: bool = False  # after saying, repeat the state's question


@dataclass(frozen=True)
class Script:
    """The whole dialogue definition."""

    prompts: dict[str, str]
    acts: dict[str, str]
    general: dict[str, Transition]
    states: dict[str, dict[str, Transition]]
    state_prompts: dict[str, str]

    def transition(self, state: str, event: str) -> Transition:
        """The transition for an event in a state, falling back to the general rules."""
        return self.states[state].get(event) or self.general[event]

    def prompt(self, name: str, **slots: str) -> tuple[str, str]:
        """(text, act) of a prompt with its slots filled."""
        return self.prompts[name].format(**slots), self.acts[name]


def _transition(raw: Any, where: str, prompts: dict[str, str]) -> Transition:
    if not isinstance(raw, dict) or not set(raw) <= {"say", "then", "do", "reprompt"}:
        raise LexiconError(f"{where}: a transition is a mapping of say/then/do/reprompt")
    if ("do" in raw) == ("say" in raw):
        raise LexiconError(f"{where}: a transition either says a prompt or does an action")
    if "say" in raw and raw["say"] not in prompts:
        raise LexiconError(f"{where}: unknown prompt {raw['say']!r}")
    return Transition(say=raw.get("say"), then=raw.get("then"), do=raw.get("do"),
                      reprompt=bool(raw.get("reprompt", False)))


def _events(raw: Any, where: str, prompts: dict[str, str]) -> dict[str, Transition]:
    table = {}
    for key, value in (raw or {}).items():
        event = "yes" if key is True else "no" if key is False else str(key)
        if event not in EVENTS:
            raise LexiconError(f"{where}: unknown event {event!r}")
        table[event] = _transition(value, f"{where}.{event}", prompts)
    return table


@functools.cache
def script() -> Script:
    """The dialogue definition, validated: every prompt has an act, every target exists."""
    doc, where = _load_yaml("dialogue.yaml"), "data/dialogue.yaml"
    prompts = {str(k): str(v) for k, v in doc["prompts"].items()}
    acts = {str(k): str(v) for k, v in doc["acts"].items()}
    missing = set(prompts) - set(acts)
    if missing:
        raise LexiconError(f"{where}: prompts without an act: {sorted(missing)}")
    general = _events(doc["general"], f"{where}:general", prompts)
    if set(EVENTS) - set(general):
        raise LexiconError(f"{where}:general must handle {sorted(set(EVENTS) - set(general))}")
    states, state_prompts = {}, {}
    for name, body in doc["states"].items():
        body = body or {}
        states[name] = _events(body.get("events"), f"{where}:states.{name}", prompts)
        if "prompt" in body:
            state_prompts[name] = str(body["prompt"])
    for table in [general, *states.values()]:
        for t in table.values():
            if t.then is not None and t.then not in states:
                raise LexiconError(f"{where}: unknown state {t.then!r}")
    for name, text in prompts.items():
        for _, field, _, _ in string.Formatter().parse(text):
            if field is not None and not field.isidentifier():
                raise LexiconError(f"{where}:prompts.{name}: bad slot {field!r}")
    return Script(prompts, acts, general, states, state_prompts)
