"""Context extraction: which contexts an utterance is about, and what it says of the situation.

Tags, situation words and activities are lexicons in data/contexts.yaml, matched on both the
lower-case text and the lemmas with spaCy's PhraseMatcher, so "raining", "rained" and "rain" all
count.
"""

from __future__ import annotations

from dataclasses import dataclass

from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc
from spacy.vocab import Vocab

from apprentice.nlp.analysis import Analysis
from apprentice.nlp.lexicon import ContextLexicon, context_lexicon

PERSONAL = frozenset({"i", "you", "we", "he", "she", "they", "me", "my"})


# Verbs of a situation ending: said of it, it no longer holds ("the rain's stopped").
EASED = frozenset({"stop", "ease", "clear", "pass", "end", "lift", "die", "finish"})

@dataclass(frozen=True)
class ContextReading:
    """What the context extractor found in one utterance.

    Attributes:
        tags: context tags the utterance is about (weather, going_out, ...).
        situation: (key, value) pairs the utterance says hold now ("It is raining": weather=rain).
        activities: what the person says they are doing or about to do (going_out).
    """

    tags: tuple[str, ...] = ()
    situation: tuple[tuple[str, str], ...] = ()
    activities: tuple[str, ...] = ()


class ContextExtractor:
    """Tags utterances with contexts, situation updates and activities."""

    def __init__(self, vocab: Vocab, lexicon: ContextLexicon | None = None) -> None:
        self.lexicon = lexicon or context_lexicon()
        self.vocab = vocab
        self._by_text = PhraseMatcher(vocab, attr="LOWER")
        self._by_lemma = PhraseMatcher(vocab, attr="LEMMA")
        for tag, words in self.lexicon.tags.items():
            self._add(f"tag:{tag}", words)
        for key, values in self.lexicon.situation.items():
            for value, words in values.items():
                self._add(f"situation:{key}={value}", words)
        for activity, words in self.lexicon.activities.items():
            self._add(f"activity:{activity}", words)
        self._add("indoors", self.lexicon.indoors)

    def _add(self, label: str, phrases: tuple[str, ...]) -> None:
        """One family of patterns: each phrase matches by lower-case text or by lemma."""
        docs = [Doc(self.vocab, words=phrase.split(), lemmas=phrase.split()) for phrase in phrases]
        self._by_text.add(label, docs)
        self._by_lemma.add(label, docs)

    def extract(self, analysis: Analysis) -> ContextReading:
        """Read the contexts of an analysed utterance."""
        if not analysis.tokens:
            return ContextReading()
        words = [text for text, _ in analysis.tokens]
        doc = Doc(self.vocab, words=words, lemmas=[lemma for _, lemma in analysis.tokens])
        labels = sorted({self.vocab.strings[match_id]
                         for matcher in (self._by_text, self._by_lemma)
                         for match_id, _, _ in matcher(doc)})
        tags = tuple(label.split(":", 1)[1] for label in labels if label.startswith("tag:"))
        eased = not analysis.problem and any(lemma in EASED for _, lemma in analysis.tokens)
        if analysis.negated or analysis.kind == "question" or analysis.over or eased:
            # "It is not raining" says nothing certain, nor does "Is it raining?"; "The rain's
            # stopped" says it is no longer so.
            return ContextReading(tags=tags)
        if analysis.subject in PERSONAL or "indoors" in labels:
            # "I am freezing" is how a person feels, "freezing in here" how the place is:
            # neither is the weather of the day.
            situation: tuple[tuple[str, str], ...] = ()
        else:
            situation = tuple(tuple(label.split(":", 1)[1].split("=", 1))  # type: ignore[misc]
                              for label in labels if label.startswith("situation:"))
        activities = tuple(label.split(":", 1)[1] for label in labels
                           if label.startswith("activity:"))
        return ContextReading(tags=tags, situation=situation, activities=activities)
