"""Idioms: fixed expressions read as the plain words they mean, before the literal reading.

"I can't bear this noise" is a complaint about the noise, not the lack "not be able to bear the
noise"; "It's raining cats and dogs" is rain; "I could eat a horse" is hunger; "I'm over the
moon" is no problem at all. The table is data/idioms.yaml (its comments say where it comes
from). Each entry is matched on the lemmas of the parse with spaCy's Matcher; the analyser then
reads the utterance with the matched words replaced by the entry's plain words.
"""

from __future__ import annotations

import functools
from typing import Annotated

from pydantic import Field, StringConstraints
from spacy.language import Language
from spacy.matcher import Matcher
from spacy.tokens import Doc, Token

from apprentice.knowledge.documents import Schema, load
from apprentice.nlp.anchors import Anchors
from apprentice.nlp.lexicon import DATA, LexiconFileError

__all__ = ["Idiom", "IdiomReader", "idioms"]

END = "END"  # in `then`: the utterance may end right after the expression
Text = Annotated[str, StringConstraints(min_length=1, max_length=200)]


class Idiom(Schema):
    """One entry of data/idioms.yaml (see the comments in that file)."""

    says: Text
    then: list[Text] = Field(default_factory=list)
    means: Text
    example: Text
    plain: Text


class IdiomsFile(Schema):
    """The schema of data/idioms.yaml."""

    idioms: Annotated[list[Idiom], Field(min_length=1)]


@functools.cache
def idioms() -> tuple[Idiom, ...]:
    """The entries of data/idioms.yaml, validated (read once)."""
    return tuple(load(IdiomsFile, DATA / "idioms.yaml", error=LexiconFileError).idioms)


def _pattern(says: str) -> list[dict[str, object]]:
    """The Matcher pattern of an entry's `says`: one token per word, "a|b" either lemma, a
    trailing "?" optional."""
    pattern: list[dict[str, object]] = []
    for word in says.split():
        optional = word.endswith("?")
        token: dict[str, object] = {"LEMMA": {"IN": word.rstrip("?").split("|")}}
        if optional:
            token["OP"] = "?"
        pattern.append(token)
    return pattern


def _be(before: Token | None) -> str:
    """The form of "be" after the subject just before an idiom ("I am", "my feet are")."""
    if before is None:
        return "is"
    word = before.lower_
    if word == "i":
        return "am"
    if word in ("you", "we", "they") or before.tag_ in ("NNS", "NNPS"):
        return "are"
    return "is"


class IdiomReader:
    """Finds the idioms of data/idioms.yaml in a parse and says the utterance plainly."""

    def __init__(self, nlp: Language) -> None:
        self._entries = idioms()
        self._matcher = Matcher(nlp.vocab, validate=True)
        patterns = [_pattern(entry.says) for entry in self._entries]
        for number, pattern in enumerate(patterns):
            self._matcher.add(str(number), [pattern])
        self._anchors = Anchors(patterns)  # a doc without any idiom's words skips the Matcher
        self._vocab = nlp.vocab

    def plain(self, doc: Doc) -> str | None:
        """The utterance with each idiom replaced by its plain words; None when it has none."""
        found: list[tuple[int, int, Idiom]] = []
        if self._anchors.absent(doc):
            return None
        for match_id, start, end in sorted(self._matcher(doc), key=lambda m: m[1] - m[2]):
            entry = self._entries[int(self._vocab.strings[match_id])]
            if not self._followed(doc, end, entry):
                continue
            if all(end <= s or start >= e for s, e, _ in found):  # the longest one wins
                found.append((start, end, entry))
        if not found:
            return None
        parts: list[str] = []
        i = 0
        for start, end, entry in sorted(found, key=lambda f: f[0]):
            parts.append(doc[i:start].text_with_ws)
            before = doc[start - 1] if start > 0 else None
            if before is not None and not before.whitespace_:
                parts.append(" ")  # "I'm fed up with" -> "I hate", not "Ihate"
            # A past "was"/"were" stays past ("My feet were killing me" -> "were hurting").
            be = doc[start].lower_ if doc[start].lower_ in ("was", "were") else _be(before)
            parts.append(entry.means.replace("{be}", be) + doc[end - 1].whitespace_)
            i = end
        parts.append(doc[i:].text_with_ws)
        return "".join(parts)

    def _followed(self, doc: Doc, end: int, entry: Idiom) -> bool:
        """Whether the word after the match is one the entry allows (`then`)."""
        if not entry.then:
            return True
        if end >= len(doc):
            return END in entry.then
        return doc[end].pos_ in entry.then
