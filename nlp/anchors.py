"""Anchors: the words without which a set of Matcher patterns cannot match.

spaCy's Matcher walks every pattern over every token, and patterns with gaps ("drink ... bleach")
cost it most. Each pattern here needs at least one token whose lemma is one of a few words (its
anchor: the rarest required step). A doc holding no anchor word of any pattern cannot match,
so the Matcher is not run on it; a doc holding one is matched as before, by the Matcher over all
its patterns. Most of what people say holds no anchor, and the answer is the same either way.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from spacy.lang.en.stop_words import STOP_WORDS
from spacy.tokens import Doc, Span

__all__ = ["Anchors"]

# A step with one of these operators (or none) must match at least one token.
REQUIRED = (None, "+")


class Anchors:
    """The anchor lemmas of some patterns; `absent(doc)` says when none can match."""

    def __init__(self, patterns: Iterable[Sequence[Mapping[str, Any]]]) -> None:
        words: set[str] = set()
        self.always = False  # some pattern has no anchor: every doc must be matched
        for pattern in patterns:
            anchor = _anchor(pattern)
            if anchor is None:
                self.always = True
            else:
                words |= anchor
        self.words = frozenset(words)

    def absent(self, doc: Doc | Span) -> bool:
        """True when no pattern can match: no token's lemma is an anchor."""
        if self.always:
            return False
        words = self.words
        return not any(token.lemma_ in words for token in doc)


def _anchor(pattern: Sequence[Mapping[str, Any]]) -> frozenset[str] | None:
    """The lemmas one required step of the pattern allows (the fewest, avoiding steps of
    everyday words such as "be" or "it"), if some required step names its lemmas."""
    best: frozenset[str] | None = None
    for step in pattern:
        if step.get("OP") not in REQUIRED:
            continue
        lemma = step.get("LEMMA")
        if isinstance(lemma, str):
            found = frozenset({lemma})
        elif isinstance(lemma, Mapping) and set(lemma) == {"IN"}:
            found = frozenset(lemma["IN"])
        else:
            continue
        if best is None or _cost(found) < _cost(best):
            best = found
    return best


def _cost(words: frozenset[str]) -> tuple[bool, int]:
    """How often a step of these lemmas holds in what people say: everyday words first."""
    return (any(word.lower() in STOP_WORDS for word in words), len(words))
