"""Knowledge as people write it in files, one schema each (checked by knowledge.documents).

:class:`KnowledgeEntry` is the one shape of a piece of knowledge written by hand; a dialogue
suite's ``knowledge:`` and a scenario's ``knowledge:`` both use it::

    - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather],
       taught_by: Anna}

:class:`KnowledgePattern` is a triple to look for (a part left out matches anything).
:class:`ExportFile` is the JSON that ``kb export`` writes and ``kb import`` reads back: every
triple with its concepts, contexts and credits (who taught which part, when, in which words).
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BeforeValidator, StringConstraints, model_validator

from apprentice.knowledge.documents import Invalid, Schema

__all__ = ["Phrase", "Tag", "KnowledgeEntry", "ScenarioKnowledge", "KnowledgePattern", "ExportFile",
           "ExportedTriple", "ExportedConcept", "ExportedCredit", "ExportedPerson",
           "EXPORT_FORMAT", "EXPORT_VERSION", "PARTS"]

Phrase = Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=300)]
"""Words a person wrote for a problem, cause or solution: not empty, at most 300 characters."""

def _printable(text: str) -> str:
    if not text.isprintable():
        raise Invalid(f"{text!r} holds a control character")
    return text


Tag = Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=60),
                AfterValidator(_printable)]
"""A context tag (``weather``) or a person's name: one printable line, at most 60 characters."""


def _tags(value: Any) -> Any:
    if isinstance(value, str):
        return (value,)  # one tag, not one tag per letter
    if value is None:
        return ()
    if isinstance(value, dict):
        raise Invalid("context is a list of tags, e.g. [weather]; when it applies is what the "
                      "learned rules decide")
    return tuple(value) if isinstance(value, list) else value


Tags = Annotated[tuple[Tag, ...], BeforeValidator(_tags)]


class KnowledgePattern(Schema):
    """A triple to look for (a suite's ``expect_knowledge``, a scenario's ``knows`` check):
    a part left out matches anything (``{}`` matches every triple)."""

    problem: Phrase | None = None
    cause: Phrase | None = None
    solution: Phrase | None = None
    # What the cause is to the problem: what it leads to, or where it came from.
    relation: Literal["consequence", "origin"] | None = None


class KnowledgeEntry(KnowledgePattern):
    """One piece of knowledge to pre-teach, written as people say it.

    ``solution`` may be left out (a known problem with no known solution); ``context`` is a list
    of context tags (one tag may be written without the list); ``taught_by`` defaults to the
    format's own name (``suite`` in a dialogue suite); ``relation`` (``consequence`` unless it
    says ``origin``) is what the cause is to the problem. An entry is also a pattern that
    matches what it teaches.
    """

    problem: Phrase
    cause: Phrase
    solution: Phrase | None = None
    context: Tags = ()
    taught_by: Tag = "suite"


class ScenarioKnowledge(KnowledgeEntry):
    """A scenario's knowledge entry: the same shape, taught by ``scenario`` unless it says."""

    taught_by: Tag = "scenario"


# --- the export file (kb export / kb import) ----------------------------------------------------

EXPORT_FORMAT = "apprentice-knowledge"
EXPORT_VERSION = 1
PARTS = ("problem", "cause", "solution", "confirmation")


def _iso_time(text: str) -> str:
    try:
        datetime.fromisoformat(text)
    except ValueError:
        raise Invalid(f"not a time: {text!r}", hint="ISO 8601, e.g. 2026-12-14T10:00:00") \
            from None
    return text  # kept as written: the import reads it as the export wrote it


Time = Annotated[str, AfterValidator(_iso_time)]


class ExportedConcept(Schema):
    """A concept as exported: its key, the phrase it is said with, and the forms heard."""

    key: Phrase
    phrase: Phrase
    kind: str = "verb"
    subject: str = ""
    label: str = ""  # how lists name it ("freezing"); files from before labels were kept lack it
    forms: list[str] = []


class ExportedCredit(Schema):
    """Who taught (or confirmed) which part of a triple, when, and in which words."""

    person: Tag
    part: Literal["problem", "cause", "solution", "confirmation"]
    at: Time
    said: str | None = None
    # The source it counted as where it was learned (a console session), if not the person;
    # used only by an import an operator vouches for (`kb import --vouch`).
    channel: Annotated[str, StringConstraints(min_length=1, max_length=200),
                       AfterValidator(_printable)] | None = None


class ExportedTriple(Schema):
    """One triple of an export, retracted or not."""

    id: int | None = None
    problem: ExportedConcept
    cause: ExportedConcept
    solution: ExportedConcept | None
    # What the cause is to the problem; files from before relations were kept lack it, and
    # everything in them was taught as a consequence.
    relation: Literal["consequence", "origin"] = "consequence"
    contexts: list[Tag] = []
    created_at: Time
    retracted_at: Time | None = None
    retracted_reason: str | None = None
    credits: list[ExportedCredit]


class ExportedPerson(Schema):
    """A person the exporting robot knew, and since when."""

    name: Tag
    first_seen: Time


class ExportFile(Schema):
    """The whole export file."""

    format: Literal["apprentice-knowledge"]
    version: Literal[1]
    exported_at: Time | None = None
    people: list[ExportedPerson] = []
    triples: list[ExportedTriple]

    @model_validator(mode="before")
    @classmethod
    def _an_export(cls, data: Any) -> Any:
        # Say what the file is not before listing everything that is different about it.
        if not isinstance(data, dict) or data.get("format") != EXPORT_FORMAT:
            raise Invalid(f"not an exported knowledge file (expected format {EXPORT_FORMAT!r})",
                          *(("format",) if isinstance(data, dict) else ()))
        version = data.get("version")
        if version != EXPORT_VERSION or isinstance(version, bool):
            raise Invalid(f"cannot import version {version!r}; this robot reads "
                          f"version {EXPORT_VERSION}", "version")
        return data
