"""Mending a misparse of the small English pipeline that the analyser would otherwise read wrong.

The small model often splits a noun-noun compound in two ("press the help button": "help" the
object and "button" a conjunct of the verb; "by pressing the help button": "button" the object of
"by"). Read as parsed, the way to solve it is "button". The component puts the compound back:
the second noun takes the first one's place and the first becomes its modifier.

It also tags as a verb an imperative the tagger took for a noun ("Book online the night
before.", "Queue early."): said as an answer, it was read as a thing, and stored as a cause.
"""

from __future__ import annotations

from spacy.language import Language
from spacy.tokens import Doc, Token

from apprentice.nlp.inflection import inflect, verb_lemma
from apprentice.nlp.lexicon import lexicon

# Where the first noun of a split compound was put.
HELD = ("dobj", "pobj", "nsubj", "attr")
# Where the parser hung the second noun, away from the first.
STRAYED = ("conj", "pcomp")


@Language.component("mend_compounds")
def mend_compounds(doc: Doc) -> Doc:
    """Rejoin noun-noun compounds the parser split ("the help button")."""
    for first, second in zip(doc, doc[1:], strict=False):
        if _split(first, second):
            _rejoin(first, second)
    _imperative(doc)
    _perfect_participle(doc)
    _doing_read_as_thing(doc)
    _past_read_as_other(doc)
    _subject_read_as_compound(doc)
    return doc


def _subject_read_as_compound(doc: Doc) -> None:
    """ "Food sticks to my pan.": a noun before a verb, hung on it as a compound (which only a
    noun can have), is its subject."""
    for token in doc:
        if token.pos_ == "VERB" and token.dep_ == "ROOT" and token.tag_ in ("VBZ", "VBP") and \
                not any(c.dep_ in ("nsubj", "nsubjpass") for c in token.children):
            for child in token.children:
                if child.dep_ == "compound" and child.i == token.i - 1 and child.pos_ in (
                        "NOUN", "PROPN"):
                    child.dep_ = "nsubj"


# Tags the small model gives a past form it does not know as a verb ("froze": XX, UH).
MISTAGGED = frozenset({"XX", "NN", "JJ", "UH", "NNP", "RB"})


def _past_read_as_other(doc: Doc) -> None:
    """ "The self checkout froze halfway.": a verb's own past form ("froze", not "-ed"), with a
    subject, that the tagger could not place (tag XX) or took for a noun or an adjective."""
    for token in doc:
        if token.tag_ not in MISTAGGED or token.dep_ != "ROOT" or token.lower_.endswith("ed") \
                or not any(c.dep_ == "nsubj" for c in token.children):
            continue
        lemma = verb_lemma(token.lower_)
        if lemma is not None and lemma != token.lower_ and inflect(lemma, "VBD") == token.lower_:
            token.tag_, token.pos_, token.lemma_ = "VBD", "VERB", lemma


# What someone or a pet does that the tagger takes for a plural noun ("My baby cries.").
DOINGS = frozenset({"cry", "scream", "bark", "snore", "bite", "howl", "whine", "itch", "ache",
                    "hurt", "sulk", "fidget", "wriggle", "squirm", "wander", "wet", "growl"})


# Where a thing goes wrong onto or off ("sticks to my pan", "slides off", "leaks onto"); not
# "fish sticks for the kids".
STUCK_TO = frozenset({"to", "on", "onto", "off", "out", "into", "under", "together", "everywhere"})


def _doing_read_as_thing(doc: Doc) -> None:
    """ "My baby cries.": the parser makes "baby cries" a compound noun; a person or a pet
    before the "-s" form of something people and pets do is its subject ("baby wipes" and
    "dog treats" stay things: wiping and treating are nothing a baby or a dog does), and so is
    a thing before what goes wrong with things, followed by its preposition ("food sticks to
    my pan"; "fish sticks" stay food)."""
    words = lexicon()
    for token in doc:
        first = token.nbor(-1) if token.i > 0 else None
        if first is None or token.tag_ != "NNS" or first.dep_ != "compound" or \
                first.head.i != token.i:
            continue
        lemma = verb_lemma(token.lower_)
        if lemma is None or inflect(lemma, "VBZ") != token.lower_:
            continue
        someone = first.lemma_.lower() in words.people | words.pets
        # "food sticks to my pan": a thing before what goes wrong with things, and "to"
        going_wrong = token.dep_ == "ROOT" and lemma in words.failures and any(
            c.dep_ in ("prep", "prt") and c.i == token.i + 1 and c.lower_ in STUCK_TO
            for c in token.children)
        if not (someone and lemma in DOINGS | words.ailing or going_wrong):
            continue
        first.dep_ = "nsubj"
        token.tag_, token.pos_, token.lemma_ = "VBZ", "VERB", lemma


def _perfect_participle(doc: Doc) -> None:
    """ "The zip on my suitcase has just burst.": after "has", a word the tagger took for an
    adjective is the verb's participle."""
    for token in doc:
        if token.pos_ == "ADJ" and token.dep_ == "ROOT" and verb_lemma(token.lower_) and any(
                c.dep_ == "aux" and c.lemma_ == "have" for c in token.children) and not any(
                c.dep_ not in ("aux", "advmod", "nsubj", "punct", "neg") for c in token.children):
            token.tag_, token.pos_ = "VBN", "VERB"


# How an action is done, said after an imperative ("Book online", "Queue early").
MANNER = frozenset({"online", "early", "ahead", "first", "instead", "quickly", "straight",
                    "tomorrow", "later", "now", "today", "tonight", "earlier"})
WEATHER = frozenset({"rain", "snow", "hail", "drizzle", "pour", "thunder", "freeze"})


def _imperative(doc: Doc) -> None:
    """ "Book online the night before.": a first word that is a verb's base form, heading the
    sentence with a word of manner and nothing a noun would have, is tagged a verb."""
    first = next((t for t in doc if not (t.is_punct or t.lower_ in ("just", "please", "then",
                                                                    "maybe", "so"))), None)
    if first is None or first.dep_ not in ("ROOT", "advcl") or first.tag_ not in ("NN", "NNP") \
            or verb_lemma(first.lower_) != first.lower_ or first.lower_ in WEATHER or \
            doc.text.rstrip().endswith("?"):
        return
    if any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") for c in first.children) or \
            not any(c.lower_ in MANNER and c.i > first.i or  # "Pop into the bike shop"
                    c.dep_ == "prep" and c.lower_ in GOING and c.i == first.i + 1
                    for c in first.children) or first.dep_ == "advcl" and first.i != 0:
        return
    first.tag_, first.pos_ = "VB", "VERB"


# Where to go, said right after an imperative ("Pop into the bike shop", "Nip to the chemist").
GOING = frozenset({"into", "to", "over", "down", "round", "across", "along", "up", "in"})


def _split(first: Token, second: Token) -> bool:
    return first.tag_ == "NN" and second.tag_ in ("NN", "NNS") and first.dep_ in HELD and \
        second.dep_ in STRAYED and second.head is not first and not any(
            c.dep_ in ("cc", "punct") for c in (*first.children, *second.children)) and \
        not any(c.i > second.i for c in first.children)


def _rejoin(first: Token, second: Token) -> None:
    modifiers = [c for c in first.children if c.i < first.i]  # "the" of "the help button"
    second.head, second.dep_ = first.head, first.dep_
    first.head, first.dep_ = second, "compound"
    for modifier in modifiers:
        modifier.head = second
