"""Spelling: typos corrected with symspellpy, only in words nobody knows.

symspellpy ships its English frequency dictionary (82,765 words, MIT licence); the words used more
than a threshold are loaded, once, the first time an unknown word is seen (about 0.7 s), so a
conversation without typos never pays for it. A word is corrected only when neither lemminflect's
English dictionary, nor our lexicons, nor the frequency dictionary know it, when it is not a
name (capitalised inside a sentence) and when one candidate is one edit away; a candidate our
lexicons know wins over a more frequent one ("hungy" is "hungry", not "hung"). Before that,
stretched letters ("soooo", "coooold") and a dropped g ("leakin") are undone when that makes a
known word.
"""

from __future__ import annotations

import functools
import itertools
import re
import threading
from importlib import resources

from apprentice.nlp.inflection import is_known_word
from apprentice.nlp.lexicon import lexicon

MIN_COUNT = 200_000  # words rarer than this in the dictionary are not candidates
WORD = re.compile(r"(?<![\w'])[A-Za-z]{4,}(?![\w'])")
STRETCHED = re.compile(r"([a-z])\1{2,}")  # a letter typed three times or more: "soooo"
_lock = threading.Lock()


@functools.cache
def _speller():  # type: ignore[no-untyped-def]
    from symspellpy import SymSpell

    speller = SymSpell(max_dictionary_edit_distance=1, prefix_length=7)
    path = resources.files("symspellpy") / "frequency_dictionary_en_82_765.txt"
    with path.open(encoding="utf-8") as lines:
        for line in lines:
            word, _, count = line.partition(" ")
            if int(count) >= MIN_COUNT:
                speller.create_dictionary_entry(word, int(count))
    return speller


@functools.cache
def _ours() -> frozenset[str]:
    """The words of our lexicons: known, and preferred as corrections."""
    words = lexicon()
    found: set[str] = set(words.discomfort) | set(words.complaint_words) | set(words.lacks)
    found |= set(words.synonyms) | set(words.synonyms.values()) | set(words.mishaps)
    found |= set(words.wrong_states) | set(words.people) | set(words.intensifiers)
    found |= words.everyday | words.good_states | words.pets | words.body | words.urges
    for phrase in (*words.fillers, *words.softeners, *words.acknowledgements, *words.dismay):
        found.update(phrase.split())
    for group in (*words.answers.values(), *words.social.values()):
        for phrase in group:
            found.update(phrase.split())
    return frozenset(found)


@functools.cache
def _unspeakable() -> frozenset[str]:
    """Words a correction never makes: profanity, slurs, insults, sexual words ("wonky" is not
    "honky")."""
    from apprentice.nlp.safety_data import safety_data

    data = safety_data()
    return frozenset().union(*data.words.values(), data.insults, data.insulting)


def _unknown(word: str) -> bool:
    lower = word.lower()
    return not (is_known_word(lower) or lower in _ours())


def respelt(word: str) -> str | None:
    """The word as written without stretching or a dropped g, when that is a known word:
    "soooo" -> "so", "coooold" -> "cold", "leakin" -> "leaking"; None when neither is."""
    lower = word.lower()
    forms = [STRETCHED.sub(r"\1", lower), STRETCHED.sub(r"\1\1", lower)] if \
        STRETCHED.search(lower) else []
    if lower.endswith("in"):
        forms.append(lower + "g")
    known = next((form for form in forms if not _unknown(form)), None)
    if known is None:
        return None
    return known.capitalize() if word[0].isupper() else known


def _one_letter_doubled(word: str, term: str) -> bool:
    """The term is the word with one of its letters written twice ("ballon" -> "balloon"):
    the commonest slip, preferred over another word as near."""
    return len(term) == len(word) + 1 and any(
        term[i] == term[i + 1] and term[:i] + term[i + 1:] == word for i in range(len(term) - 1))


def unlisped(word: str) -> str | None:
    """The word said with a lisp written as spoken, put back: "thith" -> "this", "jutht" ->
    "just", "thlopeth" -> "slopes" (each "th" that may be an "s", the last first); None when no
    such form is a known word."""
    lower = word.lower()
    spots = [m.start() for m in re.finditer("th", lower)]
    for count in range(1, len(spots) + 1):
        for chosen in itertools.combinations(reversed(spots), count):
            form = "".join("s" if i in chosen else ("" if i - 1 in chosen else ch)
                           for i, ch in enumerate(lower))
            if len(form) >= 2 and not _unknown(form):
                return form.capitalize() if word[0].isupper() else form
    return None


def _lisped(text: str) -> bool:
    """Two or more unknown words that are known words with a lisp put back: the speaker
    writes as they speak ("Thith amp ith buthing"); one alone may be a typo."""
    found = [w for w in re.findall(r"[A-Za-z]*th[A-Za-z]*", text)
             if _unknown(w) and unlisped(w) is not None]
    return len(found) >= 2


def correct(text: str) -> str:
    """The text with its unknown words corrected, when a correction is clear."""
    if "th" in text.lower() and _lisped(text):
        text = re.sub(r"[A-Za-z]*th[A-Za-z]*", lambda m: (
            unlisped(m.group(0)) or m.group(0)) if _unknown(m.group(0)) else m.group(0), text)

    def fix(match: re.Match[str]) -> str:
        word = match.group(0)
        if STRETCHED.search(word.lower()) and not is_known_word(word.lower()) and (
                plain := respelt(word)) is not None:
            # "soooo late": our lexicons know "soooo", the parser does not; a drawn-out
            # "nooo" is dismay, not the answer no
            return word[:4] if plain.lower() == "no" else plain
        if not _unknown(word) or (word[0].isupper() and match.start() > 0
                                  and text[:match.start()].rstrip()[-1:] not in ".!?"):
            return word  # known, or a name ("I'm from Leeds")
        if (plain := respelt(word)) is not None:
            return plain
        with _lock:
            speller = _speller()
            if word.lower() in speller.words:
                return word
            from symspellpy import Verbosity
            candidates = speller.lookup(word.lower(), Verbosity.CLOSEST, 1)
        candidates = [c for c in candidates if c.term not in _unspeakable()]
        if not candidates:
            return word
        ours = [c for c in candidates if _one_letter_doubled(word.lower(), c.term)] or [
            c for c in candidates if c.term in _ours()]  # "ballon", "stoped": a letter twice
        best = (ours or candidates)[0].term
        if len(candidates) > 1 and not ours and candidates[1].count * 2 > candidates[0].count:
            return word  # two likely words: leave it
        return best.capitalize() if word[0].isupper() else best
    return WORD.sub(fix, text)
