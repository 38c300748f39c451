"""One-sentence teaching: a condition with its consequence and/or advice, in one utterance.

"When it snows, the pavement gets slippery, so wear boots with a good grip." teaches a whole
triple: the condition is the problem (snowing), the consequence its cause (the pavement getting
slippery), the advice its solution (wear boots with a good grip). "If you're tired, you can sit
on a bench." gives problem and solution; "Whenever I'm cold I drink a hot tea." says what the
speaker does about it, which is advice too.

The parse finds the conditional clause ("if", "when", "whenever", "once", "every time"); the
condition and the rest, cut at its connectives ("so", "then", "and", "because"), are each read
by the analyser as an utterance of their own, so a condition gets the concept the next person
gets when they say it plainly ("It's snowing."). A conditional that is no lesson teaches
nothing: one whose condition is no problem (unless advice avoids a problem it leads to: "If you
walk in the rain you'll get wet, so take an umbrella"), such as "If you see my wife, tell her
I'm here." or "When I'm happy, I sing.", a wish ("If only it were Friday."), a question; and
what it states is read without its condition, which is only supposed (`unconditional`).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from spacy.tokens import Doc, Token

from apprentice.knowledge.records import Concept
from apprentice.nlp.concepts import addressed, base
from apprentice.nlp.inflection import inflect, verb_lemma
from apprentice.nlp.lexicon import lexicon

__all__ = ["Lesson", "Piece", "advice_for_anyone", "lesson_words", "opens_condition",
           "read_lesson", "unconditional"]

# Words that open a condition, and words before one that make it no condition ("as if").
MARKERS = frozenset({"if", "when", "whenever", "once"})
NOT_CONDITIONS = frozenset({"as", "what", "only"})
# Words that join the rest's clauses; a piece never starts or ends with one.
CONNECTIVES = frozenset({"so", "then", "and", "but", "because", "cos", "'cause", "therefore",
                         "otherwise", "or"})
# Who does what a remedy says: the speaker, the listener, anyone.
DOERS = frozenset({"i", "we", "you", "one", "people", "someone", "everyone"})
# What may come of a condition: what will or may happen, or what one gets.
LIKELY = frozenset({"will", "would", "might", "may", "could", "can", "must"})
# Verbs of becoming and being: what one becomes is a consequence, not something one does.
STATES = frozenset({"get", "be", "feel", "become", "go", "turn", "grow", "stay", "seem",
                    "look", "catch", "fall"})
LIKING = frozenset({"love", "like", "enjoy", "adore", "prefer", "fancy", "hate"})


class Piece(Protocol):
    """What this module reads of a clause the analyser read (an `analysis.Analysis`)."""

    @property
    def text(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def content(self) -> Concept | None: ...
    @property
    def detail(self) -> Concept | None: ...
    @property
    def surface(self) -> str: ...
    @property
    def subject(self) -> str | None: ...
    @property
    def predicate(self) -> str | None: ...
    @property
    def object(self) -> str | None: ...
    @property
    def modality(self) -> str | None: ...
    @property
    def tokens(self) -> tuple[tuple[str, str], ...]: ...
    @property
    def problem(self) -> bool: ...
    @property
    def lack(self) -> bool: ...
    @property
    def maybe_problem(self) -> bool: ...
    @property
    def complaint(self) -> bool: ...
    @property
    def negated(self) -> bool: ...
    @property
    def advice(self) -> bool: ...
    @property
    def means(self) -> bool: ...
    @property
    def helped(self) -> bool: ...


@dataclass(frozen=True)
class Lesson:
    """What one sentence teaches.

    Attributes:
        marker: the word that opened the condition ("when", "if").
        condition: the condition read as an utterance of its own ("it snows"): the problem.
        consequence: what follows from it, if said ("the pavement gets slippery"): the cause.
        advice: what to do about it, if said ("wear boots with a good grip"): the solution.
    """

    marker: str
    condition: Piece
    consequence: Piece | None
    advice: Piece | None


def read_lesson(doc: Doc, analyse: Callable[[str], Piece]) -> Lesson | None:
    """The lesson a parsed utterance teaches, or None; `analyse` reads each piece."""
    if doc.text.rstrip().endswith("?"):
        return None
    opening = _opening(doc)
    if opening is None:
        return None
    marker, inside = opening
    said = _pieces([t for t in doc if t.i in inside and t != marker])
    if not said:
        return None
    condition = _condition_read(said[0][1], analyse)
    if condition.content is None or condition.advice or condition.kind != "statement":
        return None
    consequence = advice = None
    explained = [(joint, piece) for joint, piece in said[1:] if joint not in EXPLAINING]
    for joint, piece in [*explained, *_pieces([t for t in doc if t.i not in inside])]:
        read = analyse(piece)
        if read.content is None or read.kind != "statement":
            continue
        if advice is not None and joint == "and" and read.advice and read.subject is None:
            advice = analyse(f"{advice.text.rstrip('.!')} and {piece[0].lower()}{piece[1:]}")
        elif advice is None and _advises(read) and not (consequence is None and _befalls(read)):
            advice = read  # "sit down and eat a biscuit": one way, in two steps; "you can
            # slip" is what follows, not what to do
        elif consequence is None and joint == "so" and read.negated and \
                (avoided := _avoided(piece, analyse)) is not None:
            consequence = avoided  # "..., so you don't faint": what the advice keeps off
        elif consequence is None and advice is not None and joint in ("otherwise", "or") \
                and read.modality in LIKELY and read.subject in DOERS:
            consequence = read  # "..., otherwise you'll be carrying the buggy up four flights"
        elif consequence is None and (_troubles(read) or _befalls(read) or
                                      advice is None and _follows(read)):
            consequence = read  # after the advice only a problem ("..., because you'll get cold")
    if advice is None and consequence is None:
        return None
    if not (_troubles(condition) or advice is not None and consequence is not None
            and _troubles(consequence)):
        return None  # "If you see my wife, tell her I'm here." teaches nothing
    return Lesson(_marker_words(marker), condition, consequence, advice)


# A negation a "so" keeps off, said as what would happen ("so you don't faint": you'll faint).
KEPT_OFF = re.compile(r"\b(?:do|does|did)(?:n't| not)\b|\bwon't\b|\bwill not\b", re.IGNORECASE)


def _avoided(piece: str, analyse: Callable[[str], Piece]) -> Piece | None:
    """ "You don't faint." after "so" read as what it keeps off ("You will faint."), when that
    is a trouble."""
    if not KEPT_OFF.search(piece):
        return None
    read = analyse(KEPT_OFF.sub("will", piece, count=1))
    return read if _troubles(read) and not read.negated else None


# A condition of becoming, read as the state it brings ("if you get lost": you are lost).
BECOMING = re.compile(r"^((?:you|we|they|it|he|she)|(?:your|my|the|his|her|our|their)\s+[a-z ]+?)"
                      r"\s+(get|gets|become|becomes)\b"
                      r"(?!\s+(?:a|an|the|some|any|my|your|his|her|their|our)\b)", re.IGNORECASE)


def _being(match: re.Match[str]) -> str:
    who, verb = match.group(1), match.group(2).lower()
    return f"{who} {'is' if verb.endswith('s') else 'are'}"


def _condition_read(piece: str, analyse: Callable[[str], Piece]) -> Piece:
    """The condition as the analyser reads it; a present event that reads as no trouble is read
    as having happened ("your phone dies": "your phone has died"), as a person will say it."""
    read = analyse(piece)
    if read.content is not None and BECOMING.search(piece):
        being = analyse(BECOMING.sub(_being, piece, count=1))  # "you get lost": "you are lost"
        if being.content is not None and _troubles(being):
            return being
    if _troubles(read) or read.content is None:
        return read
    happened = _perfect(piece, read)
    if happened is None:
        return read
    again = analyse(happened)
    return again if _troubles(again) else read


def _perfect(piece: str, read: Piece) -> str | None:
    """ "Your phone dies." said as "Your phone has died.", "Your feet swell up" as "Your feet
    have swollen up": the present verb of the piece made perfect, or None."""
    verb = read.predicate
    if verb is None or verb in STATES or read.modality is not None or read.negated:
        return None
    words = piece.split(" ")
    at = next((i for i, w in enumerate(words) if i > 0 and verb_lemma(w.lower().strip(".,!"))
               == verb and w.lower().strip(".,!") in (verb, inflect(verb, "VBZ"))), None)
    if at is None:
        return None
    said = words[at].lower().strip(".,!")
    have = "has" if said != verb else "have"
    tail = words[at][len(said):]  # the punctuation after it
    words[at] = f"{have} {inflect(verb, 'VBN')}{tail}"
    return " ".join(words)


# Who a piece of advice is for, when said of everyone it fits ("Anyone who ... should ...").
ANYONE = frozenset({"anyone", "anybody", "whoever", "everyone", "everybody", "people",
                    "someone", "somebody"})
# A verb agreeing with "you", for the ones a relative clause puts in the third person.
AS_YOU = {"gets": "get", "is": "are", "has": "have", "feels": "feel", "does": "do", "was": "were"}


def advice_for_anyone(doc: Doc) -> str | None:
    """ "Anyone who gets overwhelmed by the noise should go to the calm room" said as "If you
    get overwhelmed by the noise, go to the calm room.", "Whoever is cold should grab a hot
    chocolate" as "If you are cold, grab a hot chocolate.": a lesson with its condition; or None."""
    root = next((t for t in doc if t.dep_ == "ROOT"), None)
    if root is None or root.pos_ != "VERB" or not any(
            c.dep_ == "aux" and c.lower_ in ("should", "can", "could", "must", "ought")
            for c in root.children) or any(c.dep_ == "neg" for c in root.children):
        return None
    subject = next((c for c in root.children if c.dep_ in ("nsubj", "csubj")), None)
    if subject is None:
        return None
    if subject.lower_ in ANYONE and subject.dep_ == "nsubj":
        clause = next((c for c in subject.children if c.dep_ == "relcl"), None)
        words = [t for t in clause.subtree if t.lower_ not in ("who", "that")] if clause else []
    elif subject.dep_ == "csubj" and any(c.lower_ == "whoever" for c in subject.children):
        words = [t for t in subject.subtree if t.lower_ != "whoever"]
    else:
        return None
    if not words:
        return None
    if any(t.lower_ == "whose" for t in words):  # "Anyone whose hearing aid whistles"
        condition = " ".join("your" if t.lower_ == "whose" else t.text for t in words)
    else:
        condition = "you " + " ".join(AS_YOU.get(t.lower_, t.text) for t in words)
    done = [t for t in root.subtree if t.i > root.i - 1 and t.i not in
            {w.i for w in subject.subtree} and not (t.dep_ == "aux" and t.head == root)]
    advice = "".join(t.text_with_ws for t in done).strip().rstrip(".!")
    return f"If {condition}, {advice}."


# Connectives after which a piece of the condition says why it holds ("If your hands are wet
# because the dryer's broken, ..."): the condition's own origin, not what it leads to.
EXPLAINING = frozenset({"because", "cos", "coz", "since"})
# Subjects that open the clause after a condition said without its comma.
NEW_SUBJECTS = frozenset({"you", "they", "it", "i", "we", "he", "she", "your", "the", "my",
                          "their", "his", "her", "everyone", "nobody", "people"})
# Parts of speech a clause does not end with: what follows them belongs to it.
OPEN_ENDED = frozenset({"ADP", "DET", "CCONJ", "SCONJ", "AUX", "PART", "PRON"})
# Words after which a subject continues the condition ("If you think you're lost").
CONTINUING = frozenset({"that", "and", "or", "but", "because", "cos", "if", "when", "than", "as",
                        "so", "think", "know", "feel", "guess", "reckon", "say", "hope",
                        "believe", "find", "see", "notice", "realise", "realize", "mean",
                        "wish", "bet", "suppose", "expect", "where", "what", "how", "while"})


def comma_after_condition(doc: Doc) -> str | None:
    """ "When the pay machine only takes coins you can't pay, so get change ...": a
    condition said without its comma, given it back ("..., you can't pay, ..."), so the parser
    does not take what follows for part of it; None when there is nothing to mend."""
    first = next((t for t in doc if not (t.is_punct or t.pos_ == "INTJ")), None)
    if first is None or first.lower_ not in MARKERS:
        return None
    end = next((t.i for t in doc[first.i:] if t.text in (",", ";", ".", "!", "?")), len(doc))
    for token in doc[first.i + 3:end]:
        before = token.nbor(-1)
        if token.lower_ not in NEW_SUBJECTS or before.lower_ in CONTINUING or \
                before.lemma_ in CONTINUING or before.pos_ in OPEN_ENDED:
            continue  # "the seats on the terrace": the clause goes on
        verb = next((t for t in doc[token.i + 1:min(token.i + 4, end)]
                     if t.pos_ in ("AUX", "VERB") or t.tag_ == "MD"), None)
        if verb is None or any(t.pos_ not in ("NOUN", "PROPN", "ADJ", "DET", "ADV")
                               for t in doc[token.i + 1:verb.i]):
            continue
        if token.pos_ == "DET" or token.tag_ == "PRP$":
            if not any(t.pos_ == "NOUN" for t in doc[token.i + 1:verb.i]):
                continue  # "the presents won't", "your gloves get"
        elif verb.i != token.i + 1:
            continue  # "you can't", "they can", "it gets"
        return f"{doc[:token.i].text}, {doc[token.i:].text}"
    return None


def unconditional(doc: Doc) -> str | None:
    """What a conditional that is no lesson states, without its condition ("If you're hungry,
    the food court is upstairs." states "The food court is upstairs."): a condition is only
    supposed. None without a condition, or with nothing else."""
    marker = next((t for t in doc if opens_condition(t)), None)
    if marker is None:
        return None
    inside = _condition(marker)
    rest = _text([t for t in doc if t.i not in inside])
    return _sentence(rest) if rest else None


def lesson_words(lesson: Lesson, solution: Concept | None) -> dict[str, str]:
    """The words a reply says a lesson back with: the condition and consequence as said, to
    the person ("when it snows", "the pavement gets slippery", "if you're cold"), and the
    solution in its base form ("wear boots with a good grip")."""
    words = {"condition": f"{lesson.marker} {_said_back(lesson.condition.text)}"}
    if lesson.consequence is not None:
        words["consequence"] = _said_back(lesson.consequence.text)
    if solution is not None:
        words["solution"] = base(solution)
    return words


def _said_back(text: str) -> str:
    """A piece as the robot says it back: "I'm cold." -> "you're cold"."""
    text = text.rstrip(".!?")
    if not (text.startswith("I ") or text.startswith("I'")):
        text = text[:1].lower() + text[1:]
    return addressed(text)


def opens_condition(token: Token) -> bool:
    """ "if" / "when" opening a condition, not "as if", "if only", a past event ("It was
    raining when I arrived") or a counterfactual ("If I had known..."); "When I'm tired I get
    grumpy" asks nothing."""
    if token.lower_ not in MARKERS and not _as_soon_as(token) or \
            token.dep_ not in ("mark", "advmod"):
        return False
    head = token.head
    first = all(t.is_punct or t.pos_ == "INTJ" for t in token.doc[:token.i])
    if head.dep_ != "advcl" and not (head.dep_ == "ROOT" and first and _results(head)):
        return False  # "If I'm thirsty I'll drink some water" is parsed with "I'm" as the root
    if head.tag_ == "VBD" or any(c.tag_ == "VBD" and c.dep_ in ("aux", "auxpass")
                                 for c in head.children):
        return False
    before = token.nbor(-1).lower_ if token.i > 0 and token.lower_ != "as" else ""
    after = token.nbor(1).lower_ if token.i + 1 < len(token.doc) else ""
    return before not in NOT_CONDITIONS and after not in NOT_CONDITIONS


# Verbs whose clause is what they say, not what follows from them.
REPORTING = frozenset({"say", "tell", "show", "read", "think", "reckon", "know", "mean"})


def _as_soon_as(token: Token) -> bool:
    """The last word of "as soon as" ("Drink a cola as soon as you feel shaky")."""
    return token.lower_ == "as" and token.i >= 2 and \
        [t.lower_ for t in token.doc[token.i - 2:token.i]] == ["as", "soon"]


def _marker_words(marker: Token) -> str:
    """The words that open a condition, as the robot says them back."""
    return "as soon as" if _as_soon_as(marker) else marker.lower_


def _opening(doc: Doc) -> tuple[Token, set[int]] | None:
    """The word that opens the condition and the indexes of the condition's tokens."""
    marker = next((t for t in doc if opens_condition(t)), None)
    if marker is not None:
        return marker, _condition(marker)
    return _before_comma(doc)


def _before_comma(doc: Doc) -> tuple[Token, set[int]] | None:
    """A sentence-initial condition the parser hung on the advice after its comma ("If your
    suitcase zip bursts, wrap a strap round it": "bursts" was tagged a noun); the condition
    ends at the comma, and what follows is an imperative (no subject of its own)."""
    first = next((t for t in doc if not (t.is_punct or t.pos_ == "INTJ")), None)
    if first is None or first.lower_ not in MARKERS or first.head.dep_ != "ROOT" or \
            first.i + 1 >= len(doc) or doc[first.i + 1].lower_ in NOT_CONDITIONS:
        return None
    root = first.head
    comma = next((t for t in doc[first.i:root.i] if t.text == ","), None)
    if comma is None or root.tag_ != "VB" or root.i != comma.i + 1 or any(
            c.dep_ in ("nsubj", "nsubjpass", "aux") and c.i > comma.i for c in root.children):
        return None
    return first, set(range(first.i, comma.i))


def _results(head: Token) -> list[Token]:
    """The clauses a sentence-initial condition parsed as the root leads to ("I'm tired" with
    "I get grumpy" under "tired")."""
    found = [t for t in head.subtree if t.dep_ in ("ccomp", "conj", "parataxis") and t.i > head.i
             and t.pos_ in ("VERB", "AUX")]
    return [t for t in found if not any(a in found for a in t.ancestors)]


def _condition(marker: Token) -> set[int]:
    """The indexes of the condition's tokens: its clause, without what it leads to (what is
    said or shown is part of it: "if your pump says you're low"), and with "as soon" before
    its "as"."""
    inside = {t.i for t in marker.head.subtree}
    if marker.head.lemma_ not in REPORTING:
        for result in _results(marker.head):
            inside -= {t.i for t in result.subtree}
    if _as_soon_as(marker):
        inside |= {marker.i - 2, marker.i - 1}
    return inside


def _pieces(tokens: list[Token]) -> list[tuple[str, str]]:
    """The rest of the sentence cut into clauses at its connectives, each with the connective
    before it ("" for the first)."""
    pieces: list[tuple[str, list[Token]]] = [("", [])]
    for token in tokens:
        if _joins(token):
            pieces.append((token.lower_, []))
        elif not token.is_punct or pieces[-1][1]:
            pieces[-1][1].append(token)
    return [(joint, _sentence(text)) for joint, piece in pieces if (text := _text(piece))]


def _sentence(text: str) -> str:
    """A piece as an utterance of its own: "wear boots" is read as "Wear boots."."""
    return text[0].upper() + text[1:] + ("" if text[-1] in ".!?" else ".")


def _joins(token: Token) -> bool:
    """A connective between two clauses ("..., so wear boots"), not inside a phrase ("boots
    and gloves", "so slippery")."""
    if token.lower_ not in CONNECTIVES:
        return False
    if token.lower_ == "so" and token.i > 0 and token.nbor(-1).text == "," and \
            token.i + 1 < len(token.doc) and (token.nbor(1).pos_ not in ("ADJ", "ADV") or
                                              verb_lemma(token.nbor(1).lower_) ==
                                              token.nbor(1).lower_):
        return True  # "people slip, so spread rock salt": the parser hung "so" on a noun
    if token.lower_ in ("and", "but", "or"):  # "..., or you'll end up fainting"
        return token.dep_ == "cc" and token.head.pos_ in ("VERB", "AUX") and (
            token.lower_ != "or" or token.i + 1 < len(token.doc) and
            token.nbor(1).dep_ in ("nsubj", "nsubjpass", "expl"))
    return token.head.pos_ in ("VERB", "AUX") or token.dep_ in ("mark", "cc")


def _text(tokens: list[Token]) -> str:
    """The words of some tokens as said, without punctuation at the edges."""
    while tokens and (tokens[-1].is_punct or tokens[-1].lower_ in CONNECTIVES):
        tokens = tokens[:-1]
    while tokens and (tokens[0].is_punct or tokens[0].lower_ in CONNECTIVES):
        tokens = tokens[1:]
    return "".join(t.text_with_ws for t in tokens).strip()


def _advises(a: Piece) -> bool:
    """The piece says what to do: advice ("wear boots", "you can sit on a bench"), a means,
    or what one does about it ("I drink a hot tea", "I'll take an umbrella")."""
    if a.advice or a.means or a.helped:
        return True
    content, words = a.content, lexicon()
    if content is None or a.negated or a.lack or a.problem and a.predicate in (
            "have", "get", "be", "feel"):
        return False  # "I have a blister on my heel and it hurts when I walk": no way
    first = a.tokens[0][0] if a.tokens else ""
    if a.subject is None and a.modality is None and not a.problem and len(a.tokens) > 2 and \
            verb_lemma(first) == first:
        return True  # "Use earplugs.", tagged as a noun
    if content.kind != "verb" or a.subject not in DOERS:
        return False
    verbs = {lemma for _, lemma in a.tokens}
    if a.predicate in STATES or verbs & LIKING or a.predicate in words.mishaps | words.failures:
        return False
    does = a.object is not None or (a.detail is not None and a.detail.key != content.key)
    if a.modality in ("will", "would"):
        return a.object is not None and not a.problem  # "I'll take an umbrella"
    return a.modality in (None, "can", "could", "should", "must", "might") and (
        does or len(content.key.split()) > 1)


def _follows(a: Piece) -> bool:
    """The piece says what comes of the condition: a problem, or what will or may happen, or
    what one gets ("the pavement gets slippery"); not a plain fact ("the café is upstairs")."""
    content = a.content
    if content is None:
        return False
    words = set(content.key.split())
    if {lemma for _, lemma in a.tokens} & LIKING or words & lexicon().good_states:
        return _troubles(a)  # "you'll love the food court", "you'll be fine"
    return _troubles(a) or a.modality in LIKELY or "get" in words


# What befalls one ("you get wet", "you'll be late"); modals that advise ("you should ...").
BEFALLING = frozenset({"wet", "ill", "hurt", "late", "lost", "fine", "soak", "soaked", "burn",
                       "burnt"})
ADVISING = frozenset({"should", "must", "need", "ought", "have"})


def _befalls(a: Piece) -> bool:
    """ "You can slip", "you'll get stranded halfway home", "you get soaked on the way": a
    mishap that may befall one, said in the shape of what one can do."""
    words = lexicon()
    said = set(a.content.key.split()) if a.content is not None else set()
    return a.subject == "you" and not a.negated and a.modality not in ADVISING and bool(
        said & (words.mishaps | words.failures | words.wrong_states | BEFALLING))


def _troubles(a: Piece) -> bool:
    """The piece states a problem, or may ("it snows", "you're tired")."""
    return a.problem or a.lack or a.maybe_problem or a.complaint
