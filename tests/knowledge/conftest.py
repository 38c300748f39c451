"""Fixtures: real SQLite knowledge bases holding the example knowledge, taught through the API.

Helpers are fixtures rather than importable modules, so the tests work under any pytest import
mode (the suite runs with --import-mode=importlib, where test folders are not on sys.path).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from datetime import datetime
from pathlib import Path

import pytest

from apprentice.knowledge import Concept, KnowledgeBase, Teaching
from apprentice.nlp.inflection import concept

MAX_DAY = datetime(2026, 12, 14, 10, 0)
TINA_DAY = datetime(2026, 12, 15, 16, 30)

# A stand-in for the dialogue's normaliser (nlp is written by others at the same time): it
# keeps content words, maps a few inflections to their lemma and sorts them, like the real keys.
_LEMMAS = {"freezing": "freeze", "froze": "freeze", "raining": "rain", "rains": "rain",
           "getting": "get", "got": "get", "wet": "wet", "catching": "catch", "wearing": "wear"}
_STOP = {"i", "am", "it", "is", "so", "a", "an", "the", "will", "to", "by", "be", "you", "are"}


def simple_normalise(text: str) -> str | None:
    """Text -> canonical key: sorted content lemmas ("I am freezing" -> "freeze")."""
    words = [w for w in re.findall(r"[a-z]+", text.lower()) if w not in _STOP]
    lemmas = sorted(_LEMMAS.get(w, w) for w in words)
    return " ".join(lemmas) or None


# Concepts are made as the language floor makes them (`nlp.inflection.concept`): with the label
# lists and graphs show ("raining").


def say_and_teach(kb: KnowledgeBase, person: str, at: datetime, lines: dict[str, str],
                  concepts: dict[str, Concept | None], contexts: tuple[str, ...] = ()) -> int:
    """Log what a person said for each part and teach the triple it makes; returns its id."""
    conversation = kb.start_conversation(person, at)
    said = tuple((part, kb.log(conversation, person, text, ["inform"], at))
                 for part, text in lines.items())
    record = kb.teach(Teaching(
        person=person, problem=concepts["problem"], cause=concepts["cause"],  # type: ignore[arg-type]
        solution=concepts.get("solution"), at=at, contexts=contexts,
        surfaces=tuple(lines.items()), said=said))
    return record.id


def teach_examples(kb: KnowledgeBase) -> dict[str, int]:
    """Max's freezing lesson with Tina's thanks, the rain scenario and its chain."""
    ids = {"coat": say_and_teach(
        kb, "Max", MAX_DAY,
        {"problem": "It is freezing.", "cause": "I will get cold.",
         "solution": "By wearing a coat."},
        {"problem": concept("freeze", "freezing"), "cause": concept("cold get", "get cold"),
         "solution": concept("coat wear", "wear a coat")}, ("temperature",))}
    kb.confirm(ids["coat"], "Tina", TINA_DAY)
    ids["umbrella"] = say_and_teach(
        kb, "Ann", MAX_DAY.replace(hour=11),
        {"problem": "It is raining.", "cause": "You get wet.",
         "solution": "Take an umbrella."},
        {"problem": concept("rain", "rain"), "cause": concept("get wet", "get wet"),
         "solution": concept("take umbrella", "take an umbrella")}, ("weather",))
    ids["tea"] = say_and_teach(
        kb, "Bob", TINA_DAY.replace(hour=9),
        {"problem": "Getting wet.", "cause": "I will catch a cold.",
         "solution": "Drink hot tea."},
        {"problem": concept("get wet", "get wet"), "cause": concept("catch cold", "catch a cold"),
         "solution": concept("drink hot tea", "drink hot tea")}, ("weather",))
    return ids


PROBLEMS = ["noise", "crowd", "hunger", "thirst", "rain", "heat", "queue", "dark", "wind",
            "boredom"]
CAUSES = ["get a headache", "get lost", "feel weak", "get tired", "get wet", "sweat",
          "miss the bus", "trip over", "catch a cold", "get grumpy"]
SOLUTIONS = ["wear earplugs", "use the map", "eat a sandwich", "drink water", "take an umbrella",
             "buy an ice cream", "come back later", "use a torch", "wear a scarf",
             "visit the arcade"]
PEOPLE = ["Max", "Tina", "Ann", "Bob", "Chen", "Dana", "Eli"]
CONTEXTS = ["weather", "temperature", "shopping", "going_out", "health"]


def key_of(phrase: str) -> str:
    """A canonical key the way the normaliser makes them: sorted content words."""
    return " ".join(sorted(w for w in phrase.split() if w not in _STOP))


def teach_many(kb: KnowledgeBase, count: int = 50) -> None:
    """`count` distinct triples from seven people, with some chains through shared concepts."""
    for n in range(count):
        problem = PROBLEMS[n % len(PROBLEMS)]
        # Every fourth cause is another triple's problem, so chains appear.
        cause = PROBLEMS[(n + 3) % len(PROBLEMS)] if n % 4 == 3 else CAUSES[(n * 3) % len(CAUSES)]
        solution = f"{SOLUTIONS[(n * 7) % len(SOLUTIONS)]}" + (f" {n // 10}" if n >= 10 else "")
        at = MAX_DAY.replace(day=1 + n % 28, hour=8 + n % 10)
        kb.teach(Teaching(
            person=PEOPLE[n % len(PEOPLE)], at=at,
            problem=concept(key_of(problem), problem), cause=concept(key_of(cause), cause),
            solution=concept(key_of(solution), solution),
            contexts=(CONTEXTS[n % len(CONTEXTS)],)))
        if n % 3 == 0:
            kb.confirm(n + 1, PEOPLE[(n + 2) % len(PEOPLE)], at.replace(minute=30))


@pytest.fixture
def normalise() -> Callable[[str], str | None]:
    """The stand-in normaliser."""
    return simple_normalise


@pytest.fixture
def db_path(tmp_path: Path) -> Path:
    """Where a test's knowledge base lives: a real SQLite file."""
    return tmp_path / "knowledge.sqlite"


@pytest.fixture
def kb(db_path: Path) -> Iterator[KnowledgeBase]:
    """A knowledge base holding the example knowledge."""
    base = KnowledgeBase(str(db_path))
    teach_examples(base)
    yield base
    base.close()


@pytest.fixture
def many_kb(tmp_path: Path) -> Iterator[KnowledgeBase]:
    """A knowledge base of fifty triples from seven people, with chains."""
    base = KnowledgeBase(str(tmp_path / "many.sqlite"))
    teach_many(base, 50)
    yield base
    base.close()


@pytest.fixture
def empty_kb(tmp_path: Path) -> Iterator[KnowledgeBase]:
    """A second, empty knowledge base (the robot knowledge is moved to)."""
    base = KnowledgeBase(str(tmp_path / "other.sqlite"))
    yield base
    base.close()
