"""The project's exception tree.

It lives on the lowest floor (`knowledge`) because every other package builds on this one.
Errors are turned into log lines and words for people at the boundaries (the dialogue actor,
the command line), never swallowed.

    ApprenticeError
     ├── KnowledgeError   the knowledge base (knowledge/)
     ├── LanguageError    the pipeline and the language data (nlp/)
     ├── RuleError        the ASP solver (rules/)
     ├── SimError         the simulated body (sim/)
     │    └── ScenarioError  a scenario or map file
     └── DocumentError    a file people hand us: file, key path, why, a hint
          └── SuiteError  a dialogue suite file (apprentice/)
"""

from __future__ import annotations

__all__ = ["ApprenticeError", "KnowledgeError", "LanguageError", "RuleError", "SimError",
           "ScenarioError", "DocumentError"]


class ApprenticeError(Exception):
    """Anything that went wrong in a way a person should be told about in words."""


class KnowledgeError(ApprenticeError):
    """A knowledge-base operation failed; the message says what, in words."""


class LanguageError(ApprenticeError):
    """The language pipeline or its data could not be loaded or used."""


class RuleError(ApprenticeError):
    """The solver failed; the message says what, in words."""


class SimError(ApprenticeError):
    """A problem with the simulation: bad map, bad scene, bad scenario."""


class ScenarioError(SimError):
    """A scenario file is malformed or refers to something that does not exist."""


class DocumentError(ApprenticeError):
    """A file people hand us is not valid: one line with the file, the key path, why, a hint."""

    def __init__(self, file: str, path: str, why: str, hint: str | None = None) -> None:
        super().__init__(f"{file}: {path or '(top)'}: {why}" + (f" ({hint})" if hint else ""))
        self.file, self.path, self.why, self.hint = file, path, why, hint
