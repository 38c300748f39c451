"""Language learned from conversation: a phrase close to a known concept, and what it means.

A phrase whose key no knowledge has may still mean a concept the robot knows: "I'm parky" when
it knows about being cold. The measure is WordNet's, derived once into data/wordnet.yaml
(`close:`): a word of a canonical word's senses, or of their "similar to" satellites, that is
kept apart from it (freezing is not just cold). Only such a word, replaced by its canonical
word, can make a known problem's key, so the robot never asks about unrelated things; it asks
("Do you mean like being cold?") instead of guessing, and a yes is stored
(`KnowledgeBase.learn_meaning`), so the next person who says it meets the known concept.
"""

from __future__ import annotations

from apprentice.nlp.concepts import LINKING
from apprentice.nlp.lexicon import lexicon


def close_keys(key: str) -> list[str]:
    """The keys a phrase's key may mean: each word close to a canonical word replaced by it
    ("parky" -> "cold", "foot parky" -> "cold foot"), and without a linking verb the tagger
    kept ("feel shivery" -> "cold", as "I feel cold" keys). A negated key has none: "I am not
    parky" is no problem to check."""
    words = key.split()
    if "not" in words:
        return []
    close = lexicon().close
    keys = []
    for i, word in enumerate(words):
        canonical = close.get(word)
        if canonical is not None:
            replaced = {*words[:i], canonical, *words[i + 1:]}
            keys.append(" ".join(sorted(replaced)))
            if replaced & LINKING and replaced - LINKING:
                keys.append(" ".join(sorted(replaced - LINKING)))
    return keys
