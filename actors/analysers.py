"""The language actor: a shell over the semantic analyser and the context extractor.

One actor does both, so an utterance is parsed and read for contexts in one hop of the turn.
"""

from __future__ import annotations

from spacy.language import Language

from apprentice.actors.messages import Understand
from apprentice.actors.shell import Shell
from apprentice.nlp.analysis import Analysis, SemanticAnalyser
from apprentice.nlp.concepts import warm_up_generation
from apprentice.nlp.context import ContextExtractor, ContextReading


class SemanticAnalyserActor(Shell):
    """Parses utterances with spaCy and tags them with contexts, situation updates and
    activities."""

    name = "semantic-analyser"

    def __init__(self, nlp: Language, analyser: SemanticAnalyser | None = None) -> None:
        super().__init__()
        self.analyser = analyser or SemanticAnalyser(nlp)
        self.extractor = ContextExtractor(nlp.vocab)
        self.handlers = {Understand: lambda m: self.understand(m.text)}

    def understand(self, text: str) -> tuple[Analysis, ContextReading]:
        """The analysis of an utterance and its contexts."""
        analysis = self.analyser.analyse(text)
        return analysis, self.extractor.extract(analysis)

    def on_start(self) -> None:
        """Warm up: the first parse and the first inflection load their tables lazily."""
        self.understand("Hello, it is freezing and I will get cold.")
        warm_up_generation()
