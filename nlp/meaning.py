"""Language learned from conversation: a phrase close to a known concept, and what it means.

A phrase whose key no knowledge has may still mean a concept the robot knows: "I'm parky" when
it knows about being cold. The measure is WordNet's, derived once into data/wordnet.yaml
(`close:`): a word of a canonical word's senses, or of their "similar to" satellites, that is
kept apart from it (freezing is not just cold). Only such a word, replaced by its canonical
word, can make a known problem's key, so the robot never asks about unrelated things; it asks
("Do you mean like being cold?") instead of guessing, and a yes is stored
(`KnowledgeBase.learn_meaning`), so the next person who says it meets the known concept.

Three more WordNet tables (data/wordnet_nouns.txt, data/wordnet_opposites.txt and
data/wordnet_kin.txt, derived by tools/derive_nearby.py) widen what the robot may ask about,
never what it merges: a noun's other names in its most frequent sense ("The elevator isn't
working" when it knows about the lift), a verb's opposite with the negation turned ("I can't
find my wallet" when it knows about losing one), and a word's kin ("I spilt tea" when it knows
about spilling coffee, "I've misplaced my ticket" when it knows about losing it). A check that
finds a known solution offers it on that condition ("Do you mean like ...? If so, ...").
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import cache

from lemminflect import getAllLemmas

from apprentice.knowledge.records import Concept, Equivalence
from apprentice.nlp.concepts import LINKING, PARTICLES
from apprentice.nlp.inflection import is_known_word, verb_forms, verb_lemma
from apprentice.nlp.lexicon import DATA, lexicon


class Meanings:
    """What the learned phrases mean, held in memory, so a turn looks a phrase up without a
    database read (every problem a person states is looked up).

    Kept fresh by whoever writes or follows the knowledge base (`actors.kb.Follower`): `learned`
    after this robot commits one, `load` when the change feed shows another process changed
    them (`kb forget --word`, another robot). Readers on other threads need no lock: each
    change replaces the whole mapping, so a reader sees the old one or the new one.
    """

    def __init__(self, equivalences: Iterable[Equivalence] = ()) -> None:
        self._by_key: Mapping[str, Concept] = {}
        self.load(equivalences)

    def get(self, phrase_key: str) -> Concept | None:
        """The known concept a phrase was learned to mean, if any."""
        return self._by_key.get(phrase_key)

    def load(self, equivalences: Iterable[Equivalence]) -> None:
        """Hold exactly these phrases (oldest first: a phrase keeps what it meant first)."""
        by_key: dict[str, Concept] = {}
        for equivalence in equivalences:
            by_key.setdefault(equivalence.phrase_key, equivalence.concept)
        self._by_key = by_key

    def learned(self, equivalence: Equivalence) -> None:
        """One phrase was committed (a phrase already held keeps its meaning, as stored)."""
        if equivalence.phrase_key not in self._by_key:
            self._by_key = {**self._by_key, equivalence.phrase_key: equivalence.concept}

    def __len__(self) -> int:
        return len(self._by_key)


def same_keys(key: str) -> list[str]:
    """The keys that say what a key says in other forms of its words (see `_same_keys`); an
    animal's trouble ("pet" in its key, nlp/concepts.py) has the same other forms, its own."""
    words = key.split()
    if "pet" not in words or len(words) == 1:
        return _same_keys(key)
    bare = " ".join(w for w in words if w != "pet")
    return [k for k in (" ".join(sorted({*other.split(), "pet"})) for other in _same_keys(bare))
            if k != key]


def _same_keys(key: str) -> list[str]:
    """The keys that say what a key says in other forms of its words, so the robot meets the
    known one without asking: a participle for its verb ("frozen" is "freezing" is "freeze",
    "spilt" is "spill"), a passive with "get" for the active ("my train got cancelled" is
    "they cancelled my train"), an ache for a part that hurts ("head hurt" is "have
    headache", and back), and broken for not working ("the lift is broken" is "the lift isn't
    working")."""
    words = key.split()
    bases = [words]
    if "get" in words and any(w != "get" and _participle(w) for w in words):
        bases.append([w for w in words if w != "get"])
    keys: list[str] = [" ".join(sorted(bases[-1]))]
    for base in bases:
        for i, word in enumerate(base):
            rest = {*base[:i], *base[i + 1:]}
            for form in sorted(verb_forms(word)):
                keys.append(_key(rest, form))
                if "get" not in rest and _participle(form):
                    keys.append(_key(rest | {"get"}, form))  # "they cancelled" / "got cancelled"
        keys += _aches(set(base))
        keys += _broken(set(base))
        keys += _not_doing(set(base))
        keys += _unstoppable(set(base))
        keys += _smashed(set(base))
        keys += _allergy(set(base))
        keys += _swallowed(set(base))
        keys += _had(set(base))
        keys += _needed(set(base))
        keys += _emptied(set(base))
        keys += _long_queue(set(base))
        keys += _spilt(set(base))
        keys += _ran_out(set(base))
        keys += _dead_battery(set(base))
        keys += _compound_ailment(set(base))
        keys += _lost(set(base))
        keys += _came_off(set(base))
        keys += _not_serving(set(base))
        if "gone" in base and len(base) > 1:  # "My purse has gone" says "I lost my purse"
            keys.append(_key(set(base) - {"gone"}, "lose"))
            keys.append(_key(set(base) - {"gone"}, "not"))  # "the sellotape's all gone"
        keys += _not_eaten(set(base))
        keys += _either_state(set(base))
        keys += _either_side(set(base))
        keys += _any_queue(set(base))
        caught = set(base) & {"get", "have"}
        if len(caught) == 1 and set(base) - caught and all(
                (w in lexicon().ailments or w in SORES or w.endswith("ache")) and
                w not in ("cold", "sick", "ill", "hot")  # getting cold is not having a cold
                for w in set(base) - caught):
            # "I'll get blisters" is "I'll have blisters", and back
            keys.append(_key(set(base) - caught, "have" if "get" in caught else "get"))
        if {"enough", "not"} <= set(base):  # "I haven't got enough money": none to spare
            keys.append(" ".join(sorted(set(base) - {"enough"})))
    return [k for k in dict.fromkeys(keys) if k != key]


# What one comes out in or gets from a day on one's feet, beside the ailments of the lexicon.
SORES = frozenset({"blister", "bruise", "cramp", "sunburn", "rash", "graze"})


def _broken(words: set[str]) -> list[str]:
    """ "The lift is broken" says "The lift isn't working", and back; so do a service that is
    down ("wifi's down again") and a card that is declined."""
    if "broken" in words:
        return [_key(words - {"broken"} | {"not"}, "work")]
    if {"not", "work"} <= words:
        return [_key(words - {"not", "work"}, "broken")]
    for thing, failing in NOT_WORKING.items():
        if thing in words and words & failing:  # "the card machine keeps rejecting my card"
            rest = words - failing - {"machine", "reader"}
            return [_key(rest | {"not"}, "work"), _key(words - failing | {"not"}, "work"),
                    *(_key(rest, other) for other in sorted(failing))]
    return []


# What a thing does when it works: not doing it is not working ("the key won't turn" is "the
# key doesn't work", "the car won't start" is "the car isn't working").
FUNCTIONS = frozenset({"work", "turn", "open", "start", "move", "budge", "respond", "load",
                       "unlock", "function"})


def _not_doing(words: set[str]) -> list[str]:
    """A thing not doing what it is for, said with any verb of its working."""
    doing = words & (FUNCTIONS | {"go"})
    if "not" not in words or len(doing) != 1:
        return []
    rest = words - doing
    if doing == {"go"} and (rest == {"not"} or rest & lexicon().body):
        return []  # "the escalators aren't going" (not "I'm not going", "my legs won't go")
    return [_key(rest, other) for other in sorted(FUNCTIONS - doing)] + [
        _key(rest - {"not"}, "broken")]


# The words that say a thing of its kind is not working ("wifi's down", "card declined").
_SERVICES = frozenset({"down", "off"})
NOT_WORKING = {"wifi": _SERVICES, "internet": _SERVICES, "network": _SERVICES,
               "app": _SERVICES, "website": _SERVICES, "system": _SERVICES,
               "card": frozenset({"declined", "rejected", "refused", "decline", "reject",
                                  "refuse"})}


def _participle(word: str) -> bool:
    """A past participle of some verb ("cancelled", "stolen")."""
    return any(word in verb_forms(lemma) for lemma in verb_forms(word))


# Verbs of a part that hurts ("my head is pounding" is a headache).
PAINS = frozenset({"hurt", "ache", "pound", "throb", "kill"})


# What goes on until it stops: "the baby won't stop crying" is "the baby is crying".
ONGOING = frozenset({"cry", "scream", "shake", "shiver", "itch", "sneeze", "cough", "hiccup",
                     "bleed", "sweat", "yawn", "bark", "whine", "run"})
# Verbs of coming down with an ailment: "I've caught a cold" is "I have a cold".
CATCHING = frozenset({"catch", "develop"})  # not "get": getting cold is not having a cold
# Verbs of breaking: "I smashed my phone screen" is "my phone screen is broken".
BREAKING = frozenset({"smash", "smashed", "snap", "snapped", "crack", "cracked", "break",
                      "broke", "shatter", "shattered"})


def _unstoppable(words: set[str]) -> list[str]:
    """ "I can't stop hiccuping" says "I have hiccups", and back, for an ailment one has;
    "won't stop crying" says "crying"; "caught a cold" says "have a cold"; "a cough" is one
    had."""
    ailments = lexicon().ailments
    rest = words - {"not", "stop", "have"}
    unstopped = {"not", "stop"} <= words
    if len(rest) == 2 and len(rest & ONGOING) == 1 and not rest & ONGOING & ailments:
        # "my nose won't stop running" says "my nose is running", and back
        return [" ".join(sorted(rest))] if unstopped else \
            [_key(rest | {"not"}, "stop")] if words == rest else []
    if len(rest) != 1:
        caught = words - CATCHING
        return [_key(caught, "have")] if len(caught) == 1 and caught <= ailments and \
            caught != words else []  # "caught a cold"
    found = [" ".join(rest)] if unstopped and rest <= ONGOING else []  # "won't stop crying"
    if words == rest and rest <= ONGOING:  # "screaming constantly" meets "won't stop crying"
        found.append(_key(rest | {"not"}, "stop"))
    if not rest <= ailments:
        return found
    if unstopped or words == rest:  # "can't stop hiccuping", "this cough"
        return [*found, _key(rest, "have")]
    return [*found, _key(rest | {"not"}, "stop")] if "have" in words else found


def _smashed(words: set[str]) -> list[str]:
    """ "I smashed my phone screen" says "my phone screen is broken"."""
    breaking = words & BREAKING
    if "broken" in words and words & {"off", "down"} and len(words) > 2:
        plain = words - {"off", "down"}  # "my nail's snapped right down" is a broken nail
        return [" ".join(sorted(plain)), _key(plain - {"broken"}, "break")]
    if not breaking or len(words) < 2:
        return []
    rest = words - breaking  # "my phone screen is cracked" says "I smashed my phone screen"
    found = [_key(rest, "broken")] + [_key(rest, other) for other in sorted(BREAKING - breaking)]
    loose = rest & {"off", "down"}
    if loose and len(rest) > 1:  # "my nail just broke off", "snapped right down": broken
        found += _smashed(words - loose) + [_key(rest - loose, next(iter(breaking)))]
    return found


def _compound_ailment(words: set[str]) -> list[str]:
    """ "my nose is bleeding" says "I have a nosebleed", and back."""
    ailments = lexicon().ailments
    found = [_key(words - {part, verb} | {"have"}, part + verb)
             for part in words for verb in words if part + verb in ailments]
    for ailment in words & ailments:
        found += [_key(words - {ailment, "have"} | {ailment[:i]}, ailment[i:])
                  for i in range(3, len(ailment) - 2)
                  if {"have"} <= words and ailment[:i] in lexicon().body and
                  is_known_word(ailment[i:])]
    return found


# A machine keeping a card or a ticket, said with any of its verbs.
SWALLOWING = ("eat", "swallow", "keep", "chew", "retain")


def _had(words: set[str]) -> list[str]:
    """ "There's a splinter in my thumb" says "I have a splinter", and back: an ailment that
    is there is one that someone has; so is a thing that is not there ("no signal")."""
    # "I've got no signal" says "there's no signal", and back (not "can't stop talking")
    lacking = "not" in words and ("have" in words or len(words) == 2)
    if not words & lexicon().ailments and not lacking:
        return []
    found = [" ".join(sorted(words - {"have"}))] if "have" in words and len(words) > 1 else \
        [_key(words, "have")]
    if "signal" in words:  # "I've no signal" is my phone's: "my phone has no signal"
        found += [_key(set(k.split()) ^ {"phone"}, "signal") for k in [*found, " ".join(words)]]
    return found


# What needing a thing says one is ("the dog needs a drink" is thirsty).
NEEDS = {"drink": "thirsty", "food": "hungry", "sleep": "tired", "nap": "tired"}
# A queue by its other name, and the words for one that is too long.
QUEUES = frozenset({"queue", "line"})
LENGTHY = frozenset({"long", "massive", "huge", "enormous", "big", "ridiculous", "mega",
                     "insane", "crazy", "mental"})
# Drinks that spill: a spilt drink is the same mishap whatever the drink.
DRINKS = frozenset({"drink", "coffee", "tea", "latte", "cappuccino", "coke", "juice", "water",
                    "milk", "wine", "beer", "pop", "soda", "lemonade", "smoothie", "milkshake",
                    "squash", "cola", "hot chocolate"})


def _long_queue(words: set[str]) -> list[str]:
    """ "the queue is massive" says "there's a really long queue" and "this line is so long"."""
    queue, size = words & QUEUES, words & LENGTHY
    if len(queue) != 1 or len(size) != 1:
        return []
    rest = words - queue - size
    return [" ".join(sorted(rest | {q, s})) for q in QUEUES for s in LENGTHY]


def _spilt(words: set[str]) -> list[str]:
    """ "I spilt coffee on my shirt" says "I've spilled my latte all over my top"."""
    if "spill" not in words or not words & DRINKS:
        return []
    rest = words - DRINKS
    return [_key(rest, drink) for drink in sorted(DRINKS)]


def _ran_out(words: set[str]) -> list[str]:
    """ "I've run out of nappies" says "we haven't got any nappies left", and back."""
    if "out" in words and len(words - {"out", "run"}) == 1:
        thing = words - {"out", "run"}
        return [_key(thing | set(said), "not") for said in (["have"], ["have", "left"],
                                                           ["get", "left"])]
    if "not" in words and words & {"have", "get"}:
        thing = words - {"not", "have", "get", "left"}
        return [_key(thing, "out"), _key(thing | {"run"}, "out")] if len(thing) == 1 else []
    return []


# The ways of saying a thing or someone is lost: "I can't find my keys", "I've lost my keys",
# "my keys are missing"; "my son is lost", "my son is missing".
LOSING = ({"find", "not"}, {"lose"}, {"miss"}, {"lost"}, {"off", "wander"})


def _lost(words: set[str]) -> list[str]:
    """ "I can't find my keys" says "I've lost my keys" and "my keys are missing", and back."""
    for way in LOSING:
        if way <= words and len(words - way) <= 2 and not words & {"have", "stop", "bus",
                                                                     "train", "flight"}:
            rest = words - way
            return [" ".join(sorted(rest | other)) for other in LOSING if other != way]
    return []


# The ways of saying a part of a thing came away from it: "my bike chain's come off", "my
# bicycle chain has slipped off the gears", "a button popped off".
DETACHING = ({"come", "off"}, {"slipped"}, {"slip", "off"}, {"fall", "off"}, {"pop", "off"},
             {"popped"}, {"fall", "out"})


def _came_off(words: set[str]) -> list[str]:
    """ "The chain's come off" says "the chain slipped off" and "the chain fell off", and back."""
    for way in DETACHING:
        rest = words - way
        if way <= words and rest and len(rest) <= 3 and not rest & lexicon().people:
            return [" ".join(sorted(rest | other)) for other in DETACHING if other != way]
    return []


# What a machine does when it works, and the machines that do it.
SERVES = frozenset({"accept", "take", "read", "scan", "recognise", "recognize", "dispense",
                    "give", "print", "load"})
MACHINES = frozenset({"machine", "reader", "till", "checkout", "printer", "scanner", "gate",
                      "barrier", "charger", "meter", "kiosk", "locker", "turnstile"})


def _not_serving(words: set[str]) -> list[str]:
    """ "the machine won't give me a ticket" says "the ticket machine isn't working", and "the
    ticket machine is broken"."""
    serving = words & SERVES
    if "not" not in words or len(serving) != 1 or not words & MACHINES:
        return []
    working = words - serving | {"work"}
    return [" ".join(sorted(working)), _key(working - {"not", "work"}, "broken")]


def _either_state(words: set[str]) -> list[str]:
    """ "My throat's all scratchy and sore" says "my throat is sore" (and "scratchy"): two
    states said together meet either one alone, never the other way round."""
    states = sorted(w for w in words if "ADJ" in getAllLemmas(w))
    if len(states) != 2:
        return []
    return [" ".join(sorted(words - {state})) for state in states]


def _any_queue(words: set[str]) -> list[str]:
    """ "The queue at the tills is massive" says "the queue is massive": a queue said with what
    it is for or where meets one said plainly, never the other way round."""
    queue = words & {"queue", "line", "wait"}
    if not queue:
        return []
    plain = {w for w in words if w in queue or w == "not" or "ADJ" in getAllLemmas(w) or
             "NOUN" not in getAllLemmas(w)}
    return [" ".join(sorted(plain))] if plain != words and plain - queue else []


# Which part of a part of the body ("my lower back", "my left knee").
SIDES = frozenset({"low", "lower", "upper", "left", "right", "top", "bottom"})


def _either_side(words: set[str]) -> list[str]:
    """ "My lower back is killing me" says "my back hurts": the part said more exactly meets
    the part, never the other way round."""
    if not words & lexicon().body or not words & SIDES or not words - SIDES - lexicon().body:
        return []
    return [" ".join(sorted(words - SIDES))]


# What runs on a small battery and stops when it is flat.
TICKING = ("watch", "clock")


def _dead_battery(words: set[str]) -> list[str]:
    """ "my phone's dead" says "my mobile's battery has run out" and "my phone battery is
    flat", and back."""
    for thing in ("phone", "car", *TICKING):
        ways = [{thing, "dead"}, {thing, "battery", "flat"}, {thing, "battery", "dead"},
                {thing, "battery", "out", "run"}, {thing, "battery", "out"}]
        if thing in TICKING:  # "my watch has died on me" says "my watch has stopped"
            ways += [{thing, "stopped"}, {thing, "stop"}, {thing, "die"}, {thing, "not", "tick"}]
        if thing == "phone":  # "my battery is on 2 percent": low is a phone's
            ways += [{"phone", "battery", "low"}, {"battery", "low"},
                     # "my mobile's got no battery left"
                     {"phone", "battery", "left", "not"}, {"phone", "battery", "not"},
                     {"phone", "battery", "get", "left", "not"},
                     {"phone", "battery", "have", "left", "not"},
                     {"phone", "charge", "have", "not"}, {"phone", "battery", "have", "not"}]
        if words in ways:
            return [" ".join(sorted(way)) for way in ways if way != words]
    return []


def _not_eaten(words: set[str]) -> list[str]:
    """ "I haven't eaten since breakfast" says "I'm hungry"; not having drunk, thirsty."""
    for done, state in (("eaten", "hungry"), ("drunk", "thirsty")):
        if words == {done, "not"}:
            return [state]
    for had, state in (("drink", "thirsty"), ("food", "hungry")):
        if words in ({had, "not", "have"}, {had, "not", "had"}):  # "he's not had a drink"
            return [state]
    return []


def _needed(words: set[str]) -> list[str]:
    """ "my dog's desperate for a drink" says "the dog is thirsty", and back; "the little one
    needs a fresh nappy" says "the baby needs changing"."""
    if "need" in words and "nappy" in words and not words - {"need", "nappy", "fresh", "clean",
                                                             "new", "change"}:
        return ["change", _key({"need"}, "change"), "need nappy"]
    if words == {"toilet", "use"} or words == {"need", "toilet"}:
        return [_key({"toilet"}, "need" if "use" in words else "use")]  # "need to use the loo"
    if len(words) == 2 and "need" in words:
        thing = next(iter(words - {"need"}))
        return [NEEDS[thing]] if thing in NEEDS else []
    if len(words) == 1:
        return [_key({"need"}, thing) for thing, state in NEEDS.items() if state in words]
    return []


# Machines that give things out, and what they give ("the cash machine is empty").
DISPENSERS = frozenset({"machine", "dispenser", "tank", "till"})
STOCK = frozenset({"money", "water", "milk", "ticket", "paper", "soap", "change", "food", "drink",
                   "snack", "left"})


def _emptied(words: set[str]) -> list[str]:
    """ "the ATM's got no cash in it" and "the cash machine has run out of money" say "the
    cash machine is empty", and back."""
    if not words & DISPENSERS:
        return []
    if "empty" in words:
        rest = words - {"empty"}
    elif "not" in words and words & {"have", "get"} or "out" in words:
        rest = words - {"not", "have", "get", "out"} - STOCK
    else:
        return []
    if not rest & DISPENSERS:
        return []
    # Each way of saying it, with or without what it gives out: the known key may be any.
    ways = [{"empty"}] + [{*left, *said} for left in ([], *([s] for s in sorted(STOCK)))
                          for said in (["out"], ["not", "have"], ["not", "get"])]
    return [" ".join(sorted(rest | way)) for way in ways]


def _swallowed(words: set[str]) -> list[str]:
    """ "The ATM ate my card" says "the cash machine swallowed my card"."""
    verbs = words & set(SWALLOWING)
    if not verbs or not words & {"card", "ticket"}:
        return []
    plain = words - {"debit", "credit", "bank"}  # "my debit card" is "my card"
    return [_key(set(kept) - verbs, other) for kept in {frozenset(words), frozenset(plain)}
            for other in SWALLOWING if other not in verbs or kept != words]


def _allergy(words: set[str]) -> list[str]:
    """ "allergic to nuts" says "has a nut allergy", and back."""
    if "allergic" in words and len(words) > 1:
        return [_key(words - {"allergic"} | {"have"}, "allergy")]
    if {"have", "allergy"} <= words and len(words) > 2:
        return [_key(words - {"have", "allergy"}, "allergic")]
    return []


def _aches(words: set[str]) -> list[str]:
    """ "my head hurts" as "I have a headache", and a known ache as its part hurting; a part
    that is sore, aching or killing one is a part that hurts."""
    found = _sore(words)
    said = {w for w in words if verb_lemma(w) in PAINS and w not in PAINS}  # "pounding"
    words = words - said | {p for w in said if (p := verb_lemma(w)) is not None}
    if PAINS & words:
        pain = PAINS & words
        for part in words - pain - {"not"}:
            if is_known_word(f"{part}ache"):
                found.append(_key(words - pain - {part} | {"have"}, f"{part}ache"))
    for word in words:
        if word.endswith("ache") and len(word) > 6 and is_known_word(word[:-4]):
            rest = words - {word, "have"}
            found += [_key(rest | {word[:-4]}, pain) for pain in ("hurt", "ache", "pound", "throb")]
    return found


# How a part of the body that hurts is said: "my legs are sore", "... killing me", "aching".
SORE = frozenset({"hurt", "ache", "sore", "kill", "aching", "killing", "hurting"})


def _sore(words: set[str]) -> list[str]:
    parts, pains = words & lexicon().body, words & SORE
    if len(parts) != 1 or len(pains) != 1 or words - parts - pains:
        return []
    return [_key(parts, pain) for pain in ("hurt", "ache", "sore", "kill") if pain not in pains]


# Verbs of the senses: not hearing the stage is no trouble seeing it.
SENSES = frozenset({"see", "hear", "smell", "taste", "feel", "watch", "listen", "look", "read",
                    "notice", "sense", "touch", "spot"})


def close_keys(key: str) -> list[str]:
    """The keys a phrase's key may mean: each word close to a canonical word replaced by it
    ("parky" -> "cold", "foot parky" -> "cold foot"), and without a linking verb the tagger
    kept ("feel shivery" -> "cold", as "I feel cold" keys); a noun by another name of it
    ("elevator" -> "lift"); a verb by its opposite, negation turned ("find not wallet" ->
    "lose wallet"). A negated state is not close to one: "I am not parky" is no problem to
    check."""
    words = key.split()
    nearby = _nearby()
    keys: list[str] = []
    for i, word in enumerate(words):
        if word == "pet":
            continue  # an animal's trouble stays an animal's
        rest = {*words[:i], *words[i + 1:]}
        for opposite in nearby.opposites.get(word, ()):
            keys.append(_key(rest - {"not"} if "not" in rest else rest | {"not"}, opposite))
        for name in nearby.names(word):
            keys.append(_key(rest, name))
        for other in nearby.kin(word):
            if word in SENSES and other in SENSES:
                continue  # "hear" is kin to "see" (to learn of); one sense never means another
            keys.append(_key(rest, other))
        if "not" in words:
            continue
        canonical = lexicon().close.get(word)
        if canonical is not None:
            replaced = rest | {canonical}
            keys.append(" ".join(sorted(replaced)))
            if replaced & LINKING and replaced - LINKING:
                keys.append(" ".join(sorted(replaced - LINKING)))
            # Words close to one canonical word are close to each other ("frozen", "freeze").
            keys += [_key(rest, sibling) for sibling in _close_groups().get(canonical, ())
                     if sibling != word]
    # A word less of three or more: "my car park ticket" may mean "my park ticket".
    if len(words) >= 3:
        keys += [" ".join(w for w in words if w != dropped) for dropped in words
                 if dropped not in ("not", "pet")]
    # A particle more or less: "pouring down" may mean "pouring" ("It's pouring").
    keys += [" ".join(w for w in words if w != p) for p in PARTICLES & set(words)]
    if len(words) == 1 and verb_lemma(words[0]) == words[0]:  # a verb alone: "rain"
        keys += [_key(set(words), p) for p in sorted(PARTICLES)]
    return [k for k in dict.fromkeys(keys) if k and k != key]


@cache
def _close_groups() -> dict[str, tuple[str, ...]]:
    """The words close to each canonical word."""
    groups: dict[str, list[str]] = {}
    for word, canonical in sorted(lexicon().close.items()):
        groups.setdefault(canonical, []).append(word)
    return {canonical: tuple(words) for canonical, words in groups.items()}


def _key(words: set[str], word: str) -> str:
    return " ".join(sorted(words | {word}))


class _Nearby:
    """The nouns' other names and the verbs' opposites (both ways), read once, when first
    needed: a turn that meets a known key never reads them. A noun's line is split only when
    the noun is looked up, so loading is one pass that keeps the lines."""

    def __init__(self) -> None:
        self._names: dict[str, str] = {}
        for line in _text("wordnet_nouns.txt").splitlines():
            word, _, others = line.partition(" ")
            self._names[word] = others
        self._kin: dict[str, str] = {}
        for line in _text("wordnet_kin.txt").splitlines():
            word, _, others = line.partition(" ")
            self._kin[word] = others
        self.opposites: dict[str, list[str]] = {}
        for line in _text("wordnet_opposites.txt").splitlines():
            word, _, opposite = line.partition(" ")
            if opposite and not word.startswith("#"):
                self.opposites.setdefault(word, []).append(opposite)
                self.opposites.setdefault(opposite, []).append(word)

    def names(self, word: str) -> list[str]:
        """The other names of a noun's first sense, and of the nouns whose it is."""
        return self._names.get(word, "").split()

    def kin(self, word: str) -> list[str]:
        """A word's kin: what a noun is a kind of, its kinds and a few others of its kind
        ("tea" -> coffee, cocoa...), a verb's other words in its first senses ("misplace" ->
        lose)."""
        return self._kin.get(word, "").split()


@cache
def _nearby() -> _Nearby:
    return _Nearby()


def _text(name: str) -> str:
    return (DATA / name).read_text(encoding="utf-8")
