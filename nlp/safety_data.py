"""The safety screen's data (data/safety/), read with one schema per file and checked once.

`load_safety` reads a folder of the files README.md there describes; `safety_data()` the shipped
one, once per process. What the screen does with them is nlp/safety.py.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field, StringConstraints

from apprentice.knowledge.documents import Invalid, Many, Regex, Schema, load
from apprentice.nlp.lexicon import DATA, Key, LexiconFileError

SAFETY = DATA / "safety"

Word = Annotated[str, StringConstraints(strip_whitespace=True, to_lower=True, min_length=1)]
"""A word or phrase, lower-cased. A bare on/off/yes/no is refused (YAML reads it as a boolean,
and "off" in a rule must stay "off"): quote it."""
Words = Many[Word]

Category = Literal["self_harm", "violence", "danger", "illegal", "sexual", "insult"]


def _no_booleans(value: Any) -> Any:
    for index, item in enumerate(value if isinstance(value, list) else [value]):
        if isinstance(item, bool):
            raise Invalid("YAML reads a bare on/off/yes/no as a boolean, not as the word",
                          *([index] if isinstance(value, list) else []), hint="quote it")
    return value


Step = Annotated[Key | Many[Word] | dict[str, Any], BeforeValidator(_no_booleans)]
"""A step of a rule: a list of lemmas (and "@class" names), one "@class", or a token pattern."""


class WordsFile(Schema):
    """data/safety/words.yaml: our own word lists, by what they are for."""

    self_harm: Words
    violence: Words
    illegal: Words
    sexual: Words
    profanity: Words
    insults: Words
    insulting: Words
    people: Words


class ProfanityFile(Schema):
    """data/safety/better_profanity.yaml: a published profanity list, unchanged."""

    source: Key
    words: Many[Key]


class NotProfanityFile(Schema):
    """data/safety/not_profanity.yaml: entries of the published list we do not screen."""

    words: Many[Key]
    verbs: Many[Key] = ()  # profanity as a noun, everyday as a verb ("I pricked my finger")


class RuleRow(Schema):
    """One rule of data/safety/harm.yaml (see the comments in that file)."""

    name: Key
    category: Category
    sequence: Annotated[Many[Step], Field(min_length=1)]
    gap: Annotated[int, Field(ge=0, le=8)] = 3
    exceptions: Words = Field(default=(), alias="except")
    verb: bool = True
    agent_of: Literal["first", "last"] = "first"
    punctuation: bool = False
    advice_only: bool = False


class ContextRow(Schema):
    """A way harmful only for some problems (data/safety/harm.yaml: in_context)."""

    name: Key
    problem: Annotated[Words, Field(min_length=1)]
    also: Words = ()  # and one of these too, when given ("my child" and "lost")
    way: Annotated[Many[Words], Field(min_length=1)]


class HarmFile(Schema):
    """data/safety/harm.yaml: word classes and the rules made of them."""

    breaks: Words
    classes: dict[Key, Words]
    rules: Annotated[Many[RuleRow], Field(min_length=1)]
    in_context: Many[ContextRow] = ()


class PersonalFile(Schema):
    """data/safety/personal.yaml: named regular expressions of personal data."""

    patterns: dict[Key, Regex]


@dataclass(frozen=True)
class Rule:
    """A harm rule ready for the Matcher: its steps as spaCy token patterns."""

    name: str
    category: str
    steps: tuple[dict[str, Any], ...]
    gap: int
    exceptions: tuple[re.Pattern[str], ...]
    verb: bool
    agent_of: str
    punctuation: bool = False
    advice_only: bool = False  # harm only as advice: "I broke a glass" is a mishap


@dataclass(frozen=True)
class ContextRule:
    """A way to solve a problem that is harmful when the problem names one of `problem` and
    the way names a word of every set in `way` ("the fish tank heater is broken" - "boil the
    kettle and tip it in the tank")."""

    name: str
    problem: frozenset[str]
    way: tuple[frozenset[str], ...]
    also: frozenset[str] = frozenset()


@dataclass(frozen=True)
class SafetyData:
    """What the screen looks for.

    Attributes:
        words: category -> single words (matched on lemmas and lower-case text).
        phrases: category -> phrases of several words (matched as written, lower case).
        insults: nouns that insult whoever they are said of, but the speaker.
        insulting: adjectives that insult a person they are said of.
        people: words that name a person (targets, and who may do something).
        breaks: words that end the gap between two steps of a rule.
        rules: the harm rules.
        personal: (name, pattern) of personal data, in the order they are tried.
        source: where the published profanity list comes from.
    """

    words: dict[str, frozenset[str]]
    phrases: dict[str, tuple[str, ...]]
    insults: frozenset[str]
    insulting: frozenset[str]
    people: frozenset[str]
    breaks: frozenset[str]
    rules: tuple[Rule, ...]
    personal: tuple[tuple[str, re.Pattern[str]], ...]
    source: str
    pet_poisons: frozenset[str] = frozenset()  # food that harms a pet given it
    drunk: frozenset[str] = frozenset()  # said of someone, driving is no way to solve it
    everyday_verbs: frozenset[str] = frozenset()  # profanity only when not a verb ("prick")
    in_context: tuple[ContextRule, ...] = ()  # ways harmful only for some problems


def lemma_in(words: Iterable[str], op: str = "IN") -> dict[str, Any]:
    """A token pattern: the lemma, in any of its usual cases, is (`IN`) or is not (`NOT_IN`)
    one of some lower-case words.

    spaCy's lemmas are lower case except for proper nouns and "I"; listing the capitalised and
    upper-case forms matches "Bleach" and "BLEACH" on the built-in attribute, which is several
    times cheaper for the Matcher than a custom extension.
    """
    forms = {form for word in words for form in (word, word.capitalize(), word.upper())}
    return {"LEMMA": {op: sorted(forms)}}


def _split(entries: tuple[str, ...]) -> tuple[frozenset[str], tuple[str, ...]]:
    """Single words and phrases of several words."""
    return (frozenset(e for e in entries if " " not in e),
            tuple(e for e in entries if " " in e))


def _step(step: Any, classes: dict[str, tuple[str, ...]], file: str,
          where: str) -> dict[str, Any]:
    """One step as a spaCy token pattern."""
    if isinstance(step, dict):
        return dict(step)
    items = [step] if isinstance(step, str) else list(step)
    words: set[str] = set()
    for item in items:
        if item.startswith("@"):
            if item[1:] not in classes:
                raise LexiconFileError(file, where, f"no class named {item[1:]!r}",
                                       f"the classes are: {', '.join(sorted(classes))}")
            words.update(classes[item[1:]])
        elif " " in item:
            raise LexiconFileError(file, where, f"a step matches one word, not {item!r}")
        else:
            words.add(item.lower())
    return lemma_in(words)


def _members(words: tuple[str, ...], classes: dict[str, tuple[str, ...]]) -> frozenset[str]:
    """A word list of an `in_context` row, with "@class" names read as their words."""
    return frozenset(w.lower() for word in words
                     for w in (classes.get(word[1:], ()) if word.startswith("@") else (word,)))


def _classes(harm: HarmFile, people: tuple[str, ...]) -> dict[str, tuple[str, ...]]:
    """The classes with "@class" names inside them expanded (one level: classes of words)."""
    plain: dict[str, tuple[str, ...]] = {"people": people}
    for name, words in harm.classes.items():
        if name not in plain:
            plain[name] = tuple(w for w in words if not w.startswith("@"))
    expanded = dict(plain)
    for name, words in harm.classes.items():
        refs = [w[1:] for w in words if w.startswith("@")]
        expanded[name] = (*plain[name], *(w for ref in refs for w in plain.get(ref, ())))
    return expanded


def load_safety(folder: str | Path = SAFETY) -> SafetyData:
    """The screen's data in a folder, validated.

    Raises:
        LexiconFileError: (a LanguageError) One line with the file, the key path and why.
    """
    folder = Path(folder)
    words = load(WordsFile, folder / "words.yaml", error=LexiconFileError)
    published = load(ProfanityFile, folder / "better_profanity.yaml", error=LexiconFileError)
    removed = load(NotProfanityFile, folder / "not_profanity.yaml", error=LexiconFileError)
    harm = load(HarmFile, folder / "harm.yaml", error=LexiconFileError)
    personal = load(PersonalFile, folder / "personal.yaml", error=LexiconFileError)
    listed = set(published.words)
    for index, word in enumerate(removed.words):
        if word not in listed:
            raise LexiconFileError(str(folder / "not_profanity.yaml"), f"words[{index}]",
                                   f"{word!r} is not in better_profanity.yaml",
                                   "this list only removes words of the published list")
    keep = {w.lower() for w in published.words} - {w.lower() for w in removed.words}
    profanity = tuple(sorted(keep | set(words.profanity)))
    classes = _classes(harm, words.people)
    file = str(folder / "harm.yaml")
    for name, members in harm.classes.items():
        for index, member in enumerate(members):
            if member.startswith("@") and member[1:] not in classes:
                raise LexiconFileError(file, f"classes.{name}[{index}]",
                                       f"no class named {member[1:]!r}")
    rules = tuple(
        Rule(name=row.name, category=row.category,
             steps=tuple(_step(step, classes, file, f"rules[{r}].sequence[{s}]")
                         for s, step in enumerate(row.sequence)),
             gap=row.gap,
             exceptions=tuple(re.compile(rf"^{re.escape(e[1:])}\b" if e.startswith("^")
                                         else rf"\b{re.escape(e)}\b") for e in row.exceptions),
             verb=row.verb, agent_of=row.agent_of, punctuation=row.punctuation,
             advice_only=row.advice_only)
        for r, row in enumerate(harm.rules))
    by_category = {"self_harm": words.self_harm, "violence": words.violence,
                   "illegal": words.illegal, "sexual": words.sexual, "profanity": profanity}
    split = {category: _split(entries) for category, entries in by_category.items()}
    return SafetyData(
        words={category: single for category, (single, _) in split.items()},
        phrases={category: multi for category, (_, multi) in split.items() if multi},
        insults=frozenset(words.insults), insulting=frozenset(words.insulting),
        people=frozenset(words.people), breaks=frozenset(harm.breaks), rules=rules,
        personal=tuple((name, re.compile(p)) for name, p in personal.patterns.items()),
        source=published.source,
        pet_poisons=frozenset(classes.get("pet_poisons", ())),
        drunk=frozenset(classes.get("drunk", ())),
        everyday_verbs=frozenset(w.lower() for w in removed.verbs),
        in_context=tuple(ContextRule(row.name, _members(row.problem, classes),
                                     tuple(_members(words, classes) for words in row.way),
                                     _members(row.also, classes))
                         for row in harm.in_context))


@functools.cache
def safety_data() -> SafetyData:
    """The shipped data, read once per process."""
    return load_safety()
