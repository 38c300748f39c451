"""The word lists and pattern files under data/, loaded and checked once.

Each file has a schema (LexiconFile, ContextsFile, PatternRow) checked by knowledge.documents;
``load_lexicon``, ``load_context_lexicon`` and ``load_patterns`` read any such file, and
``lexicon()``, ``context_lexicon()`` and ``patterns(name)`` the shipped ones, once.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator, Field, StringConstraints

from apprentice.knowledge.documents import (
    Many,
    Regex,
    Schema,
    kind_of,
    load,
    read_document,
    read_json_lines,
    validate,
)
from apprentice.knowledge.errors import DocumentError, LanguageError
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
    degree: frozenset[str] = frozenset()
    dismay: tuple[str, ...] = ()
    laughter: frozenset[str] = frozenset()
    body: frozenset[str] = frozenset()
    pets: frozenset[str] = frozenset()
    urges: frozenset[str] = frozenset()
    everyday: frozenset[str] = frozenset()
    asides: frozenset[str] = frozenset()
    echoes: frozenset[str] = frozenset()  # a yes's words that only say the question again
    expletives: frozenset[str] = frozenset()  # "bleedin'" in "bleedin' typical"
    pests: frozenset[str] = frozenset()
    hassles: frozenset[str] = frozenset()
    small_talk: frozenset[str] = frozenset()  # "Lovely weather": a remark, no way to solve it
    retractions: tuple[str, ...] = ()
    address: tuple[str, ...] = ()
    relief: frozenset[str] = frozenset()
    ironic: frozenset[str] = frozenset()
    failures: frozenset[str] = frozenset()
    female: frozenset[str] = frozenset()  # "my daughter" is "her"
    male: frozenset[str] = frozenset()  # "my son" is "him"
    young: frozenset[str] = frozenset()  # "my son": the one spoken to does what helps
    services: frozenset[str] = frozenset()  # "the optician will tighten the screws"
    selling: frozenset[str] = frozenset()  # "the chemist sells them": where to buy them
    showing: frozenset[str] = frozenset()  # "the sun's out": out to be seen, no trouble
    holders: frozenset[str] = frozenset()  # "my wallet's empty": empty is a trouble
    ailing: frozenset[str] = frozenset()  # "my dog is scratching all the time"
    needs: frozenset[str] = frozenset()  # "He's overtired": where a companion's crying came from
    going_round: frozenset[str] = frozenset()  # "walk round the shops": "round" kept as said
    standing: frozenset[str] = frozenset()  # "I've sat here": "sat" is the clause's verb
    results: dict[str, str] = dataclasses.field(default_factory=dict)  # "died" -> "dead"
    # Derived from WordNet (data/wordnet.yaml, tools/derive_lexicon.py):
    mishaps: frozenset[str] = frozenset()
    wrong_states: frozenset[str] = frozenset()
    people: frozenset[str] = frozenset()
    good_states: frozenset[str] = frozenset()
    close: dict[str, str] = dataclasses.field(default_factory=dict)  # word -> close canonical
    ailments: frozenset[str] = frozenset()  # "a migraine", "a puncture", "fleas"
    harms: frozenset[str] = frozenset()  # "been overcharged", "been stung", "rip_off"
    strays: frozenset[str] = frozenset()  # "escaped", "run_off"
    stray_off: frozenset[str] = frozenset()  # "wander" with off/away
    visits: frozenset[str] = frozenset()  # "drop_by": no mishap
    bad_states: frozenset[str] = frozenset()  # antonyms of good states ("stale", "unwell")
    burdens: frozenset[str] = frozenset()  # what one puts up with ("queue", "wait", "bill")
    excess: frozenset[str] = frozenset()  # a lot of it ("massive", "endless")
    # Derived from VADER (data/valence.yaml, tools/derive_valence.py):
    negative: frozenset[str] = frozenset()
    positive: frozenset[str] = frozenset()


@dataclass(frozen=True)
class ContextLexicon:
    """Context tags, situation words, activities and exposure of data/contexts.yaml."""

    tags: dict[str, tuple[str, ...]]
    situation: dict[str, dict[str, tuple[str, ...]]]
    activities: dict[str, tuple[str, ...]]
    exposure: Exposure
    indoors: tuple[str, ...] = ()


# --- the schemas of the files ------------------------------------------------------------------

def _yes_no(value: Any) -> Any:
    # YAML reads a bare yes/no as a boolean; the word lists mean the words.
    return ("yes" if value else "no") if isinstance(value, bool) else value


Word = Annotated[str, BeforeValidator(_yes_no),
                 StringConstraints(strip_whitespace=True, to_lower=True, min_length=1)]
"""A word or phrase of a word list: lower-cased (a bare yes/no is the word)."""
Words = Many[Word]
Key = Annotated[str, StringConstraints(min_length=1)]


class LexiconFile(Schema):
    """The schema of data/lexicon.yaml (see the comments in that file)."""

    fillers: Words
    softeners: Words
    acknowledgements: Words
    address: Words = ()
    relief: Words = ()
    ironic: Words = ()
    not_praise: Words = ()
    retractions: Words = ()
    synonyms: dict[Word, Word]
    complaint_words: Words
    intensifiers: Words
    discomfort: Words
    lacks: Words
    answers: dict[Word, Words]
    social: dict[Word, Words]
    pronoun_objects: Words
    addressee_swaps: dict[Word, Key]
    max_chars: Annotated[int, Field(ge=1, le=100_000)]
    code_like: Many[Regex]
    degree: Words = ()
    dismay: Words = ()
    laughter: Words = ()
    body: Words = ()
    pets: Words = ()
    urges: Words = ()
    everyday: Words = ()
    asides: Words = ()
    echoes: Words = ()
    expletives: Words = ()
    pests: Words = ()
    small_talk: Words = ()
    kin: Words = ()
    hassles: Words = ()
    mishaps: Words = ()
    failures: Words = ()
    ailments: Words = ()
    harms: Words = ()
    glad: Words = ()
    female: Words = ()
    male: Words = ()
    young: Words = ()
    services: Words = ()
    selling: Words = ()
    showing: Words = ()
    holders: Words = ()
    ailing: Words = ()
    needs: Words = ()
    going_round: Words = ()
    standing: Words = ()
    wrong_states: Words = ()
    results: dict[Word, Word] = {}


class WordNetFile(Schema):
    """The schema of data/wordnet.yaml, derived from WordNet by tools/derive_lexicon.py."""

    synonyms: dict[Word, Words]
    mishaps: Words
    wrong_states: Words
    people: Words
    good_states: Words = ()
    close: dict[Word, Words] = {}
    ailments: Words = ()
    harms: Words = ()
    strays: Words = ()
    stray_off: Words = ()
    visits: Words = ()
    bad_states: Words = ()
    burdens: Words = ()
    excess: Words = ()


class ValenceFile(Schema):
    """The schema of data/valence.yaml, derived from VADER by tools/derive_valence.py."""

    negative: Words
    positive: Words


class ContextsFile(Schema):
    """The schema of data/contexts.yaml (see the comments in that file)."""

    tags: dict[Key, Words]
    situation: dict[Key, dict[Key, Words]]
    indoors: Words
    activities: dict[Key, Words]
    exposure: dict[Key, Key]
    ambient: Words


class PatternRow(Schema):
    """One line of data/patterns/*.jsonl: a label and a spaCy Matcher token pattern."""

    label: Key
    pattern: Annotated[list[dict[str, Any]], Field(min_length=1)]


class LexiconFileError(DocumentError, LexiconError):
    """A language data file is not valid: the file, the key path, why."""


def _load_yaml(name: str) -> dict[str, Any]:
    """A YAML file of data/, read within bounds; it must hold a mapping."""
    path = DATA / name
    doc = read_document(path, error=LexiconFileError)
    if not isinstance(doc, dict):
        raise LexiconFileError(str(path), "", f"expected a mapping, got {kind_of(doc)}")
    return doc


# --- loading ------------------------------------------------------------------------------------

def load_lexicon(path: str | Path = DATA / "lexicon.yaml",
                 wordnet: str | Path | None = DATA / "wordnet.yaml",
                 valence: str | Path | None = DATA / "valence.yaml") -> Lexicon:
    """The word classes of a lexicon file, validated, with those derived from WordNet and VADER.

    The lexicon's own synonyms win over WordNet's.

    Raises:
        LexiconFileError: (a LanguageError) One line with the file, the key path and why.
    """
    doc = load(LexiconFile, path, error=LexiconFileError)
    derived = load(WordNetFile, wordnet, error=LexiconFileError) if wordnet else None
    synonyms = {word: canonical for canonical, words in (derived.synonyms.items() if derived
                                                          else ()) for word in words}
    synonyms.update(doc.synonyms)
    rated = load(ValenceFile, valence, error=LexiconFileError) if valence else None
    situations = {name: frozenset(getattr(derived, name)) if derived else frozenset()
                  for name in ("ailments", "harms", "strays", "stray_off", "visits",
                               "bad_states", "burdens", "excess")}
    situations["ailments"] |= frozenset(doc.ailments)  # everyday senses WordNet lacks
    situations["harms"] |= frozenset(doc.harms)
    return Lexicon(
        **situations,
        negative=frozenset(rated.negative) if rated else frozenset(),
        positive=frozenset(rated.positive) - frozenset(doc.not_praise) if rated else frozenset(),
        degree=frozenset(doc.degree), dismay=doc.dismay, laughter=frozenset(doc.laughter),
        mishaps=(frozenset(derived.mishaps) if derived else frozenset()) | frozenset(doc.mishaps),
        wrong_states=(frozenset(derived.wrong_states) if derived else frozenset())
        | frozenset(doc.wrong_states),
        people=(frozenset(derived.people) if derived else frozenset()) | frozenset(doc.kin),
        good_states=((frozenset(derived.good_states) if derived else frozenset())
                     | frozenset(doc.glad)) - frozenset(doc.not_praise),  # everyday ones too
        close={word: canonical for canonical, words in (derived.close.items() if derived
                                                        else ()) for word in words},
        body=frozenset(doc.body), pets=frozenset(doc.pets), urges=frozenset(doc.urges),
        everyday=frozenset(doc.everyday), asides=frozenset(doc.asides),
        echoes=frozenset(doc.echoes), expletives=frozenset(doc.expletives),
        pests=frozenset(doc.pests), hassles=frozenset(doc.hassles),
        small_talk=frozenset(doc.small_talk),
        failures=frozenset(doc.failures), female=frozenset(doc.female),
        male=frozenset(doc.male), young=frozenset(doc.young),
        services=frozenset(doc.services), results=dict(doc.results),
        selling=frozenset(doc.selling), showing=frozenset(doc.showing),
        holders=frozenset(doc.holders), ailing=frozenset(doc.ailing),
        needs=frozenset(doc.needs),
        going_round=frozenset(doc.going_round), standing=frozenset(doc.standing),
        fillers=doc.fillers, softeners=doc.softeners, acknowledgements=doc.acknowledgements,
        retractions=doc.retractions, address=doc.address,
        relief=frozenset(doc.relief), ironic=frozenset(doc.ironic),
        synonyms=synonyms, complaint_words=frozenset(doc.complaint_words),
        intensifiers=frozenset(doc.intensifiers), discomfort=frozenset(doc.discomfort),
        lacks=frozenset(doc.lacks), answers=dict(doc.answers), social=dict(doc.social),
        addressee_swaps=dict(doc.addressee_swaps),
        pronoun_objects=frozenset(doc.pronoun_objects), max_chars=doc.max_chars,
        code_like=tuple(re.compile(p, re.IGNORECASE) for p in doc.code_like),
    )


def load_context_lexicon(path: str | Path = DATA / "contexts.yaml") -> ContextLexicon:
    """Context tags, situation words, activities and exposure of a contexts file, validated.

    Raises:
        LexiconFileError: (a LanguageError) One line with the file, the key path and why.
    """
    doc = load(ContextsFile, path, error=LexiconFileError)
    return ContextLexicon(
        tags=dict(doc.tags),
        situation={key: dict(values) for key, values in doc.situation.items()},
        activities=dict(doc.activities),
        exposure=Exposure(tuple(doc.exposure.items()), doc.ambient),
        indoors=doc.indoors,
    )


def load_patterns(path: str | Path) -> tuple[tuple[str, list[dict[str, Any]]], ...]:
    """(label, token pattern) pairs of a JSON Lines pattern file, validated line by line.

    Raises:
        LexiconFileError: (a LanguageError) One line with ``file:line``, the key path and why.
    """
    rows = []
    for number, raw in read_json_lines(path, error=LexiconFileError):
        row = validate(PatternRow, raw, f"{path}:{number}", error=LexiconFileError,
                       quote_hint=False)
        rows.append((row.label, row.pattern))
    if not rows:
        raise LexiconFileError(str(path), "", "holds no patterns (one JSON object a line)")
    return tuple(rows)


@functools.cache
def lexicon() -> Lexicon:
    """The word classes of data/lexicon.yaml, validated (read once)."""
    return load_lexicon()


@functools.cache
def context_lexicon() -> ContextLexicon:
    """Context tags and situation words of data/contexts.yaml, validated (read once)."""
    return load_context_lexicon()


@functools.cache
def patterns(name: str) -> tuple[tuple[str, list[dict[str, Any]]], ...]:
    """(label, token pattern) pairs of data/patterns/NAME.jsonl (read once)."""
    return load_patterns(DATA / "patterns" / f"{name}.jsonl")
