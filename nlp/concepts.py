"""Canonical concepts: from spaCy tokens to a `Concept`, and from a `Concept` back to words.

The key is what matching compares: the sorted lemmas of the content words, so "It is freezing"
and "I am freezing", or "wearing a coat", "wear a coat" and "a coat wearing", are one concept.
The phrase keeps how a person said it (verb first, in base form), so the robot can say it back
in the form a sentence needs ("getting cold", "wear a coat"). Inflection is lemminflect's.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from lemminflect import getAllLemmas, getInflection, getLemma
from spacy.tokens import Token

from knowledge.records import Concept
from nlp.lexicon import lexicon

# Word classes that never carry the content of a concept.
FUNCTION_POS = frozenset({"DET", "PRON", "AUX", "PART", "PUNCT", "SPACE", "CCONJ", "SCONJ",
                          "INTJ", "SYM", "X"})
# Adverbs that change what a verb means ("go out", "walk home") stay in a concept.
PARTICLES = frozenset({"out", "up", "down", "away", "home", "off", "in", "on", "back", "over",
                       "around", "outside", "inside", "together", "ahead", "forward"})
COPULA = "be"


def key_lemma(token: Token) -> str:
    """The lemma a token contributes to a concept key."""
    text = token.lower_
    # A gerund alone ("freezing") is sometimes tagged as a noun; key it by its verb.
    if text.endswith("ing") and token.pos_ == "NOUN":
        verb = getLemma(text, upos="VERB")
        if verb and verb[0] != text:
            return verb[0]
    return token.lemma_.lower()


def is_content(token: Token) -> bool:
    """True for tokens that belong in a concept key."""
    if token.pos_ in FUNCTION_POS or token.is_punct or token.is_space:
        return token.pos_ == "PART" and token.dep_ == "prt"
    if token.pos_ in ("ADV", "ADP"):
        return token.lower_ in PARTICLES
    if token.lemma_.lower() == COPULA or token.lower_ in lexicon().intensifiers:
        return False
    return any(ch.isalnum() for ch in token.text)


def make_key(tokens: Iterable[Token]) -> str:
    """The canonical key of some tokens: their content lemmas, sorted, without duplicates."""
    return " ".join(sorted({key_lemma(t) for t in tokens if is_content(t)}))


def concept_from(head: Token, tokens: Sequence[Token]) -> Concept | None:
    """Build the concept whose head is `head` from the tokens of its phrase (in text order)."""
    key = make_key(tokens)
    if not key:
        return None
    words = []
    for token in tokens:
        if token.i == head.i and head.pos_ in ("VERB", "AUX"):
            words.append(head.lemma_.lower())
        elif token.pos_ == "PROPN":
            words.append(token.text)
        else:
            words.append(token.lower_)
    kind = "verb" if head.pos_ in ("VERB", "AUX") else (
        "state" if head.pos_ == "ADJ" else "thing")
    return Concept(key=key, phrase=" ".join(words), kind=kind)


# -- generation ---------------------------------------------------------------------------------


def _inflect_first(phrase: str, tag: str) -> str:
    first, _, rest = phrase.partition(" ")
    forms = getInflection(first, tag=tag)
    word = forms[0] if forms else first
    return f"{word} {rest}".strip()


def addressed(phrase: str) -> str:
    """The phrase said back to the person: "my keys" becomes "your keys"."""
    swaps = lexicon().addressee_swaps
    return " ".join(swaps.get(word.lower(), word) for word in phrase.split())


def gerund(concept: Concept) -> str:
    """The -ing form: "get cold" -> "getting cold", a state "hungry" -> "being hungry"."""
    if concept.phrase.startswith("not "):
        return "not " + gerund(Concept(concept.key, concept.phrase[4:], concept.kind))
    if concept.kind == "verb":
        return addressed(_inflect_first(concept.phrase, "VBG"))
    if concept.kind == "state":
        return addressed(f"being {concept.phrase}")
    return addressed(concept.phrase)


def base(concept: Concept) -> str:
    """The base form after "should": "wear a coat", "be careful", "get an umbrella"."""
    if concept.kind == "verb":
        return addressed(concept.phrase)
    if concept.kind == "state":
        return addressed(f"be {concept.phrase}")
    return addressed(f"get {concept.phrase}")


def third_person(concept: Concept) -> str:
    """The form after "it can make you": "get cold", "hungry" -> "be hungry"."""
    return base(concept) if concept.kind != "thing" else addressed(concept.phrase)


def is_known_word(text: str) -> bool:
    """True when lemminflect's English dictionary knows the word in some inflection."""
    return bool(getAllLemmas(text.lower()))


def negate(concept: Concept) -> Concept:
    """The negated concept: "find my keys" -> "not find my keys"."""
    key = " ".join(sorted([*concept.key.split(), "not"]))
    return Concept(key=key, phrase=f"not {concept.phrase}", kind=concept.kind)


def warm_up_generation() -> None:
    """Load lemminflect's tables now rather than during someone's first reply."""
    gerund(Concept("cold get", "get cold"))
    is_known_word("freezing")
