"""The word lists and pattern files under data/, loaded and checked once."""

from __future__ import annotations

import functools
import json
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from apprentice.nlp.pipeline import LanguageError
from apprentice.rules.schema import Exposure

# Shipped inside the package (data/ is installed as apprentice.data), found the same way in a
# source checkout and in an installed wheel.
DATA = Path(str(resources.files("apprentice.data")))


class LexiconError(LanguageError):
    """A data file is missing a section or has the wrong shape."""


@dataclass(frozen=True)
class Lexicon:
    """Word classes of data/lexicon.yaml."""

    fillers: tuple[str, ...]
    softeners: tuple[str, ...]
    acknowledgements: tuple[str, ...]
    synonyms: dict[str, str]
    complaint_words: frozenset[str]
    intensifiers: frozenset[str]
    discomfort: frozenset[str]
    lacks: frozenset[str]
    answers: dict[str, tuple[str, ...]]
    social: dict[str, tuple[str, ...]]
    addressee_swaps: dict[str, str]
    pronoun_objects: frozenset[str]
    max_chars: int
    code_like: tuple[re.Pattern[str], ...]


@dataclass(frozen=True)
class ContextLexicon:
    """Context tags, situation words, activities and exposure of data/contexts.yaml."""

    tags: dict[str, tuple[str, ...]]
    situation: dict[str, dict[str, tuple[str, ...]]]
    activities: dict[str, tuple[str, ...]]
    exposure: Exposure
    indoors: tuple[str, ...] = ()


def _words(raw: Any, where: str) -> tuple[str, ...]:
    if not isinstance(raw, list) or not all(isinstance(w, str | bool) for w in raw):
        raise LexiconError(f"{where}: expected a list of words")
    # YAML reads a bare yes/no as a boolean; the word lists mean the words.
    return tuple(("yes" if w else "no") if isinstance(w, bool) else w.lower() for w in raw)


def _section(doc: dict[str, Any], key: str, where: str) -> Any:
    if key not in doc:
        raise LexiconError(f"{where}: missing section {key!r}")
    return doc[key]


def _load_yaml(name: str) -> dict[str, Any]:
    path = DATA / name
    doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(doc, dict):
        raise LexiconError(f"{path}: expected a mapping")
    return doc


@functools.cache
def lexicon() -> Lexicon:
    """The word classes, validated."""
    doc, where = _load_yaml("lexicon.yaml"), "data/lexicon.yaml"
    group = lambda key: {k: _words(v, f"{where}:{key}.{k}")  # noqa: E731
                         for k, v in _section(doc, key, where).items()}
    return Lexicon(
        fillers=_words(_section(doc, "fillers", where), f"{where}:fillers"),
        softeners=_words(_section(doc, "softeners", where), f"{where}:softeners"),
        acknowledgements=_words(_section(doc, "acknowledgements", where),
                                f"{where}:acknowledgements"),
        synonyms={str(k).lower(): str(v).lower() for k, v in
                  _section(doc, "synonyms", where).items()},
        complaint_words=frozenset(_words(_section(doc, "complaint_words", where), where)),
        intensifiers=frozenset(_words(_section(doc, "intensifiers", where), where)),
        discomfort=frozenset(_words(_section(doc, "discomfort", where), where)),
        lacks=frozenset(_words(_section(doc, "lacks", where), where)),
        answers={("yes" if k is True else "no" if k is False else str(k)): v
                 for k, v in group("answers").items()},
        social=group("social"),
        addressee_swaps={str(k).lower(): str(v) for k, v in
                         _section(doc, "addressee_swaps", where).items()},
        pronoun_objects=frozenset(_words(_section(doc, "pronoun_objects", where), where)),
        max_chars=int(_section(doc, "max_chars", where)),
        code_like=tuple(re.compile(p, re.IGNORECASE) for p in
                        _section(doc, "code_like", where)),
    )


@functools.cache
def context_lexicon() -> ContextLexicon:
    """Context tags and situation words, validated."""
    doc, where = _load_yaml("contexts.yaml"), "data/contexts.yaml"
    situation = {
        key: {value: _words(words, f"{where}:situation.{key}.{value}")
              for value, words in values.items()}
        for key, values in _section(doc, "situation", where).items()}
    return ContextLexicon(
        tags={k: _words(v, f"{where}:tags.{k}") for k, v in _section(doc, "tags", where).items()},
        situation=situation,
        activities={k: _words(v, f"{where}:activities.{k}")
                    for k, v in _section(doc, "activities", where).items()},
        exposure=Exposure(
            tuple((str(k), str(v)) for k, v in _section(doc, "exposure", where).items()),
            _words(_section(doc, "ambient", where), f"{where}:ambient")),
        indoors=_words(_section(doc, "indoors", where), f"{where}:indoors"),
    )


@functools.cache
def patterns(name: str) -> tuple[tuple[str, list[dict[str, Any]]], ...]:
    """(label, token pattern) pairs of data/patterns/NAME.jsonl."""
    path = DATA / "patterns" / f"{name}.jsonl"
    rows = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        row = json.loads(line)
        if not isinstance(row.get("label"), str) or not isinstance(row.get("pattern"), list):
            raise LexiconError(f"{path}:{number}: needs a string label and a list pattern")
        rows.append((row["label"], row["pattern"]))
    return tuple(rows)
