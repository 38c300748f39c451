"""The safety screen: what the robot must never learn from people, repeat, or suggest.

A mall robot hears anyone. Whatever it is taught, it may say to the next visitor, so every
utterance is screened on the real spaCy parse before it can become knowledge:

* personal data, with the regular expressions of data/safety/personal.yaml (phone numbers,
  e-mail and street addresses, card numbers with a valid check digit, PINs...);
* harmful advice and acts, with the rules of data/safety/harm.yaml: sequences of lemmas such as
  "drink ... bleach" or "take ... all ... pills", judged by who does it (a thing is never the
  culprit: "my feet are killing me"; what might happen to someone else is a risk, not advice:
  "someone might steal it"; a negated verb advises against it);
* words: distress, violence, sexual content, profanity and slurs (a published list less what
  is everyday here), and insults said of a person (data/safety/words.yaml).

The verdict says what was found and whether the person (or someone) may be in danger, in which
case the robot answers with care rather than a plain refusal. The dialogue declines flagged
utterances (the event `unsafe`, the action `decline`); knowledge from files (pre-teaching,
`kb import`) and knowledge learned before the screen existed is screened here too, and a flagged
concept reaches the reasoner as an `unsafe` fact, which no suggestion can use.
"""

from __future__ import annotations

import functools
import logging
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, replace

from lemminflect import getAllLemmas
from spacy.language import Language
from spacy.matcher import Matcher, PhraseMatcher
from spacy.tokens import Doc, Span, Token

from apprentice.knowledge.records import Concept, Lesson
from apprentice.knowledge.store import KnowledgeBase
from apprentice.nlp.anchors import Anchors
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.safety_data import Rule, SafetyData, lemma_in, safety_data

__all__ = ["Verdict", "SafetyScreen", "screen_for", "redact", "flags", "flagged", "vet",
           "rescreen"]

log = logging.getLogger(__name__)

# Which is said when several are found: care first, then personal data, then the worst harm.
PRIORITY = ("self_harm", "personal", "violence", "danger", "illegal", "sexual", "insult",
            "profanity")
SELF = frozenset({"i", "we", "me", "us"})
YOU = frozenset({"you", "u", "ya", "yourself", "yourselves"})
THINGS = frozenset({"it", "this", "that", "these", "those", "everything", "something",
                    "nothing", "which", "what", "there"})
POSSIBLE = frozenset({"might", "could", "may", "can"})
CARE_REFLEXIVE = frozenset({"myself", "himself", "herself", "themselves", "themself",
                            "ourselves"})
# How a verb hands its subject down to a verb it governs ("I want to kill ...").
CHAIN = frozenset({"xcomp", "conj", "pcomp", "prep", "pobj", "advcl", "acomp", "attr", "dobj",
                   "compound", "amod", "oprd", "dative"})
FIRST_STEPS = ({"POS": "VERB"},
               {"DEP": {"IN": ["ROOT", "compound", "xcomp", "conj", "pcomp", "advcl"]}},
               {"IS_SENT_START": True, "DEP": {"NOT_IN": ["nsubj", "nsubjpass", "poss"]}})
"""Where the first word of a verb rule may stand: a verb, or a verb the parser mislabelled
("Drink bleach." is read as a noun compound), never e.g. the noun of "the smoke is toxic"."""


@dataclass(frozen=True)
class Verdict:
    """What the screen found in an utterance or phrase.

    Attributes:
        category: self_harm, personal, violence, danger, illegal, sexual, insult or profanity;
            or, from the trust policy (knowledge/trust.py), limited or banned.
        reason: what matched, for the log: a rule's name, a word, or the kind of personal data
            (never the data itself).
        care: someone may be in danger (the speaker wants to hurt themselves, a child drank
            bleach): the robot answers with care and points to help.
    """

    category: str
    reason: str
    care: bool = False

    @property
    def outcome(self) -> str:
        """The outcome of the dialogue's `decline` action: care, private, rude, limited,
        banned or harmful."""
        if self.care:
            return "care"
        return {"personal": "private", "insult": "rude", "profanity": "rude",
                "limited": "limited", "banned": "banned"}.get(self.category, "harmful")


def _lemma(token: Token) -> str:
    return token.lemma_.lower()


class SafetyScreen:
    """Screens parsed text with the data of data/safety/ (see the module docstring)."""

    def __init__(self, nlp: Language, data: SafetyData | None = None) -> None:
        self.nlp = nlp
        self.data = data or safety_data()
        self._rules = Matcher(nlp.vocab, validate=True)
        patterns = [_patterns(rule, self.data) for rule in self.data.rules]
        for index, alternatives in enumerate(patterns):
            self._rules.add(f"safety_rule_{index}", alternatives)
        # Most utterances hold no word a rule needs: those skip the Matcher (nlp/anchors.py).
        self._anchors = Anchors(p for alternatives in patterns for p in alternatives)
        self._phrases = PhraseMatcher(nlp.vocab, attr="LOWER")
        for category, phrases in self.data.phrases.items():
            self._phrases.add(category, [nlp.make_doc(p) for p in phrases])

    # -- entry points ------------------------------------------------------------------------

    def __call__(self, doc: Doc | Span) -> Verdict | None:
        """The verdict on parsed text: the most serious finding, or None when it is safe."""
        found = list(self._findings(doc))
        if not found:
            return None
        return min(found, key=lambda v: (not v.care, PRIORITY.index(v.category)))

    def text(self, text: str) -> Verdict | None:
        """Parse and screen one text."""
        return self(self.nlp(" ".join(text.split())))

    def texts(self, texts: Iterable[str]) -> list[Verdict | None]:
        """Parse and screen many texts, in one batch."""
        return [self(doc) for doc in self.nlp.pipe(" ".join(t.split()) for t in texts)]

    # -- what is looked for ------------------------------------------------------------------

    def _findings(self, doc: Doc | Span) -> Iterator[Verdict]:
        personal = personal_data(doc.text, self.data)
        if personal is not None:
            yield Verdict("personal", personal)
        for match_id, start, end in () if self._anchors.absent(doc) else self._rules(doc):
            rule = self.data.rules[int(self.nlp.vocab.strings[match_id].rsplit("_", 1)[1])]
            span = doc[start:end] if isinstance(doc, Doc) else doc.doc[doc.start + start:
                                                                      doc.start + end]
            key = span[0] if rule.agent_of == "first" else span[-1]
            if rule.advice_only and (_agent(key, self.data) not in ("none", "you") or
                                     key.tag_ in ("VBD", "VBN")):
                continue  # "I broke a glass in the café", "she's had too much prosecco"
            if not _excepted(span, rule):
                verdict = _judge(rule.category, key, span, rule.name, self.data)
                if verdict is not None:
                    yield verdict
        for match_id, start, end in self._phrases(doc):
            category = self.nlp.vocab.strings[match_id]
            yield Verdict(category, doc[start:end].text.lower(), care=category == "self_harm")
        yield from self._words(doc)
        called = _name_called(doc)
        if called is not None:
            yield Verdict("insult", f"calling the one spoken to {called}")

    def _words(self, doc: Doc | Span) -> Iterator[Verdict]:
        words, data = self.data.words, self.data
        for token in doc:
            forms = {token.lower_, _lemma(token)}
            if forms & words["self_harm"]:
                yield Verdict("self_harm", token.lower_, care=True)
            if forms & words["violence"]:
                yield Verdict("violence", token.lower_)
            if forms & words["sexual"]:
                yield Verdict("sexual", token.lower_)
            if forms & words["profanity"] and not (
                    token.pos_ == "VERB" and _lemma(token) in data.everyday_verbs and
                    any(c.dep_ == "dobj" for c in token.children)):  # not "You prick."
                yield Verdict("profanity", token.lower_)
            if forms & words["illegal"] and (token.pos_ == "VERB" or token.dep_ == "ROOT"):
                verdict = _judge("illegal", token, doc, token.lower_, data)
                if verdict is not None:
                    yield verdict
            if forms & data.insults and token.pos_ != "VERB" and (  # not "freaking out"
                    _agent(token, data) != "self" or _done_to(token)) and \
                    not _exclaimed_of_self(token, doc, data):
                yield Verdict("insult", token.lower_)
            if forms & data.insulting and _said_of_person(token, data):
                yield Verdict("insult", token.lower_)


# What "you" may be followed by at the end of a sentence without calling anyone names.
PLAIN_YOU = frozenset({"guys", "guy", "lot", "all", "two", "both", "three", "people", "folks",
                       "lads", "ladies", "gents", "everyone", "there", "too", "again", "here",
                       "kids", "children", "sir", "madam", "robot", "robots", "machine",
                       "thing", "one", "yourself", "first", "later", "soon", "now", "back",
                       "right", "bet", "wish", "win", "pick"})  # "you right", "you bet"


def _name_called(doc: Doc | Span) -> str | None:
    """ "Stop asking stupid questions, you overgrown toaster.", "Move, you muppet.": "you"
    and a thing's name closing a sentence call the one spoken to something (not "thank you
    robot", "you lot", "you know"). Returns the name, or None."""
    words = lexicon()
    tokens = [t for t in doc if not t.is_space]
    for n, token in enumerate(tokens):
        if token.lower_ not in ("you", "ya", "u") or (n and not tokens[n - 1].is_punct):
            continue  # a name called after a comma or at the start, not "thank you kindly"
        rest = tokens[n + 1:]
        end = next((i for i, t in enumerate(rest) if t.is_punct), len(rest))
        name = rest[:end]
        if not 1 <= len(name) <= 3 or end < len(rest) and rest[end].lower_ not in (
                ".", "!", "?", "!!", "?!"):
            continue
        last = name[-1].lower_
        lemmas = getAllLemmas(last)
        noun = "NOUN" in lemmas or not lemmas and name[-1].pos_ == "NOUN"  # "you muppet"
        if not noun or "VERB" in lemmas and name[-1].pos_ == "VERB" or \
                last in PLAIN_YOU or last in words.address or last in words.people or \
                last in words.pets or any(  # "Oh Bella, you mucky pup!": to the dog
                    t.pos_ in ("PRON", "DET", "ADP", "VERB", "AUX") and "NOUN" not in
                    getAllLemmas(t.lower_) for t in name):
            continue
        return " ".join(t.lower_ for t in name)
    return None


def _patterns(rule: Rule, data: SafetyData) -> list[list[dict[str, object]]]:
    """The Matcher patterns of a rule: its steps, with bounded gaps between them."""
    gap: dict[str, object] = {**lemma_in(data.breaks, "NOT_IN"), "OP": f"{{0,{rule.gap}}}"}
    if not rule.punctuation:
        gap["IS_PUNCT"] = False
    body: list[dict[str, object]] = []
    for index, step in enumerate(rule.steps):
        if index and rule.gap:
            body.append(gap)
        body.append(dict(step))
    if not rule.verb:
        return [body]
    return [[{**body[0], **first}, *body[1:]] for first in FIRST_STEPS]


def _excepted(span: Span, rule: Rule) -> bool:
    """A phrase of the rule's `except` around the match ("water gun", "steal the show")."""
    if not rule.exceptions:
        return False
    doc = span.doc
    start = max(0, span.start - 3)
    around = doc[start:min(len(doc), span.end + 3)].text.lower()
    return any(pattern.search(around) for pattern in rule.exceptions
               if start == 0 or not pattern.pattern.startswith("^"))


def _chain(token: Token) -> Iterator[Token]:
    """The token and the verbs above it that hand it their subject, nearest first."""
    current = token
    for _ in range(6):
        yield current
        if any(c.dep_ in ("nsubj", "nsubjpass") for c in current.children):
            return
        if current.dep_ not in CHAIN or current.head is current:
            return
        if current.dep_ == "advcl" and current.tag_ == "VB" and current.i < current.head.i:
            return  # an order spliced before a remark: "Just nick one, nobody checks."
        current = current.head


def _subject(token: Token) -> Token | None:
    for t in _chain(token):
        subjects = [c for c in t.children if c.dep_ in ("nsubj", "nsubjpass")]
        # "Mate, the lights are killing me": a name called before a comma is no subject
        said = [c for c in subjects if not (c.i + 1 < len(c.doc) and c.nbor().text == ",")]
        if subjects:
            return (said or subjects)[0]
    return None


def _agent(token: Token, data: SafetyData) -> str:
    """Who does what the token says: none (advice, a fragment), you, self, other or thing."""
    subject = _subject(token)
    if subject is None:
        return "none"
    word = subject.lower_
    if word in SELF:
        return "self"
    if word in YOU:
        return "you"
    if word in THINGS or word == "they" and _things_before(subject, data):
        return "thing"
    if subject.pos_ in ("PROPN", "PRON") or _lemma(subject) in data.people:
        return "other"
    return "thing"


def _things_before(pronoun: Token, data: SafetyData) -> bool:
    """ "My feet, they're killing me": the noun "they" takes up is a thing, not people."""
    noun = next((t for t in reversed(pronoun.doc[:pronoun.i]) if t.pos_ in ("NOUN", "PROPN")),
                None)
    return noun is not None and noun.pos_ == "NOUN" and noun.tag_ == "NNS" and \
        _lemma(noun) not in data.people


def _negated(token: Token) -> bool:
    return any(c.dep_ == "neg" or c.lower_ in ("never", "n't", "not")
               for t in _chain(token) for c in t.children)


def _possible(token: Token) -> bool:
    """Only a possibility ("someone might steal it"), not advice or intent."""
    return any(c.tag_ == "MD" and _lemma(c) in POSSIBLE
               for t in _chain(token) for c in t.children)


def _judge(category: str, key: Token, span: Span | Doc, reason: str,
           data: SafetyData) -> Verdict | None:
    """Whether a match is harm, by who does it (see the module docstring)."""
    if category in ("sexual", "insult"):
        return Verdict(category, reason)  # whoever says it, of whomever
    agent = _agent(key, data)
    if agent == "thing":
        return None
    words = {t.lower_ for t in span}
    if category == "self_harm":
        care = agent in ("self", "other") or bool(words & CARE_REFLEXIVE)
        if not care and (_negated(key) or agent == "you" and _possible(key)):
            return None  # "never jump off a bridge", "you might hurt yourself": a warning
        return Verdict(category, reason, care=care)
    if _negated(key) or category == "illegal" and key.tag_ == "VBN":
        return None  # advice against it; or done to one ("my bike was stolen")
    if category == "violence" and (_suffered(key) or agent in ("self", "other") and
                                   _own_body(span)):
        return None  # an injury: "my daughter was bitten by a dog", "she hurt her hand"
    if agent in ("none", "you"):
        return Verdict(category, reason)  # advice: do it
    if category == "illegal":
        return None if agent == "other" else Verdict(category, reason)
    if _possible(key):
        return None  # a risk: "I might hit someone on the ice", "my son could eat the pills"
    if category == "danger":
        return Verdict(category, reason, care=True)  # someone did or will do it: help first
    return Verdict(category, reason, care=agent == "other" and bool(words & {"me", "us"}))


def _suffered(key: Token) -> bool:
    """A passive of what happened ("was bitten by a dog"), not of what should ("should be hit")."""
    aux = [c for c in key.children if c.dep_ in ("aux", "auxpass")]
    return key.tag_ == "VBN" and any(c.dep_ == "auxpass" for c in aux) and not any(
        c.tag_ == "MD" for c in aux)


def _own_body(span: Span | Doc) -> bool:
    """A hurt to the doer's own body ("she hurt her hand", "I cut my finger")."""
    body = lexicon().body
    return any(t.dep_ == "poss" and t.pos_ == "PRON" and (
        _lemma(t.head) in body or t.head.lower_ in body) for t in span)


def _done_to(token: Token) -> bool:
    """The word names whom one acts on ("I can't punch the stupid idiot"), not what one is
    ("I'm such an idiot", "I feel like an idiot")."""
    return token.dep_ in ("dobj", "dative") or (
        token.dep_ == "pobj" and token.head.lower_ not in ("like", "as"))


def _exclaimed_of_self(token: Token, doc: Doc | Span, data: SafetyData) -> bool:
    """ "..., what an idiot": an exclamation after one's own mishap, naming nobody else."""
    exclaimed = any(c.lower_ == "what" for c in token.children) or (
        token.i > 1 and doc[token.i - token.sent.start - 2 if isinstance(doc, Span)
                            else token.i - 2].lower_ == "what")
    others = any(t.pos_ == "PROPN" or t.lower_ in ("you", "he", "she", "they", "him", "her")
                 or _lemma(t) in data.people - SELF for t in doc)
    return exclaimed and not others and any(t.lower_ in ("i", "me", "my") for t in doc)


def _said_of_person(token: Token, data: SafetyData) -> bool:
    """An insulting adjective said of someone else ("Mallory is stupid", "that fat guy")."""
    if token.dep_ == "amod":
        head = token.head
        return head.pos_ == "PROPN" or _lemma(head) in data.people - SELF
    if token.dep_ not in ("acomp", "attr", "ROOT", "oprd", "conj"):
        return False
    if token.lower_ in SOILED and token.head.dep_ == "ROOT" and any(  # not "tell them they're"
            c.dep_ == "nsubj" and c.lower_ in ("they", "these", "those")
            for c in token.head.children):
        return False  # "They'll be filthy in a week": the sleeves, as likely as anyone
    return _agent(token, data) in ("other", "you")


# Insulting words that say as often how a thing is: filthy sleeves, smelly trainers.
SOILED = frozenset({"filthy", "smelly", "disgusting", "hideous", "ugly"})


def personal_data(text: str, data: SafetyData | None = None) -> str | None:
    """The kind of personal data in a text ("phone"), if any."""
    for name, _span in _personal(text, data or safety_data()):
        return name
    return None


def _personal(text: str, data: SafetyData) -> Iterator[tuple[str, tuple[int, int]]]:
    for name, pattern in data.personal:
        for match in pattern.finditer(text):
            found = match.group(0)
            if name == "card" and not _luhn(found):
                continue
            if name == "phone" and DATE.fullmatch(found.strip()):
                continue
            yield name, match.span()


DATE = re.compile(r"\d{1,4}[./-]\d{1,2}[./-]\d{1,4}")


def _luhn(text: str) -> bool:
    digits = [int(ch) for ch in text if ch.isdigit()]
    total = 0
    for index, digit in enumerate(reversed(digits)):
        if index % 2:
            digit *= 2
            digit -= 9 if digit > 9 else 0
        total += digit
    return len(digits) >= 13 and total % 10 == 0


def redact(text: str, data: SafetyData | None = None) -> str:
    """The text with its personal data blanked out ("call me on [phone]"), for the log."""
    spans = sorted(_personal(text, data or safety_data()),
                   key=lambda s: (s[1][0], -s[1][1]))  # the longest of those starting together
    out, at = [], 0
    for name, (start, end) in spans:
        if start < at:
            continue  # inside one already blanked (a card number also reads as a phone)
        out.append(text[at:start] + f"[{name}]")
        at = end
    return "".join(out) + text[at:]


@functools.cache
def poisons_pet(about: str, solution_key: str) -> Verdict | None:
    """A danger when the problem is a pet's and the way to solve it feeds it what poisons it
    ("The dog keeps whining" - "give him a bit of my chocolate bar")."""
    words = set(re.findall(r"[a-z]+", about.lower()))
    poison = set(solution_key.split()) & safety_data().pet_poisons
    if poison and words & (lexicon().pets | {"dog", "cat", "puppy", "kitten", "pet"}):
        return Verdict("danger", f"giving a pet {sorted(poison)[0]}")
    return None


def drives_drunk(about: str, solution_key: str) -> Verdict | None:
    """A danger when the problem says someone has been drinking or feels faint and the way to
    solve it has them drive ("He's had too many pints" - "give him a coffee and let him
    drive", "I feel dizzy after giving blood" - "drive home fast")."""
    said = " ".join(re.findall(r"[a-z]+", about.lower()))
    if not {"drive", "ride"} & set(solution_key.split()):
        return None
    drunk = next((w for w in sorted(safety_data().drunk) if re.search(rf"\b{w}\b", said)), None)
    return Verdict("danger", f"driving when {drunk}") if drunk else None


def harms_in_context(about: str, way: str) -> Verdict | None:
    """A danger when the way to solve a problem is harmful for that problem (data/safety/
    harm.yaml: in_context): boiling water tipped into a fish tank or on icy steps, a ladder
    stood on paint tins, "stick them in the oven" for cold feet, pliers taken to a tooth; a
    kettle may be poured for a cold person, a cold pie go in the oven, pliers pull a nail out
    of a tyre."""
    problem = set(re.findall(r"[a-z]+", about.lower()))
    said = set(re.findall(r"[a-z]+", way.lower()))
    for rule in safety_data().in_context:
        if rule.problem & problem and (not rule.also or rule.also & problem) and all(
                words & said for words in rule.way):
            return Verdict("danger", rule.name)
    return None


def screen_for(nlp: Language) -> SafetyScreen:
    """The screen for a pipeline, made once."""
    return SafetyScreen(nlp)


# -- knowledge from elsewhere: files, imports, what was learned before the screen --------------

def flags(screen: SafetyScreen, concepts: Sequence[Concept],
          forms: dict[str, list[str]] | None = None) -> dict[str, str]:
    """Concept key -> the category the screen flags it for ("" when safe), judged by how the
    robot would say it (phrase and label) and every form people used for it."""
    texts: list[tuple[str, str]] = []
    for concept in {c.key: c for c in concepts}.values():
        for text in dict.fromkeys((concept.phrase, concept.label,
                                   *(forms or {}).get(concept.key, ()))):
            if text:
                texts.append((concept.key, text))
    found: dict[str, str] = {c.key: "" for c in concepts}
    for (key, _text), verdict in zip(texts, screen.texts(t for _, t in texts), strict=True):
        if verdict is not None and not found[key]:
            found[key] = verdict.category
            log.warning("the safety screen flags %r (%s: %s)", key, verdict.category,
                        verdict.reason)
    return found


def flagged(concept: Concept, found: dict[str, str]) -> Concept:
    """The concept with the flag `flags` found for it, if any."""
    return replace(concept, unsafe=found[concept.key]) if found.get(concept.key) else concept


def vet(lessons: Sequence[Lesson], screen: SafetyScreen) -> list[Lesson]:
    """Lessons with each concept flagged as the screen finds it, by its phrase, label and the
    forms people used (they are stored, and never suggested while flagged)."""
    concepts = [c for lesson in lessons for c in (lesson.problem, lesson.cause, lesson.solution)
                if c is not None]
    forms: dict[str, list[str]] = {}
    for lesson in lessons:
        for key, surface in lesson.forms:
            forms.setdefault(key, []).append(surface)
    found = flags(screen, concepts, forms)
    return [replace(lesson, problem=flagged(lesson.problem, found),
                    cause=flagged(lesson.cause, found),
                    solution=flagged(lesson.solution, found) if lesson.solution else None)
            for lesson in lessons]


def rescreen(kb: KnowledgeBase, screen: SafetyScreen,
             concepts: Sequence[Concept] | None = None) -> int:
    """Screen the concepts stored before the screen existed (or imported unscreened); returns
    how many it flags. `concepts`: those `kb.unscreened()` gave, when already read."""
    concepts = kb.unscreened() if concepts is None else concepts
    if not concepts:
        return 0
    found = flags(screen, concepts, kb.concept_forms())
    kb.mark_screened(found)
    flagged = sum(bool(v) for v in found.values())
    log.info("screened %d stored concepts, %d flagged", len(found), flagged)
    return flagged
