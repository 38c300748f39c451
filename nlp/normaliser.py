"""The one normaliser: any phrase to its canonical concept key.

The dialogue, the suite runner's `problem`/`cause`/`solution` checks, `kb why` and
`graph --around` all use it, so "It is freezing", "I am freezing" and "freezing" are one concept
everywhere.
"""

from __future__ import annotations

from spacy.language import Language

from apprentice.knowledge.records import Concept
from apprentice.nlp.analysis import SemanticAnalyser, clean
from apprentice.nlp.concepts import about_person, concept_from, make_key
from apprentice.nlp.lexicon import context_lexicon, lexicon


class Normaliser:
    """Canonical keys and concepts of free phrases."""

    def __init__(self, nlp: Language, analyser: SemanticAnalyser | None = None) -> None:
        """`analyser`: one to share (its patterns and screen are built once per process)."""
        self.nlp = nlp
        self._analyser = analyser or SemanticAnalyser(nlp)

    def key(self, text: str) -> str | None:
        """The canonical key of a phrase: the key of the concept it carries (`concept`), so a
        phrase said of a person ("my son will cry") or a state ("the lift is out of order")
        is keyed as the dialogue keys it."""
        concept = self.concept(text)
        return concept.key if concept is not None else None

    def words_key(self, text: str) -> str | None:
        """The sorted lemmas of all the content words of a phrase, an idiom read as the
        words it means ("out of order" is "not working"), as the analyser reads it."""
        text, _ = clean(text, lexicon().max_chars)
        doc = self.nlp(text)
        plain = self._analyser.idioms.plain(doc)
        if plain is not None:
            doc = self.nlp(plain)
        fillers = lexicon().fillers
        return make_key(t for t in doc if t.lower_ not in fillers) or None

    def concept(self, text: str) -> Concept | None:
        """The concept a phrase or sentence carries: its content phrase, else all its words."""
        content = self._analyser.analyse(text).content
        key = self.words_key(text)
        if content is not None and key is not None and (
                content.key == key or about_person(content)
                or set(content.key.split()) >= set(key.split()) - {"able", "unable"}):
            return content  # the whole phrase, said of a person, or a state ("out of order")
        if key is None:
            return None
        doc = self.nlp(clean(text, lexicon().max_chars)[0])
        return concept_from(doc[0], list(doc)) if len(doc) else None

    def situation_value(self, context: str, text: str) -> str:
        """A perceived value as a concept key: "raining" -> "rain", "sunny" -> "sun"."""
        words = text.strip().lower()
        for value, forms in context_lexicon().situation.get(context, {}).items():
            if words == value or words in forms:
                return value
        return self.key(words) or words
