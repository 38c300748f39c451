"""What a person says to someone else while talking to the robot.

A parent or a dog owner talks to the robot and, in the same breath, to the child or the dog:
"Yes. Sit, Rufus, good boy. Yes, it is.", "Yes, it is. Rufus, leave it!", "Oh for goodness'
sake. Harvey, get down off there!". The order to Rufus or Harvey is neither an answer nor a
problem; read with the rest, it turns a yes into a way to solve it or a complaint into the
problem "Harvey getting down". Such sentences are set aside when something else is said.
"""

from __future__ import annotations

import re

from spacy.tokens import Doc, Span, Token

from apprentice.nlp.lexicon import lexicon

# A name before or after a comma, or a pet praised: what may be said to someone else.
CALLED = re.compile(r"\b[A-Z][a-z]+,|,\s*[A-Z][a-z]+\s*[.!]|(?i:\bgood (?:boy|girl|dog|lad)\b"
                    r"|[.!]\s+sorry\b)")
PRAISE = frozenset({"good boy", "good girl", "good dog", "good lad", "there's a good boy",
                    "there's a good girl", "good boy!", "good girl!"})


def _called(sentence: Span) -> bool:
    """The sentence calls someone by name: "Rufus, leave it!", "Sit, Rufus, good boy."."""
    return any(t.pos_ == "PROPN" and (
        t.i + 1 < sentence.end and t.nbor(1).text == "," or
        t.i > sentence.start and t.nbor(-1).text == ",") for t in sentence)


def _order(sentence: Span) -> bool:
    """An imperative: a bare verb with no subject ("leave it", "get down off there")."""
    return any(t.tag_ == "VB" and t.dep_ in ("ROOT", "conj", "ccomp") and not any(
        c.dep_ in ("nsubj", "nsubjpass", "aux") and not _name_called(c) for c in t.children)
        for t in sentence)


def _name_called(token: Token) -> bool:
    """ "Rufus," before an order: the parser may take the name for its subject."""
    return token.pos_ == "PROPN" and token.i + 1 < len(token.doc) and token.nbor(1).text == ","


def _praise(sentence: Span) -> bool:
    """Only praise of a pet or a child ("good boy", "Sit, Rufus, good boy.")."""
    words = re.sub(r"[^a-z' ]", " ", sentence.text.lower())
    return any(p in words for p in PRAISE) and len(sentence) <= 8


def aside_to_others(doc: Doc) -> str | None:
    """The text without its sentences said to someone else (an order to a named child or pet,
    praise of a pet), when something else is said; None when there are none."""
    if CALLED.search(doc.text) is None:
        return None
    people = lexicon().people
    sentences = list(doc.sents)
    # "Stop pulling that! Sorry. They've sold out ...": an order, then an apology to the robot
    excused = {i for i, s in enumerate(sentences[:-1]) if _order(s) and
               sentences[i + 1].text.lower().startswith("sorry") and i + 1 < len(sentences)}
    kept = [s for i, s in enumerate(sentences) if not (
        _praise(s) or i in excused or _order(s) and (_called(s) or any(
            t.lower_ in people and t.i + 1 < s.end and t.nbor(1).text == "," for t in s)))]
    if not kept or len(kept) == len(sentences):
        return None
    return " ".join(s.text for s in kept)
