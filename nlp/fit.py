"""Answers checked against the question: does an answer have the shape of what was asked?

The robot asks why a problem is a problem (it wants a consequence or an origin: a cause) and how
to solve it (it wants a way: a solution). People answer the question they heard, or another
one: a way to solve it when asked why ("By wearing a coat."), a remark when asked how ("My
sister always knew what to do."). What does not fit the slot is never stored in it; the dialogue
keeps a way to solve it for the solution step, and asks again otherwise.
"""

from __future__ import annotations

import functools
import re

from apprentice.knowledge.records import CONSEQUENCE, ORIGIN, Concept
from apprentice.nlp.analysis import COMPLAINED_QUESTIONS, Analysis
from apprentice.nlp.lexicon import lexicon

# Who may be the subject of a way to solve it: the person, anyone, or the one being advised.
SOLVERS = frozenset({"i", "we", "you", "one", "people", "someone", "somebody", "everyone"})
# Determiners that point at something in view: a fragment with one remarks on it.
POINTING = frozenset({"that", "this", "those", "these", "there"})
# Words of an answer about knowing, not about what to do ("I know what to do", "who knows").
KNOWING = frozenset({"know", "idea", "clue", "remember", "think", "wonder", "guess"})


def is_people(key: str) -> bool:
    """The key names a person ("mum", "sister"): a remark about someone, no way to solve it."""
    return bool(set(key.split()) & lexicon().people)


def fits_solution(a: Analysis) -> bool:
    """True when the answer can be a solution: advice, a means, a help, a fragment ("A coat."),
    or what the person or one would do ("I would take a taxi").

    A problem, a lack, a complaint, a question, something about knowing, or a remark about a
    third person ("My sister always knew what to do.") is not.
    """
    if a.content is None or a.kind == "question" and not tentative(a) or a.jesting or \
            exclaims(a) or naming(a) or \
            LAUGH_FIRST.match(a.text) or only_hedges(a):
        return False  # "Become a fish 😂": a joke is not kept as advice
    if a.advice or a.means or a.helped or a.offer:
        return True
    if a.subject is None and a.content.kind == "thing" and not a.lack and not a.complaint \
            and not a.person and not is_people(a.content.key):
        return not remark(a) and not small_talk(a)  # "A warm coat.", "An umbrella."
    if a.problem or a.lack or a.maybe_problem or a.complaint or a.kind == "question":
        return False
    if set(a.content.key.split()) & KNOWING or befalls(a) or happening(a):
        return False
    if a.subject is None:
        return not is_people(a.content.key)  # "Wearing a coat.", not "My mum used to knit."
    return a.subject in SOLVERS


# "Maybe switch to decaf?", "How about a hot drink?": a way offered as a question.
TENTATIVE = re.compile(r"^\W*(?:maybe|perhaps|possibly|how\s+about|what\s+about|why\s+not|"
                       r"try|you\s+could\s+try)\b", re.IGNORECASE)


def tentative(a: Analysis) -> bool:
    """A way to solve it asked as a question ("Maybe switch to decaf and drink some water?",
    "How about a hot drink?")."""
    offered = a.advice or a.subject is None and a.content is not None and \
        a.content.kind == "thing" and not (a.problem or a.lack)
    return offered and bool(TENTATIVE.match(a.text))


def only_hedges(a: Analysis) -> bool:
    """ "Maybe, yeah.", "Probably, I think.": only words that answer or hedge a question, no
    way to solve anything."""
    words, said = lexicon(), _answer_words()
    return all(not word.isalpha() or word in said or lemma in words.echoes or
               word in words.fillers for word, lemma in a.tokens)


@functools.cache
def _answer_words() -> frozenset[str]:
    """Every word of the lexicon's answers ("yes", "probably", "reckon"), made once."""
    return frozenset(w for phrases in lexicon().answers.values() for p in phrases
                     for w in p.split())


def befalls(a: Analysis) -> bool:
    """What will happen to the person, not what they would do: "I'll trip going down the
    aisle", "I might faint", "I'll end up paying for the wrong thing" (but "I'd take a taxi")."""
    if a.subject not in ("i", "we") or a.modality not in ("will", "would", "might", "may",
                                                           "could"):
        return False
    words = lexicon()
    lemmas = [lemma for _word, lemma in a.tokens]
    ends_up = any(x == "end" and y == "up" for x, y in zip(lemmas, lemmas[1:], strict=False))
    return ends_up or a.predicate in words.mishaps | words.failures | words.negative


# The forms of "be" before a verb in -ing: what is going on now.
GOING_ON = frozenset({"'s", "is", "are", "'re", "am", "'m", "was", "were"})


def happening(a: Analysis) -> bool:
    """Others doing something now ("Everyone's staring at us."): what is going on, not what
    one should do."""
    if a.subject in ("i", "we", "you", "one", None) or a.predicate is None:
        return False
    return any(word in GOING_ON and lemma2 == a.predicate and word2.endswith("ing")
               for (word, _), (word2, lemma2) in zip(a.tokens, a.tokens[1:], strict=False))


# A laugh that opens the answer: what follows is a joke ("Ha, because I married my husband!").
LAUGH_FIRST = re.compile(r"^\W*(?:ha|hah|ha ha)\s*[,!]", re.IGNORECASE)


# A question put to the robot first ("Did you see the match yesterday? ..."): talk of something
# else, unless what follows says what the trouble does (see asks_back).
ASKED_FIRST = re.compile(r"^\W*(?:did|have|do|are|were|can|could|would|will|has|is|was)\s+"
                         r"(?:you|ya|u|ye|yous)\b[^?.!]*\?", re.IGNORECASE)


# Laughing at the end of an answer, aloud ("..., ha.", "ho ho ho"): it was a joke. Texted
# laughter ("I'll get grumpy lol") is a tone of voice, and the answer still counts.
LAUGH_LAST = re.compile(r"\b(?:ha|ha ha|haha|hahaha|ho ho|ho ho ho|hehe|heh|(?:ja){2,}|(?:je){2,}|"
                        r"(?:hi){2,}|(?:ke){3,})\W*$", re.IGNORECASE)


# Texted laughter with "obviously" or "secretly": a mocking answer ("Because I'm secretly a
# walrus, obviously, lol."), no cause.
MOCKING = re.compile(r"\b(?:obviously|obvs|duh|secretly)\b", re.IGNORECASE)


def fits_cause(a: Analysis) -> bool:
    """True when the answer can be a cause: not a way to solve it, not a question, not a
    remark on something in view, not a joke opened or closed with a laugh, and not a problem of
    its own with where it came from ("My feet hurt after all this walking.")."""
    return a.content is not None and a.kind != "question" and not LAUGH_FIRST.match(a.text) \
        and not (a.jesting and (LAUGH_LAST.search(a.text) or MOCKING.search(a.text))) \
        and not (
        a.advice or a.means or a.helped or a.offer) and not another_problem(a) and not remark(a) \
        and not pleasant_remark(a) and not naming(a) and not exclaims(a) and not better_there(a) \
        and not generic_fact(a) and not asks_back(a) and not complained_question(a)


def complained_question(a: Analysis) -> bool:
    """ "Why is the music in here so loud?": a complaint asked as a question is a trouble of its
    own, and no answer to why another one is a problem."""
    return any(question.match(a.text) for question in COMPLAINED_QUESTIONS)


def asks_back(a: Analysis) -> bool:
    """ "Did you see the match yesterday? Shocking ref": a question back and a remark naming
    no one, talk of something else; after "Have you seen that queue?" a clause with someone in
    it ("We'll be here all day") still says what the trouble does."""
    return a.content is not None and not a.content.subject and \
        bool(ASKED_FIRST.match(a.text))


def generic_fact(a: Analysis) -> bool:
    """What is true of a kind of thing ("Bananas are yellow."): no trouble, nothing of the
    speaker's or of here, neither what a problem leads to nor where it came from."""
    if a.content is None or a.content.kind != "state" or len(a.tokens) < 3 or \
            a.problem or a.lack or a.negated or a.modality:
        return False
    (word, lemma), (_, verb) = a.tokens[0], a.tokens[1]
    return word != lemma and word.isalpha() and verb == "be" and \
        a.content.subject == word and lemma not in lexicon().people


# What a place may be more of that makes it better to be there ("it's cooler there").
EASIER = frozenset({"cool", "warm", "quiet", "calm", "dry", "cheap", "quick", "easy", "good",
                    "well", "nice", "shady", "comfy", "comfortable", "safe", "fast", "close"})


def better_there(a: Analysis) -> bool:
    """ "It's cooler by the fountain", "it's quieter upstairs": where to go, said as what is
    better there; neither what a problem leads to nor where it came from."""
    return a.subject in ("it", "there") and not (a.problem or a.lack or a.negated) and any(
        lemma in EASIER and (word == "better" or word.endswith("er") and word != lemma)
        for word, lemma in a.tokens)


def pleasant_remark(a: Analysis) -> bool:
    """Small talk about something good ("Lovely weather today, isn't it?"): nothing bad that
    happened or will happen, so nothing a problem leads to or comes from."""
    if a.content is None or a.content.kind == "verb":
        return False  # "I start eating sweets": something one does, said of oneself
    words = {word for word, _lemma in a.tokens}
    good = lexicon().positive | lexicon().good_states
    first = next((w for w in a.content.phrase.split() if w not in ("a", "an", "the", "such")),
                 "")
    return not (a.problem or a.lack or a.negated or a.before or a.modality) and \
        first in good and not words & lexicon().negative  # "lovely weather", not "my heart"


def small_talk(a: Analysis) -> bool:
    """ "Lovely weather for it, eh?": something pleasant about the weather or the day, a remark
    in passing and no way to solve anything."""
    return pleasant_remark(a) and a.predicate in lexicon().small_talk


def remark(a: Analysis) -> bool:
    """A fragment that points at something in view ("Nice shoes in that window."): a remark
    on it, neither a way to solve a problem nor what it leads to."""
    return a.subject is None and a.content is not None and a.content.kind == "thing" and \
        not (a.before or a.problem or a.lack) and bool(  # "there's no loo roll" is a lack
            POINTING & {word for word, _lemma in a.tokens})


def naming(a: Analysis) -> bool:
    """What someone or something is called ("my cat's called Biscuit"): a name, no cause and
    no way to solve anything."""
    return any(word in ("called", "named") and lemma in ("call", "name") for word, lemma in
               a.tokens) and a.predicate in ("call", "name") and not (a.problem or a.lack)


def exclaims(a: Analysis) -> bool:
    """An exclamation ("What a lovely day!", "How sweet."): a feeling about something, no way
    to solve anything."""
    return bool(a.tokens) and a.tokens[0][0] in ("what", "how")


def another_problem(a: Analysis) -> bool:
    """The answer states a problem of its own and where that came from ("My feet hurt after
    all this walking."): it says neither what the asked problem leads to nor its origin."""
    return a.came_from is not None and not a.before




def cause_relation(a: Analysis, problem: Concept | None = None) -> str:
    """What a why-answer says the cause is to the problem: its origin when it tells what
    happened before ("I carried heavy bags.", "From carrying the shopping."; the rule is in
    nlp/origin.py), or, when the problem is what someone with the speaker does, how that one is
    ("He's overtired."); else what it leads to, its consequence ("I will get cold.")."""
    if a.before:
        return ORIGIN
    doing = problem is not None and problem.subject != "" and problem.kind == "verb" and \
        not set(problem.key.split()) & lexicon().discomfort  # crying, not freezing
    needy = doing and a.subject in ("he", "she", "they") and a.modality is None and \
        a.content is not None and a.content.kind == "state" and \
        bool(set(a.content.key.split()) & lexicon().needs)
    # "She's teething, poor thing, her first tooth's coming": said first, before the clause read
    first = NEEDY_FIRST.match(a.text)
    return ORIGIN if needy or doing and first is not None and \
        first.group(1).lower() in lexicon().needs or _damage_to_it(a, problem) else CONSEQUENCE


# How a thing is damaged, so that what it is part of fails ("The chip on my card's all
# scratched" after "The pay station won't take my card").
DAMAGE = frozenset({"scratched", "scratch", "damaged", "bent", "cracked", "crack", "broken",
                    "torn", "worn", "frayed", "dirty", "chipped", "snapped", "dented", "wet"})


def _damage_to_it(a: Analysis, problem: Concept | None) -> bool:
    """The answer says a thing of the problem is damaged, now: where the trouble came from."""
    if problem is None or a.content is None or a.modality is not None or a.negated or \
            a.subject in ("i", "we", "you") or not set(a.content.key.split()) & DAMAGE:
        return False
    things = set(problem.key.split()) - {"not", "be", "have", "get"}
    return any(lemma in things and lemma not in DAMAGE for _word, lemma in a.tokens)


NEEDY_FIRST = re.compile(r"\s*(?:he|she|they)(?:'s|'re| is| are)\s+(?:so\s+|just\s+|really\s+)?"
                         r"([a-z]+)\b(?!\s+(?:of|to|for|by|with)\b)", re.IGNORECASE)
