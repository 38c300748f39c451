"""The project's exception tree.

It lives on the lowest floor (`knowledge`) because every other package builds on this one.
Errors are turned into log lines and words for people at the boundaries (the dialogue actor,
the command line), never swallowed.

    ApprenticeError
     ├── KnowledgeError   the knowledge base (knowledge/)
     │    ├── KnowledgeFault  the database cannot do it now: read-only, full, locked ...
     │    └── Declined       the trust policy will not learn this now (knowledge/trust.py)
     ├── LanguageError    the pipeline and the language data (nlp/)
     ├── RuleError        the ASP solver (rules/)
     ├── SimError         the simulated body (sim/)
     │    └── ScenarioError  a scenario or map file
     └── DocumentError    a file people hand us: file, key path, why, a hint
          ├── ExportFileError    a knowledge export being imported (also a KnowledgeError)
          ├── ScenarioFileError  a scenario or map file (also a ScenarioError)
          ├── TrustFileError     a trust policy file (also a KnowledgeError)
          ├── LexiconFileError   a language data file (nlp/lexicon.py; also a LanguageError)
          └── SuiteError         a dialogue suite file (apprentice/suite_format.py)

Every file is read and checked by knowledge/documents.py, which raises the DocumentError its
caller names, so a bad scenario is still a SimError to the code that runs scenarios.
"""

from __future__ import annotations

import re

__all__ = ["ApprenticeError", "KnowledgeError", "KnowledgeFault", "LanguageError", "RuleError",
           "SimError", "ScenarioError", "DocumentError", "ExportFileError", "ScenarioFileError",
           "TrustFileError", "Declined"]


class ApprenticeError(Exception):
    """Anything that went wrong in a way a person should be told about in words."""


class KnowledgeError(ApprenticeError):
    """A knowledge-base operation failed; the message says what, in words."""


class KnowledgeFault(KnowledgeError):
    """The database under the knowledge base cannot do its job (knowledge/faults.py names why).

    Attributes:
        fault: what is wrong: read_only, full, locked, corrupt, gone, io, cannot_open,
            unreachable or failed (the keys of knowledge.faults.FAULTS).
        spoken: the reason as the robot says it to a person ("my memory is read-only").
    """

    def __init__(self, message: str, fault: str, spoken: str) -> None:
        super().__init__(message)
        self.fault, self.spoken = fault, spoken

    def __reduce__(self) -> tuple[type[KnowledgeFault], tuple[str, str, str]]:
        return self.__class__, (str(self), self.fault, self.spoken)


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
        # Bounded: what a file holds (a megabyte-long key) must not make the line endless, and
        # escape codes in its keys or values are shown, not obeyed by the terminal.
        self.file, self.path, self.why = _shown(file), _capped(path, 200), _capped(why, 500)
        self.hint = None if hint is None else _capped(hint, 200)
        super().__init__(f"{file}: {self.detail}".replace("\n", " "))  # always one line

    @property
    def detail(self) -> str:
        """The message without the file: ``key.path: why (hint)``."""
        return f"{self.path or '(top)'}: {self.why}" + (f" ({self.hint})" if self.hint else "")

    def __reduce__(self) -> tuple[type[DocumentError], tuple[str, str, str, str | None]]:
        # Rebuilt from its parts (the message alone is not enough), e.g. across processes.
        return self.__class__, (self.file, self.path, self.why, self.hint)


# Controls, bidirectional overrides and isolates, and lone surrogates: shown as escapes.
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u200e\u200f\u202a-\u202e\u2066-\u2069"
                          "\ud800-\udfff]")


def _shown(text: str) -> str:
    return _UNPRINTABLE.sub(lambda m: m.group().encode("unicode_escape").decode("ascii"), text)


def _capped(text: str, limit: int) -> str:
    text = _shown(text)
    return text if len(text) <= limit else text[:limit - 1] + "…"


class ExportFileError(DocumentError, KnowledgeError):
    """A knowledge export file handed to `kb import` is not valid."""


class ScenarioFileError(DocumentError, ScenarioError):
    """A scenario file, or the map it names, is not valid."""


class TrustFileError(DocumentError, KnowledgeError):
    """A trust policy file (`data/trust.yaml`, `$APPRENTICE_TRUST`) is not valid."""


class Declined(KnowledgeError):
    """The trust policy will not let this person teach or confirm now (nothing was stored).

    Args:
        reason: ``banned`` (an operator banned the person) or ``limited`` (the source taught
            its hourly allowance already).
    """

    def __init__(self, reason: str, person: str) -> None:
        super().__init__(f"the trust policy declines what {person} teaches ({reason})")
        self.reason, self.person = reason, person

    def __reduce__(self) -> tuple[type[Declined], tuple[str, str]]:
        return self.__class__, (self.reason, self.person)
