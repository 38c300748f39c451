"""The example knowledge (Max, Tina, the rain scenario and its chain), taught through the real API.

A plain module rather than conftest, so tests can import its helpers by a unique name.
"""

from __future__ import annotations

import re
from datetime import datetime

from knowledge import Concept, KnowledgeBase, Teaching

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
        {"problem": Concept("freeze", "freezing"), "cause": Concept("cold get", "get cold"),
         "solution": Concept("coat wear", "wear a coat")}, ("temperature",))}
    kb.confirm(ids["coat"], "Tina", TINA_DAY)
    ids["umbrella"] = say_and_teach(
        kb, "Ann", MAX_DAY.replace(hour=11),
        {"problem": "It is raining.", "cause": "You get wet.",
         "solution": "Take an umbrella."},
        {"problem": Concept("rain", "rain"), "cause": Concept("get wet", "get wet"),
         "solution": Concept("take umbrella", "take an umbrella")}, ("weather",))
    ids["tea"] = say_and_teach(
        kb, "Bob", TINA_DAY.replace(hour=9),
        {"problem": "Getting wet.", "cause": "I will catch a cold.",
         "solution": "Drink hot tea."},
        {"problem": Concept("get wet", "get wet"), "cause": Concept("catch cold", "catch a cold"),
         "solution": Concept("drink hot tea", "drink hot tea")}, ("weather",))
    return ids
