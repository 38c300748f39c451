"""Canonical concepts: from spaCy tokens to a `Concept`, and from a `Concept` back to words.

The key is what matching compares: the sorted lemmas of the content words, so "It is freezing"
and "I am freezing", or "wearing a coat", "wear a coat" and "a coat wearing", are one concept.
The phrase keeps how a person said it (verb first, in base form), so the robot can say it back
in the form a sentence needs ("getting cold", "wear a coat"). Every word form comes from
`nlp.inflection` (lemminflect), and every concept is made there, with its label.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from spacy.tokens import Token

from apprentice.knowledge.records import Concept
from apprentice.nlp.inflection import concept as make_concept
from apprentice.nlp.inflection import inflect_first, is_known_word, verb_lemma
from apprentice.nlp.lexicon import lexicon

__all__ = ["about_person", "addressed", "base", "concept_from", "effect", "general", "gerund",
           "is_content", "is_known_word", "is_person", "key_lemma", "make_key", "negate", "owner",
           "participle_state",
           "warm_up_generation"]

# Word classes that never carry the content of a concept.
FUNCTION_POS = frozenset({"DET", "PRON", "AUX", "PART", "PUNCT", "SPACE", "CCONJ", "SCONJ",
                          "INTJ", "SYM", "X"})
# Adverbs that change what a verb means ("go out", "walk home") stay in a concept.
PARTICLES = frozenset({"out", "up", "down", "away", "home", "off", "in", "on", "back", "over",
                       "around", "round", "outside", "inside", "together", "ahead", "forward",
                       "upstairs", "downstairs", "indoors", "outdoors"})
COPULA = "be"
# Verbs that link a subject to a state as "be" does: "I feel cold" is "I am cold".
LINKING = frozenset({"feel", "seem", "look", "appear", "sound"})
# Nouns that only say how much of a state ("stone cold", "bone dry", "piping hot").
STRONG_AS = frozenset({"stone", "bone", "ice", "piping", "dirt", "brand", "rock"})
# Verbs of becoming, keyed as "get": "I'm becoming cold" is "I'm getting cold".
BECOME = frozenset({"become", "grow", "turn"})


def participle_state(token: Token) -> bool:
    """ "I'm bored", "I'm parched", "being bored": a past participle that names a state."""
    if token.tag_ != "VBN" or any(c.dep_ == "agent" for c in token.children):
        return False
    if token.dep_ == "ROOT" and not any(c.dep_ in ("nsubj", "nsubjpass", "dobj", "aux")
                                        for c in token.children):
        return True  # a participle alone: "bored", "exhausted"
    return token.dep_ == "acomp" or any(c.dep_ == "auxpass" and c.lemma_ == "be"
                                        for c in token.children)


def key_lemma(token: Token) -> str:
    """The lemma a token contributes to a concept key (a synonym's canonical word)."""
    text = token.lower_
    if token.dep_ == "neg":
        return "not"
    if (token.lemma_ in BECOME or token.lemma_ == "go" and token.tag_ == "VBG") and \
            _links_state(token):
        return "get"  # "My tea is going cold" is "getting cold"
    if token.lemma_ == "get" and any(c.dep_ == "aux" and c.lemma_ == "have"
                                     for c in token.children) and \
            any(c.dep_ == "dobj" for c in token.children):
        return "have"  # "I've got a cough" is "I have a cough"
    synonyms = lexicon().synonyms
    if text in synonyms:
        return _synonym(text, token)
    if token.pos_ == "VERB" and token.tag_ in ("VBD", "VBN") and not any(
            c.dep_ in ("dobj", "agent", "acomp", "oprd") or c.dep_ == "prt" and not _swells(c)
            for c in token.children) and (
            state := lexicon().results.get(verb_lemma(text) or token.lemma_)) is not None:
        return state  # "My phone died", "my feet have swollen up": the state it left
    if token.lemma_ == "die" and token.tag_ in ("VBZ", "VBP", "VBG") and not any(
            c.dep_ == "dobj" for c in token.children):
        return "dead"  # "My phone dies", "it keeps dying": dead, as it will be
    if token.lemma_ == "swell" and token.tag_ in ("VB", "VBZ", "VBP", "VBG") and not any(
            c.dep_ == "dobj" for c in token.children):
        return "swollen"  # "my ankle is swelling", "if your feet swell up": swollen
    if token.lemma_ == "drop" and any(c.lower_ == "somewhere" for c in token.children):
        return "lose"  # "I've dropped my bank card somewhere" is "I've lost my bank card"
    # A gerund alone ("freezing") is sometimes tagged as a noun; key it by its verb.
    if text.endswith("ing") and token.pos_ == "NOUN":
        verb = verb_lemma(text)
        if verb and verb != text:
            return synonyms.get(verb, verb)
    # spaCy lemmatises "bored" as "bore" in some parses and keeps "bored" in others: a
    # participle without an object is keyed as it is written ("get dehydrated", "bored").
    intransitive = token.tag_ == "VBN" and not any(c.dep_ == "dobj" for c in token.children)
    lemma = text if intransitive or participle_state(token) else token.lemma_.lower()
    guessed = lemma != text and not is_known_word(lemma)  # "dinged": spaCy guessed "dinge"
    if token.pos_ == "VERB" and (lemma == text and token.tag_ in ("VBP", "VBD") or guessed):
        lemma = verb_lemma(text) or lemma  # a past form the lemmatiser kept: "trod" is "tread"
    return _synonym(lemma, token)


def _swells(particle: Token) -> bool:
    """The "up" of "swollen up", "puffed up": it adds nothing to the state."""
    return particle.dep_ == "prt" and particle.lower_ == "up" and (
        particle.head.lemma_ in ("swell", "puff") or particle.head.lower_ in ("swelled", "swollen"))


def _synonym(word: str, token: Token) -> str:
    """The canonical word of `word`; the weather's only without an object ("pour some
    vinegar" is no rain)."""
    canonical = lexicon().synonyms.get(word, word)
    if canonical == "rain" and any(c.dep_ == "dobj" for c in token.children):
        return word
    if canonical == "stolen" and any(c.dep_ == "dobj" and c.lemma_.lower() in lexicon().body
                                     for c in token.children):
        return "pinch"  # "I pinched my finger in the door": hurt, not stolen
    return canonical


def _causative(token: Token) -> bool:
    """ "made" in "it's made my fingers sore": a verb of causing, with what it caused."""
    return token.lemma_ == "make" and any(c.dep_ in ("ccomp", "xcomp", "oprd")
                                          for c in token.children)


def _causer(token: Token) -> bool:
    """A word of what caused it ("this shopping" in "this shopping has made my arms sore")."""
    while token.head.i != token.i:
        if token.dep_ in ("nsubj", "csubj") and _causative(token.head):
            return True
        token = token.head
    return False


def is_content(token: Token) -> bool:
    """True for tokens that belong in a concept key."""
    if (token.dep_ == "auxpass" and token.lemma_ == "get") or token.dep_ == "neg":
        return True  # "get dehydrated" is not "be dehydrated"; "not find" is not "find"
    if token.pos_ in FUNCTION_POS or token.is_punct or token.is_space:
        return token.pos_ == "PART" and token.dep_ == "prt"
    if token.pos_ in ("ADV", "ADP"):
        if token.pos_ == "ADV" and token.dep_ == "ROOT" and not token.is_stop:
            return True  # a lone word the tagger guessed as an adverb ("chilly")
        if token.lower_ in ("long", "late") and any(c.dep_ == "npadvmod"
                                                    for c in token.children):
            return True  # "twenty minutes long": a measure the tagger took for an adverb
        if _swells(token):
            return False  # "swollen up" is "swollen"
        if token.pos_ == "ADV" and any(c.lower_ == "too" for c in token.children):
            return True  # "the plates go too fast": fast is the trouble
        if state_as_adverb(token):
            return True  # "gone streaky"
        return token.lower_ in PARTICLES and token.dep_ != "prep"  # "sit down", not "on"
    if token.lemma_.lower() == COPULA or (token.lemma_ in LINKING and _links_state(token)):
        return False
    if token.lemma_ == "go" and token.tag_ in ("VBN", "VBD") and _links_state(token) and not any(
            c.dep_ in ("acomp", "oprd") and c.lower_ in lexicon().intensifiers
            for c in token.children):
        return False  # "My coffee's gone cold" is "my coffee is cold" ("gone dead" stays)
    if token.lower_ in STRONG_AS and token.i + 1 < len(token.doc) and \
            token.doc[token.i + 1].pos_ == "ADJ":
        return False  # "stone cold" is "cold", "bone dry" is "dry"
    if _causative(token) or _causer(token):
        return False  # "the shopping has made my fingers sore" is "my fingers are sore"
    if token.dep_ == "amod" and token.lower_ in lexicon().degree and \
            token.head.pos_ in ("NOUN", "PROPN"):
        return False  # "a nasty cough" is "a cough"
    if token.dep_ in ("amod", "compound") and _rates_ailment(token):
        return False  # "a rotten cold", "a horrid rash" are "a cold", "a rash"
    if token.lower_ in lexicon().intensifiers and token.dep_ in ("advmod", "amod", "npadvmod"):
        return False  # "dead tired" drops "dead"; "my phone is dead" keeps it
    return any(ch.isalnum() for ch in token.text)


def _rates_ailment(token: Token) -> bool:
    """An evaluative word before an ailment ("rotten" in "a rotten cold"), or an -ing word
    that says how it feels ("a splitting headache", "a hacking cough")."""
    words = lexicon()
    head = token.head.lemma_.lower()
    if head not in words.ailments and not head.endswith("ache"):
        return False
    return token.tag_ == "VBG" or token.lower_ in words.negative or \
        token.lower_ in words.bad_states or token.lower_ in words.degree


def state_as_adverb(token: Token) -> bool:
    """A state the tagger took for an adverb after "go" ("My spray tan has gone streaky")."""
    words = lexicon()
    return token.dep_ == "advmod" and token.head.lemma_ == "go" and \
        token.lower_ in words.wrong_states | words.bad_states | words.discomfort


def _links_state(token: Token) -> bool:
    """A verb with a state as its complement ("feel cold", "become tired")."""
    return any(c.dep_ in ("acomp", "oprd") or state_as_adverb(c) or (c.dep_ == "attr" and (
        c.pos_ == "ADJ" or c.lower_ in lexicon().discomfort or c.lower_ in lexicon().synonyms
        and c.tag_ == "NN" and token.lemma_ == "feel")) for c in token.children)  # "all woozy"


def _companions() -> frozenset[str]:
    """The people and pets one is with, whom a problem can be about."""
    return lexicon().people | lexicon().pets


def is_person(tokens: Sequence[Token]) -> bool:
    """The noun phrase names a person or a pet ("my wife", "our kids", "Tom", "our puppy"):
    not part of a key."""
    heads = [t for t in tokens if t.head not in tokens or t.head == t]
    if _little_one([t.lower_ for t in tokens]):
        return True
    companions = _companions()
    return any(t.lemma_.lower() in companions or t.lower_ in companions
               or (t.pos_ == "PROPN" and t.ent_type_ in ("", "PERSON") and t.is_title)
               or (t.lower_ == "half" and any(c.lower_ == "other" for c in t.children))
               for t in heads)  # "my other half": one's partner


def _owner(subject: Sequence[Token]) -> list[Token]:
    """The person or pet whose thing the subject is ("my girlfriend's" in "my girlfriend's
    phone"), or nothing."""
    heads = [t for t in subject if t.head not in subject or t.head == t]
    for possessor in (c for h in heads for c in h.children if c.dep_ == "poss"):
        owner = [t for t in possessor.subtree if t.dep_ != "case"]
        if possessor.pos_ in ("NOUN", "PROPN") and is_person(owner):
            return [t for t in possessor.subtree]
    return []


def make_key(tokens: Iterable[Token]) -> str:
    """The canonical key of some tokens: their content lemmas, sorted, without duplicates.

    A canonical word goes when a stronger word close to it is there: "freezing cold" is
    "freezing" (WordNet's `close:` words, data/wordnet.yaml), as "boiling hot" would be.
    """
    tokens = list(tokens)
    joined = _hyphened(tokens)
    # A canonical phrase counts word by word ("hayfever" is "hay fever").
    lemmas = {word for t in tokens if is_content(t)
              for word in (joined.get(t.i) or key_lemma(t)).split()}
    close = lexicon().close
    return " ".join(sorted(lemmas - {close[w] for w in lemmas if w in close}))


def _hyphened(tokens: Sequence[Token]) -> dict[int, str]:
    """Words written with a hyphen that are one word ("wi-fi" is "wifi", "e-mail" is "email"):
    when the joined word is known, or a part is no word of its own. "self-checkout" stays two
    words, as "self checkout" is said."""
    joined: dict[int, str] = {}
    for left in tokens:
        doc = left.doc
        if left.i + 2 >= len(doc) or left.whitespace_ or not left.is_alpha:
            continue
        dash, right = doc[left.i + 1], doc[left.i + 2]
        if dash.text != "-" or dash.whitespace_ or not right.is_alpha:
            continue
        word = f"{left.lower_}{right.lower_}"
        if is_known_word(word) or not (is_known_word(left.lower_) and
                                       is_known_word(right.lower_)):
            joined[left.i] = joined[right.i] = word
    return joined


def concept_from(head: Token, tokens: Sequence[Token],
                 subject: Sequence[Token] = ()) -> Concept | None:
    """Build the concept whose head is `head` from the tokens of its phrase (in text order).

    `subject` is the noun phrase the content is about when it is not the person ("my feet"
    in "my feet will hurt"); it joins the key and is said back with the phrase.
    """
    concept = _concept_from(head, tokens)
    if concept is not None and (not subject or subject[0].pos_ == "PRON") and \
            _said_of_an_animal(head):
        # "The pup's tongue is hanging out, he needs a drink": "he" is the pup
        concept = make_concept(" ".join(sorted({*concept.key.split(), "pet"})), concept.phrase,
                               concept.kind, concept.subject)
    if concept is None or not subject:
        return concept
    words = _join([t.text if t.pos_ == "PROPN" else t.lower_ for t in subject])
    if is_person(subject):
        # Whom it is about stays beside the key: "My wife is freezing" meets "I am freezing".
        # An animal's trouble is an animal's: "my dog is thirsty" meets "the cat's parched",
        # never "I'm thirsty" (a water bowl is no answer for a person).
        key = concept.key
        if _an_animal(subject) or "pet" in key.split():
            key = " ".join(sorted({*key.split(), "pet"}))
        return make_concept(key, concept.phrase, concept.kind, words)
    # So does whose thing it is: "My girlfriend's phone has died" meets "My phone has died".
    owner = _owner(subject)
    key = " ".join(sorted({*concept.key.split(),
                           *make_key([t for t in subject if t not in owner]).split()}))
    return make_concept(key, concept.phrase, concept.kind, words)


def _said_of_an_animal(head: Token) -> bool:
    """The clause's subject is "he", "she" or "it" after an animal was named as a subject or
    an owner earlier in the sentence ("the dog's hobbling, I think he's hurt his paw")."""
    pronoun = next((c for c in head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if pronoun is None and head.head.i != head.i:
        pronoun = next((c for c in head.head.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    if pronoun is None or pronoun.lower_ not in ("he", "she", "it"):
        return False
    pets, companions = lexicon().pets, _companions()
    named = [t for t in head.doc[head.sent.start:pronoun.i] if t.pos_ in ("NOUN", "PROPN") and
             t.dep_ in ("nsubj", "nsubjpass", "poss") and
             (t.lemma_.lower() in companions or t.lower_ in companions)]
    return bool(named) and (named[-1].lemma_.lower() in pets or named[-1].lower_ in pets)


def _an_animal(subject: Sequence[Token]) -> bool:
    """The noun phrase names a pet or another animal one is with ("my dog", "our guide dog")."""
    heads = [t for t in subject if t.head not in subject or t.head == t]
    return any(t.lemma_.lower() in lexicon().pets or t.lower_ in lexicon().pets for t in heads)


def about_person(concept: Concept) -> bool:
    """The concept's subject is a person or a pet, kept beside its key rather than in it."""
    words = concept.subject.split()
    if not words or any(w.lower() in concept.key.split() for w in words) or any(
            w.endswith("'s") for w in words[:-1]):  # "my son's shoes" are a thing
        return False
    return _names_companion(words)


def _names_companion(words: Sequence[str]) -> bool:
    companions = _companions()
    said = [w.lower().removesuffix("'s") for w in words]
    return any(w in companions or w.removesuffix("s") in companions for w in said) or (
        len(words) == 1 and words[0][:1].isupper()) or (  # "Tom", "our Kayla"
        len(words) == 2 and said[0] in ("my", "our") and words[1][:1].isupper()) or \
        said[-2:] == ["other", "half"] or \
        _little_one([w.lower() for w in words]) or [w.lower() for w in words] in (
            ["he"], ["she"], ["they"])  # "she won't sleep": someone with the speaker


def owner(concept: Concept) -> str | None:
    """Whose thing the concept's subject is, when a person's or a pet's: "my girlfriend" for
    "my girlfriend's phone"."""
    words = concept.subject.split()
    mark = next((i for i, w in enumerate(words) if w.endswith("'s") or w == "'s"), None)
    if mark is None or about_person(concept):
        return None
    named = [*words[:mark], words[mark].removesuffix("'s")] if words[mark] != "'s" \
        else words[:mark]
    if not named or any(w.lower() in concept.key.split() for w in named) or \
            not _names_companion(named):
        return None
    return " ".join(w for w in named if w)


# "Our little one", "my youngest one": a child, said the way parents say it.
CHILD_WORDS = frozenset({"little", "young", "youngest", "eldest", "oldest"})


def _little_one(words: Sequence[str]) -> bool:
    return bool(words) and words[-1] in ("one", "ones") and bool(CHILD_WORDS & set(words[:-1]))


def general(concept: Concept) -> Concept:
    """The concept as knowledge keeps it: without the person it was about ("my wife"), and
    with "my" for another's thing ("my girlfriend's phone" is "my phone")."""
    if about_person(concept):
        return _bare(concept)
    whose = owner(concept)
    if whose is None:
        return concept
    thing = concept.subject.split()[len(whose.split()):]
    thing = thing[1:] if thing and thing[0] == "'s" else thing
    return make_concept(concept.key, concept.phrase, concept.kind, " ".join(["my", *thing]))


def _concept_from(head: Token, tokens: Sequence[Token]) -> Concept | None:
    key = make_key(tokens)
    if not key:
        return None
    words = []
    passive = any(t.dep_ == "auxpass" and t.head == head for t in tokens)
    # "be late picking my daughter up": the -ing verb stays as said, after "be late".
    timed = head.tag_ == "VBG" and any(t.dep_ == "advmod" and t.head == head and
                                       t.lower_ in ("late", "early") for t in tokens)
    for token in tokens:
        if token.is_punct:
            continue
        if timed and token.head == head and token.lower_ in ("late", "early"):
            words += ["be", token.lower_]
        elif timed and token.i == head.i:
            words.append(token.lower_)
        elif token.dep_ == "auxpass" and token.head == head:
            words.append(token.lemma_.lower())  # "get dehydrated": "get" leads, in base form
        elif token.i == head.i and head.pos_ in ("VERB", "AUX") and not passive:
            # "I've got a headache" is said back as having one, as it is keyed.
            words.append("have" if key_lemma(head) == "have" else head.lemma_.lower())
        elif token.pos_ == "PROPN":
            words.append(token.text)
        else:
            words.append(token.lower_)
    kind = "verb" if head.pos_ in ("VERB", "AUX") else (
        "state" if head.pos_ == "ADJ" else "thing")
    first = next((t for t in tokens if not t.is_punct), head)
    if kind == "thing" and first.tag_ == "VB" and first.dep_ == "compound" and first.i < head.i:
        kind = "verb"  # "Wear wellies.", parsed as a noun compound, says what to do
    if participle_state(head) and len(tokens) == 1:
        # "I'm exhausted": a participle after "be" is a state, said as it was.
        kind, words = "state", [head.lower_]
    elif participle_state(head) and all(t.head != head or t.dep_ == "prep" for t in tokens
                                        if t.i != head.i):
        # "covered in sap", "locked out of the car": so is one with where or in what it is
        kind = "state"
        words = [head.lower_ if t.i == head.i else w
                 for t, w in zip((t for t in tokens if not t.is_punct), words, strict=True)]
    return make_concept(key, _join(words), kind)


def _join(words: Sequence[str]) -> str:
    """Words as a phrase; clitics stay on their word ("your dad's coat")."""
    text = ""
    for word in words:
        text += word if text and (word.startswith("'") or word == "n't") else f" {word}"
    return text.strip()


# -- generation ---------------------------------------------------------------------------------


def addressed(phrase: str) -> str:
    """The phrase said back to the person: "my keys" becomes "your keys"."""
    swaps = lexicon().addressee_swaps
    return " ".join(swaps.get(word.lower(), word) for word in phrase.split())


# A pronoun before a gerund or after "make" is in its object form ("her not knowing").
OBJECT_FORMS = {"he": "him", "she": "her", "they": "them"}


def _about(concept: Concept, text: str) -> str:
    """Put the concept's subject, if any, before a form of its phrase."""
    subject = OBJECT_FORMS.get(concept.subject, concept.subject)
    return addressed(f"{subject} {text}" if subject else text)


def _bare(concept: Concept) -> Concept:
    return make_concept(concept.key, concept.phrase, concept.kind)


def gerund(concept: Concept) -> str:
    """The -ing form: "get cold" -> "getting cold", a state "hungry" -> "being hungry",
    with a subject "your feet hurting"."""
    if concept.subject:
        return _about(concept, gerund(_bare(concept)))
    if concept.phrase.startswith("not "):
        return "not " + gerund(make_concept(concept.key, concept.phrase[4:], concept.kind))
    if concept.kind == "verb":
        return addressed(inflect_first(concept.phrase, "VBG"))
    if concept.kind == "state":
        if " " not in concept.phrase and concept.phrase.endswith("ing"):
            return addressed(concept.phrase)  # "freezing", not "being freezing"
        return addressed(f"being {concept.phrase}")
    return addressed(concept.phrase)


def base(concept: Concept) -> str:
    """The base form after "should": "wear a coat", "be careful", "get an umbrella"."""
    if concept.subject:
        return _about(concept, base(_bare(concept)))
    if concept.kind == "verb":
        return addressed(concept.phrase)
    if concept.kind == "state":
        return addressed(f"be {concept.phrase}")
    first, _, rest = concept.phrase.partition(" ")
    if first.endswith("ing") and (lemma := verb_lemma(first)) and lemma != first:
        return addressed(f"{lemma} {rest}".strip())  # "taking the stairs" -> "take the stairs"
    return addressed(f"get {concept.phrase}")


# Pronouns of someone a way to solve it is done to ("give him a banana", "change her nappy").
DONE_TO = {"him": "object", "them": "object", "his": "owner", "their": "owner", "her": None}
PRONOUNS = {"female": {"object": "her", "owner": "her"}, "male": {"object": "him", "owner": "his"},
            "self": {"object": "yourself", "owner": "your"},
            "someone": {"object": "them", "owner": "their"}}
DETERMINERS = frozenset({"a", "an", "the", "some", "any", "this", "that", "something"})


def done_for(solution: str, person: str | None) -> tuple[str, str]:
    """Who should do it, and the way said for the one the problem is about now.

    A way done to someone ("give him a banana") is done by the one spoken to: for their own
    problem to themselves ("give yourself a banana"), for a daughter to her ("give her a
    banana"). Any other way is done by the one the problem is about ("your husband should
    eat something"), unless that is a child ("you should ask at the desk" for a son)."""
    words = solution.split()
    if not any(w.lower() in DONE_TO for w in words):
        young = person is not None and _last_word(person) in lexicon().young
        return (addressed(person) if person and not young else "you"), solution
    gender = "self" if person is None else _gender(person)
    said = []
    for i, word in enumerate(words):
        role = DONE_TO.get(word.lower(), "")
        if role is None:  # "give her a bottle" (object), "change her nappy" (owner)
            after = words[i + 1].lower() if i + 1 < len(words) else ""
            role = "object" if not after or after in DETERMINERS else "owner"
        said.append(PRONOUNS[gender][role] if role else word)
    return "you", " ".join(said)


def said_of(text: str, person: str | None) -> str:
    """A phrase that opens with someone else ("her not sleeping") said of the one the problem
    is about now: of a son "him not sleeping", of oneself "not sleeping"."""
    first, _, rest = text.partition(" ")
    if first == "your" and rest:  # "your son getting overwhelmed": the teacher's son, said
        kin, _, after = rest.partition(" ")  # of the one it is about now
        first, rest = ("them", after) if kin.lower() in lexicon().people and after else (
            first, rest)
    if first not in ("him", "her", "them") or not rest:
        return text
    return rest if person is None else f"{PRONOUNS[_gender(person)]['object']} {rest}"


def _last_word(person: str) -> str:
    """The word that names the person ("daughter" in "my little daughter")."""
    return person.split()[-1].lower() if person.split() else ""


def _gender(person: str) -> str:
    """ "female" or "male" for "my daughter" or "he"; "someone" when the words do not say."""
    last, words = _last_word(person), lexicon()
    return "female" if last in words.female else "male" if last in words.male else "someone"


def effect(concept: Concept) -> str:
    """What a problem can do, after "can": "make you get cold", "make you hungry",
    "make your feet hurt", "lead to the noise"."""
    who = addressed(OBJECT_FORMS.get(concept.subject, concept.subject)) if concept.subject \
        else "you"
    if concept.kind == "thing":
        return f"lead to {addressed(concept.phrase)}"
    if concept.kind == "state" and not concept.phrase.startswith("not "):
        return f"make {who} {addressed(concept.phrase)}"
    return f"make {who} {base(_bare(concept))}"


# A word of none, said after "not" as a word of any.
ANY_FOR_NONE = {"nothing": "anything", "nobody": "anybody", "nowhere": "anywhere",
                "noone": "anyone"}


def negate(concept: Concept, unable: bool = False) -> Concept:
    """The negated concept: "find my keys" -> "not find my keys".

    With `unable` ("I can't find my keys") the phrase says so: "not be able to find my keys",
    which reads well in every form ("not being able to find your keys"). The key is the same.
    """
    if concept.negated:
        return concept
    key = " ".join(sorted([*concept.key.split(), "not"]))
    phrase = concept.phrase
    if phrase.startswith("n't "):
        phrase = phrase[4:]
    # "have nothing to do", negated, is "not have anything to do"
    phrase = " ".join(ANY_FOR_NONE.get(word, word) for word in phrase.split())
    if unable and concept.kind == "verb":
        return make_concept(key, f"not be able to {phrase}", "verb", concept.subject)
    if "no" in phrase.split():
        return make_concept(key, phrase, concept.kind, concept.subject)  # "have no receipt"
    return make_concept(key, f"not {phrase}", concept.kind, concept.subject)


def warm_up_generation() -> None:
    """Load lemminflect's tables now rather than during someone's first reply."""
    gerund(make_concept("cold get", "get cold"))
    is_known_word("freezing")
