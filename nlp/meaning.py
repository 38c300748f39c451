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

from collections.abc import Iterable, Mapping

from apprentice.knowledge.records import Concept, Equivalence
from apprentice.nlp.concepts import LINKING
from apprentice.nlp.lexicon import lexicon


class Meanings:
    """What the learned phrases mean, held in memory, so a turn looks a phrase up without a
    database read (every problem a person states is looked up).

    Kept fresh by whoever writes or follows the knowledge base (`actors.kb.Follower`): `learned`
    after this robot commits one, `load` when the change feed shows another process changed
    them (`kb forget --word`, another robot). Readers on other threads need no lock: each
    change replaces the whole mapping, so a reader sees the old one or the new one.
    """

    def __init__(self, equivalences: Iterable[Equivalence] = ()) -> None:
        self._by_key: Mapping[str, Concept] = {}
        self.load(equivalences)

    def get(self, phrase_key: str) -> Concept | None:
        """The known concept a phrase was learned to mean, if any."""
        return self._by_key.get(phrase_key)

    def load(self, equivalences: Iterable[Equivalence]) -> None:
        """Hold exactly these phrases (oldest first: a phrase keeps what it meant first)."""
        by_key: dict[str, Concept] = {}
        for equivalence in equivalences:
            by_key.setdefault(equivalence.phrase_key, equivalence.concept)
        self._by_key = by_key

    def learned(self, equivalence: Equivalence) -> None:
        """One phrase was committed (a phrase already held keeps its meaning, as stored)."""
        if equivalence.phrase_key not in self._by_key:
            self._by_key = {**self._by_key, equivalence.phrase_key: equivalence.concept}

    def __len__(self) -> int:
        return len(self._by_key)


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
