"""Anchors: the words without which a set of Matcher patterns cannot match.

spaCy's Matcher walks every pattern over every token, and patterns with gaps ("drink ... bleach")
cost it most. Each pattern here needs at least one token whose lemma (or lower-case text) is one
of a few words: its anchor, the rarest step it requires. A doc holding no anchor word of any
pattern cannot match, so the Matcher is not run on it; a doc holding one is matched as before,
by the Matcher over all its patterns. Most of what people say holds no anchor, and the answer
is the same either way.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from spacy.lang.en.stop_words import STOP_WORDS
from spacy.tokens import Doc, Span

__all__ = ["Anchors"]

# A step with one of these operators (or none) must match at least one token.
REQUIRED = (None, "+")
ATTRIBUTES = ("LEMMA", "LOWER")  # what an anchor step may name its words by


class Anchors:
    """The anchor words of some patterns; `absent(doc)` says when none can match."""

    def __init__(self, patterns: Iterable[Sequence[Mapping[str, Any]]]) -> None:
        found: dict[str, set[str]] = {attribute: set() for attribute in ATTRIBUTES}
        self.always = False  # some pattern has no anchor: every doc must be matched
        for pattern in patterns:
            anchor = _anchor(pattern)
            if anchor is None:
                self.always = True
            else:
                found[anchor[0]] |= anchor[1]
        self.lemmas, self.lowers = frozenset(found["LEMMA"]), frozenset(found["LOWER"])

    def absent(self, doc: Doc | Span) -> bool:
        """True when no pattern can match: no token's lemma or lower-case text is an anchor."""
        if self.always:
            return False
        lemmas, lowers = self.lemmas, self.lowers
        return not any(token.lemma_ in lemmas or token.lower_ in lowers for token in doc)


def _anchor(pattern: Sequence[Mapping[str, Any]]) -> tuple[str, frozenset[str]] | None:
    """The attribute and words of one required step of the pattern (the fewest, avoiding steps
    of everyday words such as "be" or "it"), if some required step names its words."""
    best: tuple[str, frozenset[str]] | None = None
    for step in pattern:
        if step.get("OP") not in REQUIRED:
            continue
        for attribute in ATTRIBUTES:
            value = step.get(attribute)
            if isinstance(value, str):
                words = frozenset({value})
            elif isinstance(value, Mapping) and set(value) == {"IN"}:
                words = frozenset(value["IN"])
            else:
                continue
            if best is None or _cost(words) < _cost(best[1]):
                best = (attribute, words)
    return best


def _cost(words: frozenset[str]) -> tuple[bool, int]:
    """How often a step of these words holds in what people say: everyday words first."""
    return (any(word.lower() in STOP_WORDS for word in words), len(words))
