"""The project's exception tree.

It lives in `knowledge` because every other package builds on this one. Errors are turned into
log lines and words for people at the boundaries (the dialogue actor, the CLI), never swallowed.

    ApprenticeError
     ├── KnowledgeError   the knowledge base (knowledge/)
     ├── LanguageError    the pipeline and the language data (nlp/)
     ├── RuleError        the ASP solver (rules/)
     ├── SimError         the simulated body (sim/)
     └── SuiteError       a dialogue suite file (actors/)
"""

from __future__ import annotations


class ApprenticeError(Exception):
    """Anything that went wrong in a way a person should be told about in words."""


class KnowledgeError(ApprenticeError):
    """A knowledge-base operation failed; the message says what, in words."""
