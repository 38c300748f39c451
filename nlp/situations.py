"""Situations that are problems by their structure and the lexical class of their words.

The semantic analyser (nlp/analysis.py) asks `shape` when no complaint word, discomfort or
mishap made a clause a problem, and `pleasant` before it reads a state as one. The word classes
come from real resources, derived once into data/ (tools/derive_lexicon.py from WordNet 3.0,
tools/derive_valence.py from VADER), with a few everyday British senses in data/lexicon.yaml:

- having an ailment or mishap ("Our pushchair has a puncture", "My cat has fleas");
- a harm done to someone, in the passive ("I've been overcharged", "been stung by a wasp");
- someone or a pet gone astray ("My husband's wandered off", "The hamster's escaped");
- a leak or breakdown said with "there is" ("There's water leaking from the ceiling");
- a bad state of someone or something ("My sandwich is stale", "I feel awful");
- a lot of what one has to put up with ("The queue is massive", "The wait is endless").

`verb_clitic` reads "'s" after a noun as "is" or "has" when the parse took it for a possessive
("My boy's starving", "My husband's wandered off").
"""

from __future__ import annotations

import functools
import re

from spacy.tokens import Doc, Token

from apprentice.nlp.clauses import Clause
from apprentice.nlp.concepts import LINKING
from apprentice.nlp.inflection import inflect, is_known_word, verb_lemma
from apprentice.nlp.lexicon import Lexicon, lexicon

HAVING = frozenset({"have", "get", "got", "catch", "develop"})
# Verbs of a trouble easing: "The storm has passed", "The pain has eased" is good news.
EASING = frozenset({"pass", "ease", "clear", "subside", "abate", "stop", "end", "lift", "go"})
AWAY = frozenset({"off", "away"})
STATE_DEPS = frozenset({"acomp", "attr", "oprd", "conj", "ROOT", "ccomp", "xcomp"})


def shape(clause: Clause) -> str | None:
    """ "problem" when the clause states one of the situations above, else None."""
    head, words = clause.head, lexicon()
    if head is None or clause.negated or clause.subject == "you":
        return None
    if head.lemma_ in HAVING and any(_ailment(c, words) or _damaged(c, words)
                                     for c in head.children if c.dep_ == "dobj"):
        return "problem"  # "has a puncture", "has a broken wheel"
    if head.lemma_ == "sell" and any(c.lower_ == "out" for c in head.children):
        return "problem"  # "The shop's sold out of bread"
    if _passive(head) and ({head.lemma_, verb_lemma(head.lower_), _phrasal(head)} & words.harms):
        return "problem"
    if clause.subject not in ("i", "we") and _astray(head, words):
        return "problem"
    if head.lemma_ == "be" and any(c.dep_ == "expl" for c in head.children) and any(
            c.dep_ == "attr" and _ailment(c, words) and not any(
                d.lower_ in ("no", "any") for d in c.children) for c in head.children):
        return "problem"  # "There's a massive grease stain on my new top" (not "no stain")
    if head.lemma_ == "be" and any(c.dep_ == "expl" for c in head.children) and any(
            a.dep_ == "acl" and a.lower_ in words.wrong_states
            for c in head.children if c.dep_ == "attr" for a in c.children):
        return "problem"  # "There's a bit of wood stuck in my thumb"
    if head.lemma_ == "be" and any(c.dep_ == "expl" for c in head.children) and any(
            (a.lemma_ in words.failures or a.lemma_ in words.mishaps) and a.tag_ == "VBG"
            for c in head.children if c.dep_ == "attr" for a in (c, *c.children)):
        return "problem"  # "There's water leaking from the ceiling"
    states = _states(head)
    if any(s in words.bad_states or s in words.negative or _over(s, words) for s in states):
        return "problem"  # "stale", "awful", "overcrowded"
    modified = [head, *(c for c in head.children if c.dep_ == "acomp")]
    if states and any(m.dep_ == "advmod" and m.lower_ in words.negative
                      for h in modified for m in h.children):
        return "problem"  # "horribly crowded"
    subject = clause.subject_token
    if subject is not None and subject.lemma_.lower() in words.burdens and \
            any(s in words.excess for s in states):
        return "problem"  # "The queue is massive"
    return None


def never_came(clause: Clause) -> bool:
    """ "The bus never turned up", "He never called back", "the taxi still hasn't turned up":
    what should have happened did not."""
    head = clause.head
    if head is None or clause.subject in ("i", "we"):
        return False
    if head.tag_ == "VBD" and any(c.lower_ == "never" for c in head.children):
        return True
    # "the school bus didn't turn up", "half the kids haven't turned up"
    did = head.tag_ == "VB" and any(c.dep_ == "aux" and c.lemma_ == "do" and c.tag_ == "VBD"
                                    for c in head.children)
    return (head.tag_ == "VBN" or did) and clause.negated and _phrasal(head) in ARRIVING


# What should come and has not yet ("still hasn't turned up", "hasn't arrived yet").
ARRIVING = frozenset({"turn_up", "show_up", "arrive", "come", "appear"})


def eased(clause: Clause) -> bool:
    """A trouble that has passed: "The storm has passed", "The rain has cleared"."""
    head, subject = clause.head, clause.subject_token
    return head is not None and subject is not None and head.lemma_ in EASING and \
        not clause.negated and not any(c.dep_ == "dobj" or c.lower_ == "nowhere"  # "going
                                       for c in head.children) and \
        subject.lemma_.lower() in _troubles()  # "The queue's gone down"; not "... nowhere"


def pleasant(clause: Clause) -> bool:
    """The state is a pleasant one: a positive word and no negative one ("It's warm and
    sunny", "nice and cool", "The puppy is so cute")."""
    states = _states(clause.head) if clause.head is not None and not clause.negated else set()
    good = states & _pleasant()
    bad = states & _unpleasant()
    return bool(good) and not bad - {"warm", "hot", "cool"}


@functools.cache
def _pleasant() -> frozenset[str]:
    words = lexicon()
    return words.positive | words.good_states


@functools.cache
def _unpleasant() -> frozenset[str]:
    words = lexicon()
    return words.negative | words.bad_states | words.wrong_states | (
        words.discomfort - words.positive - words.good_states)


@functools.cache
def _troubles() -> frozenset[str]:
    """What can ease: "the storm", "the pain", "the queue"."""
    words = lexicon()
    return words.discomfort | words.ailments | words.negative | words.burdens


# British states said with an adverb's form: "My son is poorly" is ill.
ADVERB_STATES = {"poorly": "ill"}


def adverb_state(doc: Doc) -> str | None:
    """The text with a state said as an adverb ("is poorly", "feel poorly") in its plain
    adjective, or None: the parse reads no state in an adverb."""
    for token in doc:
        if token.lower_ in ADVERB_STATES and token.dep_ in ("advmod", "acomp") and \
                token.head.lemma_ in ("be", "feel", "look", "seem", "get"):
            return doc.text[:token.idx] + ADVERB_STATES[token.lower_] + \
                doc.text[token.idx + len(token.text):]
    return None


# "nothing", "nowhere", "nobody" said as what one can't do something with.
NONE_TO_ANY = {"nothing": "anything", "nowhere": "anywhere", "nobody": "anybody",
               "noone": "anyone"}


def none_one_can(doc: Doc) -> str | None:
    """ "there's nothing I can eat in this food court" said as "I can't eat anything in this
    food court", or None: the parse hangs what one cannot do under "nothing"."""
    for none in doc:
        relcl = next((c for c in none.children if c.dep_ == "relcl"), None)
        if none.lower_ not in NONE_TO_ANY or none.dep_ != "attr" or relcl is None or not any(
                c.dep_ == "expl" for c in none.head.children):
            continue
        subject = next((c for c in relcl.children if c.dep_ == "nsubj"), None)
        if subject is None or relcl.lemma_ == "do" or not any(
                c.lower_ == "can" for c in relcl.children):
            continue  # "There's nothing I can do about it" gives up; it is no lack
        after = [t for t in relcl.subtree if t.i > relcl.i]
        start = min(t.i for t in none.head.subtree)
        said = f"{subject.text} can't {relcl.text} {NONE_TO_ANY[none.lower_]}"
        rest = " ".join(t.text for t in after)
        return f"{doc[:start].text_with_ws}{said} {rest}".strip() + \
            doc[max(t.i for t in none.head.subtree) + 1:].text_with_ws.rstrip()
    return None


# "my phone's on 2 percent", "my battery is at 1%": how much charge is left.
CHARGE_LEFT = re.compile(r"(?:\b(my|our|his|her|the)\s+((?:wheelchair|scooter|phone|laptop)\s+)?|^)"
                         r"(phone|mobile|battery|laptop|tablet|telephone|"
                         r"ipad|watch|headphones|earbuds|airpods|scooter|wheelchair|car)"
                         r"(?:'s|\s+is|\s+s|s|)\s+"  # "phone on 1% n i need to ring my mum"
                         # "my telephone has only three percent"
                         r"(?:on|at|down\s+to|(?:has|'s\s+got|has\s+got)\s+(?:only\s+|just\s+)?)"
                         r"\s*(\d{1,3})\s*(?:%|percent|per\s+cent)",
                         re.IGNORECASE)


# "my phone's about to die", "my laptop is dying": a battery running out, said as dying.
DYING = re.compile(r"(?:\b(my|our|his|her|the)\s+|^)(phone|mobile|battery|laptop|tablet)"
                   r"(?:'s|\s+is)\s+(?:about to die|dying|on its last legs|going to die)",
                   re.IGNORECASE)


PERCENT_LEFT = re.compile(r"\b(\d{1,3})\s*(?:%|percent|per\s+cent)\s+left\b", re.IGNORECASE)


def low_charge(text: str) -> str | None:
    """ "my phone is on 1%" said as "my phone battery is low" (at 20 percent or less), or None."""
    dying = DYING.search(text)
    if dying is not None:
        what = _battery(dying.group(2))
        return f"{text[:dying.start()]}{dying.group(1) or 'my'} {what} is low{text[dying.end():]}"
    text = PERCENT_WORDS.sub(_percent_digits, text)  # "on two percent": "on 2 percent"
    match = CHARGE_LEFT.search(text)
    left = PERCENT_LEFT.search(text)
    if match is None and left is not None and int(left.group(1)) <= 20 and \
            re.search(r"\b(?:phone|mobile|battery|telephone)", text, re.IGNORECASE):
        return "my phone battery is low"  # "mobile's about to die, like 3% left"
    if match is None or int(match.group(4)) > 20:
        return None
    what = _battery(match.group(3))
    whose = match.group(1) or "my"  # "mobiles on 3%": one's own
    return f"{text[:match.start()]}{whose} {match.group(2) or ''}{what} is low" \
           f"{text[match.end():]}"


NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
           "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15,
           "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50}
PERCENT_WORDS = re.compile(rf"\b({'|'.join(NUMBERS)})(?=\s*(?:%|percent|per\s+cent))",
                           re.IGNORECASE)


def _percent_digits(match: re.Match[str]) -> str:
    return str(NUMBERS[match.group(1).lower()])


def _battery(device: str) -> str:
    """What runs low in a device: "phone battery" for a mobile, "battery" for a battery."""
    device = device.lower()
    return "battery" if device == "battery" else \
        f"{'phone' if device == 'mobile' else device} battery"


def missing_from(doc: Doc) -> str | None:
    """ "my purse isn't in my bag" said as "my purse is missing from my bag", or None: a thing
    of one's own, or one asked for ("the book I reserved"), not where it should be."""
    words = lexicon()
    for be in doc:
        if be.lemma_ != "be":
            continue
        subject = next((c for c in be.children if c.dep_ == "nsubj"), None)
        neg = next((c for c in be.children if c.dep_ == "neg"), None)
        where = next((c for c in be.children if c.dep_ == "prep" and c.lower_ in ("in", "on")
                      and any(o.dep_ == "pobj" for o in c.children)), None)
        if subject is None or neg is None or where is None or \
                subject.pos_ != "NOUN" or subject.lemma_.lower() in words.people | words.pets:
            continue
        mine = any(d.lower_ in ("my", "our") for d in subject.children) or any(
            c.dep_ == "relcl" and any(n.lower_ in ("i", "we") for n in c.children)
            for c in subject.children)
        if not mine:
            continue
        said = doc[:be.i].text_with_ws + ("are" if subject.tag_ == "NNS" else "is")
        return f"{said} missing from {doc[where.i + 1:].text}"
    return None


# Words that only say where one looked ("I can't find my son anywhere").
LOOKED = frozenset({"anywhere", "now", "again"})


def lost_someone(doc: Doc) -> str | None:
    """ "I've lost my son", "I can't find my little girl anywhere" said as "my son is lost",
    "my little girl is lost", or None: a lost child or companion is the one the trouble is
    about, as in "my son is missing"."""
    words = lexicon()
    known = words.young | words.female | words.male
    for verb in doc:
        subject = next((c for c in verb.children if c.dep_ == "nsubj"), None)
        person = next((c for c in verb.children if c.dep_ == "dobj"), None)
        if subject is None or person is None or subject.lower_ not in ("i", "we") or \
                person.lemma_.lower() not in known or not any(
                    d.lower_ in ("my", "our") for d in person.children if d.dep_ == "poss"):
            continue
        negated = any(c.dep_ == "neg" for c in verb.children)
        can = any(c.lower_ in ("ca", "can", "could") for c in verb.children if c.dep_ == "aux")
        if not (verb.lemma_ == "lose" and not negated or
                verb.lemma_ == "find" and negated and can):
            continue
        phrase = [t for t in person.subtree if not t.is_punct]
        rest = [t for t in doc[phrase[-1].i + 1:]]
        while rest and rest[0].lower_ in LOOKED:
            rest = rest[1:]
        after = doc[rest[0].i:].text if rest else ""
        said = " ".join(t.text for t in phrase)
        be = "are" if person.tag_ == "NNS" else "is"
        if verb.tag_ == "VBD":  # "I lost my son for a minute but ...": the past, kept
            be = "were" if person.tag_ == "NNS" else "was"
        return f"{doc[:verb.left_edge.i].text_with_ws}{said} {be} lost {after}".strip()
    return None


# Ways a thing goes from one without anyone taking it: "floated away", "blew off".
CARRIED_OFF = frozenset({"float", "blow", "fly", "drift", "roll", "wash", "sail"})


def carried_off(doc: Doc) -> str | None:
    """ "My son's balloon floated away", "my hat's blown off" said as "I've lost my son's
    balloon", "I've lost my hat", or None: one's own thing gone off on its own is lost."""
    for verb in doc:
        subject = next((c for c in verb.children if c.dep_ == "nsubj"), None)
        if verb.lemma_ not in CARRIED_OFF or subject is None or subject.pos_ != "NOUN" or \
                verb.tag_ not in ("VBD", "VBN") or any(c.dep_ == "neg" for c in verb.children):
            continue
        away = next((c for c in verb.children if c.lower_ in ("away", "off") and
                     c.dep_ in ("prt", "advmod")), None)
        owners = [t for t in subject.subtree if t.dep_ == "poss"]
        if away is None or not owners or owners[0].lower_ not in ("my", "our", "me"):
            continue
        if subject.lemma_.lower() in lexicon().young | lexicon().people:
            continue  # "my son ran off" is a lost child, read elsewhere
        owner = "I" if owners[0].lower_ in ("my", "me") else "we"
        said = " ".join("my" if t.lower_ == "me" else t.text for t in subject.subtree
                        if not t.is_punct and t.i < verb.i)
        after = doc[away.i + 1:].text
        return f"{doc[:subject.left_edge.i].text_with_ws}{owner}'ve lost {said} {after}".strip()
    return None


# What a part of one's body may be made to do, which the parser may take for a noun.
FELT = frozenset({"itch", "ache", "hurt", "sting", "burn", "throb", "sweat", "water", "tingle"})


def _made_state(make: Token) -> str | None:
    """ "The cats made my sister's eyes all itchy" said as "my sister's eyes are all itchy": a
    part of one's own, or of someone with one, made into a state; None otherwise."""
    state = next((c for c in make.children if c.dep_ in ("ccomp", "xcomp", "oprd")
                  and c.pos_ == "ADJ"), None)
    part = next((n for n in state.children if n.dep_ == "nsubj" and n.lemma_.lower() in
                 lexicon().body and any(d.dep_ == "poss" for d in n.children)),
                None) if state is not None else None
    if state is None or part is None:
        return None
    owner = make.doc[part.left_edge.i:part.i].text
    how = " ".join(t.text for t in state.subtree if t.i > part.i and not t.is_punct)
    after = make.doc[state.right_edge.i + 1:].text  # ", but she already went home" stays
    return f"{owner} {part.text} {'are' if part.tag_ == 'NNS' else 'is'} {how}{after}"


def made_me(doc: Doc) -> str | None:
    """ "the smell is making me want to throw up", "this queue is making me late" said as "I
    want to throw up", "I am late", or None: what something does to one is how one is."""
    for make in doc:
        if make.lemma_ != "make" or any(c.dep_ == "neg" for c in make.children):
            continue
        done = next((c for c in make.children if c.dep_ in ("ccomp", "xcomp") and any(
            n.dep_ == "nsubj" and n.lower_ in ("me", "us") for n in c.children)), None)
        part = next((n for c in make.children if c.dep_ in ("ccomp", "xcomp") and c.pos_ in (
                         "VERB", "NOUN")
                     for n in c.children if n.dep_ == "nsubj" and n.i > make.i and (
                         n.lower_ in lexicon().body or n.lemma_.lower() in lexicon().people)
                     and any(d.lower_ in ("my", "our") for d in n.children)), None)
        felt = next((c for c in make.children if c.dep_ == "dobj" and c.lower_ in FELT and any(
            n.dep_ == "compound" and n.lower_ in lexicon().body for n in c.children) and any(
            d.lower_ in ("my", "our") for d in c.children)), None)
        if done is None and part is None and felt is not None:
            # "This scarf makes my neck itch": the parser makes "neck itch" a noun
            owner = next(d.lower_ for d in felt.children if d.lower_ in ("my", "our"))
            body = " ".join(n.text for n in felt.children if n.dep_ == "compound")
            be = "are" if body.endswith("s") and body not in ("glasses",) else "is"
            return f"{owner} {body} {be} {inflect(felt.lemma_, 'VBG')}"
        if done is None and part is not None:  # "the tellies have made my head pound", "... my
            # baby cry"
            rest = " ".join(t.text for t in part.head.subtree if t.i > part.head.i
                            and not t.is_punct)
            owner = next(d.lower_ for d in part.children if d.lower_ in ("my", "our"))
            be = "are" if part.tag_ == "NNS" else "is"
            return f"{owner} {part.text} {be} {inflect(part.head.lemma_, 'VBG')} {rest}".strip()
        if done is None and (state := _made_state(make)) is not None:
            return state  # "The cats made my sister's eyes all itchy"
        if done is None:
            continue
        who = next(n for n in done.children if n.dep_ == "nsubj")
        rest = " ".join(t.text for t in done.subtree if t.i > who.i and not t.is_punct)
        subject = "I" if who.lower_ == "me" else "we"
        # "made me late", "made me lightheaded" (the tagger may read it as a participle)
        be = ("am " if subject == "I" else "are ") if done.pos_ == "ADJ" or done.tag_ in (
            "VBN", "VBD") else ""
        return f"{subject} {be}{rest}"
    return None


# Who gave an ailment to themselves.
SELVES = ("myself", "himself", "herself", "themselves", "ourselves")


def given_me(doc: Doc) -> str | None:
    """ "These new boots have given me a massive blister" said as "I've got a massive blister
    from these new boots", or None: an ailment given to one is an ailment one has."""
    words = lexicon()
    for give in doc:
        dative = next((c for c in give.children if c.dep_ in ("dative", "iobj")
                       and c.lower_ in ("me", "us", *SELVES)), None)
        ailment = next((c for c in give.children if c.dep_ == "dobj" and (
            _ailment(c, words) or c.lemma_.lower() in words.discomfort)), None)
        subject = next((c for c in give.children if c.dep_ in ("nsubj", "nsubjpass")), None)
        if give.lemma_ != "give" or dative is None or ailment is None or subject is None or \
                any(c.dep_ == "neg" for c in give.children):
            continue
        if dative.lower_ in SELVES:  # "My boy's given himself a carpet burn": he has one
            have = "have" if subject.lower_ in ("i", "we", "they") or subject.tag_ == "NNS" \
                else "has"
            return f"{doc[:subject.left_edge.i].text_with_ws}{_span_text(subject)} {have} got " \
                f"{_span_text(ailment)}."
        who = "I've" if dative.lower_ == "me" else "we've"
        return f"{who} got {_span_text(ailment)} from {_span_text(subject).lower()}."
    return None


def _span_text(head: Token) -> str:
    return " ".join(t.text for t in head.subtree if not t.is_punct)


def verb_clitic(doc: Doc) -> str | None:
    """The text with "'s" read as "is" or "has" where the parse took it for a possessive, or
    None when there is none: "My boy's starving" -> "My boy is starving"."""
    for token in doc:
        if token.lower_ not in ("'s", "s") or token.i + 1 >= len(doc) or not (
                token.tag_ == "POS" or token.tag_ == "VBZ" and token.dep_ in ("case", "poss")):
            continue
        after = doc[token.i + 1]
        if after.is_punct or after.lower_ in ("is", "are", "was", "has") or (
                _possessive(token) and not _verb_follows(token)):
            continue  # "my mobile's is dead", as an idiom said it plainly, keeps its verb
        verb = "has" if after.lower_ in ("got", "been") or _participle_form(after) or (
            after.pos_ == "VERB" and (after.tag_ in ("VBN", "VBD") or (
                after.tag_ == "VB" and not after.lower_.endswith("ing")))) else "is"
        start = token.idx
        return doc.text[:start].rstrip() + f" {verb}" + doc.text[start + len(token.text):]
    return None


def _possessive(token: Token) -> bool:
    """The parse reads the "'s" as a possessive, and not of a root state ("My boy's starving")."""
    owner = token.head
    root = owner.head
    if root.lower_ == "all" and root.dep_ in ("nsubj", "nsubjpass"):
        root = root.head  # "The fan's all clogged up": the parse took "all" for the subject
    after = token.i + 1  # the word after it, past adverbs ("My arm's really sore", "all")
    while after < root.i and (token.doc[after].pos_ == "ADV" or token.doc[after].lower_ == "all"):
        after += 1
    return owner.dep_ not in ("nsubj", "nsubjpass", "ROOT") and not (
        root.dep_ == "ROOT" and owner.dep_ == "poss" and root.i == after
        and (root.pos_ == "ADJ" or root.tag_ in ("VBN", "VBD")
             or root.lower_.endswith(("ing", "ed"))))  # "My wallet's gone."


def _participle_form(token: Token) -> bool:
    """A word the tagger took for a noun that is a verb's past participle ("split")."""
    lemma = verb_lemma(token.lower_)
    return token.pos_ == "NOUN" and lemma is not None and token.lower_ == inflect(lemma, "VBN")


def _verb_follows(token: Token) -> bool:
    """What follows the "'s" is a verb or a state, not a possessed noun phrase: "my wife's
    twisted her ankle", "wifi's down again", "My husband's feeling faint" (not "my son's dead
    phone", "my son's swimming lessons")."""
    doc = token.doc
    after = doc[token.i + 1]
    then = doc[token.i + 2] if token.i + 2 < len(doc) else None
    no_noun = then is None or then.pos_ not in ("NOUN", "PROPN")
    if (after.tag_ in ("VBD", "VBN") or _participle_form(after)) and then is not None and \
            then.tag_ in ("PRP$", "DT"):
        return True  # a past verb, then an object of its own ("our lad's split his trousers")
    if after.lower_ in lexicon().wrong_states and after.pos_ != "NOUN":
        return no_noun
    if (after.pos_ == "ADJ" or after.dep_ == "ROOT" and not any(
            t.pos_ in ("VERB", "AUX") for t in after.sent)) and (
            then is None or then.pos_ in ("ADP", "CCONJ") or then.lower_ in (".", "!", "?", ",")):
        return True  # "the dog's desperate for a wee", not "my son's new phone"
    if after.pos_ == "ADP" and after.lower_ in ("in", "on", "at", "out", "off", "under"):
        return True  # "My back's in bits", "My phone's on 2%"
    if after.tag_ in ("VBD", "VBN") and after.dep_ == "amod" and after.head.dep_ == "ROOT" and \
            not any(t.pos_ in ("VERB", "AUX") and t.i != after.i and (
                t.i < after.i or t.head == after.head and t.dep_ != "conj") for t in after.sent):
        return True  # "My husband's gone grey and sweaty": a sentence needs its verb
    return after.lower_.endswith("ing") and after.pos_ in ("VERB", "NOUN") and no_noun


def dropped_subject(doc: Doc, start: int) -> str | None:
    """The text with the "I" people drop before a past or "-ing" verb put back, or None:
    "Smashed my phone screen on the escalator" -> "I smashed ...", "Feeling a bit dizzy" ->
    "I'm feeling a bit dizzy". An imperative ("Put it on") and a bare "Got it." are left."""
    if start >= len(doc):
        return None
    if start + 2 < len(doc) and doc[start].lower_ in ("ca", "can", "could", "cannot") and \
            doc[start + 1].lower_ in ("n't", "not") or doc[start].lower_ == "cannot":
        # "cant find the car park ticket anywhere": what one cannot do
        return doc[:start].text_with_ws + "I " + doc[start:].text_with_ws
    if start + 2 < len(doc) and doc[start].lower_ == "need" and doc[start + 1].lower_ == "to" \
            and any(t.lower_ in ("and", "but") for t in doc[start:]):
        # "need to charge my phone and I forgot my cable": a need, and what is in its way
        return doc[:start].text_with_ws + "I " + doc[start:].text_with_ws
    # "Almost slipped on the wet floor": the "I" goes before the adverb.
    at = start + 1 if doc[start].lower_ in LEADING_ADVERBS and start + 1 < len(doc) else start
    verb = doc[at]
    word = verb.lower_
    lemma = verb_lemma(word)
    # "Got soaked on the way in": the verb the auxiliary belongs to heads the clause.
    clause = verb.head if verb.dep_ in ("aux", "auxpass") and verb.head.dep_ == "ROOT" else verb
    # "Lost my AirPods case somewhere, I had it at lunch": a clause of its own before a comma.
    spliced = clause.dep_ == "advcl" and clause.head.i > clause.i and not any(
        c.dep_ == "mark" for c in clause.children) and any(
            t.lower_ == "," for t in doc[clause.i:clause.head.i])
    # The tagger often takes a past form at the start for an imperative ("Smashed" as VB).
    # "Forgot to charge it": a capital past form the tagger took for a name, with a verb's
    # dependents
    named = verb.tag_ == "NNP" and verb.dep_ == "ROOT" and word.endswith(("ed", "got", "ot")) \
        and any(c.dep_ in ("xcomp", "dobj") for c in verb.children)
    if verb.pos_ not in ("VERB", "AUX") and not named or \
            (clause.dep_ != "ROOT" and not spliced) or \
            lemma is None or \
            lemma == word or verb.tag_ not in ("VB", "VBD", "VBN", "VBG", "NNP") or any(
                c.dep_ in ("nsubj", "nsubjpass", "expl") for c in clause.children):
        return None
    done = [c for c in clause.children if c.dep_ in ("dobj", "prep", "acomp", "prt", "xcomp")]
    if clause is not verb:
        done.append(clause)
    if not done or all(c.lower_ in ("it", "that", "this", "them") for c in done):
        return None  # "Got it.", "Sorted that."
    said = "I'm " if word.endswith("ing") else "I've " if word == "been" else "I "
    return doc[:start].text_with_ws + said + doc[start:at].text_with_ws + word + \
        verb.whitespace_ + doc[at + 1:].text_with_ws


# Adverbs said before a verb whose "I" was dropped ("Nearly missed my bus").
LEADING_ADVERBS = frozenset({"almost", "nearly", "just", "totally", "completely", "literally"})


def misread_imperative(doc: Doc, start: int) -> str | None:
    """The text with its first word in lower case when the tagger took an imperative for a noun
    ("Pop into the shoe shop and get some insoles": "Pop" as a noun heading the sentence), or
    None. Only where a conjoined verb shows it is a list of things to do, or "it" or "them"
    after it is its object ("Lace them tighter")."""
    if start >= len(doc):
        return None
    first = doc[start]
    if not first.is_title or verb_lemma(first.lower_) is None:
        return None
    listed = first.tag_ in ("NN", "NNP") and first.dep_ == "ROOT" and any(
        c.dep_ == "conj" and c.tag_ == "VB" for c in first.children)
    # "Lace them tighter at the top": a word with "them" for its object is a verb
    done_to = first.tag_ in ("NN", "NNP", "RB", "JJ") and any(
        c.dep_ == "dobj" and c.lower_ in ("it", "them") and c.i == first.i + 1
        for c in first.children)
    if not (listed or done_to):
        return None
    return doc[:start].text_with_ws + first.lower_ + first.whitespace_ + \
        doc[start + 1:].text_with_ws


def causative_have(doc: Doc, start: int) -> str | None:
    """ "Have them taken up at the tailor's", "Have the tailor take them up": an order to get
    something done, which the parser reads as the start of a question, said as "Get them taken
    up ...", "Get the tailor to take them up ...", or None. Not a question ("Have you tried
    ...?"), and not with the person spoken to or the speaker as its subject."""
    if start >= len(doc) or doc[start].lower_ != "have" or doc[start].dep_ != "aux" or \
            doc.text.rstrip().endswith("?"):
        return None
    head = doc[start].head
    subject = next((c for c in head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if subject is None or head.tag_ not in ("VBN", "VB") or subject.lower_ in (
            "you", "ya", "u", "we", "i", "they") or subject.i < start:
        return None
    before = doc[:start].text_with_ws
    if head.tag_ == "VBN":
        return before + "get " + doc[start + 1:].text
    return before + "get " + doc[subject.left_edge.i:subject.i + 1].text_with_ws + "to " + \
        doc[head.i:].text


def retag_imperative(doc: Doc, start: int) -> bool:
    """Tag a first word as the verb it is when the tagger took an order with no other verb for
    a noun ("Order from the tablet on the table", "Queue at the other till"); True if it did.
    Only a word whose base form is a verb, heading a sentence with no verb, with a place."""
    if start >= len(doc):
        return False
    first = doc[start]
    if first.tag_ == "JJ" and verb_lemma(first.lower_) == first.lower_ and any(
            c.dep_ == "dobj" for c in first.children):
        first.tag_, first.pos_ = "VB", "VERB"  # "Empty the dust box": no adjective has an object
        return True
    if first.dep_ != "ROOT" or first.tag_ not in ("NN", "NNP") or \
            verb_lemma(first.lower_) != first.lower_ or \
            any(t.pos_ in ("VERB", "AUX") for t in doc) or \
            any(c.dep_ in ("det", "poss", "amod", "compound", "nummod") for c in first.children) \
            or not any(c.dep_ == "prep" and any(o.dep_ == "pobj" for o in c.children)
                       for c in first.children):
        return False
    first.tag_, first.pos_ = "VB", "VERB"
    return True


def offered(doc: Doc, start: int) -> str | None:
    """ "The first aid point by security has got tweezers": a place that has what helps, said
    as what to do ("use the tweezers at the first aid point by security"), or None. Only a
    thing's or a place's having; not a person's, a pet's, an ailment or a damage."""
    span = doc[start:]
    root = span.root
    if root.lemma_ == "be" and any(c.dep_ == "expl" for c in root.children):
        return _there_is(root)
    if root.lemma_ in lexicon().services or root.lemma_ == "take" and any(
            c.dep_ == "prt" and c.lower_ in ("up", "in") for c in root.children):
        return _will_do(root)  # "... can take the hem up", "... take it in"
    if root.lemma_ in lexicon().selling and root.tag_ in ("VBZ", "VBP"):
        return _sold_at(root)  # "The chemist on the ground floor sells those little batteries"
    if root.lemma_ not in ("have", "get") or any(
            c.dep_ == "neg" or c.lower_ == "only" for c in root.children) or root.tag_ == "VBD":
        return None  # "The shop only had long leg in my size": what was there, no offer
    if root.lemma_ == "get" and not any(c.dep_ == "aux" and c.lemma_ == "have"
                                        for c in root.children):
        return None  # "the cafe got busy": no having
    subject = next((c for c in root.children if c.dep_ == "nsubj"), None)
    thing = next((c for c in root.children if c.dep_ == "dobj"), None)
    words = lexicon()
    if subject is None or thing is None or subject.pos_ != "NOUN" or thing.pos_ != "NOUN" or \
            subject.lemma_.lower() in words.people | words.pets | words.body or \
            any(t.tag_ == "PRP$" for t in subject.subtree) or \
            _ailment(thing, words) or _damaged(thing, words) or \
            any(d.lower_ in ("no", "any") for d in thing.children):
        return None
    if any(c.dep_ not in ("det", "amod", "compound", "nummod") for c in thing.children):
        return None  # "the lift has a sign on it" says where the thing is, not what helps
    return f"Use the {_without_article(thing)} at the {_without_article(subject)}."


def _sold_at(verb: Token) -> str | None:
    """ "The chemist on the ground floor sells those little batteries": where one can buy what
    helps, said as "Buy the little batteries at the chemist on the ground floor", or None. Only
    a place's selling, in the present, with what it sells named."""
    words = lexicon()
    subject = next((c for c in verb.children if c.dep_ == "nsubj"), None)
    thing = next((c for c in verb.children if c.dep_ == "dobj"), None)
    if subject is None or thing is None or subject.pos_ not in ("NOUN", "PROPN") or \
            thing.pos_ != "NOUN" or any(c.dep_ in ("neg", "aux") for c in verb.children) or \
            subject.lemma_.lower() in words.people | words.pets | words.body or \
            any(t.tag_ == "PRP$" for t in subject.subtree) or \
            any(d.lower_ in ("no", "any") for d in thing.children):
        return None
    sold = [t for t in thing.subtree if not t.is_punct and not (
        t.dep_ == "det" and t.head == thing)]
    return f"Buy the {' '.join(t.lower_ for t in sold)} at the {_without_article(subject)}."


def _will_do(verb: Token) -> str | None:
    """ "the optician will tighten the screws for free", "the key cutter can sort it": a shop
    or its staff that will do a service for one, said as "Ask the optician to tighten the
    screws for free", or None. Not someone close, a child or a pet, and not without an object
    ("the shop will close")."""
    words = lexicon()
    subject = next((c for c in verb.children if c.dep_ == "nsubj"), None)
    modal = any(c.dep_ == "aux" and c.lower_ in ("will", "'ll", "can", "could", "would")
                for c in verb.children)
    done = any(c.dep_ == "dobj" and (c.pos_ in ("NOUN", "PROPN") or c.lower_ in ("it", "them"))
               for c in verb.children) and not any(  # "will charge me a fortune"
        c.dep_ in ("dobj", "dative") and c.lower_ in ("me", "us", "you") for c in verb.children)
    if subject is None or not modal or not done or subject.pos_ not in ("NOUN", "PROPN") and \
            not any(c.dep_ == "compound" for c in subject.children) or \
            any(c.dep_ == "neg" for c in verb.children) or \
            subject.lemma_.lower() in words.female | words.male | words.young | words.pets or \
            any(t.tag_ == "PRP$" or t.lower_ in ("me", "my") for t in subject.subtree):
        return None
    done_words = [t for t in verb.subtree if t.i > verb.i and not t.is_punct]
    who = " ".join(t.lower_ for t in subject.subtree if not t.is_punct)
    return f"Ask {who} to {verb.lemma_} {' '.join(t.lower_ for t in done_words)}."


def _there_is(be: Token) -> str | None:
    """ "there's a baby change room by the toilets" said as "Use the baby change room by the
    toilets", or None for a trouble that is there, or nothing."""
    words = lexicon()
    thing = next((c for c in be.children if c.dep_ == "attr" and c.pos_ == "NOUN"), None)
    if thing is None or any(c.dep_ == "neg" for c in be.children) or \
            thing.lemma_.lower() in words.ailments | words.pests | words.hassles | words.burdens \
            or _damaged(thing, words) or any(d.lower_ in ("no", "any") for d in thing.children):
        return None
    if any(c.tag_ == "VBG" and c.lemma_ in ("go", "happen", "run", "take") for c in
           thing.children):
        return None  # "There's a wedding party going on next door": what is happening, no help
    return f"Use the {_without_article(thing)}."


def _without_article(head: Token) -> str:
    words = [t for t in head.subtree if not t.is_punct]
    if words and words[0].dep_ == "det" and words[0].head == head:
        words = words[1:]
    return " ".join(t.lower_ for t in words)


def visit(head: Token) -> bool:
    """ "I dropped by", "popped in": a visit, no mishap."""
    return _phrasal(head) in lexicon().visits


def _states(head: Token) -> set[str]:
    """The words of the state a clause says: the head adjective, its conjoined adjectives and,
    after a linking verb, its adverb ("feel poorly")."""
    found = {head.lower_} if head.pos_ == "ADJ" and head.dep_ in STATE_DEPS else set()
    for child in head.children:
        # A bare "attr" noun is an adjective the tagger missed ("my glasses are smudgy").
        bare = child.dep_ == "attr" and (child.pos_ == "ADJ" or not any(child.children))
        if child.dep_ in ("acomp", "oprd") or bare or (
                child.dep_ == "advmod" and head.lemma_ in LINKING and child.pos_ == "ADV") or (
                child.dep_ == "advmod" and child.lower_ in ("long", "late")  # "an hour long"
                and any(c.dep_ == "npadvmod" for c in child.children)):
            found.add(child.lower_)
            found.update(c.lower_ for c in child.children
                         if c.dep_ == "conj" and c.pos_ == "ADJ")
        elif child.dep_ == "conj" and child.pos_ == "ADJ" and head.pos_ == "ADJ":
            found.add(child.lower_)
    return found


def _over(word: str, words: Lexicon) -> bool:
    """ "overcrowded", "overpriced", "overcooked": too much of a state."""
    rest = word[4:] if word.startswith("over") else ""
    return len(rest) > 3 and (is_known_word(rest) or rest in words.wrong_states)


def _ailment(token: Token, words: Lexicon) -> bool:
    if token.lemma_.lower() in words.ailments or token.lower_ in words.ailments:
        return True
    return any(c.dep_ == "compound" and c.lemma_.lower() in words.ailments
               for c in token.children)


# Wrong states of a place, not of a thing one has ("a full breakfast", "a packed lunch").
PLACE_STATES = frozenset({"full", "packed", "crowded", "busy", "overbooked", "closed"})


def _damaged(token: Token, words: Lexicon) -> bool:
    """A thing one has is damaged ("a broken wheel", "a flat tyre")."""
    return any(c.dep_ == "amod" and c.lower_ not in PLACE_STATES and (
        c.lower_ in words.wrong_states | words.bad_states
                                     or c.lower_ in words.negative or (
        c.tag_ == "VBN" and verb_lemma(c.lower_) in words.mishaps)) for c in token.children)


def _passive(head: Token) -> bool:
    return head.tag_ == "VBN" and any(c.dep_ in ("auxpass", "nsubjpass") for c in head.children)


def _phrasal(head: Token) -> str:
    particle = next((c.lower_ for c in head.children if c.dep_ == "prt" or (
        c.dep_ in ("advmod", "prep") and c.lower_ in ("by", "in", "off", "away")
        and not list(c.children))), None)
    return f"{head.lemma_.lower()}_{particle}" if particle else head.lemma_.lower()


def _astray(head: Token, words: Lexicon) -> bool:
    """Gone astray: "escaped", "run off", "wandered off"."""
    if head.pos_ != "VERB" or any(c.dep_ in ("xcomp", "advcl") or (
            c.dep_ == "prep" and c.lower_ in ("to", "for")) for c in head.children):
        return False  # "The kids ran off to play", "went off to the shops": gone on purpose
    phrasal = _phrasal(head)
    if phrasal in words.strays or (phrasal == head.lemma_ and head.lemma_ in words.strays):
        return True
    return head.lemma_ in words.stray_off and any(c.dep_ in ("prt", "advmod") and
                                                  c.lower_ in AWAY for c in head.children)
