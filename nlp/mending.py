"""Mending a misparse of the small English pipeline that the analyser would otherwise read wrong.

The small model often splits a noun-noun compound in two ("press the help button": "help" the
object and "button" a conjunct of the verb; "by pressing the help button": "button" the object of
"by"). Read as parsed, the way to solve it is "button". The component puts the compound back:
the second noun takes the first one's place and the first becomes its modifier.
"""

from __future__ import annotations

from spacy.language import Language
from spacy.tokens import Doc, Token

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
    return doc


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
