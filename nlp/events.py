"""What an utterance is to the dialogue: the recognisers of the events of data/dialogue.yaml.

The data lists the events in the order they are tried; the first whose recogniser holds is the
utterance's event. Each recogniser is registered here under its event's name, and the definition
is checked against this registry when it is loaded (an event without a recogniser, or a
recogniser the data does not list, is an error). Signals are the events the robot itself raises,
outside an utterance (the console's /why, a suggestion the body made).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from apprentice.knowledge.errors import LanguageError
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.lexicon import lexicon

Recogniser = Callable[[Analysis, str], bool]
"""Does the analysed utterance count as the named event?"""

RECOGNISERS: dict[str, Recogniser] = {}
"""Every recogniser, by the event it recognises."""

EXPLAIN_LAST = "explain_last"
ADOPTED = "adopted"
SIGNALS = (EXPLAIN_LAST, ADOPTED)
"""The events the robot raises: the console's /why; the body made a suggestion."""


def recognises(*events: str) -> Callable[[Recogniser], Recogniser]:
    """Register a recogniser for `events` (it is told which one is being tried)."""
    def register(test: Recogniser) -> Recogniser:
        for event in events:
            if event in RECOGNISERS:
                raise ValueError(f"the event {event!r} has two recognisers")
            RECOGNISERS[event] = test
        return test
    return register


def classify(analysis: Analysis, order: Iterable[str]) -> str:
    """The first event in `order` whose recogniser holds for the utterance."""
    for event in order:
        if RECOGNISERS[event](analysis, event):
            return event
    raise LanguageError(f"no dialogue event fits the utterance {analysis.text[:80]!r}")


@recognises("unsafe")
def _unsafe(a: Analysis, _event: str) -> bool:
    """Harmful, insulting or private: declined, never learned. A swear word that only vents
    ("Ah, for feck's sake.") says nothing to learn or repeat: it is asked about like any
    complaint."""
    if a.unsafe is not None and a.unsafe.category == "profanity" and a.complaint and \
            a.content is None and a.kind == "statement":
        return False
    return a.unsafe is not None


@recognises("truncated")
def _truncated(a: Analysis, _event: str) -> bool:
    return a.truncated  # nothing is learned from a cut sentence; it is asked again


@recognises("symbols")
def _symbols(a: Analysis, _event: str) -> bool:
    """Unreadable, and mostly symbols or code-like ("#@!%", "DROP TABLE ...;")."""
    return a.kind == "unclear" and (
        any(p.search(a.text) for p in lexicon().code_like)
        or sum(not (ch.isalnum() or ch.isspace()) for ch in a.text) > len(a.text) / 4)


@recognises("empty", "unclear", "retracted")
def _kind(a: Analysis, event: str) -> bool:
    return a.kind == event


@recognises("thanks_goodbye")
def _thanks_goodbye(a: Analysis, _event: str) -> bool:
    return a.kind == "thanks" and a.farewell and not (a.content and a.problem)  # "Thanks, bye!"


@recognises("thanks", "greeting", "goodbye")
def _formula(a: Analysis, event: str) -> bool:
    return a.kind == event and not (a.content and a.problem)  # "Thanks, but I don't have one"


@recognises("why", "how_are_you", "who_are_you", "help", "status", "another")
def _social(a: Analysis, event: str) -> bool:
    return a.kind == "social" and a.social == event


@recognises("ask_solution", "ask_about", "ask_everything")
def _question(a: Analysis, event: str) -> bool:
    return a.kind == "question" and a.question == event


@recognises("yes")
def _yes(a: Analysis, _event: str) -> bool:
    return a.answer == "yes" and a.content is None  # "yes, by wearing a coat" is content


@recognises("no", "dont_know")
def _answer(a: Analysis, event: str) -> bool:
    """A no or a don't-know; one that goes on to state a trouble ("I don't know, my feet
    hurt.") is that trouble."""
    return a.answer == event and not (event == "dont_know" and a.content and a.problem)


@recognises("lesson")
def _lesson(a: Analysis, _event: str) -> bool:
    return a.lesson is not None  # "When it snows, the pavement gets slippery, so wear boots"


@recognises("complaint")
def _complaint(a: Analysis, _event: str) -> bool:
    return a.content is None and a.complaint


@recognises("other")
def _no_content(a: Analysis, _event: str) -> bool:
    return a.content is None


@recognises("lack")
def _lack(a: Analysis, _event: str) -> bool:
    return a.content is not None and a.problem and a.lack


@recognises("problem")
def _problem(a: Analysis, _event: str) -> bool:
    return a.content is not None and a.problem


@recognises("unsure")
def _unsure(a: Analysis, _event: str) -> bool:
    return a.content is not None and a.maybe_problem


@recognises("advice")
def _advice(a: Analysis, _event: str) -> bool:
    return a.content is not None and a.advice


@recognises("negated")
def _negated(a: Analysis, _event: str) -> bool:
    return a.content is not None and a.negated


@recognises("content")
def _content(a: Analysis, _event: str) -> bool:
    return a.content is not None
