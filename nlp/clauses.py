"""Reading one clause of a dependency parse: who, what state or action, and its content phrase."""

from __future__ import annotations

from dataclasses import dataclass, field

from spacy.tokens import Token

from apprentice.knowledge.records import Concept
from apprentice.nlp.concepts import PARTICLES, concept_from, is_person, state_as_adverb
from apprentice.nlp.inflection import concept as make_concept
from apprentice.nlp.lexicon import lexicon

# Verbs that report another clause: the content is in the reported one ("I think I'll get wet").
REPORTING = frozenset({"say", "think", "guess", "believe", "suppose", "mean", "feel", "bet",
                       "reckon", "fear", "expect", "imagine"})
# Verbs whose infinitive complement carries the content ("I have to go out").
CATENATIVE = frozenset({"have", "need", "want", "go", "plan", "try", "like", "love", "must",
                        "got", "gotta", "wanna", "start", "begin", "keep", "tend", "end"})
# Dependents that belong to a verb's content phrase, with their own subtrees.
PHRASE_DEPS = frozenset({"prt", "dobj", "acomp", "oprd", "attr", "dative", "ccomp", "xcomp"})
# Dependents that never belong to a content phrase.
DROP_DEPS = frozenset({"prep", "relcl", "advcl", "punct", "cc", "conj", "mark", "aux",
                       "auxpass", "neg", "nsubj", "nsubjpass", "intj", "appos", "npadvmod"})
# Subjects that stand for the situation, not for something it happens to ("the weather is cold").
IMPERSONAL = frozenset({"weather", "day", "today", "tonight", "morning", "evening", "outside"})
PRONOUN_SUBJECTS = frozenset({"it", "this", "that", "everything", "things", "life"})
# Verbs that say their subject is a solution: "Drinking tea helps" is about drinking tea.
HELPING = frozenset({"help", "work"})
# Verbs that say a thing solves it, with "that" or "it" for the trouble ("would sort that out").
SORTING = frozenset({"sort", "fix", "solve", "cure"})
# Prepositions a bare verb needs to keep its meaning ("get into my flat", "go to work").
DIRECTIONAL = frozenset({"into", "onto", "to", "through", "across", "inside", "toward",
                         "towards"})
# Verbs of motion, after which "outside" or "inside" is where one goes.
MOTION = frozenset({"go", "come", "walk", "run", "step", "head", "move", "get", "stay", "rush",
                    "hurry", "wander", "wait", "take", "bring"})
# Objects of prepositions that only say when, for how long or where exactly.
TIME_NOUNS = frozenset({"while", "moment", "minute", "minutes", "hour", "hours", "bit",
                        "second", "seconds", "day", "days", "night", "week", "time", "now",
                        "today", "tonight", "morning", "evening", "afternoon", "weekend",
                        "here", "there", "way", "case"})
# Objects of "to" that only say how much ("freezing to death", "soaked to the skin").
DEGREE_OBJECTS = frozenset({"death", "bone", "skin", "core", "tears", "bits", "mind", "minds",
                            "wits", "skull", "head", "heads"})


@dataclass(frozen=True)
class Clause:
    """One clause: its parts and its content."""

    subject: str | None
    predicate: str
    object: str | None
    negated: bool
    modality: str | None
    content: Concept | None
    surface: str
    detail: Concept | None  # the content with its prepositional phrases, for solutions
    evaluative: bool  # the clause only evaluates ("It is so annoying", "I hate it")
    intensified: bool  # "so hungry", "too loud"
    advice: bool = False  # "Drink hot tea.", "You should wear a coat": how to solve, not why
    head: Token | None = field(default=None, compare=False)  # the token carrying the content
    subject_token: Token | None = field(default=None, compare=False)
    helped: bool = False  # "Wearing a coat helps": the subject is a way to solve it
    top: Token | None = field(default=None, compare=False)  # the clause's head, as parsed


def _unwrap(head: Token) -> Token:
    """Follow reporting verbs, catenatives and prepositions to the head carrying the content."""
    for _ in range(4):
        kids = {c.dep_: c for c in head.children}
        # What is reported follows the verb: "My husband is with me, he feels dizzy" reports
        # nothing (the parser hangs the clause before the comma on "feels").
        reported = {c.dep_: c for c in head.children if c.i > head.i}
        if head.lemma_ in REPORTING and ("ccomp" in reported or "xcomp" in reported):
            head = reported.get("ccomp") or reported["xcomp"]  # "I think I'll get wet"
        elif head.lemma_ in HELPING and "csubj" in kids:
            head = kids["csubj"]  # "Eating something usually works"
        elif head.lemma_ in CATENATIVE and "xcomp" in kids:
            head = kids["xcomp"]
        elif head.pos_ == "ADP" and ("pcomp" in kids or "pobj" in kids):
            head = kids.get("pcomp") or kids["pobj"]
        elif head.lower_ == "because" and "pcomp" in kids and "pobj" in kids:
            head = kids["pobj"]  # "Because of the heavy bags."
        elif head.lemma_ in ("go", "come", "try") and head.tag_ == "VB" and "conj" in kids and \
                kids["conj"].pos_ == "VERB" and not kids.keys() & {"dobj", "prep", "nsubj"} \
                and any(c.lower_ == "and" for c in head.children):
            head = kids["conj"]  # "Go and ask at the desk": the asking is the content
        else:
            break
    return head


# States that are nothing without what they are towards ("allergic to nuts").
TOWARDS = frozenset({"allergic", "scared", "afraid", "frightened", "terrified", "intolerant"})


def _phrase_tokens(head: Token, full: bool = False) -> list[Token]:
    """The tokens of the content phrase headed by `head`, in text order.

    With `full`, a verb keeps its prepositional phrases ("sit down on a bench", "ask at the
    desk") except places and times that only situate it ("in here", "for a while").
    """
    if head.pos_ == "ADJ":
        # "allergic to eggs", "scared of dogs": what it is towards makes the state
        return [head, *(t for c in head.children if c.dep_ == "prep" and (
            (c.lower_ in ("to", "of") and head.lower_ in TOWARDS) or _held_in(head, c))
            for t in c.subtree if not t.is_punct), *_and_also(head)]
    chosen = [head, *_and_also(head)]
    bare = not any(c.dep_ in PHRASE_DEPS or c.dep_ == "prt" for c in head.children)
    moved = any(c.dep_ in ("dobj", "prt") for c in head.children)  # "get the pram up to ..."
    for child in head.children:
        if child.dep_ == "prep" and head.pos_ == "VERB" and (
                _kept_prep(child, bare or moved, full) or _held_in(head, child)):
            chosen.extend(t for t in child.subtree if not t.is_punct)
            continue
        if child.dep_ == "auxpass" and child.lemma_ == "get":
            chosen.append(child)  # "you get dehydrated"
            continue
        if child.dep_ == "advcl" and _to_do(child):  # "got nobody to hold him"
            chosen.extend(t for t in child.subtree if not t.is_punct)
            continue
        if full and _how_or_when(child):  # "stretch properly before you leave"
            chosen.extend(t for t in child.subtree if not t.is_punct)
            continue
        if head.lemma_ in ("go", "turn") and child.lemma_ in ("colour", "color"):
            chosen.extend(t for t in child.subtree if not t.is_punct)  # "gone a funny colour"
            continue
        if state_as_adverb(child):
            chosen.append(child)  # "My spray tan has gone streaky" (tagged as an adverb)
            continue
        if head.pos_ == "NOUN" and _queued_for(child):
            chosen.extend(t for t in child.subtree if not t.is_punct)
            continue  # "There's a really long queue for the loos"
        if child.dep_ in DROP_DEPS or (_locative(child) and not full) or (
                child.dep_ == "ccomp" and child.i < head.i):
            continue  # a clause before its verb is spliced on, not its object ("he's five, ...")
        if child.dep_ == "advmod" and child.i > head.i and any(
                c.lower_ == "too" for c in child.children):
            chosen.extend(t for t in child.subtree if t.lower_ != "far")  # "go too fast"
            continue
        if child.dep_ == "advmod" and child.lower_ in ("late", "early") and \
                head.tag_ == "VBG":
            chosen.append(child)  # "I'll be late picking my daughter up": late is the point
            continue
        if child.dep_ in PHRASE_DEPS or (child.dep_ == "advmod" and child.lower_ in PARTICLES) \
                or (head.pos_ in ("NOUN", "PROPN") and child.dep_ in ("det", "amod", "compound",
                                                                       "poss", "nummod")):
            chosen.extend(t for t in child.subtree if not _dropped(t, child, full)
                          and (t.lower_ not in lexicon().intensifiers or _how_much(t)))
    if full:
        chosen += _and_then(head)
    # A misparsed "helps" / "works" at the end ("Drinking a hot tea helps") is no content.
    chosen = [t for t in chosen if (t == head or not helping_noun(t)) and not t.is_punct]
    return sorted(set(chosen), key=lambda t: t.i)


# States that are nothing without where or in what ("stuck in the lift", "covered in sap",
# "locked out of the car", "full of wasps"): stuck in traffic is another trouble.
HELD = frozenset({"stuck", "covered", "cover", "trapped", "trap", "locked", "lock", "full",
                  "caked", "cake", "plastered", "plaster", "smothered", "smother", "coated",
                  "coat", "tangled", "tangle", "wedged", "wedge", "jammed", "jam"})
# What "too" or "so" says how much of ("pay too much", "so many people"): it is the point.
QUANTITIES = frozenset({"much", "many", "few", "little"})


def _and_also(state: Token) -> list[Token]:
    """The other state said with "and" ("all scratchy and sore"): both are the trouble, and
    the robot meets either (nlp/meaning.py, `_either_state`)."""
    if state.dep_ not in ("acomp", "ROOT") or state.pos_ not in ("ADJ", "NOUN") or \
            not any(c.dep_ == "cc" and c.lower_ == "and" for c in state.children):
        return []
    return [c for c in state.children if c.dep_ == "conj" and c.pos_ == "ADJ" and
            not any(True for _ in c.children)]


def _held_in(head: Token, prep: Token) -> bool:
    """Whether a prepositional phrase says where or in what a held state is ("stuck in the
    lift"), not when ("stuck for an hour")."""
    if head.lower_ not in HELD and head.lemma_ not in HELD or head.tag_ not in ("JJ", "VBN"):
        return False
    objects = [t for t in prep.subtree if t.dep_ == "pobj" and t.pos_ in ("NOUN", "PROPN")]
    return bool(objects) and all(o.lower_ not in TIME_NOUNS for o in objects)


def _how_much(token: Token) -> bool:
    """ "too" in "pay too much": how much is what is said, not how strongly."""
    return token.lower_ in ("too", "so") and token.head.lower_ in QUANTITIES


# Measures the parser hangs on "be" as adverbs ("twenty minutes long").
MEASURED = frozenset({"long", "late"})
# Object pronouns that stand for a thing said earlier in the sentence, by number.
REFERRING = {"it": "NN", "them": "NNS"}
# Nouns that are never what "it" or "them" stands for.
NOT_ANTECEDENTS = frozenset({"hell", "heck", "god", "day", "time", "way", "lot", "bit"})


def _resolved(tokens: list[Token]) -> list[Token]:
    """The phrase with an object pronoun put back as the thing it stands for, said before it
    in the same sentence ("Where the hell are my keys, I've lost them": lose my keys)."""
    for n, token in enumerate(tokens):
        if token.lower_ in REFERRING and token.dep_ == "dobj":
            thing = _antecedent(token)
            if thing is not None:
                return [*tokens[:n], *thing, *tokens[n + 1:]]
    return tokens


def _antecedent(pronoun: Token) -> list[Token] | None:
    """The noun phrase a pronoun refers back to: the nearest thing before its verb, of its
    number, that a clause is about (subject, object, state), not a person."""
    words = lexicon()
    for token in reversed(pronoun.doc[pronoun.sent.start:pronoun.head.i]):
        if token.pos_ == "NOUN" and token.dep_ in ("nsubj", "nsubjpass", "dobj", "attr") \
                and token.tag_ == REFERRING[pronoun.lower_] and \
                token.lower_ not in NOT_ANTECEDENTS | words.people:
            return [t for t in token.subtree if t.i <= token.i and t.dep_ in (
                "poss", "compound", "amod", "det") or t == token]
    return None


def _and_then(head: Token) -> list[Token]:
    """The next thing to do in a list of them ("Nip to the chemist and get some plasters")."""
    if head.tag_ != "VB":
        return []
    links = [c for c in head.children if c.dep_ == "cc" and c.lower_ == "and"]
    nexts = [c for c in head.children if c.dep_ == "conj" and c.tag_ == "VB"]
    if not links or not nexts:
        return []
    return links + [t for verb in nexts for t in _phrase_tokens(verb, full=True)]


def _kept_prep(prep: Token, bare: bool, full: bool) -> bool:
    """Whether a verb's prepositional phrase belongs to its content phrase."""
    objects = [c for c in prep.children if c.dep_ == "pobj"]
    if prep.lower_ == "out" and prep.head.tag_ != "VBN":  # "get out of the car park"
        objects = [o for c in prep.children if c.dep_ == "prep" and c.lower_ == "of"
                   for o in c.children if o.dep_ == "pobj"]
    if not objects:
        return False
    if bare and (prep.lower_ in DIRECTIONAL or prep.lower_ == "out") and \
            all(o.lower_ not in TIME_NOUNS | DEGREE_OBJECTS for o in objects):
        return True  # "I can't get into my flat", "go to work", "get out of the car park"
    return full and all(_placed(o) for o in objects)


def _placed(obj: Token) -> bool:
    """The object of a preposition that says where or with what, not only when: "on a
    bench", "for ten minutes" (how long to do it), and "on it" after an object ("put a plaster
    on it")."""
    if obj.pos_ == "PRON":
        return obj.lower_ in ("it", "them") and any(
            c.dep_ == "dobj" for c in obj.head.head.children)
    if obj.lower_ == "one" and any(c.dep_ in ("amod", "prep") for c in obj.children):
        return True  # "ask for a cold one from the back fridge"
    if obj.pos_ not in ("NOUN", "PROPN"):
        return False
    return obj.lower_ not in TIME_NOUNS or any(c.dep_ == "nummod" for c in obj.children)


# Adverbs that say how sure or how often one is, not how to do it.
SENTENCE_ADVERBS = frozenset({"just", "only", "really", "probably", "maybe", "actually",
                              "always", "usually", "definitely", "honestly", "literally",
                              "basically", "obviously", "apparently", "hopefully", "simply",
                              "normally", "generally", "certainly", "seriously", "totally"})
# How to do it, said without "-ly".
MANNER = frozenset({"online", "first", "beforehand", "instead", "straight", "slowly"})
# What starts a clause that says when to do it.
WHEN_MARKS = frozenset({"before", "after", "when", "while", "until", "once"})


# Verbs of getting someone to do a thing ("get the nail bar to file it down").
ASKING = frozenset({"get", "ask", "tell", "have"})


def _beside(adverb: Token) -> bool:
    """ "next to the bike racks", "close to the lifts": where, said with an adverb."""
    return adverb.lower_ in ("next", "close", "near", "right") and any(
        c.dep_ == "prep" and c.lower_ in ("to", "by") for c in adverb.children)


def _how_or_when(child: Token) -> bool:
    """In a way to solve it, the words that say how or when to do it belong to it: "stretch
    properly", "book online the night before", "stretch before you leave"."""
    if child.dep_ == "advmod":
        word = child.lower_
        return (word.endswith("ly") or word in MANNER or _beside(child)) and \
            word not in SENTENCE_ADVERBS and child.i > child.head.i
    if child.dep_ == "advcl":  # "before you leave", "get the nail bar to file it down"
        return any(m.dep_ == "mark" and m.lower_ in WHEN_MARKS for m in child.children) or (
            child.head.lemma_ in ASKING and any(a.dep_ == "aux" and a.lower_ == "to"
                                                for a in child.children))
    if child.dep_ == "npadvmod":  # "the night before"
        return child.lower_ in TIME_NOUNS and child.i > child.head.i
    # the "before" of "the night before", left without an object
    return child.dep_ == "prep" and child.lower_ in ("before", "after") and not any(
        child.children) and child.i > 0 and child.doc[child.i - 1].dep_ == "npadvmod"


def helping_noun(token: Token) -> bool:
    """ "helps" or "works" tagged as a noun: the verb that says the rest is a solution."""
    return token.pos_ == "NOUN" and token.tag_ == "NNS" and token.lemma_ in HELPING


def _locative(token: Token) -> bool:
    """A particle that only says where ("freezing in here", "pouring outside") is no content.

    After a verb of motion it is ("go outside").
    """
    following = token.nbor(1) if token.i + 1 < len(token.doc) else None
    if token.lower_ in ("outside", "inside", "outdoors", "indoors"):
        return token.head.lemma_ not in MOTION
    return token.dep_ == "prt" and following is not None and following.lower_ in ("here", "there")


def _dropped(token: Token, top: Token, full: bool = False) -> bool:
    """True when the token hangs under a dependent that never belongs to a phrase.

    "of" after a noun is part of it ("plenty of water"); with `full`, so is any prepositional
    phrase after a noun ("a snack from the bakery"), unless it only says when.
    """
    while token != top:
        if token.dep_ in DROP_DEPS - {"nsubj", "aux"} and not _to_do(token) and \
                not _kept_inside(token, full) and not (full and _listed(token)):
            return True
        token = token.head
    return False


def _listed(token: Token) -> bool:
    """One more thing in a list of things ("honey and warm water", "a hat and gloves"): a way
    to solve it keeps them all."""
    if token.dep_ == "cc":
        return token.lower_ == "and" and token.head.pos_ in ("NOUN", "PROPN") and any(
            c.dep_ == "conj" and c.pos_ in ("NOUN", "PROPN") for c in token.head.children)
    return token.dep_ == "conj" and token.pos_ in ("NOUN", "PROPN") and \
        token.head.pos_ in ("NOUN", "PROPN")


# Pronouns that say how much of a thing ("some of the wipes"): the thing is the point.
PARTS_OF = frozenset({"some", "any", "all", "one", "none", "most", "both", "each", "either",
                      "few", "several", "more", "half"})


def _kept_inside(prep: Token, full: bool) -> bool:
    """A prepositional phrase inside a phrase's object that belongs to it: "of" after a noun;
    with `full`, any that does not only say when, after a noun, what a thing is for, or a verb
    the phrase's verb takes ("get it repaired at the phone shop")."""
    if prep.dep_ != "prep":
        return False
    head = prep.head
    if (head.pos_ in ("NOUN", "NUM") or head.lower_ in PARTS_OF) and prep.lower_ == "of":
        return True  # "one of the trolleys", "some of your ibuprofen"
    if full and _beside(head):  # "the changing room on level one next to the lifts"
        return True
    return full and _kept_prep(prep, False, True) and (
        head.pos_ == "NOUN" or _to_do(head) or (head.pos_ == "VERB" and
                                                head.dep_ in ("ccomp", "xcomp")))


def _to_do(token: Token) -> bool:
    """What a thing is for: "something to eat", "a place to sit" (an infinitive relative)."""
    to = next((c for c in token.children if c.dep_ == "aux" and c.lower_ == "to"), None)
    if to is None or token.tag_ != "VB":
        return False
    # "nobody to hold him": the parser may hang the infinitive on the verb, not on "nobody"
    return token.dep_ == "relcl" or token.dep_ == "advcl" and to.i > 0 and \
        token.doc[to.i - 1].lower_ in NONE_TO_DO


# Who or what is missing, before what it would do ("nobody to hold him").
NONE_TO_DO = frozenset({"nobody", "noone", "nothing", "anybody", "anyone", "anything"})
# Nothing, nowhere, nobody: what is missing when there is nothing to do something with.
NONE_WORDS = frozenset({"nothing", "nowhere", "nobody", "noone"})
# What one is glad to have nothing of: "nothing to worry about", "nothing to hide".
UNBURDENED = frozenset({"hide", "lose", "fear", "complain", "worry", "say", "add", "prove",
                        "declare", "report", "apologise", "apologize", "regret"})


def none_to_do(head: Token) -> Token | None:
    """The infinitive after a missing thing: "eat" in "There's nothing to eat", "sit" in "I've
    nowhere to sit", "drink" in "nothing to drink"; None when there is none, or it is good
    to have none ("nothing to worry about")."""
    if head.dep_ == "ROOT" and head.tag_ == "VB" and any(
            c.lower_ in NONE_WORDS and c.i < head.i for c in head.children) and any(
            c.dep_ == "aux" and c.lower_ == "to" for c in head.children):
        return head if not any(t.lower_ == "but" for t in head.subtree) else None  # "nowhere
        # to sit", said without a verb before it; not "nowhere to go but up"
    if head.lemma_ not in ("be", "have", "get") and not (
            head.dep_ == "ROOT" and head.lower_ in NONE_WORDS):
        return None
    missing = [head] if head.lower_ in NONE_WORDS else [
        c for c in head.children if c.lower_ in NONE_WORDS and c.dep_ in (
            "attr", "dobj", "advmod", "nsubj")]
    if any(t.lower_ == "but" for t in head.subtree):
        return None  # "nowhere to go but up"
    for none in missing:
        for verb in (*none.children, *head.children):
            if verb.tag_ == "VB" and verb.i > none.i and verb.dep_ in (
                    "relcl", "acl", "xcomp", "advcl") and verb.lemma_ not in UNBURDENED and \
                    any(c.dep_ == "aux" and c.lower_ == "to" for c in verb.children):
                return verb
    return None


# Adverbs that all but negate: "I can barely walk" is nearly "I can't walk".
NEARLY_NOT = frozenset({"never", "n't", "barely", "hardly", "scarcely"})


# Who a verdict on the whole situation is said of: "It's maddening, this."
SITUATION = frozenset({"it", "this", "that"})
# What the situation is said to be, beside the negative words ("this is so hard").
VERDICTS = frozenset({"nightmare", "hard", "difficult", "tough", "tricky", "confusing",
                      "impossible", "unbelievable", "average", "ripoff", "robbery"})
# What a place or a service is called to mock it ("this place is a joke").
MOCKERY = frozenset({"joke", "farce", "shambles", "disgrace", "nightmare", "circus", "ripoff",
                     "robbery", "scam"})


def _verdict(head: Token, subject: str | None) -> bool:
    """A bad word said of the situation, of no thing in particular: "It's maddening, this.",
    "This is rotten", "What a disaster" (not "It's broken", "It's freezing": a state)."""
    words = lexicon()
    said_now = not (head.dep_ in ("attr", "acomp") and head.head.tag_ == "VBD")  # "it was a joke"
    if head.lower_ in MOCKERY and head.dep_ == "attr" and said_now and subject is not None:
        return True  # "This place is a joke", "the parking here is a shambles"
    if subject not in SITUATION and not (subject is None and head.dep_ == "ROOT"):
        return False
    if not (head.pos_ in ("ADJ", "NOUN") or head.tag_ == "VBG") or head.lower_ not in \
            words.negative | VERDICTS or any(c.lower_ in ("no", "not") for c in head.children) \
            or not said_now or head.lower_ in VERDICTS and any(  # "it's hard to find the exit"
                c.dep_ in ("xcomp", "ccomp") for c in (head, *head.head.children)):
        return False  # "it's no trouble"
    return not {head.lower_, head.lemma_.lower()} & (
        words.wrong_states | words.discomfort | words.ailments | words.failures)


def _none_of(verb: Token) -> Concept | None:
    """ "be to eat": the concept of a way to do something, said as "There's nowhere to sit"
    says it."""
    found = concept_from(verb, _resolved(_phrase_tokens(verb)))
    return make_concept(found.key, "be to " + found.phrase, found.kind, found.subject) \
        if found is not None else None


def _is_negated(head: Token, clause_head: Token) -> bool:
    for token in (head, clause_head):
        if any(c.dep_ == "neg" or c.lower_ in NEARLY_NOT or (  # "None of the dryers work"
                c.dep_ == "nsubj" and c.lower_ in ("none", "neither") and any(
                    p.lower_ == "of" for p in c.children)) for c in token.children):
            return True
    return False


def _aux_subject(head: Token) -> Token | None:
    """A subject the parser hung on the verb's auxiliary ("My husband is absolutely starving":
    "husband" under "is")."""
    return next((g for a in head.children if a.dep_ in ("aux", "auxpass")
                 for g in a.children if g.dep_ in ("nsubj", "nsubjpass")), None)


def _purpose(head: Token) -> Token | None:
    """The object of "for" after a bare "be" ("They were for my son's birthday")."""
    prep = next((c for c in head.children if c.dep_ == "prep" and c.lower_ == "for"), None)
    return next((c for c in prep.children if c.dep_ == "pobj"), None) if prep else None


def read_clause(clause_head: Token) -> Clause:
    """Read the clause headed by `clause_head`."""
    words = lexicon()
    head = _unwrap(clause_head)
    kids = {c.dep_: c for c in head.children}
    copula_kids = {c.dep_: c for c in clause_head.children}
    subject_token = kids.get("nsubj") or kids.get("nsubjpass") or copula_kids.get("nsubj") \
        or _aux_subject(head) or _shared_subject(clause_head)
    subject = subject_token.lemma_.lower() if subject_token is not None else None
    content_head = head
    if head.lemma_ == "be" and ("acomp" in kids or "attr" in kids):
        # The first state said: "It's not too busy today, nice" is about busy.
        content_head = next(c for c in head.children if c.dep_ == ("acomp" if "acomp" in kids
                                                                    else "attr"))
    elif head.lemma_ == "be" and "advmod" in kids and kids["advmod"].lower_ in MEASURED and \
            any(c.dep_ == "npadvmod" for c in kids["advmod"].children):
        content_head = kids["advmod"]  # "The queue is twenty minutes long": how long it is
    elif head.lemma_ == "be" and (purpose := _purpose(head)) is not None:
        content_head = purpose  # "They were for my son's birthday": what it is for
    modality = next((c.lemma_.lower() for t in (head, clause_head) for c in t.children
                     if c.tag_ == "MD"), None)
    if content_head.lemma_ in ("able", "unable"):
        able = next((c for c in content_head.children if c.dep_ == "xcomp"), None)
        if able is not None:  # "I won't be able to open my car" is "I can't open my car"
            content_head, head, modality = able, able, "can"
    if modality is None and clause_head.lemma_ == "go" and "xcomp" in copula_kids:
        modality = "will"  # "I am going to get wet"
    if modality is None and subject == "you" and clause_head.lemma_ in ("need", "have", "get") \
            and head is not clause_head and head.tag_ == "VB" and any(
                c.lower_ == "to" for c in head.children):
        modality = "must"  # "You just need to cut the stems", "you've got to ask at the desk"
    # "It's annoying", "I hate the rain"; not an act done to others ("he's annoying everyone").
    evaluative = (content_head.lemma_.lower() in words.complaint_words or
                  content_head.lower_ in words.complaint_words or
                  _verdict(content_head, subject)) and not any(
        c.dep_ == "dobj" and c.lower_ in ("everyone", "everybody", "people", "them", "him",
                                          "her", "others") for c in content_head.children) and \
        not (content_head.pos_ == "ADJ" and subject_token is not None and
             subject_token.lemma_.lower() in words.body)  # "My knees are bad": their state
    # "I really need to use the toilet": a need said strongly, of the verb it needs.
    needing = (clause_head,) if clause_head.lemma_ == "need" else ()
    # Before its word: "really hungry"; after it, "really" is a hedge ("Just browsing really").
    # "our little routine" is small, not "a little cold".
    intensified = any(c.lower_ in words.intensifiers for t in (content_head, head, *needing)
                      for c in t.children if c.dep_ in ("advmod", "amod") and c.i < t.i and
                      not (c.lower_ == "little" and c.dep_ == "amod"))
    content, surface = None, ""
    target: Token | None = content_head
    if evaluative:
        # "The noise is annoying", "I hate the rain", "I hate waiting": the evaluated thing.
        target = _evaluated(content_head, subject_token) or next(
            (_unwrap(c) for c in head.children if c.dep_ == "csubj"), None)
    helped = _helped(head, subject_token)
    if helped is not None:
        target = None
        content = concept_from(*helped)
        surface = " ".join(t.text for t in helped[1])
    out_of = _out_of(head)
    if out_of is not None and content_head is head and not evaluative:
        # "The lift is out of order", "I'm out of cash", "We've run out of milk": a state.
        target = None
        about = _subject_phrase(subject_token)
        content = concept_from(out_of[-1], out_of, about)
        if content is not None:
            content = make_concept(" ".join(sorted({"out", *content.key.split()})),
                                   " ".join(t.lower_ for t in out_of), "state", content.subject)
        surface = " ".join(t.text for t in [*about, *out_of])
    detail = content
    if target is not None:
        tokens = _resolved(_phrase_tokens(target))
        if helping_noun(target) and len(tokens) > 1:  # "A hot tea helps."
            tokens = [t for t in tokens if t != target]
            target = next(t for t in reversed(tokens) if t.pos_ in ("NOUN", "PROPN", "PRON")) \
                if any(t.pos_ in ("NOUN", "PROPN", "PRON") for t in tokens) else tokens[-1]
        about = (_subject_phrase(subject_token) or _someone_else(subject_token)) \
            if target is content_head else []
        content = concept_from(target, tokens, about)
        surface = " ".join(t.text for t in [*about, *tokens])
        detail = concept_from(target, _phrase_tokens(target, full=True), about) \
            if not helping_noun(target) else content
        worn = _worn_out(target, subject)
        if worn is not None and content is not None:  # "I'm worn out": a state, not wearing out
            content = detail = make_concept(content.key, worn, "state", content.subject)
        if content is not None and clause_head.lemma_ == "need" and target is head and \
                head is not clause_head and head.tag_ == "VBG" and content.phrase == head.lemma_:
            # "The baby needs changing": said back as needing it, not as the baby changing
            content = detail = make_concept(content.key, f"need {head.lower_}", "verb",
                                            content.subject)
    missing = none_to_do(head)
    if missing is not None and (content is None or missing is head):
        content = _none_of(missing)  # "There's nothing to eat": no way to eat
        surface, detail = " ".join(t.text for t in head.subtree if not t.is_punct), content
    obj = kids.get("dobj")
    return Clause(
        subject=subject, predicate=content_head.lemma_.lower(),
        object=obj.lemma_.lower() if obj is not None else None,
        negated=_is_negated(head, clause_head), modality=modality, content=content,
        surface=surface, detail=detail, evaluative=evaluative, intensified=intensified,
        advice=_is_advice(head, subject, modality) and missing is not head, head=head,
        subject_token=subject_token,
        helped=helped is not None, top=clause_head)


def _out_of(head: Token) -> list[Token] | None:
    """The tokens of "out of X" after "be", "run" or "sell" ("out of order", "out of cash",
    "They've sold out of the trainers")."""
    if head.lemma_ not in ("be", "run", "sell", "go"):  # "gone out of stock"
        return None
    for out in head.children:
        if out.lower_ == "out" and out.dep_ in ("prep", "prt", "advmod", "acomp"):
            of = next((c for c in out.children if c.lower_ == "of"), None)
            if of is None:
                of = next((c for c in head.children if c.lower_ == "of" and c.i == out.i + 1),
                          None)
            if of is not None and any(c.dep_ == "pobj" for c in of.children):
                return [out, *(t for t in of.subtree if not t.is_punct)]
    return None


def _shared_subject(clause_head: Token) -> Token | None:
    """The subject a conjoined verb shares with the one before ("she'll be waiting outside and
    won't know where I am": she)."""
    if clause_head.dep_ != "conj" or clause_head.pos_ not in ("VERB", "AUX"):
        return None
    return next((c for c in clause_head.head.children if c.dep_ in ("nsubj", "nsubjpass")),
                None)


def _someone_else(subject: Token | None) -> list[Token]:
    """The pronoun of someone else kept with the phrase: "she won't sleep" is about her, said
    back as "her not sleeping" ("it", "I" and "you" are not kept)."""
    return [subject] if subject is not None and subject.lower_ in ("he", "she", "they") else []


# States of the weather or the air, which "it" is said of without standing for a thing.
WEATHER = frozenset({"rain", "raining", "snow", "snowing", "pour", "pouring", "freezing",
                     "freeze", "cold", "hot", "warm", "windy", "sunny", "boiling", "roasting",
                     "chilly", "humid", "muggy", "dark", "late", "early", "busy", "quiet"})


def _earlier_thing(pronoun: Token) -> list[Token] | None:
    """The thing a subject "it" or "they" of a later clause stands for, when that clause
    says how the thing is ("the zipper of this dress will not move, it's jammed"): the
    subject or object of the clause before, of its number, that is no person."""
    head = pronoun.head
    if pronoun.lower_ not in ("it", "they") or pronoun.dep_ not in ("nsubj", "nsubjpass"):
        return None
    states = [c for c in (head, *head.children) if c.dep_ in ("acomp", "ROOT", "ccomp", "conj")
              or c == head]
    if not any(t.tag_ in ("JJ", "VBN") for t in states) or \
            any(t.lower_ in WEATHER or t.lemma_ in WEATHER for t in states):
        return None
    number = "NN" if pronoun.lower_ == "it" else "NNS"
    words = lexicon()
    for token in reversed(pronoun.doc[pronoun.sent.start:pronoun.i]):
        if token.pos_ == "NOUN" and token.dep_ in ("nsubj", "nsubjpass", "dobj") and \
                token.tag_ == number and token.head != head and \
                token.lower_ not in NOT_ANTECEDENTS | words.people | words.pets:
            return [t for t in token.subtree if t.i <= token.i and t.dep_ in (
                "poss", "compound", "amod", "det") or t == token]
    return None


def _subject_phrase(subject: Token | None) -> list[Token]:
    """The noun phrase a clause is about, when it is not the person or the day ("my feet")."""
    words = lexicon()
    subject = _none_of_them(subject)
    earlier = _earlier_thing(subject) if subject is not None else None
    if earlier is not None:  # "the zipper won't move, it's jammed": the zipper is jammed
        return earlier
    if subject is None or subject.pos_ not in ("NOUN", "PROPN", "NUM") or \
            subject.pos_ == "NUM" and not is_person(list(subject.subtree)) or \
            subject.lower_ in PRONOUN_SUBJECTS | IMPERSONAL or \
            subject.lower_ in words.complaint_words or subject.lower_ in words.fillers:
        return []  # "Ugh, it's raining" is parsed with "Ugh" as a subject
    return sorted((t for t in subject.subtree
                   if t == subject or not _dropped(t, subject) and (
                       t.dep_ not in DROP_DEPS or _kept_inside(t, False))  # "the door of"
                   and not (t.lower_ in ("here", "there") and t.head == subject)  # "my mate here"
                   or _what_for(t, subject)),
                  key=lambda t: t.i)


def _what_for(token: Token, subject: Token) -> bool:
    """ "the queue for the lift", "the queue at the tills": what a queue is for, or where,
    belongs to it (the two are other troubles; nlp/meaning.py lets either meet a queue
    said plainly)."""
    prep = next((a for a in (token, *token.ancestors) if a.head == subject and a.dep_ == "prep"),
                None)
    return prep is not None and _queued_for(prep) and \
        token.dep_ in ("prep", "pobj", "compound", "amod", "det")


def _queued_for(prep: Token) -> bool:
    """A prepositional phrase that says what a queue is for or where it is."""
    return prep.dep_ == "prep" and prep.lower_ in ("for", "at") and \
        prep.head.lemma_ in WAITED_FOR and any(o.dep_ == "pobj" for o in prep.children)


# What is there to wait for something ("the queue for the lift", "the wait for a table").
WAITED_FOR = frozenset({"queue", "line", "wait", "waiting", "list"})


def _worn_out(head: Token, subject: str | None) -> str | None:
    """ "worn out", "stressed out", "freaked out" said of a person with "be": the state they
    are in, said back as "being worn out"."""
    prt = next((c for c in head.children if c.dep_ == "prt"), None)
    words = lexicon()
    person = subject in ("i", "we", "he", "she", "they") or subject in words.people | words.pets
    being = any(c.dep_ == "auxpass" and c.lemma_ == "be" for c in head.children) or (
        head.dep_ == "acomp" and head.head.lemma_ == "be")
    if prt is None or head.tag_ != "VBN" or not person or not being \
            or any(c.dep_ in ("dobj", "agent") for c in head.children):
        return None
    return f"{head.lower_} {prt.lower_}"


def _none_of_them(subject: Token | None) -> Token | None:
    """ "none of the lifts" is about the lifts: the negation is said ("none ... are working"
    is "the lifts aren't working"); "one of the lenses" is about the lenses."""
    if subject is None or subject.lower_ not in ("none", "neither", "one", "some", "both",
                                                 "all", "two", "half", "most"):
        return subject  # "One of the lenses has popped out" is about the lenses too
    return next((o for c in subject.children if c.dep_ == "prep" and c.lower_ == "of"
                 for o in c.children if o.dep_ == "pobj"), subject)


def _is_advice(head: Token, subject: str | None, modality: str | None) -> bool:
    """An imperative, "you should/could ..." or "I/we should ...": what to do."""
    if head.pos_ != "VERB" or head.lemma_ == "be":
        return False
    if subject is None:  # an imperative has no modal: "might need to sit down" is no advice
        return head.tag_ == "VB" and modality is None and not any(
            c.dep_ in ("aux", "auxpass") and c.tag_ == "MD" for c in head.children) and not (
            head.dep_ == "xcomp" and head.head.lemma_ in ("mean", "suppose") and any(
                c.dep_ in ("nsubj", "nsubjpass") and c.lower_ in ("i", "we")
                for c in head.head.children))  # "I'm meant to meet my sister": a plan of mine
    if subject in ("i", "we") and modality == "should":  # "I should get some water"
        return head.tag_ == "VB"  # not a regret: "I should have brought an umbrella"
    if subject in ("i", "we") and modality in ("will", "would") and head.tag_ == "VB" and any(
            c.lower_ == "just" and c.dep_ == "advmod" for c in head.children):
        return True  # "I'll just pay at the machine for a new one", "I'd just wear a glove"
    if subject in ("i", "we") and modality in ("will", "would") and head.tag_ == "VB" and \
            head.lemma_ in PLANS and any(c.dep_ in ("dobj", "prt") for c in head.children) and any(
                c.dep_ == "aux" and c.lower_ in ("will", "'ll", "would", "'d")
                for c in head.children) and not any(t.lower_ in MISTAKEN for t in head.subtree):
        # "I'll ask the man for another bag" (not "I was going to buy a coat", nor "I'll buy
        # the wrong one": what the trouble leads to)
        return True
    if subject == "you" and modality == "might":  # "you might pass out" is a warning
        return head.lemma_ in MIGHT_ADVISE
    if subject == "you" and modality is None and head.tag_ == "VBP" and \
            head.lemma_ in INSTRUCTING and any(c.dep_ == "dobj" for c in head.children):
        return True  # "You put brown paper over it and iron it": how one does it
    return subject == "you" and modality in ("should", "could", "can", "must")


# What "you ..." in the present tells one how to do ("you put brown paper over it"); not what
# happens to one ("you lose your place").
INSTRUCTING = frozenset({"put", "use", "wrap", "press", "push", "pull", "tie", "iron", "rub",
                         "wipe", "spray", "stick", "pour", "hold", "ask", "buy", "grab", "tap",
                         "soak", "dab", "squeeze", "twist", "unplug", "plug", "reset", "restart"})
# What one says one will do about it ("I'll ask the man for another bag"), not what will befall
# one ("I'll get cold", "I'll miss my bus").
# What makes a plan a mistake one fears ("I'll buy the wrong one").
MISTAKEN = frozenset({"wrong", "much", "many", "mistake", "twice"})
PLANS = frozenset({"ask", "try", "buy", "borrow", "use", "ring", "phone", "fetch", "grab",
                   "swap", "turn", "book"})
# What "you might ..." advises ("you might try the lift", "you might want to sit down").
MIGHT_ADVISE = frozenset({"try", "want", "like", "consider", "ask", "find", "prefer", "wish"})


def _helped(head: Token, subject: Token | None) -> tuple[Token, list[Token]] | None:
    """ "Wearing earplugs would help": (the gerund, the subject's tokens) of a helping verb."""
    # "Wearing gloves would sort that right out", "A bit of chalk does the trick"
    sorting = head.tag_ != "VBD" and head.lemma_ in SORTING and any(
        c.dep_ == "dobj" and c.lower_ in ("that", "it", "this", "them") for c in head.children) \
        or head.tag_ != "VBD" and head.lemma_ == "do" and any(
            c.dep_ == "dobj" and c.lower_ in ("trick", "job") for c in head.children)
    if head.lemma_ not in HELPING and not sorting or subject is None or \
            subject.dep_ != "nsubj" or any(c.dep_ == "neg" for c in head.children):
        return None  # "The heating isn't working" says nothing helps
    tokens = [t for t in subject.subtree if not t.is_punct]
    gerunds = [t for t in tokens if t.tag_ == "VBG"]
    if gerunds:
        return gerunds[0], tokens
    if sorting and subject.pos_ in ("NOUN", "PROPN") and subject.lemma_.lower() not in \
            lexicon().people | PRONOUN_SUBJECTS | {"staff", "someone", "somebody", "man", "woman"}:
        return subject, tokens
    people = lexicon().people
    if head.lemma_ == "help" and subject.pos_ in ("NOUN", "PROPN") and \
            subject.lower_ not in PRONOUN_SUBJECTS and subject.lemma_.lower() not in people:
        return subject, tokens  # "Some earplugs would help", not "My brother works here"
    return None


def _evaluated(head: Token, subject: Token | None) -> Token | None:
    """What an evaluative clause is about, when it names it; None for "it", "this"."""
    for child in head.children:
        if child.dep_ in ("xcomp", "ccomp", "advcl", "csubj") and child.pos_ in ("VERB", "AUX"):
            return _unwrap(child)  # "I hate waiting", "Getting wet is awful"
        if child.dep_ == "dobj" and child.pos_ in ("NOUN", "PROPN"):
            return child
    if subject is not None and subject.pos_ in ("NOUN", "PROPN") and \
            subject.lower_ not in PRONOUN_SUBJECTS | WHOLE_PLACE:
        return subject
    return None


# Where or when one is, as a whole: "This place is a joke", "Christmas Eve is a nightmare"
# name no trouble yet; the robot asks.
WHOLE_PLACE = frozenset({"place", "centre", "center", "mall", "day", "week", "today", "tonight",
                         "morning", "afternoon", "evening", "eve", "christmas", "weekend",
                         "year", "everything", "life"})
