"""The semantic analyser and context extractor actors: shells over `nlp` classes."""

from __future__ import annotations

from spacy.language import Language

from apprentice.actors.messages import Analyse, Extract
from apprentice.actors.shell import Shell
from apprentice.nlp.analysis import SemanticAnalyser
from apprentice.nlp.concepts import warm_up_generation
from apprentice.nlp.context import ContextExtractor


class SemanticAnalyserActor(Shell):
    """Parses utterances with spaCy."""

    name = "semantic-analyser"

    def __init__(self, nlp: Language) -> None:
        super().__init__()
        self.analyser = SemanticAnalyser(nlp)
        self.handlers = {Analyse: lambda m: self.analyser.analyse(m.text)}

    def on_start(self) -> None:
        """Warm up: the first parse and the first inflection load their tables lazily."""
        self.analyser.analyse("Hello, it is freezing and I will get cold.")
        warm_up_generation()


class ContextExtractorActor(Shell):
    """Tags utterances with contexts, situation updates and activities."""

    name = "context-extractor"

    def __init__(self, nlp: Language) -> None:
        super().__init__()
        self.extractor = ContextExtractor(nlp.vocab)
        self.handlers = {Extract: lambda m: self.extractor.extract(m.analysis)}
