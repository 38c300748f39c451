"""Where a problem came from, or what it leads to: the time of a why-answer, read from its parse.

Asked why a problem is a problem, people give what it leads to, its consequence ("I will get
cold.", "I can't get home.", "Because I'll be late."), or where it came from, its origin ("I
carried heavy bags.", "I've been walking all day.", "From carrying the shopping."). Both are
causes; they are different relations, and the robot must say back the one it learned.

The rule is structural, not a word list: an answer is an origin when its content happened
before now, that is

- its clause is in the past or the perfect, with no modal ("I carried", "I've been walking",
  "I didn't sleep last night", "I had to stand for hours", "It was cold all night");
- or it is a phrase of where something came from: "from" or "after" with what happened ("From
  carrying all the shopping.", "After all this walking."), or "because of" ("Because of the
  heavy bags.").

- or it gives a reason in the present about the world, not about the person ("Because the
  heating is off.", "Because it's raining."): how things stand, where the problem comes from.

Anything else with a modal ("will", "can", "might", "would"...), or in the present, is what the
problem leads to, as before. Two exceptions keep results where they belong: becoming a state in
the past, with nothing more ("I got soaked.", "I got cold."), is a consequence that has already
come (with where or when, "I got stuck in traffic.", it is an event: an origin), and "have got"
is the present of "have" ("I've got no umbrella.").

A present clause that names where *it* came from ("My feet hurt after all this walking.")
states a problem of its own with its own origin, not the reason why the asked problem is one:
`own_origin` reads that origin, and the dialogue does not store the answer as a cause.

Limits: a consequence that already happened and is told in the past tense ("The train is late."
-> "I missed my connection.") reads as an origin.
"""

from __future__ import annotations

from spacy.tokens import Token

from apprentice.knowledge.records import Concept
from apprentice.nlp.clauses import TIME_NOUNS, Clause, read_clause
from apprentice.nlp.inflection import inflect, verb_lemma
from apprentice.nlp.lexicon import lexicon

# Prepositions that open a phrase of where something came from ("from the cold").
ORIGIN_MARKERS = frozenset({"from", "after"})
# Verbs of becoming: in the past, with a state, they say a result came ("I got soaked").
BECOMING = frozenset({"get", "become", "turn", "grow", "go"})
# Who a present "because" clause may be about and still say what the problem leads to
# ("Because I'm cold."); about anything else it says how things stand: where it came from.
PERSONAL = frozenset({"i", "we", "you", "me", "us", "my", "our", "your"})
# Words of a time before now ("yesterday", "last night", "two hours ago").
PAST_TIMES = frozenset({"yesterday", "ago", "last", "earlier"})


def _verbs(clause: Clause) -> list[Token]:
    """The verbs that carry the clause's tense: its own head, the content head, their
    auxiliaries."""
    heads = [t for t in (clause.top, clause.head) if t is not None]
    tokens = list(dict.fromkeys(heads))
    tokens += [c for t in heads for c in t.children if c.dep_ in ("aux", "auxpass")]
    return tokens


def _marker(top: Token) -> bool:
    """The clause is a phrase of where something came from: "From carrying the shopping.",
    "After all this walking.", "Because of the heavy bags."."""
    if top.pos_ != "ADP" and top.lower_ != "because":
        return False
    if top.lower_ in ORIGIN_MARKERS:
        return any(c.dep_ in ("pobj", "pcomp") for c in top.children)
    return top.lower_ == "because" and any(c.lower_ == "of" for c in top.children)


def _result(clause: Clause, verbs: list[Token]) -> bool:
    """Becoming a state in the past, and nothing more: a consequence already come ("I got
    soaked.", "I got cold."). Said with where or when ("I got stuck in traffic.", "I got
    caught in the rain."), it is an event that happened: an origin."""
    head, subject = clause.head, clause.subject_token
    if head is None:
        return False
    words = lexicon()
    if subject is not None and subject.pos_ == "NOUN" and subject.lemma_.lower() not in \
            words.people | words.pets | words.body and any(t.tag_ == "VBD" for t in verbs):
        return False  # "my ticket got wet": what happened to a thing, not how one ended up
    states = [c for c in head.children if c.dep_ in ("acomp", "oprd")]
    if any(c.dep_ in ("prep", "npadvmod") or c.dep_ == "advcl" and any(
            m.lower_ in ("when", "while", "as") for m in c.children)  # "... when it surged"
           for t in (head, *states) for c in t.children):
        return False
    if any(t.dep_ == "auxpass" and t.lemma_ == "get" for t in verbs):
        return True  # "I got soaked"
    return head.lemma_ in BECOMING and bool(states)


def _past_time(clause: Clause) -> bool:
    """A time before now is named ("I couldn't sleep last night")."""
    heads = [t for t in (clause.top, clause.head) if t is not None]
    return any(d.lower_ in PAST_TIMES for t in heads for c in t.children
               if c.dep_ in ("npadvmod", "advmod") for d in c.subtree)


def happened_before(clause: Clause) -> bool:
    """True when the clause tells what happened before now: the past or the perfect without a
    modal, or a phrase of where something came from (see the module's rule)."""
    if clause.top is not None and _marker(clause.top):
        return True
    if _all_those(clause) or _too_much_of(clause) or _kind_of_it(clause) or _its_age(clause) \
            or _none_here_so(clause):
        return True
    if _keeps_doing_to_it(clause) or _past_said_first(clause) or _hot_in_there(clause) or \
            _ever_since(clause) or _too_much_so(clause) or _going_on(clause):
        return True
    if clause.head is not None and any(t.lemma_ in ("allergic", "intolerant") for t in (
            clause.head, *clause.head.children)):
        return True  # "I think I'm allergic to the glue they used": where the itch comes from
    if _will_follow(clause):
        return False  # "They're a present and they'll look a right mess": what it leads to
    if clause.head is not None and any(c.lower_ in ("nearly", "almost") and c.dep_ == "advmod"
                                       for c in clause.head.children):
        return False  # "I nearly keeled over in the car park": what it all but led to
    if clause.head is not None and clause.head.lemma_ == "be" and any(
            c.dep_ == "prep" and c.lower_ == "for" for c in clause.head.children):
        return False  # "They were for my son's birthday": what it was for, a consequence
    verbs = _verbs(clause)
    if clause.modality is not None:
        # "I couldn't sleep last night": a past ability; "I can't get home": what follows;
        # "It must have fallen out of my pocket": a guess at what happened.
        guessed = clause.modality in ("must", "might", "may", "could") and any(
            t.lemma_ == "have" and t.dep_ == "aux" for t in verbs) and \
            clause.head is not None and clause.head.tag_ == "VBN"
        return guessed or (clause.modality == "could" and _past_time(clause))
    if _result(clause, verbs):
        return False
    perfect = any(t.lemma_ == "have" and t.dep_ == "aux" or t.lower_ == "been" and
                  t.dep_ in ("aux", "auxpass") for t in verbs)  # "Some kid's been mashing"
    if perfect and clause.head is not None and clause.head.lemma_ == "get" and not any(
            t.lower_ == "been" for t in verbs):
        return _standing_reason(clause)  # "I've got no umbrella" is the present of "have"
    return perfect or any(t.tag_ == "VBD" or _past_form(t, clause) for t in verbs) or \
        _standing_reason(clause) or _then_what_happened(clause)


def _too_much_of(clause: Clause) -> bool:
    """ "Too much soy.", "too many people": a thing there was too much of, said alone, is what
    brought the trouble on."""
    head = clause.head
    return head is not None and head.pos_ == "NOUN" and head.dep_ == "ROOT" and any(
        c.lower_ in ("much", "many") and any(d.lower_ == "too" for d in c.children)
        for c in head.children)


def _ever_since(clause: Clause) -> bool:
    """ "He's been up since five o'clock this morning": a state that began before now, however
    the parser took "'s been"."""
    head = clause.head
    return head is not None and clause.modality is None and not clause.negated and any(
        c.dep_ == "prep" and c.lower_ == "since" and any(o.dep_ == "pobj" for o in c.children)
        for c in (head, *(() if clause.top is None else (clause.top,))) for c in c.children)


# What a thing is too much or too little of to do its job ("it's far too thin").
MAKINGS = frozenset({"thin", "thick", "small", "big", "tight", "loose", "short", "long", "old",
                     "cheap", "weak", "flimsy", "narrow", "wide", "heavy", "light", "soft",
                     "hard", "low", "high", "shallow", "slippery", "worn"})


def _too_much_so(clause: Clause) -> bool:
    """ "It's cheap paper, it's far too thin": what the thing itself is too much of is where
    the trouble came from (not "it's too heavy to carry": what that leads to)."""
    head, subject = clause.head, clause.subject_token
    if head is None or subject is None or subject.lower_ not in ("it", "they", "these",
                                                                 "this", "those"):
        return False
    state = head if head.pos_ == "ADJ" else next(
        (c for c in head.children if c.dep_ == "acomp"), None)
    return state is not None and state.lower_ in MAKINGS and clause.modality is None and any(
        c.lower_ == "too" for c in state.children) and not any(
        c.dep_ in ("xcomp", "ccomp", "advcl") and c.i > state.i
        for c in (*state.children, *state.head.children))


def _then_what_happened(clause: Clause) -> bool:
    """ "It's four years old and I've never replaced the battery": a state, and then what was
    done (or never done) before now, conjoined."""
    top = clause.top
    return top is not None and any(
        c.dep_ == "conj" and not any(a.tag_ == "MD" for a in c.children) and (
            c.tag_ == "VBD" or c.tag_ == "VBN" and any(
                a.dep_ == "aux" and a.lemma_ == "have" for a in c.children))
        for c in top.children)


def _past_said_first(clause: Clause) -> bool:
    """ "Slept funny on a hotel pillow.": a past verb opening the answer without its subject,
    which the tagger took for a noun."""
    top = clause.top
    if top is None or top.i != top.sent.start or top.pos_ != "NOUN" or clause.subject:
        return False
    lemma = verb_lemma(top.lower_)
    return lemma is not None and inflect(lemma, "VBD") == top.lower_ != lemma


def _hot_in_there(clause: Clause) -> bool:
    """ "It's roasting in this shopping centre": the heat or cold of a place, where what
    spoiled or hurts came from."""
    top = clause.top
    if top is None or clause.modality is not None or clause.negated or not any(
            c.dep_ in ("nsubj", "expl") and c.lower_ == "it" for c in top.children):
        return False
    heat = [t for t in (top, *top.children) if t.lower_ in HEAT and (t is top or t.dep_ == "acomp")]
    return bool(heat) and any(c.dep_ == "prep" and c.lower_ in ("in", "inside") or
                              c.dep_ == "advmod" and c.lower_ == "here" and any(
                                  d.lower_ == "in" for d in c.children)  # "in here"
                              for t in (top, *heat) for c in t.children)


def _going_on(clause: Clause) -> bool:
    """ "There's a wedding party going on in the room next door": what is happening nearby,
    how things stand, where the trouble comes from."""
    top = clause.top
    if top is None or top.lemma_ != "be" or clause.negated or not any(
            c.dep_ == "expl" for c in top.children):
        return False
    return any(c.dep_ == "attr" and any(v.tag_ == "VBG" and v.lemma_ in ("go", "happen") and (
        v.lemma_ == "happen" or any(p.lower_ == "on" for p in v.children)) for v in c.children)
        for c in top.children)


def _will_follow(clause: Clause) -> bool:
    """A clause conjoined to the answer says what will come of it ("... and they'll look a
    right mess")."""
    top = clause.top
    return top is not None and clause.modality is None and any(
        c.dep_ == "conj" and any(a.dep_ == "aux" and a.lower_ in ("will", "'ll", "wo")
                                 for a in c.children) for c in top.children)


def _keeps_doing_to_it(clause: Clause) -> bool:
    """ "I keep catching it on my scarf": what one keeps doing to the thing is where its
    trouble comes from (not "I keep tripping": what the trouble leads to)."""
    head = clause.head
    return head is not None and clause.subject in ("i", "we") and clause.modality is None and \
        head.tag_ == "VBG" and head.head.lemma_ == "keep" and any(
            c.dep_ == "dobj" and c.lower_ in ("it", "them") for c in head.children)


# Verbs whose past is their present ("we put too much butter in"): said by the speaker of what
# went wrong, the past is meant.
SAME_PAST = frozenset({"put", "cut", "hit", "set", "let", "shut", "spread", "burst"})


def _past_form(token: Token, clause: Clause | None = None) -> bool:
    """A past form the tagger took for the present ("I forgot" tagged VBP): the verb it is a
    form of is another word, or one whose past is its present, said by the speaker of
    something done to a thing."""
    if token.tag_ in ("VB", "VBP") and token.pos_ == "VERB" and token.lower_ in SAME_PAST and \
            any(c.dep_ == "nsubj" and c.tag_ == "NN" for c in token.children) and not any(
                c.dep_ in ("aux", "auxpass") for c in token.children):
        return True  # "The last guy never put it back on charge": not "puts", so the past
    if token.tag_ != "VBP" or token.pos_ != "VERB" or not token.is_alpha:
        return False
    if clause is not None and token.lower_ in SAME_PAST and clause.subject in ("i", "we") and \
            any(c.dep_ == "dobj" for c in token.children):
        return True  # "We put too much butter in"
    lemma = verb_lemma(token.lower_)
    return lemma is not None and lemma != token.lower_


def _standing_reason(clause: Clause) -> bool:
    """ "Because the heating is off.", "Because it's raining.": a reason in the present about
    the world, not about the person or what they have, is how things stand, where the
    problem comes from. "Because I'm cold." and "Because my feet get wet." are what it leads
    to."""
    top = clause.top
    if top is None:
        return False
    if top.doc[top.left_edge.i].lower_ not in ("because", "'cause", "cos"):
        return _how_things_stand(clause)
    # The weather's "it" is no subject to the clause reader: look for it in the parse.
    subject = clause.subject_token or next(
        (t for t in top.subtree if t.dep_ in ("nsubj", "nsubjpass", "expl")), None)
    return subject is not None and not ({t.lower_ for t in subject.subtree} & PERSONAL)


# Words of a time to come: "The film starts in five minutes" says what is coming.
COMING = frozenset({"soon", "later", "tonight", "tomorrow", "minute", "minutes", "hour", "hours",
                    "shortly", "next"})


# Where a thing is kept ("It sits by the front door", "they hang next to the radiator").
PLACED = frozenset({"sit", "stand", "live", "hang", "stay", "lie", "rest"})
BESIDE = frozenset({"by", "near", "next", "beside", "against", "under", "behind", "above",
                    "over", "in", "on", "at"})


def _how_things_stand(clause: Clause) -> bool:
    """A present state of a thing, said without "because": "The air con's on full blast.",
    "They've only got one till open." (a shop's "they", having or being). What people do or
    feel, and what is coming ("The film starts in five minutes"), are what it leads to."""
    subject, head = clause.subject_token, clause.head
    if subject is None or head is None or any(t.lower_ in COMING for t in head.subtree):
        return False
    if clause.negated:  # "These new boots aren't broken in yet": a thing not yet as it should be
        return subject.pos_ == "NOUN" and any(t.lower_ == "yet" for t in head.subtree) and \
            subject.lemma_.lower() not in lexicon().people | lexicon().pets
    words = lexicon()
    if subject.lower_ in ("he", "she") and head.dep_ != "xcomp" and (  # not "keeps scratching"
            head.lemma_ in words.ailments or any(
            c.dep_ in ("dobj", "attr") and c.lemma_.lower() in words.ailments
            for c in head.children) and head.lemma_ in ("have", "get", "be")):
        return True  # "She's teething, poor thing", "He's got a temperature": what ails them
    if subject.lower_ in ("he", "she") and _explained_by_past(head):
        return True  # "she's overtired cos she missed her nap": how she came to be so
    if subject.lower_ == "they":  # "They've only got one till open", "They roast it dark here"
        return head.lemma_ in ("be", "have", "get") or head.tag_ == "VBP" and (any(
            t.lower_ == "here" for t in head.subtree) and any(
            t.lower_ == "it" for t in head.subtree) or any(  # "They only change notes here"
            c.lower_ == "only" and c.dep_ == "advmod" for c in head.children))
    if subject.lower_ in ("it", "they") and head.lemma_ in PLACED and head.tag_ in ("VBZ", "VBP") \
            and any(c.dep_ in ("prep", "advmod") and c.lower_ in BESIDE for c in head.children) \
            and not _reaches_me(head):
        return True  # "It sits by the front door where the draught comes in": where it is kept
    if subject.lower_ in ("it", "they") and head.lower_ == "made" and any(
            c.dep_ == "prep" and c.lower_ in ("of", "from", "with") for c in head.children):
        return True  # "It's made of cheap scratchy wool": what the thing is
    if subject.lower_ == "it":
        return it_is_the(head)
    if head.tag_ == "VBG" and head.head.lemma_ == "keep" and head.lemma_ in FALLING | GIVING_WAY:
        return False  # "The gingerbread roof keeps collapsing": what happens because of it
    if head.lemma_ in FALLING and _straying(head):
        return False  # "The ball goes everywhere except the hole": where it ends up, a result
    if subject.lower_ in CROWD and not (head.lemma_ in BECOMING and any(
            c.dep_ == "acomp" for c in head.children)):
        # "Everyone's panic-buying before Christmas": what all the others do is how things
        # stand; "Everyone's staring at us" reaches the speaker, "everyone's getting cross" is
        # how they take it: what the trouble leads to.
        return not _reaches_me(head)
    return subject.pos_ == "NOUN" and subject.lemma_.lower() not in words.people | words.pets \
        and subject.lemma_.lower() not in words.body and \
        not ({t.lower_ for t in subject.subtree} & PERSONAL) and not _reaches_me(head)


def _reaches_me(head: Token) -> bool:
    """What the thing does reaches the speaker or theirs: "The sun's right in my eyes all
    afternoon", "the seats stay dirty and my customers complain": what it leads to."""
    words = lexicon()
    for t in head.subtree:
        if t.dep_ in ("pobj", "dobj") and (t.lower_ in ("me", "us") or (
                t.lemma_.lower() in words.body and any(
                    d.lower_ in ("my", "our") for d in t.children))):
            return True
        if t.dep_ == "conj" and t.pos_ == "VERB" and any(
                c.dep_ == "nsubj" and (c.lemma_.lower() in words.people or c.lower_ in PERSONAL
                                       or any(d.lower_ in ("my", "our") for d in c.children))
                for c in t.children):
            return True
    return False


# Verbs of a thing giving way, which a thing does as the result of a trouble.
GIVING_WAY = frozenset({"collapse", "crumble", "break", "sink", "melt", "tip", "topple", "sag",
                        "crack", "split", "tear", "snap", "fall"})


# The heat or cold of a place, which spoils or melts things left in it.
HEAT = frozenset({"roasting", "boiling", "baking", "sweltering", "hot", "warm", "freezing",
                  "cold", "humid", "damp"})


# What points at the thing that does it: "it's the noise", "it's all these flashing lights".
POINTERS = frozenset({"the", "this", "that", "these", "those", "all"})


# What a thing is said to be that brings its trouble on: "It's an old machine".
SHODDY = frozenset({"old", "cheap", "second-hand", "secondhand", "used", "plastic", "flimsy",
                    "rubbish", "fake", "faulty", "ancient", "tiny", "knackered"})


def it_is_the(head: Token) -> bool:
    """ "it's all the flashing lights in the arcade", "It's one of them cheap paperbacks",
    "It's an old machine that doesn't do contactless": "it" is the trouble or its thing, and
    what it is brought the trouble on."""
    if head.lemma_ == "be" and any(
            c.dep_ == "attr" and c.pos_ == "NOUN" and any(
                d.dep_ == "relcl" or d.dep_ == "amod" and d.lower_ in SHODDY for d in c.children)
            for c in head.children):
        return True
    return head.lemma_ == "be" and any(
        c.dep_ == "attr" and c.pos_ == "NOUN" and any(
            d.lower_ in POINTERS for d in c.children if d.dep_ in ("det", "predet"))
        or c.dep_ == "ccomp" and c.tag_ == "VBG" and any(  # "It is the steam coming off it"
            n.dep_ == "nsubj" and n.pos_ == "NOUN" and any(
                d.lower_ in POINTERS for d in n.children if d.dep_ in ("det", "predet"))
            for n in c.children)
        or c.dep_ == "attr" and c.pos_ == "NOUN" and any(  # "It's her dementia"
            d.dep_ == "poss" and d.lower_ in ("her", "his", "their", "my") for d in c.children)
        or c.dep_ == "attr" and c.lower_ == "one" and any(
            o.dep_ == "pobj" and (o.lower_ in ("them", "those", "these") or any(
                d.lower_ in POINTERS for d in o.children))
            for p in c.children if p.dep_ == "prep" and p.lower_ == "of" for o in p.children)
        for c in head.children)


# Everyone at once: what they all do is how things stand in the mall, not what one person does.
CROWD = frozenset({"everyone", "everybody"})
# Where a thing ends up when it goes wrong ("goes everywhere", "goes all over the floor").
STRAYING = frozenset({"everywhere", "anywhere", "astray", "sideways", "wide", "wrong"})


def _straying(head: Token) -> bool:
    """The thing goes everywhere, or all over: it strays from where it should go."""
    return any(c.dep_ == "advmod" and c.lower_ in STRAYING or c.dep_ == "prep" and
               c.lower_ == "over" and any(a.lower_ == "all" for a in c.children)
               for c in head.children)


def _kind_of_it(clause: Clause) -> bool:
    """ "Because I've got the wide one with the child seat": the kind of thing one has (an
    adjective before "one", meaning the problem's thing) is where its trouble comes from."""
    head = clause.head
    return head is not None and clause.subject in ("i", "we") and clause.modality is None and \
        not clause.negated and head.lemma_ in ("have", "get") and any(
            c.dep_ == "dobj" and c.lower_ in ("one", "ones") and any(
                a.dep_ == "amod" for a in c.children) for c in head.children)


AGES = frozenset({"year", "years", "yr", "yrs", "month", "months", "week", "weeks", "decade",
                  "decades"})


def _its_age(clause: Clause) -> bool:
    """ "It's fifteen year old": how old a thing or a child is, how things stand, is where
    the trouble came from."""
    head = clause.head
    if head is None or clause.modality is not None or clause.negated:
        return False
    state = head if head.lower_ == "old" else next(
        (c for c in head.children if c.dep_ == "acomp" and c.lower_ == "old"), None)
    return state is not None and any(
        c.lower_ in AGES and any(n.dep_ == "nummod" or n.pos_ == "NUM" for n in c.children)
        for c in state.children)


def _none_here_so(clause: Clause) -> bool:
    """ "There's no fan in the bathroom so it stays damp": a thing missing from the place, and
    "so" what follows from it; the lack is where the trouble came from."""
    top = clause.top if clause.top is not None else clause.head
    if top is None:
        return False
    there = next((t for t in top.sent if t.dep_ == "expl" and t.head.lemma_ == "be" and any(
        c.dep_ == "attr" and any(d.lower_ == "no" for d in c.children) for c in t.head.children)),
        None)
    if there is None:
        return False
    lack = there.head
    return any(t.lower_ == "so" and t.dep_ in ("mark", "advmod", "cc") and t.i > lack.i
               for t in lack.doc)  # the parser may make what follows "so" a sentence


def _all_those(clause: Clause) -> bool:
    """ "all them perfume testers", "all this walking": a thing pointed at, said alone, is what
    brought the trouble on."""
    head = clause.head
    return head is not None and head.pos_ == "NOUN" and head.dep_ == "ROOT" and any(
        c.lower_ == "all" and c.dep_ in ("predet", "det") for c in head.children) and any(
        c.lower_ in POINTERS | {"them"} for c in head.children)


def state_with_past(main: Clause, clauses: list[Clause]) -> bool:
    """ "I'm pregnant and I've been on my feet all day": how one is, then what one did before
    now; together, where the trouble came from."""
    head = main.head
    if head is None or main.modality is not None or main.negated or main.subject not in (
            "i", "we") or not (head.pos_ == "ADJ" or any(c.dep_ == "acomp"
                                                         for c in head.children)):
        return False
    return any(happened_before(c) for c in clauses[clauses.index(main) + 1:]
               if c.head is not None and c.modality is None)


def _explained_by_past(head: Token) -> bool:
    """A state given with a reason that happened ("overtired cos she missed her nap")."""
    state = head.pos_ == "ADJ" or head.tag_ == "VBN" or any(c.dep_ == "acomp"
                                                            for c in head.children)
    return state and any(
        c.dep_ == "advcl" and c.tag_ == "VBD" and any(
            m.dep_ == "mark" and m.lower_ in ("because", "cos", "coz", "'cause", "since")
            for m in c.children) for c in head.children)


def own_origin(clause: Clause) -> Concept | None:
    """Where a present clause says its own content came from ("My feet hurt after all this
    walking": walking), or None."""
    head = clause.head
    if head is None or clause.modality is not None or any(c.dep_ == "dobj"
                                                           for c in head.children):
        return None  # "picking my daughter up from school": where one does it, no origin
    # "I'm exhausted from all the walking": the phrase may hang under the state.
    states = [c for c in head.children if c.dep_ in ("acomp", "attr")]
    for prep in [c for t in (head, *states) for c in t.children]:
        if prep.dep_ != "prep" or prep.lower_ not in ORIGIN_MARKERS:
            continue
        objects = [c for c in prep.children if c.dep_ in ("pobj", "pcomp")]
        if prep.lower_ == "from" and head.lemma_ in FALLING:
            continue  # "My glasses fall down from my nose": whence, not what brought it on
        if objects and all(o.lower_ not in TIME_NOUNS for o in objects):
            return read_clause(prep).content
    return None


# Verbs of moving off or down, after which "from" says whence.
FALLING = frozenset({"fall", "slide", "slip", "drop", "come", "go", "hang", "drip", "leak",
                     "fly", "blow", "roll", "tumble", "run"})
