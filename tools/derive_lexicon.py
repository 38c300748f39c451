"""Derive data/wordnet.yaml from WordNet 3.0, once, so the robot never reads WordNet at run time.

    apt-get install wordnet-base        # Princeton WordNet 3.0 (Debian's package)
    .venv/bin/python tools/derive_lexicon.py [/usr/share/wordnet] > data/wordnet.yaml

For a short list of senses that matter to the robot (discomfort, weather, states, mishaps), it
reads the WordNet synsets of the chosen sense and, for adjectives, the satellites "similar to" it,
and writes which words key as which canonical word. It also writes the nouns that name a person
(the hyponyms of relative and a few person senses), the verbs of a mishap and the adjectives of
a state that is wrong. The licence of WordNet is in data/WORDNET-LICENSE.
"""

from __future__ import annotations

import sys
from collections import defaultdict
from pathlib import Path

POS = {"n": "noun", "v": "verb", "a": "adj", "s": "adj", "r": "adv"}

# canonical word <- senses (word, WordNet pos, sense number) whose words all key as it, and the
# words by which "similar to" satellites of those senses are taken too (adjectives).
SYNONYMS: list[tuple[str, list[tuple[str, str, int]], set[str]]] = [
    ("cold", [("cold", "adj", 1), ("chilly", "adj", 2)], {"chilly", "icy", "frosty"}),
    ("wet", [("wet", "adj", 1)], {"sodden", "damp", "moist"}),
    ("angry", [("angry", "adj", 1), ("furious", "adj", 2), ("cross", "adj", 2)],
     {"furious", "irate", "incensed", "huffy"}),
    ("tired", [("tired", "adj", 1)], {"weary", "exhausted", "beat", "bleary"}),
    ("hungry", [("hungry", "adj", 1)], {"famished", "peckish"}),
    ("scared", [("scared", "adj", 1), ("afraid", "adj", 1)], set()),
    ("sad", [("sad", "adj", 1)], {"melancholy"}),
    ("loud", [("loud", "adj", 1)], {"deafening", "blaring"}),
    ("sick", [("ill", "adj", 1), ("nauseous", "adj", 1)], set()),
    ("broken", [("broken", "adj", 11)], set()),
    ("dizzy", [("dizzy", "adj", 1)], set()),
    ("lonely", [("lonely", "adj", 1)], set()),
    ("sweat", [("sweat", "verb", 1)], set()),
    ("lose", [("misplace", "verb", 1)], set()),
]
# Words WordNet files under a sense but that the robot keeps apart: concepts of their own in what
# people taught (freezing is not just cold), or words that mean something else in a mall.
KEEP_APART = {"freezing", "freeze", "cool", "warm", "mad", "crazy", "black", "blue", "dark",
              "green", "down", "low", "brown", "unfit", "hard", "fresh", "raw", "smart", "crank",
              "high", "full", "open", "uneasy", "blistering", "red", "pink", "white", "tight",
              "spicy", "live", "lively", "heavy", "big", "old", "dead", "fast", "new", "young",
              "bored", "beat", "empty", "sore", "crabbed", "fussy", "parky", "worn", "drawn",
              "spent", "stiff", "loaded", "frozen", "loathsome", "nauseating", "noisome",
              "offensive", "sickening", "vile", "crisp", "snappy", "nipping", "polar", "lone",
              "alone", "sudate", "esurient", "aweary", "gelid", "umbrageous", "ireful"}
# Verbs whose past says something went wrong for the speaker ("I dropped my ice cream").
MISHAPS = [("drop", 1), ("spill", 1), ("forget", 1), ("forget", 2), ("lose", 1), ("lose", 2),
           ("break", 3), ("break", 5), ("miss", 2), ("miss", 3), ("fall", 1), ("trip", 1),
           ("slip", 1), ("tear", 1), ("burn", 1), ("cut", 1), ("crash", 2), ("stain", 1),
           ("smash", 1), ("crack", 1), ("ruin", 1), ("scratch", 1), ("sprain", 1), ("twist", 5),
           ("bump", 1), ("injure", 1), ("hurt", 1), ("damage", 1), ("misplace", 1),
           ("spoil", 1), ("leak", 1), ("bang", 1), ("steal", 1), ("splash", 2), ("sting", 1),
           ("choke", 1), ("faint", 1), ("wreck", 1), ("chip", 2),
           ("bruise", 1), ("scald", 1), ("dent", 1), ("shatter", 1), ("stub", 1)]
# Adjectives of a state that is wrong ("The lift is broken", "My phone is dead").
WRONG = [("broken", 1), ("broken", 4), ("late", 1), ("closed", 1), ("empty", 1), ("flat", 5),
         ("stuck", 1), ("dirty", 1), ("lost", 1), ("missing", 1), ("damaged", 1), ("sick", 1),
         ("ill", 1), ("injured", 1), ("wet", 1), ("locked", 1), ("blocked", 1), ("cancelled", 1),
         ("delayed", 1), ("ruined", 1), ("stolen", 1), ("sore", 1), ("faulty", 1),
         ("dead", 1), ("slow", 1), ("lame", 1), ("itchy", 1), ("smelly", 1), ("jammed", 1),
         ("torn", 1), ("crowded", 1), ("messy", 1), ("sticky", 1), ("swollen", 1), ("bust", 1)]
# Adjectives of a state that is good, with their "similar to" satellites: intensified ("really
# friendly") they are no problem; negated ("I don't feel well") they are one.
GOOD = [("good", 1), ("happy", 1), ("nice", 1), ("friendly", 1), ("well", 1), ("fine", 1),
        ("great", 1), ("lovely", 1), ("comfortable", 1), ("delicious", 1), ("glad", 1),
        ("pleasant", 1), ("beautiful", 1), ("clean", 1), ("fun", 1),
        ("pleased", 1), ("safe", 1), ("quiet", 1), ("helpful", 1)]
NOT_GOOD = {"hot", "solid", "large", "big", "intimate", "informal", "social", "easy", "keen",
            "bully", "fair", "golden", "bright", "companionate", "redeeming"}
PEOPLE_ROOTS = [("relative", 1), ("child", 1), ("child", 2), ("friend", 1), ("spouse", 1),
                ("parent", 1), ("grandparent", 1), ("sibling", 1), ("baby", 1),
                ("colleague", 1), ("partner", 1), ("boss", 1), ("neighbor", 1), ("girlfriend", 2),
                ("boyfriend", 1)]
PEOPLE_EXTRA = ["kid", "kids", "mum", "mom", "mummy", "mommy", "dad", "daddy", "grandma",
                "grandpa", "granny", "nan", "nana", "hubby", "missus", "wife", "husband",
                "son", "daughter", "brother", "sister", "children", "friends", "boyfriend",
                "girlfriend", "mate", "toddler", "grandson", "granddaughter", "auntie", "aunt",
                "uncle", "cousin", "nephew", "niece", "fiance", "fiancee", "family",
                "parents", "neighbour", "colleague", "flatmate", "roommate", "teenager"]


# Reviewed out of what WordNet gives: other senses, rare words, words that are no mishap, wrong
# state or person in everyday talk.
NOT_MISHAPS = {"get", "go", "have", "take", "make", "come", "leave", "give", "put", "run", "let",
               "set", "do", "be", "pass", "cause", "split", "blast", "block", "blow", "boom",
               "bury", "check", "fire", "fret", "nail", "rub", "smart", "turn", "squish",
               "squelch", "slop", "slosh", "wrack", "rick", "wrick", "bollocks", "bollix",
               "bodge", "bobble", "muff", "flub", "fluff", "snap", "conk", "slam", "bite",
               "knock", "ache", "chafe", "destroy", "bumble", "whip"}
NOT_WRONG = KEEP_APART - {"dead", "full", "down"} | {
    "antsy", "conceited", "egotistic", "egotistical", "feeble", "vain", "sensitive", "tender",
    "funky", "gluey", "glutinous", "gummy", "mucilaginous", "viscid", "viscous", "pasty",
    "noisome", "fetid", "foetid", "off", "fidgety", "fretful", "lacerate", "unkept", "mussy",
    "busy", "wet"}
# Good states whose antonyms are bad states ("fresh" -> "stale"): not sizes ("great" -> "small").
BAD_OF = [sense for sense in GOOD if sense not in (("great", 1), ("quiet", 1))] + [("fresh", 1)]
# Antonyms of good states that are no trouble in everyday talk, or mean something else.
NOT_BAD = {"loud", "noisy", "plain", "homely", "ordinary", "simple", "unused", "used", "old",
           "hot", "light", "funny", "negative", "sharp", "tough", "mean", "tart", "acid",
           "atomic", "bantam", "rubber", "lesser", "pensive", "naughty", "sorry", "wild",
           "desperate", "bitter", "elfin", "elflike", "gnomish", "midget", "micro", "pocketable",
           "diminutive", "bittie", "bitty", "wee", "weensy", "weeny", "teensy", "teentsy",
           "teeny", "tiny", "little", "littler", "small", "smaller", "smallish", "petite", "slim",
           "slender", "lean", "puny", "runty", "shrimpy", "undersize", "undersized", "miniature",
           "minute", "minuscule", "miniscule", "infinitesimal", "microscopic", "microscopical",
           "subatomic", "lilliputian", "dinky", "dwarfish", "uncool", "riotous", "severe",
           "autistic", "diabetic", "spastic", "paralytic", "paraplegic", "gouty", "convalescent",
           "recovering", "suicidal", "grotesque", "chanceful", "breakneck", "heavyhearted"}
NOT_PEOPLE = {"bastard", "filicide", "cuckold", "date", "chief", "fry", "familiar", "fellow",
              "escort", "baas", "gaffer", "ganger", "foreman", "buster", "brat", "babe", "boy",
              "girl", "eldest", "firstborn", "associate", "companion", "consort", "adopter",
              "affine", "agnate", "cognate", "enate", "ancestor", "ancestress", "antecedent",
              "ascendant", "ascendent", "begetter", "descendant", "descendent", "forbear",
              "forebear", "forefather", "foremother", "fosterling", "foundling", "changeling",
              "benedick", "benedict", "bigamist", "cherub", "kin", "kinsman", "kinswoman",
              "relation", "relative", "sibling", "parent", "spouse", "mate", "partner", "issue",
              "offspring", "progeny", "child", "boss", "head", "honcho", "beau", "swain",
              "young", "youngster", "tiddler", "minor", "nipper", "tike", "tyke", "shaver",
              "small", "juvenile", "kid", "light", "monkey", "root", "silly", "peanut",
              "quad", "quin", "quint", "imp", "rascal", "rapscallion", "scalawag", "scallywag",
              "scamp", "urchin", "waif", "intimate", "monogamist", "monogynist", "polygamist",
              "matrikin", "matrisib", "patrikin", "patrisib", "kinsperson", "helpmeet",
              "picaninny", "piccaninny", "pickaninny", "papoose", "pappoose", "nestling",
              "nurseling", "nursling", "suckling", "yearling", "sib", "orphan", "honeymooner"}


# Close but kept apart: the words of a canonical word's senses and of all their "similar to"
# satellites that do not key as it. Someone saying one ("I'm parky") when only the canonical
# concept is known is asked "Do you mean like being cold?" (nlp/meaning.py). Reviewed out: words
# with another everyday sense, or that name a condition rather than a feeling.
NOT_CLOSE = {"bleak", "crisp", "cutting", "raw", "snappy", "polar", "black", "fussy", "sore",
             "big", "vocal", "dead", "empty", "light", "green", "funny", "numb", "hunted",
             "autistic", "diabetic", "spastic", "paralytic", "paraplegic", "palsied", "gouty",
             "consumptive", "rachitic", "scrofulous", "tubercular", "tuberculous", "bronchitic",
             "hallucinating", "delirious", "offensive", "loathsome", "nauseating", "noisome",
             "sickening", "vile", "unwholesome", "washed", "sticky", "tacky", "sloppy",
             "steaming", "steamy", "reeking", "rainy", "showery", "drizzly", "misty", "humid",
             "muggy", "boggy", "marshy", "miry", "quaggy", "sloughy", "swampy", "mucky",
             "muddy", "squashy", "watery", "rheumy", "bittersweet", "tragic", "tragical",
             "tragicomic", "tragicomical", "pensive", "clarion", "earthshaking", "shattering",
             "shouted", "yelled", "alone", "lone", "unaccompanied", "bored", "drawn", "spent",
             "worn", "ragged", "raddled", "flagging", "drooping", "beat", "careworn", "haggard",
             "mad", "smoldering", "smouldering", "provoked", "aggravated", "upset",
             "stricken", "afflicted", "recovering", "convalescent", "peaked", "seedy", "livery",
             "faint", "swooning", "refrigerant", "refrigerated", "refrigerating",
             "frigorific", "algid", "acold", "frore", "hangdog", "shocked", "aghast",
             "appalled", "dismayed", "horrified", "esurient", "aweary", "sudate",
             "umbrageous", "ireful", "crabbed", "supperless", "xenophobic", "hydrophobic",
             "shitless", "triskaidekaphobic", "mysophobic", "algophobic", "aquaphobic",
             "acrophobic", "agoraphobic", "claustrophobic", "rickety", "paralyzed", "bedfast",
             "bedrid", "bedridden", "heatless", "besprent", "aguish", "liverish"}
# Everyday words WordNet files elsewhere that are close to a canonical word.
CLOSE_EXTRA = {"freeze": "cold", "frozen": "cold", "shivery": "cold", "knackered": "tired",
               "starve": "hungry", "soaked": "wet", "drenched": "wet"}


# Noun senses of an ailment or mishap one can have ("got a migraine", "has a puncture", "has
# fleas"): their hyponyms, keeping a word only when its most frequent sense is among them.
AILMENTS = [("illness", 1), ("symptom", 1), ("injury", 1), ("pain", 1), ("mishap", 1),
            ("ectoparasite", 1), ("infection", 1), ("wound", 1), ("misadventure", 1)]
# Of these, every word whatever its first sense: "tick" is first the sound, but a dog with ticks
# has parasites.
DISEASES = [("illness", 1), ("ectoparasite", 1), ("infection", 1)]
NOT_AILMENTS = {"add", "amd", "cf", "dle", "dm", "bends", "bighead", "blackheart", "bunt",
                "mouse", "breakdown", "collapse", "depression", "drop", "blast", "smut", "rust",
                "scab", "wilt", "crown", "curl", "leak", "spot", "ms"}
# Verb senses of harm done to someone ("I've been overcharged", "been stung", "been ripped off").
HARMS = [("cheat", 1), ("injure", 1), ("bite", 1), ("sting", 1), ("rob", 1), ("attack", 1),
         ("overcharge", 1), ("steal", 1), ("hurt", 1), ("insult", 1), ("scratch", 1)]
NOT_HARMS = {"beat", "juggle", "short", "turn", "grass", "pull", "skin", "hit", "strike", "stroke",
             "surprise", "occupy", "gas", "storm", "ebb", "chop", "slice", "pepper", "zap",
             "rack", "squeeze", "wring", "hook", "plume", "soak", "pluck", "bleed", "nip",
             "snap", "nibble", "gnaw", "surround", "circumvent", "retaliate", "shell"}
# Going astray, said of someone else or a pet: alone ("the hamster's escaped") or with off/away
# (STRAY_OFF: "wandered off").
STRAYS = [("escape", 1), ("go_off", 1), ("run_away", 1)]
STRAY_OFF = [("wander", 1)]
# What one has to put up with, so that more of it is a problem ("The queue is massive", "The
# bill is enormous"), and the adjectives of size and length that say there is a lot of it.
BURDENS = [("queue", 1), ("delay", 1), ("wait", 2), ("traffic", 1), ("price", 1), ("price", 2),
           ("cost", 1), ("bill", 2), ("fee", 1), ("fare", 1), ("crowd", 1)]
EXCESS = [("large", 1), ("long", 1), ("long", 2)]
NOT_EXCESS = {"great", "double", "deep", "broad", "wide", "spacious", "epic", "heroic", "far",
              "stretch", "oblong", "polysyllabic", "sesquipedalian", "durable", "perennial",
              "lasting", "chronic", "continuing", "extended", "extendible", "extendable",
              "semipermanent", "longitudinal", "eternal", "agelong", "bimestrial", "ample",
              "cosmic", "puffy", "bouffant", "lank", "elongate", "elongated", "lengthened",
              "overnight"}
# Visits: "I dropped by" is no mishap although "drop" is one.
VISITS = [("visit", 1), ("drop_by", 1), ("pop_in", 1)]


class WordNet:
    def __init__(self, root: Path) -> None:
        self.root = root
        self.index: dict[tuple[str, str], list[int]] = {}
        self.data: dict[tuple[str, int], tuple[list[str], list[tuple[str, int, str]]]] = {}
        for pos in ("noun", "verb", "adj"):
            for line in (root / f"index.{pos}").read_text().splitlines():
                if line.startswith(" "):
                    continue
                f = line.split()
                n_ptr = int(f[3])
                offsets = [int(o) for o in f[4 + n_ptr + 2:]]
                self.index[(f[0], pos)] = offsets
            for line in (root / f"data.{pos}").read_text(errors="replace").splitlines():
                if line.startswith(" "):
                    continue
                f = line.split(" | ")[0].split()
                count = int(f[3], 16)
                words = [f[4 + 2 * i].lower() for i in range(count)]
                words = [w.split("(")[0] for w in words]
                at = 4 + 2 * count
                n = int(f[at])
                ptrs = [(f[at + 1 + 4 * i], int(f[at + 2 + 4 * i]), POS[f[at + 3 + 4 * i]])
                        for i in range(n)]
                self.data[(pos, int(f[0]))] = (words, ptrs)

    def sense(self, word: str, pos: str, number: int) -> tuple[str, int] | str:
        """The synset of a word's sense; the word itself when WordNet lacks that sense."""
        offsets = self.index.get((word, pos), [])
        return (pos, offsets[number - 1]) if len(offsets) >= number else word

    def all_words(self, synset: tuple[str, int] | str) -> list[str]:
        """The words of a synset, phrasal verbs too ("rip_off")."""
        return [synset] if isinstance(synset, str) else list(self.data[synset][0])

    def first(self, word: str, pos: str) -> tuple[str, int] | None:
        """The most frequent sense of a word."""
        offsets = self.index.get((word, pos), [])
        return (pos, offsets[0]) if offsets else None

    def words(self, synset: tuple[str, int] | str) -> list[str]:
        if isinstance(synset, str):
            return [synset]
        return [w for w in self.data[synset][0] if "_" not in w and "-" not in w]

    def related(self, synset: tuple[str, int] | str, symbol: str) -> list[tuple[str, int]]:
        if isinstance(synset, str):
            return []
        return [(pos, off) for s, off, pos in self.data[synset][1] if s == symbol]

    def hyponyms(self, synset: tuple[str, int] | str, depth: int = 3) -> set[tuple[str, int] | str]:
        found: set[tuple[str, int] | str] = {synset}
        frontier: list[tuple[str, int] | str] = [synset]
        for _ in range(depth):
            frontier = [h for s in frontier for h in self.related(s, "~")]
            found.update(frontier)
        return found


def main() -> None:
    wn = WordNet(Path(sys.argv[1] if len(sys.argv) > 1 else "/usr/share/wordnet"))
    synonyms: dict[str, str] = {}
    for canonical, senses, via in SYNONYMS:
        members: set[str] = set()
        for word, pos, number in senses:
            synset = wn.sense(word, pos, number)
            members.update(wn.words(synset))
            for similar in wn.related(synset, "&"):
                if via & set(wn.words(similar)):
                    members.update(wn.words(similar))
        for member in sorted(members):
            if member != canonical and member not in KEEP_APART and member not in synonyms:
                synonyms[member] = canonical
    mishaps = sorted({w for word, n in MISHAPS for w in wn.words(wn.sense(word, "verb", n))}
                     - NOT_MISHAPS
                     | {"break", "lock"})
    wrong = sorted({w for word, n in WRONG for w in wn.words(wn.sense(word, "adj", n))}
                   - NOT_WRONG | {"dead", "flat", "full", "down", "declined", "canceled",
                                  "overbooked", "stuck", "broken"})
    good: set[str] = {"ok", "okay", "alright", "fantastic", "amazing", "brilliant", "wonderful",
                      "awesome", "perfect", "excellent", "super", "gorgeous"}
    for word, n in GOOD:
        synset = wn.sense(word, "adj", n)
        good.update(wn.words(synset))
        for similar in wn.related(synset, "&"):
            good.update(wn.words(similar))
    good -= NOT_GOOD
    people: set[str] = set(PEOPLE_EXTRA) | {"child", "partner", "boss", "kid", "boy", "girl", "lad",
                          "lass"}
    for word, n in PEOPLE_ROOTS:
        for synset in wn.hyponyms(wn.sense(word, "noun", n), depth=1):
            people.update(w for w in wn.words(synset) if len(w) > 2 and w not in NOT_PEOPLE)
    close = _close(wn, synonyms)
    extra = _situations(wn, good)
    groups: dict[str, list[str]] = defaultdict(list)
    for word, canonical in synonyms.items():
        groups[canonical].append(word)
    out = ["# Derived from Princeton WordNet 3.0 by tools/derive_lexicon.py; do not edit by hand.",
           "# WordNet licence: data/WORDNET-LICENSE.", "", "synonyms:"]
    for canonical in sorted(groups):
        out.append(f"  {canonical}: [{', '.join(sorted(groups[canonical]))}]")
    out.append(f"mishaps: [{', '.join(mishaps)}]")
    out.append(f"wrong_states: [{', '.join(wrong)}]")
    out.append(f"people: [{', '.join(sorted(people))}]")
    out.append(f"good_states: [{', '.join(sorted(good))}]")
    near: dict[str, list[str]] = defaultdict(list)
    for word, canonical in close.items():
        near[canonical].append(word)
    out.append("close:")
    for canonical in sorted(near):
        out.append(f"  {canonical}: [{', '.join(sorted(near[canonical]))}]")
    for name, words in extra.items():
        out.append(f"{name}: [{', '.join(sorted(words))}]")
    print("\n".join(out))


def _tree(wn: WordNet, roots: list[tuple[str, int]], pos: str,
          depth: int) -> set[tuple[str, int] | str]:
    return {s for word, n in roots for s in wn.hyponyms(wn.sense(word, pos, n), depth=depth)}


def _situations(wn: WordNet, good: set[str]) -> dict[str, set[str]]:
    """Ailments, harms, strays, visits and bad states: the word classes of nlp/situations.py."""
    ailing = _tree(wn, AILMENTS, "noun", 6)
    diseased = _tree(wn, DISEASES, "noun", 6)  # words of another first sense too ("ticks")
    ailments = {w for s in ailing for w in wn.words(s) if wn.first(w, "noun") in ailing}
    ailments |= {w for s in diseased for w in wn.words(s)} - NOT_AILMENTS
    harmful = _tree(wn, HARMS, "verb", 3)
    harms = {w for s in harmful for w in wn.all_words(s)
             if "_" in w or wn.first(w, "verb") in harmful} - NOT_HARMS
    straying = {wn.sense(word, "verb", n) for word, n in STRAYS}
    strays = {w for s in straying for w in wn.all_words(s)
              if "_" in w or wn.first(w, "verb") in straying}
    burdens = {w for word, n in BURDENS
               for w in wn.words(wn.sense(word, "noun", n))} - {"menu", "hold", "terms", "account"}
    excess = {w for word, n in EXCESS for s in [wn.sense(word, "adj", n)]
              for near in [s, *wn.related(s, "&")] for w in wn.words(near)} - NOT_EXCESS
    stray_off = {w for word, n in STRAY_OFF for w in wn.words(wn.sense(word, "verb", n))}
    visits = {w for s in _tree(wn, VISITS, "verb", 1) for w in wn.all_words(s) if "_" in w}
    bad: set[str] = set()
    for word, n in BAD_OF:  # the antonyms of good states and their "similar to" satellites
        synset = wn.sense(word, "adj", n)
        for near in [synset, *wn.related(synset, "&")]:
            for opposite in wn.related(near, "!"):
                for far in [opposite, *wn.related(opposite, "&")]:
                    bad.update(wn.words(far))
    bad -= good | KEEP_APART | NOT_BAD
    return {"ailments": ailments, "harms": harms, "strays": strays, "stray_off": stray_off,
            "visits": visits, "bad_states": bad, "burdens": burdens,
            "excess": excess}


def _close(wn: WordNet, synonyms: dict[str, str]) -> dict[str, str]:
    """Words close to a canonical word but kept apart from it: word -> canonical."""
    canonicals = {canonical for canonical, _, _ in SYNONYMS}
    close: dict[str, str] = {}
    for canonical, senses, _ in SYNONYMS:
        for word, pos, number in senses:
            synset = wn.sense(word, pos, number)
            for near in [synset, *wn.related(synset, "&")]:
                for member in wn.words(near):
                    if member not in synonyms and member not in canonicals | NOT_CLOSE:
                        close.setdefault(member, canonical)
    close.update(CLOSE_EXTRA)
    return close


if __name__ == "__main__":
    main()
