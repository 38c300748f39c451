"""Inflection, in one place: every word form the robot makes, from lemminflect.

The generation of sentences (`nlp.concepts`: "getting cold", "make you get cold"), the name a
concept is listed and drawn by (its label: "freezing"), and the body's narration ("I am walking
up to you") all inflect through these functions. The module does not load spaCy, so a concept's
label can be made wherever a concept is made.
"""

from __future__ import annotations

from functools import lru_cache

from lemminflect import getAllLemmas, getInflection, getLemma

from apprentice.knowledge.records import Concept

__all__ = ["concept", "inflect", "inflect_first", "is_known_word", "label", "verb_lemma",
           "verb_forms"]


@lru_cache(maxsize=8192)  # lemminflect copies its tables on every call; a turn asks a few times
def inflect(word: str, tag: str) -> str:
    """One word in the form a Penn tag names ("take", "VBG" -> "taking"); unknown words stay.
    A form that is no verb's lemma is inflected from its verb ("trod", "VBG" -> "treading")."""
    lemmas = getAllLemmas(word).get("VERB", ()) if tag.startswith("VB") else ()
    if lemmas and word not in lemmas:
        word = lemmas[0]
    forms = getInflection(word, tag=tag)
    return forms[0] if forms else word


def inflect_first(phrase: str, tag: str) -> str:
    """A phrase with its first word inflected ("get cold", "VBG" -> "getting cold")."""
    first, _, rest = phrase.partition(" ")
    return f"{inflect(first, tag)} {rest}".strip()


@lru_cache(maxsize=8192)
def verb_lemma(word: str) -> str | None:
    """The verb a word is a form of ("freezing" -> "freeze"), if lemminflect knows one."""
    lemmas = getLemma(word, upos="VERB")
    lemma = lemmas[0] if lemmas else None
    if lemma is not None and not getAllLemmas(lemma) and word.endswith("ed") and \
            getAllLemmas(word[:-2]):
        return word[:-2]  # "dinged": the rule for unknown words guessed "dinge"
    return lemma


@lru_cache(maxsize=8192)
def verb_forms(word: str) -> frozenset[str]:
    """The forms a state said with a verb form may take instead: a past or -ing form's verb
    and its participle ("frozen" -> freeze; "freezing" -> freeze, frozen; "spilt" -> spill,
    spilled), a verb's participle ("cancel" -> cancelled). Not its -ing form: "training" is
    no form of "train" a person states. A word that is no verb form has none ("dead")."""
    lemmas = getAllLemmas(word).get("VERB", ())
    forms = {form for lemma in lemmas
             for form in (lemma, *getInflection(lemma, tag="VBN"))}
    if word in lemmas:
        forms -= set(lemmas)
    return frozenset(forms - {word})


@lru_cache(maxsize=8192)
def is_known_word(text: str) -> bool:
    """True when lemminflect's English dictionary knows the word in some inflection."""
    return bool(getAllLemmas(text.lower()))


def label(phrase: str, kind: str = "verb", subject: str = "") -> str:
    """How lists and graphs name a concept: a lone verb as its -ing form ("freezing").

    "freeze -> get cold" reads wrong; "freezing -> get cold -> wear a coat" is how people say
    it. Longer phrases stay as said; a subject leads ("my feet hurting", "the music being loud").
    """
    if subject:
        if kind == "state":
            return f"{subject} being {phrase}"
        if kind == "verb" and phrase.startswith("not ") and len(phrase) > 4:
            return f"{subject} not {inflect_first(phrase[4:], 'VBG')}"  # "the lift not opening"
        return f"{subject} {inflect_first(phrase, 'VBG') if kind == 'verb' else phrase}".strip()
    if kind == "verb" and " " not in phrase and not phrase.endswith("ing"):
        return inflect(phrase, "VBG")
    return phrase


def concept(key: str, phrase: str, kind: str = "verb", subject: str = "") -> Concept:
    """A concept with its label: the one way the language floor makes concepts."""
    return Concept(key, phrase, kind, subject, label(phrase, kind, subject))
