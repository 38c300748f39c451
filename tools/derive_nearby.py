"""Derive data/wordnet_nouns.txt, data/wordnet_opposites.txt and data/wordnet_kin.txt from
WordNet 3.0, once.

    apt-get install wordnet-base        # Princeton WordNet 3.0 (Debian's package)
    .venv/bin/python tools/derive_nearby.py [/usr/share/wordnet]

Both tables only ever make the robot *ask* ("Do you mean like the lift not working?"), never
merge two concepts by themselves (nlp/meaning.py):

- nouns: each line a noun, then the other one-word names of its most frequent sense and of the
  nouns whose most frequent sense it names ("elevator lift", "nappy diaper napkin"), so "The
  elevator isn't working" can meet a known "The lift isn't working";
- opposites: each line a verb and its WordNet antonym in one of its three most frequent senses
  ("find lose", "remember forget"), so "I can't find my wallet" can meet "I lost my wallet";
- kin: each line a word, then its kin: for a noun, the nouns its most frequent sense is a kind
  of, the kinds of it, and the other kinds of the same thing when there are few ("tea coffee
  cocoa ...", "migraine headache"); for a verb, the members of its two most frequent senses
  ("misplace lose mislay"). Only words lemminflect knows, so rare and proper names stay out.

The licence of WordNet is in data/WORDNET-LICENSE.
"""

from __future__ import annotations

import sys
from pathlib import Path

from derive_lexicon import POS, WordNet

DATA = Path(__file__).resolve().parent.parent / "data"
HEADER = "# Derived from Princeton WordNet 3.0 by tools/derive_nearby.py; do not edit by hand.\n" \
         "# WordNet licence: data/WORDNET-LICENSE.\n"


def noun_names(wn: WordNet) -> dict[str, list[str]]:
    """Each noun's other names: the one-word members of every noun's first sense, both ways
    (a line per word, so the robot looks a word up without building an index)."""
    names: dict[str, set[str]] = {}
    for (_word, pos), offsets in wn.index.items():
        if pos != "noun" or not offsets:
            continue
        members = {w for w in wn.words(("noun", offsets[0])) if len(w) > 2 and w.isalpha()}
        for member in members if len(members) > 1 else ():
            names.setdefault(member, set()).update(members - {member})
    return {word: sorted(others) for word, others in sorted(names.items())}


def antonyms(root: Path) -> dict[tuple[str, int], list[tuple[str, str, int, int]]]:
    """The lexical antonym pointers of verb synsets: (source word, target pos, target offset,
    target word number) by synset."""
    found: dict[tuple[str, int], list[tuple[str, str, int, int]]] = {}
    for line in (root / "data.verb").read_text(errors="replace").splitlines():
        if line.startswith(" "):
            continue
        f = line.split(" | ")[0].split()
        count = int(f[3], 16)
        words = [f[4 + 2 * i].lower().split("(")[0] for i in range(count)]
        at = 4 + 2 * count
        for i in range(int(f[at])):
            symbol, offset, pos, numbers = f[at + 1 + 4 * i: at + 5 + 4 * i]
            source, target = int(numbers[:2], 16), int(numbers[2:], 16)
            if symbol == "!" and source:
                found.setdefault(("verb", int(f[0])), []).append(
                    (words[source - 1], POS[pos], int(offset), target))
    return found


def opposites(wn: WordNet, root: Path) -> dict[str, str]:
    """Each verb's antonym in the first of its three most frequent senses that has one."""
    pointers = antonyms(root)
    result: dict[str, str] = {}
    for (word, pos), offsets in sorted(wn.index.items()):
        if pos != "verb" or not word.isalpha():
            continue
        for offset in offsets[:3]:
            targets = [wn.data[(p, o)][0][t - 1] for source, p, o, t in
                       pointers.get(("verb", offset), []) if source == word]
            targets = [t for t in targets if t.isalpha()]
            if targets:
                result[word] = targets[0]
                break
    return result


SIBLINGS = 30  # a kind with more kinds than this ("person") says too little to be kin


def kin(wn: WordNet) -> dict[str, list[str]]:
    """Each word's kin (see the module docstring), both ways."""
    from lemminflect import getAllLemmas

    def usable(word: str) -> bool:
        return len(word) > 2 and word.isalpha() and bool(getAllLemmas(word))

    def hypernyms(synset: tuple[str, int]) -> list[tuple[str, int]]:
        return wn.related(synset, "@") + wn.related(synset, "@i")

    found: dict[str, set[str]] = {}
    first = {word: ("noun", offsets[0]) for (word, pos), offsets in wn.index.items()
             if pos == "noun" and offsets and usable(word)}
    kinds: dict[tuple[str, int], set[str]] = {}
    for word, synset in first.items():
        for above in hypernyms(synset):
            kinds.setdefault(above, set()).add(word)
    for word, synset in first.items():
        for above in hypernyms(synset):
            for member in (w for w in wn.words(above) if usable(w)):
                found.setdefault(word, set()).add(member)
                found.setdefault(member, set()).add(word)
            if len(kinds[above]) <= SIBLINGS:
                found.setdefault(word, set()).update(kinds[above] - {word})
    for (word, pos), offsets in wn.index.items():
        if pos != "verb" or not usable(word):
            continue
        for offset in offsets[:2]:
            for member in (w for w in wn.words(("verb", offset)) if usable(w) and w != word):
                found.setdefault(word, set()).add(member)
                found.setdefault(member, set()).add(word)
    return {word: sorted(others) for word, others in sorted(found.items()) if others}


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "/usr/share/wordnet")
    wn = WordNet(root)
    (DATA / "wordnet_nouns.txt").write_text(
        HEADER + "".join(f"{word} {' '.join(others)}\n"
                         for word, others in noun_names(wn).items()))
    (DATA / "wordnet_opposites.txt").write_text(
        HEADER + "".join(f"{word} {opposite}\n" for word, opposite in opposites(wn, root).items()))
    (DATA / "wordnet_kin.txt").write_text(
        HEADER + "".join(f"{word} {' '.join(others)}\n" for word, others in kin(wn).items()))


if __name__ == "__main__":
    main()
