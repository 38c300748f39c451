"""Semantic analysis: one utterance in, an immutable `Analysis` out.

The analyser reads the real spaCy parse. It finds what kind of sentence this is (statement,
question, yes / no / don't-know answer, thanks, greeting, goodbye), whether it is a complaint or
states a problem, the subject, predicate, object, negation and modality of the clause that carries
the content, and that content as a canonical `Concept` ("It is freezing" -> freeze).
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from datetime import date

from lemminflect import getAllLemmas, getInflection
from spacy.language import Language
from spacy.matcher import Matcher, PhraseMatcher
from spacy.tokens import Doc, Span, Token

from apprentice.knowledge.records import Concept
from apprentice.nlp.anchors import Anchors
from apprentice.nlp.clauses import (
    SITUATION,
    TIME_NOUNS,
    UNBURDENED,
    Clause,
    helping_noun,
    none_to_do,
    read_clause,
)
from apprentice.nlp.concepts import (
    LINKING,
    about_person,
    concept_from,
    is_known_word,
    negate,
    owner,
)
from apprentice.nlp.forgetting import LEFT_BEHIND, left_at, noticed, went_without
from apprentice.nlp.idioms import IdiomReader
from apprentice.nlp.inflection import concept as make_concept
from apprentice.nlp.inflection import inflect, verb_lemma
from apprentice.nlp.lexicon import lexicon, patterns
from apprentice.nlp.meaning import DISPENSERS, SWALLOWING
from apprentice.nlp.oneshot import (
    Lesson,
    advice_for_anyone,
    comma_after_condition,
    opens_condition,
    read_lesson,
    unconditional,
)
from apprentice.nlp.origin import happened_before, it_is_the, own_origin, state_with_past
from apprentice.nlp.overheard import aside_to_others
from apprentice.nlp.safety import Verdict, screen_for
from apprentice.nlp.safety_data import safety_data
from apprentice.nlp.situations import (
    PLACE_STATES,
    adverb_state,
    carried_off,
    causative_have,
    dropped_subject,
    eased,
    given_me,
    lost_someone,
    low_charge,
    made_me,
    misread_imperative,
    missing_from,
    never_came,
    none_one_can,
    offered,
    pleasant,
    retag_imperative,
    shape,
    verb_clitic,
    visit,
)
from apprentice.nlp.spelling import correct

ANSWER_KINDS = ("dont_know", "yes", "no")  # longest match first; ties in this order
SOCIAL_KINDS = ("thanks", "greeting", "goodbye", "how_are_you", "who_are_you", "why", "help",
                "status", "another")
# Verbs of becoming: an imperative made of these and discomforts is a state ("Get cold.").
BECOMING = frozenset({"get", "be", "feel", "become", "catch", "go", "turn", "grow", "stay"})
# Verbs of liking: what one likes is no problem ("I love the rain").
POSITIVE = frozenset({"love", "like", "enjoy", "adore", "prefer", "fancy"})
# Verbs that end what follows them: "It stopped raining" is good news.
ENDING = frozenset({"stop", "quit", "end", "finish", "cease"})
# Verbs of a thing doing its job: negated, it is broken ("The heating isn't working").
WORKING = frozenset({"work", "start", "open", "charge", "load", "function", "run", "print",
                     "connect", "respond", "flush", "move", "budge", "tick"})
# What a thing is made to do: a thing that does not do it is broken ("the key won't turn"); a
# person not doing it is a choice ("I don't turn left here"), and "not till" only a time.
DOING = frozenset({"turn", "fit", "unlock", "lock", "scroll", "swipe", "sync", "pair", "boot",
                   "dry", "stick", "close", "shut", "zip", "latch", "click", "write", "count",
                   "heat", "switch", "screw", "light", "show", "boil", "cool", "spin", "play",
                   "drain", "warm", "beep", "inflate", "pump", "match"})
# What a thing not doing says nothing is wrong ("it doesn't cost much", "it doesn't matter").
UNDEMANDING = frozenset({"be", "have", "get", "need", "cost", "matter", "mind", "require", "want",
                         "like", "seem", "look", "sound", "feel", "mean", "bother", "care",
                         "happen", "last", "weigh", "take", "stop", "end", "close", "shut"})
# What a machine does for one: not doing it, it is broken ("the machine isn't taking cards");
# said of a person it is a choice ("I'm not taking the bus").
SERVING = frozenset({"accept", "take", "read", "scan", "recognise", "recognize", "dispense",
                     "give", "print", "load", "connect", "pick"})
SYMBOLS = re.compile(r"[^\w\s'’,.!?-]")
# Typographic quotes and dashes, as phones and word processors type them, read as plain ones.
TYPOGRAPHIC = str.maketrans({"’": "'", "‘": "'", "´": "'", "`": "'", "“": '"', "”": '"',
                             "„": '"', "–": "-", "—": "-", "…": "..."})


@dataclass(frozen=True)
class Analysis:
    """What one utterance means, as far as the learning dialogue cares.

    Attributes:
        text: the utterance as read (cleaned of control characters, maybe cut).
        kind: statement, question, yes, no, dont_know, thanks, greeting, goodbye, social,
            retracted (what was said is taken back: "..., no, forget it"),
            empty or unclear.
        social: for kind social: how_are_you, who_are_you, why, help or status.
        question: for knowledge questions: ask_solution, ask_about or ask_everything.
        topic: what a knowledge question asks about.
        complaint: the person evaluates something negatively ("so annoying", "I hate it").
        problem: the utterance states a problem (a complaint, an intensified or
            discomfort state, not negated).
        lack: the problem is a lack ("I can't find my keys", "I don't have a coat").
        content: the phrase that carries the content, as a concept.
        surface: the words of that phrase as the person said them.
        advice: the utterance says what to do ("Drink hot tea.", "You should wear a coat").
        detail: the content with its prepositional phrases ("sit down on a bench"), which
            is what a solution keeps.
        tokens: (lower text, lemma) of every token, for context extraction.
        truncated: the utterance was longer than the limit and was cut.
        unsafe: what the safety screen (nlp/safety.py) found in it: it must not be learned
            or repeated.
    """

    text: str
    kind: str
    social: str | None = None
    question: str | None = None
    topic: Concept | None = None
    complaint: bool = False
    problem: bool = False
    lack: bool = False
    negated: bool = False
    subject: str | None = None
    predicate: str | None = None
    object: str | None = None
    modality: str | None = None
    content: Concept | None = None
    surface: str = ""
    detail: Concept | None = None
    advice: bool = False
    consequence: Concept | None = None  # "It's pouring and I'll get soaked": what it leads to
    remedy: Concept | None = None  # "I can't see, so I wipe them with a cloth": what one did
    before: bool = False  # it happened before now: an origin, as a why-answer (nlp/origin.py)
    came_from: Concept | None = None  # "My feet hurt after all this walking": its own origin
    means: bool = False  # "By wearing a coat.": how, the shape of a solution
    offer: bool = False  # "The first aid point has got tweezers": a place with what helps
    # The other troubles said beside the main one ("my shoes have rubbed and I've got a
    # blister": a blister), met when the main one is not known.
    others: tuple[Concept, ...] = ()
    maybe_problem: bool = False  # it may be a problem: the robot asks whether it is
    laughing: bool = False  # said with laughter ("haha"): asked about even when known
    jesting: bool = False  # laughter or an eye-roll in it ("Become a fish 😂"): no way to solve it
    over: bool = False  # a trouble a later clause says is over ("... but I'm warm now")
    person: str | None = None  # whom it is about when not the speaker ("my wife", "he")
    helped: bool = False  # "Wearing a coat helps": says what would solve it
    farewell: bool = False  # thanks that also say goodbye ("Thank you, bye!")
    tokens: tuple[tuple[str, str], ...] = field(default=(), repr=False)
    truncated: bool = False
    unsafe: Verdict | None = None
    lesson: Lesson | None = None  # "When it snows, ... so wear boots": a lesson in one sentence

    @property
    def answer(self) -> str | None:
        """yes, no or dont_know when the utterance answers a yes/no question."""
        return self.kind if self.kind in ANSWER_KINDS else None


# A closing tag question ("..., isn't it?", "..., right?") asks nothing and negates nothing.
TAG_QUESTION = re.compile(
    r",\s*(?:(?:(?:is|are|was|were|do|does|did|have|has|will|would|can|could|should)(?:n't)?|"
    r"ain't|won't|am|(?:is|are|do|does)\s+not)\s+(?:it|you|they|we|i|he|she|there|that)"
    r"(?:\s+think)?\s*[?!.]*|(?:right|eh|huh|no|yeah|yes)\s*\?+[?!.]*)\s*$", re.IGNORECASE)
# ... also without its comma, when it is negative and ends a longer remark ("lovely and crisp
# out today isn't it"): "the lift isn't it" is too short to have one.
TAG_UNMARKED = re.compile(
    r"(?<=\w)(?<!\bthat)(?<!\bthis)(?<!\bwhat)\s+(?:is|are|was|were|do|does|did|has|have)n't\s+"
    r"(?:it|they|you|he|she|there)\s*[?!.]*\s*$", re.IGNORECASE)


def untag(text: str) -> str:
    """The text without a closing tag question."""
    text = TAG_QUESTION.sub(".", text)
    return TAG_UNMARKED.sub(".", text) if len(text.split()) > 4 else text


# "seems to be", "appear to have": what seems so is said as what is so.
RAISING = re.compile(r"\b(I\s+)?(seems|appears|seem|appear|seemed|appeared)\s+to\s+(be|have)\b",
                     re.IGNORECASE)
RAISED = {("s", "be"): "is", ("", "be"): "are", ("ed", "be"): "was",
          ("s", "have"): "has", ("", "have"): "have", ("ed", "have"): "had"}


def _raised(match: re.Match[str]) -> str:
    """The verb "seem to be" or "appear to have" stands for, in the same person and tense."""
    speaker, verb, said = match.group(1), match.group(2).lower(), match.group(3).lower()
    ending = "ed" if verb.endswith("ed") else "s" if verb.endswith("s") else ""
    plain = RAISED[(ending, said)]
    if speaker:
        return speaker + ("am" if plain == "are" else plain)
    return plain


# "I've got nine presents to wrap and no scissors": what one has not got, said without a verb.
# A "'ll" the tokenizer leaves on a word it does not know to split ("everyone'll", "mum'll").
WILL_CLITIC = re.compile(r"\b(?!(?:i|you|we|they|he|she|it|that|there|who|what)'ll\b)"
                         r"([a-z]+)['’]ll\b", re.IGNORECASE)
# Advice said as the best thing to do ("Best thing is to go and stand by the fountain").
BEST_BET = re.compile(r"^\s*(?:(?:the|your|my)\s+)?best\s+(?:thing|bet|idea|option|plan|way)"
                      r"(?:\s+to\s+do)?(?:\s+is|'s|\s+would\s+be)\s+(?:to\s+)?", re.IGNORECASE)
# Money one has only a little of ("I've only got a tenner", "we've only got twenty quid on us"):
# not enough, after a price.
_AMOUNT = (r"(?:a\s+tenner|a\s+fiver|[£$€]\s?\d+(?:\.\d\d)?|\d+\s?(?:quid|pounds|euros|dollars|p)"
           r"|(?:one|two|three|four|five|six|seven|eight|nine|ten|fifteen|twenty|thirty|forty|"
           r"fifty)(?:\s+(?:quid|pounds|euros|dollars|p))?)")
ONLY_GOT = re.compile(rf"\b(i|we)(?:'ve|\s+have)?\s+only\s+(?:got\s+)?{_AMOUNT}"
                      r"(?:\s+(?:on\s+me|on\s+us|left|with\s+me|with\s+us))?(\s*[.!,]|\s*$)",
                      re.IGNORECASE)
# Words that turn the talk to something else ("Anyway, did you see the match?").
OFF_TOPIC = re.compile(r"(?i)\W*(anyway|anyhow|by the way|btw|speaking of which|on another note)\b")
# "Look," opening what one says, to be heard ("Look, I don't want to make a fuss, but ...").
LOOK_HERE = re.compile(r"^\s*look\s*,\s*(?=\w)", re.IGNORECASE)
# What is hard to do, said of "it": one cannot do it ("It's really hard to find the exit").
HARD_TO = re.compile(r"(^|[,;]\s*|\band\s+|\bbut\s+)(?:(?:honestly|seriously|well|oh),?\s+)?"
                     r"it(?:'s|\s+is)\s+(?:really\s+|so\s+|very\s+|"
                     r"quite\s+|a\s+bit\s+)?(?:hard|difficult|tricky|impossible)\s+to\s+(?=\w)",
                     re.IGNORECASE)
# What one is used to is no trouble ("I'm used to the cold", "we're used to queues").
USED_TO = re.compile(r"\b(i'm|i am|we're|we are)\s+(?:so\s+|really\s+|quite\s+)?used\s+to\s+"
                     r"(?=(?:the|this|that|these|it|queues|crowds|noise)\b)", re.IGNORECASE)
# Nigerian English "don" before a verb: it has happened ("my phone don die").
DONE = {"die": "died", "spoil": "broken", "finish": "run out", "break": "broken", "lost": "gone"}
DON_DONE = re.compile(r"(?<=\w )don\s+(die|spoil|finish|break|lost)\b", re.IGNORECASE)


# "Everyone's panic-buying": the parser takes the "'s" before a hyphened verb for "of".
CROWD_IS = re.compile(r"\b(everyone|everybody)['’]s\s+(?=[a-z]+-[a-z]+ing\b)", re.IGNORECASE)


# "Nobody at the desk and I need a receipt", "There's no one on the counter": no staff there.
NOBODY_AT = re.compile(r"\b(?:there(?:'s|\s+is|\s+are)\s+)?(?:nobody|no\s+one|no-one|noone)"
                       r"(?:'s|\s+is)?\s+(?=(?:at|on|behind|manning|serving)\s+(?:the|this|that)\s+"
                       r"(?:[a-z]+\s+)?(?:desk|counter|till|tills|kiosk|reception|checkout|checkouts|"
                       r"stall|booth|bar|office)\b(?!\s+to\b))", re.IGNORECASE)
# "My boy is gone", "my little girl was gone": someone gone from one's side is lost.
GONE_PERSON = re.compile(r"\b((?:my|our|me|his|her)\s+(?:little\s+|wee\s+)?(?:boy|girl|son|"
                         r"daughter|kid|child|toddler|little\s+one|grandson|granddaughter|husband|"
                         r"wife|mum|mam|dad|nan|gran|grandad|grandma|grandpa|mate|friend))"
                         r"(\s+is|\s+was|'s)\s+gone\b(?=\s*(?:[,.!?;]|$|and\b|from\b|again\b))",
                         re.IGNORECASE)
# "All the scooters in the bay are gone", "the trolleys are all gone": none of them left.
ALL_GONE = re.compile(r"\ball\s+(?:of\s+)?the\s+((?:[a-z]+\s+){0,4}?[a-z]+)\s+(?:are|were|have)\s+"
                      r"(?:all\s+)?gone\b|\bthe\s+([a-z]+s)\s+(?:are|were|have)\s+all\s+gone\b",
                      re.IGNORECASE)
# "My son don't want to smile", "my orchid does not want to flower": it won't.
WONT_WANT = re.compile(r"\b((?:my|our|me|his|her|the)\s+[a-z]+)\s+(?:don't|dont|doesn't|doesnt|"
                       r"does\s+not|do\s+not)\s+want\s+to\b", re.IGNORECASE)
# "The ladder'll no fit in ma wee car": Scots "no" after a modal is "not".
LL_NO = re.compile(r"((?<=[a-z])'ll|\bwill)\s+no\b(?=\s+(?!more\b|longer\b|one\b|way\b)[a-z])",
                   re.IGNORECASE)
# Pidgin and dialect "da" for "the" ("da rental desk"); "me da", "my da" is one's dad.
DA = re.compile(r"(?<!\bme\s)(?<!\bmy\s)(?<!\bour\s)(?<!\byour\s)(?<!\bhis\s)(?<!\bher\s)"
                r"\bda\b(?=\s+[a-z]{3,})", re.IGNORECASE)
# "I no can hear my friends": "no can" is "can't".
NO_CAN = re.compile(r"\b(i|we|you|he|she|they|it)\s+no\s+can\b", re.IGNORECASE)
# Hawaiian Pidgin "stay" before a state ("dis bag stay leakin'", "da handlebar stay all loose",
# "da desk stay pau"): "is"; "pau" is finished, closed.
STAY_IS = re.compile(r"\b((?:da|dis|dat|the|my|this|that|our)\s+(?:[a-z]+\s+)?[a-z]+)\s+stay\s+"
                     r"(?=all\s+[a-z]+|[a-z]+in['’]?(?=[\s,.!?]|$)|[a-z]+ing\b|pau\b)",
                     re.IGNORECASE)
PAU = re.compile(r"\bis\s+pau\b", re.IGNORECASE)
# "Do forgive me, but my husband ...": an apology before what is wrong.
FORGIVE_ME = re.compile(r"^\W*(?:do\s+)?(?:forgive|pardon)\s+me\s*,?\s*(?:but\s+)?(?=\w)",
                        re.IGNORECASE)


# "The deposit's more than I've got", "it costs more than I have": not enough money.
MORE_THAN_I_HAVE = re.compile(
    r"\b(it|(?:the|this|that|these|those|my|our)(?:\s+[a-z-]+){1,3}?)\s*(?:is|'s|are|'re|costs?|"
    r"comes?\s+to)\s+(?:way\s+|far\s+|a\s+lot\s+)?more\s+than\s+(?:i|we)(?:'ve\s+got|\s+have"
    r"\s+got|\s+have|'ve|\s+got)(?:\s+(?:in\s+my\s+account|on\s+me|left))?\b", re.IGNORECASE)


def _more_than_i_have(match: re.Match[str]) -> str:
    """ "The deposit's more than I've got" -> "I haven't got enough money for the deposit"."""
    return f"I haven't got enough money for {match.group(1)}"


# "I put my umbrella down for one second and now it's gone": the thing named is gone, said
# first (what was done before it says where it came from).
NOW_GONE = re.compile(r"^(?P<before>.*?\b(?P<owner>my|our)\s+(?P<thing>[a-z]+)\b[^.!?]*?)[\s,]*"
                      r"(?:and\s+)?now\s+(?:it['’]s|it\s+is|it\s+has|they['’]re|they\s+are|"
                      r"they['’]ve|they\s+have)\s+(?:gone|vanished|disappeared)\b", re.IGNORECASE)


def _now_gone(match: re.Match[str]) -> str:
    """ "I put my umbrella down ... and now it's gone" -> "My umbrella is gone, I put ..."."""
    owner, thing, words = match.group("owner").capitalize(), match.group("thing"), lexicon()
    if thing.lower() in words.negative | words.discomfort | words.ailments | words.burdens:
        return match.group(0)  # "I had my headache all morning and now it's gone": good news
    return f"{owner} {thing} is gone, {match.group('before')}"


# "the bottle I wanted for my boss", "the pushchair I bought here last week": which thing.
WHICH_ONE = re.compile(
    r"\b(the|my|our|this|that|these|those)\s+((?:[a-z-]+\s+){0,2}?[a-z-]+)\s+(?:that\s+|which\s+)?"
    r"(?:i|we)\s+(?:really\s+|just\s+)?(?:wanted|want|ordered|order|bought|buy|booked|reserved|need|"
    r"needed|asked\s+for|came\s+in\s+for|came\s+for|picked|chose|got)(?:\s+(?:it\s+)?(?:for\s+"
    r"(?:my|our)\s+[a-z]+|here|online|from\s+you|last\s+\w+|yesterday|earlier|on\s+\w+day))*\b",
    re.IGNORECASE)
# "They've given me someone else's shopping": the wrong one.
SOMEONE_ELSES = re.compile(r"\b(given|gave|give|sent|handed|sold)\s+(me|us)\s+(?:someone|somebody|"
                           r"some\s+one)\s+else['’]?s\b", re.IGNORECASE)
# "There's nothing left in my size": none left (not "nothing left to say").
NOTHING_LEFT = re.compile(r"\b(there(?:'s|’s|s|\s+is|\s+are))\s+nothing\s+left\b(?!\s+to\b)",
                          re.IGNORECASE)


def _none_left(match: re.Match[str]) -> str:
    """ "All the scooters in the bay are gone" -> "there are no scooters in the bay left"."""
    return f"there are no {match.group(1) or match.group(2)} left"


# "Dis fascinator won' stay on": a "n't" with its "t" dropped.
CLIPPED_NT = re.compile(r"\b(won|can|don|didn|doesn|isn|wasn|aren|couldn|wouldn|shouldn|haven|"
                        r"hasn)['’](?=\s|$|[,.!?])", re.IGNORECASE)
# "There's a nail poking up through the insole", "there's water coming through": a thing doing
# something, said as that.
THERE_DOING = re.compile(r"\bthere(?:'s|\s+is|\s+was|(\s+are|\s+were|'re))\s+((?:a|an|some|this|"
                         r"that|these|those)\s+(?:[a-z]+\s+){0,2}?[a-z]+(?<!\bof)|(?!(?:a|an|the|my|your|his|her|"
                         r"our|their|nothing|"
                         r"nobody|no|none|loads|lots|plenty|something|someone|somebody|anything|"
                         r"one|enough|more|too)\b)[a-z]+)\s+(?=([a-z]+ing)\b)(?!going\s+on\b)"
                         r"(?![a-z]+ing\s+(?:room|rooms|area|station|table|facilities|bag|machine|"
                         r"point|unit|mat|trolley|lane|pool|shoes|board|kit|stall|desk|counter)\b)",
                         re.IGNORECASE)


# "There's something wrong with my car", "there's nothing working": said of the thing; "there's
# nothing wrong with it" says it is fine.
# Words ending in "-ing" that are no doing ("nothing", "a ceiling").
NOT_DOINGS = frozenset({"nothing", "something", "anything", "everything", "morning", "evening",
                        "ceiling", "building", "thing", "king", "ring", "spring", "string", "wing",
                        "wedding", "pudding", "clothing", "icing", "stuffing"})
SOMETHING_WRONG = re.compile(r"\bthere(?:'s|\s+is)\s+(?:(something|summat)\s+(?=(?:wrong|up|the\s+"
                             r"matter)\b)|(nothing)\s+(?=working\b))", re.IGNORECASE)


def _thing_doing(match: re.Match[str]) -> str:
    """ "there's a nail poking" -> "a nail is poking"; "there are kids" -> "kids are"; not
    before a word that only ends like a verb ("there's literally nothing")."""
    doing = match.group(3).lower()
    if verb_lemma(doing) in (None, doing) or doing in NOT_DOINGS:
        return match.group(0)
    return f"{match.group(2)} {'are' if match.group(1) else 'is'} "


# "The machine gave me no change": it did not give any.
GAVE_NO = re.compile(r"\b(gave|gives|give)\s+(me|us|him|her|them)\s+no\b", re.IGNORECASE)


def _gave_none(match: re.Match[str]) -> str:
    """ "gave me no" -> "didn't give me any"; "gives me no" -> "doesn't give me any"."""
    verb = match.group(1).lower()
    negation = {"gave": "didn't", "gives": "doesn't"}.get(verb, "don't")
    return f"{negation} give {match.group(2)} any"


# A thing named last with what is wrong with it ("..., a toaster that won't even switch on").
THING_THAT = re.compile(r"(?:^|[,;:]|\.\.\.)\s*(?:and\s+)?(?:a|an|the|my|our|this)\s+"
                        r"((?:[a-z]+\s+)?[a-z]+)\s+"
                        r"(?:that|which)\s+((?:won't|doesn't|can't|isn't|wouldn't|didn't|keeps|"
                        r"has|is|just)\b[^.!?]*)[.!?]*\s*$", re.IGNORECASE)
# Help asked for at the end ("..., help.", "... please help me").
HELP_ASKED = re.compile(r"(?:[,.!;]|\bplease)\s*(?:please\s+)?help(?:\s+me|\s+us)?(?:\s+please)?"
                        r"\s*[.!?]*\s*$", re.IGNORECASE)
# A complaint asked as a question: "Why is this floor so slippy, do they want us to break our
# necks?", "How am I meant to carry forty balloons on the tram?", "Is there no soap in any of
# these dispensers?": said as what is wrong.
WHY_SO = re.compile(r"^(\W*)why\s+(is|are)\s+((?:the|this|that|these|those|my|our|it)\b[^?,]*?)\s+"
                    r"so\s+([a-z]+)\b[^?]*\?*\s*$", re.IGNORECASE)
HOW_MEANT = re.compile(r"^(\W*)how\s+(?:am\s+i|are\s+we)\s+(?:meant|supposed)\s+to\s+"
                       r"(?!know\b|guess\b|tell\b)([^?.]*?)"
                       r"(?:,?\s+eh)?[?.]*\s*$", re.IGNORECASE)
IS_THERE_NO = re.compile(r"^(\W*)(?:is|are)\s+there\s+no\s+(?!end\b|limit\b)([^?]*?)\?+\s*$",
                         re.IGNORECASE)
COMPLAINED_QUESTIONS = (WHY_SO, HOW_MEANT, IS_THERE_NO)


def _why_so(match: re.Match[str]) -> str:
    """ "Why is this floor so slippy, ...?" -> "this floor is so slippy."; a question about
    something not wrong ("Why is the sky so blue?") stays a question."""
    words = lexicon()
    state = match.group(4).lower()
    if state not in words.negative | words.wrong_states | words.discomfort | \
            set(words.synonyms) | {"long", "slow", "loud", "dear", "expensive", "busy", "dark"}:
        return match.group(0)
    return f"{match.group(1)}{match.group(3)} {match.group(2)} so {match.group(4)}."
# "There's like fifty people waiting in this line": a long queue.
CROWD_WAITING = re.compile(r"\bthere(?:'s|\s+is|\s+are|\s+must\s+be)\s+(?:like\s+|about\s+|"
                           r"at\s+least\s+)?(?:\d+|twenty|thirty|forty|fifty|sixty|a\s+hundred|hundreds\s+of|loads\s+of|"
                           r"dozens\s+of)\s+people\s+(?:waiting|queuing|queueing|in\s+the\s+queue|in\s+"
                           r"front\s+of\s+(?:me|us)|ahead\s+of\s+(?:me|us))\b", re.IGNORECASE)
# "My umbrella gone already": a state said without its "is".
BARE_GONE = re.compile(r"\b(my|me|our)\s+([a-z]{3,})\s+(?=(?:gone|broke|dead|stolen|missing)\b)",
                       re.IGNORECASE)


# "Isn't the frost beautiful on the roses": praise asked, said as praise.
ISNT_IT_LOVELY = re.compile(r"^(\W*)(?:isn't|aren't|is\s+not|are\s+not)\s+((?:the|this|that|these|"
                            r"those|it|my|your|our)\b(?:\s+[a-z]+){0,2}?)\s+(?=(?:so\s+|just\s+|"
                            r"really\s+)?(?:beautiful|lovely|gorgeous|pretty|stunning|amazing|"
                            r"wonderful|magical|cute|adorable|fab|fabulous|brilliant|delicious)\b)",
                            re.IGNORECASE)


# A stretch of time complained of as a whole ("what an evening"); "even" is how the lemmatiser
# reads "evening".
TIME_SPANS = frozenset({"day", "night", "evening", "even", "morning", "afternoon", "week",
                        "weekend", "christmas", "xmas", "today", "tonight", "year", "month"})
# What is said of such a time that names no trouble in it ("going nowhere", "not so good",
# "such bad luck", "you wouldn't believe", "what can I say", "proving rather trying").
VAGUE_SAYING = frozenset({"go", "going", "nowhere", "good", "not", "luck", "bad", "right",
                          "scunner", "believe", "have", "say", "tell", "junk", "peak", "prove",
                          "trying", "try", "rather", "beg", "pardon", "long", "rough", "hard",
                          "tough", "nightmare", "mess", "disaster", "weird", "mad", "one", "so",
                          "such", "what", "hey", "just", "actually", "really", "bit", "quite",
                          "all", "wrong", "total", "complete", "write-off", "downhill",
                          "honestly"})


# The opening of a joke: nothing to learn from ("Knock knock.").
JOKE = re.compile(r"^\W*knock[\s,.!]+knock\b", re.IGNORECASE)
# An apology for something one does, before what is wrong ("Sorry, excuse the sniffing, my
# nose is pouring", "Pardon my French, this queue is a joke"): not the problem itself.
EXCUSING = re.compile(r"(^|,\s*)(?:excuse|pardon|forgive)\s+(?:the|my|all the|all my)\s+"
                      r"(?:\w+\s+){0,2}\w+\s*,\s*(?=\w)", re.IGNORECASE)
AND_NO = re.compile(r"(?i)\b((?:i|i've|i'm|we|we've|we're)\b.*\band) (no \w+(?: \w+)?)\s*([.!?]*)$")
# "You'll end up fainting": what one will end up doing is what will happen ("you'll faint").
END_UP = re.compile(r"\b(will|'ll|might|may|could|would|'d)(\s+)end\s+up\s+([a-z]+)\b",
                    re.IGNORECASE)
# "I end up overpaying", "she always ends up late": what one ends up doing, said now.
END_UP_NOW = re.compile(r"\b(I|you|we|they|he|she|it)(\s+(?:always|often|usually|just|"
                        r"sometimes|normally))?\s+end(s?)\s+up\s+([a-z]+)\b", re.IGNORECASE)
BE_NOW = {"i": "am", "you": "are", "we": "are", "they": "are"}


def _done(match: re.Match[str]) -> str:
    return "has " + DONE[match.group(1).lower()]


# Everyday forms said plainly before the parse, in this order (each pattern says what it reads).
# "the escalator's packed up", "my phone's conked out": a thing that has broken down.
PACKED_UP = re.compile(r"\b((?:the|my|our|this|that|me) (?:[a-z]+ )?[a-z]+)(?:'s| has| have|'ve) "
                       r"(?:packed|conked) (?:up|in|out)\b", re.IGNORECASE)
# "The zip on my dress has bust": "bust" is broken (the tagger takes it for a noun).
BUST = re.compile(r"\b(has|have|'s|'ve|is|are)\s+(?:just\s+)?bust\b", re.IGNORECASE)
# "My bag's leaking brine": the parser reads "bag's" as a possessive before a trouble verb.
TROUBLE_ING = re.compile(r"\b((?:my|the|our|this|that|me|his|her|their) [a-z]+)'s ([a-z]+ing)\b",
                         re.IGNORECASE)


def _is_doing(match: re.Match[str]) -> str:
    """ "My bag's leaking" -> "My bag is leaking", for a verb of things going wrong only (not
    "the baby's changing bag"), and "her hip's playing up"."""
    verb, words = verb_lemma(match.group(2).lower()), lexicon()
    acting_up = verb in ("play", "act") and match.string[match.end():].startswith(" up")
    if verb in words.failures or verb in PAINS or acting_up:
        return f"{match.group(1)} is {match.group(2)}"
    return match.group(0)


# "I've only gone and left the tickets at home": "gone and" says it was a silly mistake.
GONE_AND = re.compile(r"\b(i've|i have|we've|we have|he's|she's)\s+(?:only\s+)?(?:gone|went)"
                      r"\s+and\s+", re.IGNORECASE)
# A dropped "h" ("doing me 'ead in", "I want to go 'ome").
H_DROPPED = re.compile(r"(?<![\w'])'(ead|ome|and|ands|ouse|ot|eart|air|ungry|urt|urts|orrible|"
                       r"elp|ospital|oliday|eck|ell)\b", re.IGNORECASE)
# "This thing is so annoying": "thing" names nothing, as "this" alone does not.
THIS_THING = re.compile(r"\b(this|that) thing(?= (?:is|'s|was)\b)", re.IGNORECASE)
# "Have it netted": having a thing done, said as an order, is getting it done (the parser takes
# "have" for an auxiliary).
HAVE_IT_DONE = re.compile(r"(^|[,;.!]\s*|\bso\s+|\bjust\s+)have\s+(it|them)\s+(?=[a-z]+ed\b)",
                          re.IGNORECASE)
# "That's a problem because I can't hear": the answer to why is what follows "because".
A_PROBLEM_BECAUSE = re.compile(r"^\s*(?:well,?\s+)?(?:that|it|this)(?:'s|\s+is)\s+(?:a\s+)?"
                               r"(?:problem|an\s+issue|bad|a\s+pain)\s+(?=because\b|cos\b)",
                               re.IGNORECASE)
# One's own things, after "me" said for "my" ("in me bag", "at the end of me tether").
MINE = "|".join(("phone", "bag", "coat", "purse", "wallet", "keys?", "car", "tether", "shoes?",
                 "boots?", "glasses", "specs", "ticket", "card", "jumper", "jeans", "trousers",
                 "dress", "shirt", "hat", "scarf", "gloves?", "umbrella", "brolly", "pocket",
                 "pram", "buggy", "bike", "watch", "money", "change", "shopping", "tea", "dinner",
                 "lunch", "drink", "coffee", "tongue"))
# "my nose don't smell nothing": a double negative says it once ("doesn't smell anything").
NOT_NOTHING = re.compile(r"\b(don't|doesn't|didn't|can't|cannot|won't|ain't|couldn't)\s+"
                         r"([a-z]+)\s+nothing\b", re.IGNORECASE)
# "The bus has gone without me": missed it.
GONE_WITHOUT = re.compile(r"\b(?:the|my|our)\s+(?:last\s+)?(bus|train|coach|tram|taxi|ferry|"
                          r"minibus|lift|shuttle)(?:\s+has|'s)?\s+(?:just\s+)?(?:gone|went|left|"
                          r"pulled\s+(?:away|off|out)|driven\s+off|drove\s+off)\s+without\s+"
                          r"(?:me|us)\b", re.IGNORECASE)
# What one asked for, and what one was given instead ("They gave me strawberry but I ordered
# pistachio", "The colour has come out orange, I asked for ash blonde!").
ORDERED = re.compile(r"\b(?:i|we)\s+(?:had\s+|'d\s+|specifically\s+|literally\s+|clearly\s+)?"
                     r"(?:ordered|asked\s+for|paid\s+for|requested|booked)\b", re.IGNORECASE)
GIVEN = re.compile(r"\b(?:gave|given|brought|served|sent|handed)\s+(?:me|us)\b|"
                   r"\b(?:came|come|turned)\s+out\b", re.IGNORECASE)
# Advice passed on ("My daughter told me to put a firm topper on it", "my nan always says you
# should ..."): the advice itself, said as an order.
TOLD_TO = re.compile(r"(^|[.!?]\s+)(?:my|our|the|his|her|a)\s+(?:[a-z-]+\s+){1,3}?(?:always\s+|"
                     r"once\s+|just\s+)?(?:told|tells|advised|advises|said|says|swears|reckons)"
                     r"\s+(?:me\s+|us\s+)?(?:to|(?:that\s+)?(?:I|we|you)\s+should)\s+",
                     re.IGNORECASE)
# "The kettle I bought here last week already leaks": the parser, lost in the relative clause,
# takes "leaks" for a noun; the thing is read without it ("The kettle already leaks").
BOUGHT_IT = re.compile(r"\b(?:the|my|this|that|these|those|our)\s+((?:[a-z-]+\s+){0,2}?[a-z-]+)\s+"
                       r"(I|we)\s+(?:bought|buy|got|ordered|order|hired|rented|picked\s+up)"
                       r"(?:\s+(?:here|there|from\s+you|online|in\s+the\s+sale))?"
                       r"(?:\s+(?:last|this)\s+[a-z]+|\s+yesterday|\s+earlier|\s+today|"
                       r"\s+on\s+[a-z]+day|\s+a\s+(?:week|month|fortnight)\s+ago)?"
                       r"(?=\s+(?:already\s+|just\s+|now\s+|keeps?\s+|has\s+|is\s+|'s\s+)?"
                       r"[a-z]+s\b)", re.IGNORECASE)
# "Can't believe you lot are open tonight": what one can hardly believe is what is said.
CANT_BELIEVE = re.compile(r"(^|[.!?]\s+)(?:i\s+)?(?:just\s+|honestly\s+)?"
                          r"(?:can'?t|cannot|can\s+not)\s+believe\s+(?:that\s+)?"
                          r"(?=(?:you|they|he|she|we|the|my|our|there)\b)", re.IGNORECASE)
# "me phones dead": a "'s" typed without its apostrophe before a wrong state.
BARE_IS = re.compile(r"\b(my|me|our|the)\s+([a-z]{3,})s\s+(?=(?:dead|broken|flat|gone|empty|"
                     r"frozen|stuck|bust|knackered|soaked|ruined|missing|lost|jammed|cracked)\b)",
                     re.IGNORECASE)
# A thing needed by a time, and a wait longer than that ("it'll take two days but I need these
# for tomorrow", "The jewellers want three weeks ... and I need it for Saturday").
NEEDED_BY = re.compile(r"\b(?:I|we)\s+need\s+(?:it|them|these|those|this|that|my\s+\w+)\b.*?"
                       r"\b(?:for|by|before)\s+(?:tomorrow|tonight|saturday|sunday|monday|"
                       r"tuesday|wednesday|thursday|friday|the\s+weekend|christmas|work|school|"
                       r"the\s+morning|my\s+\w+)", re.IGNORECASE)
TAKES_LONG = re.compile(r"\b(?:\d+|two|three|four|five|six|seven|eight|ten|a\s+few|several)\s+"
                        r"(?:days?|weeks?|months?)\b|\bnext\s+(?:week|month)\b|\b(?:three|"
                        r"four|five|six)-week\b", re.IGNORECASE)
# British "I've a splinter", "we've no milk": "have" without "got", read with it.
HAVE_A = re.compile(r"\b(I|we|you|they)'ve\s+(?=(?:a|an|no|some)\s)(?!no\s+(?:idea|clue|time)\b)",
                    re.IGNORECASE)  # not "I've no idea where I am"
# "Ai, is not good": "it" left out, as in Portuguese or Spanish.
PRO_DROP = re.compile(r"(^|[,.!?;]\s+|\bai,?\s+)(is|was)\s+(?=(?:not|very|so|too|really|no|"
                      r"broken|closed|cold|freezing|bad|terrible|horrible)\b)", re.IGNORECASE)
# "give me headache every night": "it" left out before what it does to one; not an order.
PRO_DROP_GIVES = re.compile(r"^(gives?|makes?|giving|making)\s+(me|us)\s+(?=(?:a\s+|such\s+a\s+"
                            r"|bad\s+|terrible\s+)?(?:headaches?|migraines?|sick|ill|dizzy|"
                            r"nauseous|cold|tired|a\s+rash|rash|spots|blisters?|cramps?)\b)",
                            re.IGNORECASE)
# "This is a right rip-off": one word, as the parser reads it best.
RIP_OFF = re.compile(r"\b(an?|right|total|complete|real|proper|such a)\s+rip[- ]off\b",
                     re.IGNORECASE)
# "'Tis, yes.": it is, said the old way.
# "It's from walking round all day", "That's because of the bags": where it came from, said
# as "From walking round all day" (the parser leaves the phrase after "It's" without content).
IT_IS_FROM = re.compile(r"^\s*(?:(?:well|oh|erm|um|i think|probably)\s*,?\s+)?(?:it|that|this)"
                        r"(?:'s|\s+is|\s+was|s)\s+(?:(?:all|probably|just|mostly|definitely)\s+)?"
                        r"(?=from\b|because\s+of\b|cos\s+of\b|due\s+to\b)",
                        re.IGNORECASE)  # not "after": "It's after the jam" (it wants it)
# "My arms ache": the tagger takes a plural part's "ache" for a noun or an adverb.
PLURAL_ACHE = re.compile(r"\b((?:my|his|her|our|their|your|me|me\s+poor|both)\s+(?:\w+\s+)?"
                         r"(?:\w+s|feet|teeth))\s+ache\b", re.IGNORECASE)
# "My hands hurt from carrying all these bags": the parser takes a plural part's "hurt" for a
# participle after a noun; said in the progressive, it is read as the verb it is.
PLURAL_HURT = re.compile(r"\b(?:(makes?|made|making|lets?)\s+)?"
                         r"((?:my|his|her|our|their|your|me|both)\s+(?:\w+\s+)?"
                         r"(?:\w+s|feet|teeth))\s+(hurt|sting|throb|itch|burn)(?=\s+(?:from|after|"
                         r"since|because|so|like|all|really|a\s+lot)\b)", re.IGNORECASE)


# Written out: lemminflect gives "sting" as its own -ing form.
ING = {"hurt": "hurting", "sting": "stinging", "throb": "throbbing", "itch": "itching",
       "burn": "burning"}


def _hurting(match: re.Match[str]) -> str:
    if match.group(1):
        return match.group(0)  # "This wool makes my hands itch like mad": made to, as said
    return f"{match.group(2)} are {ING[match.group(3).lower()]}"


# "If you tell the balloon man he'll make him another one": what to do, and who will help,
# said as advice ("Tell the balloon man, he'll make ..."); not a condition one is in ("If
# you're cold, ...") nor one that leads to trouble for oneself ("If you lose it you'll pay").
IF_YOU_DO = re.compile(r"^\s*(?:(?:well|oh|just|honestly|mate|love)\W+)?if\s+you\s+"
                       r"(?!(?:are|'re|re|feel|get|have|'ve|were|was|be|lose|miss|forget|"
                       r"don't|do not|can't|cannot)\b)"
                       r"(\w+\b.*?),?\s+(he|she|they|someone|somebody|the\s+\w+)"
                       r"('ll|\s+will|\s+can|\s+should)\b", re.IGNORECASE)
# "The creche will give you a spare nappy if you ask at the front desk": the same advice
# with who helps said first.
HELP_IF_YOU = re.compile(r"^\s*((?:he|she|they|someone|somebody|the\s+[\w\s]+?)"
                         r"(?:'ll|\s+will|\s+can)"
                         r"\s+(?:give|help|sort|fix|lend|find|make|get|reset|replace|change|swap|"
                         r"let|show|bring|call|open|do)\b.*?),?\s+if\s+you\s+"
                         r"(?!(?:are|'re|re|feel|get|have|'ve|were|was|be|lose|miss|forget|"
                         r"don't|do not|can't|cannot)\b)(\w.*?)\s*([.!]*)\s*$",
                         re.IGNORECASE)
# "I have no more diapers": none left is none ("no more than ten" is a number).
NO_MORE = re.compile(r"\b(no)\s+more\s+(?!than\b)(?=[a-z])", re.IGNORECASE)
# "..., so it is.", "..., so ye can.": an Irish and Scots tag that only stresses what was said.
SO_IT_IS = re.compile(r",\s*so\s+(?:it|i|ye|you|he|she|we|they)\s+(?:is|am|are|was|were|can|"
                      r"could|do|does|did|will|would|have|has)\s*([.!?]*)\s*$", re.IGNORECASE)
# "Ye can get matches at the newsagent", Black Country "Yow wanna wash them": "you" before a
# verb (not "ye kinda": a yes).
YE = re.compile(r"\b(?:ye|yow)(?=\s+(?:can|could|should|need|have|will|would|must|might|get|"
                r"go|just|want|wanna|know)\b|'ll\b|'re\b|'d\b|'ve\b)", re.IGNORECASE)
# Homophones of speech-to-text and quick typing: "I cant where this jumper" is "wear" (after a
# modal or a negation, before what is worn), "i dont no how to scan" is "know".
WHERE_WEAR = re.compile(r"\b((?:can'?t|cannot|can|could|couldn'?t|will|won'?t|would|wouldn'?t|"
                        r"should|gonna|wanna|i'?ll|not|never)\s+)where\b(?=\s+(?:a|an|the|this|"
                        r"that|these|those|my|your|it|them|one)\b)", re.IGNORECASE)
NO_KNOW = re.compile(r"\b(don'?t|didn'?t|doesn'?t)\s+no\b(?=\s+(?:how|what|where|when|why|which|"
                     r"who|if|whether|anything|anyone|any)\b)", re.IGNORECASE)
# "these samples are to heavy to carry": "to" before a word of how much is "too".
TO_TOO = re.compile(r"\b((?:is|are|was|were|'s|'re|be|feel|feels|got|get|gets|far|way|it)\s+)to"
                    r"(?=\s+(?:heavy|big|small|hot|cold|loud|tight|long|short|expensive|busy|full|"
                    r"late|early|high|low|bright|dark|slow|fast|much|many|tired|young|old|"
                    r"scared|crowded|noisy|sweet|salty|spicy|strong|weak|narrow|wide|steep|"
                    r"stiff|loose|sore|small|little|dear|pricey)\b)", re.IGNORECASE)
# "look at dat mess", "dis is a right scunner", "dey took it": the dialect's "th" said "d".
D_FOR_TH = re.compile(r"\b([dD])(at|is|ere|ey|em|ese|ose)\b(?!['\w])")


def _th(match: re.Match[str]) -> str:
    """ "dat" as "that", "Dey" as "They"."""
    return ("th" if match.group(1) == "d" else "Th") + match.group(2)


# "I'm after running out of wool", "This brolly's after turning itself inside out": the
# Irish "after" perfect, said as "I have just run out", "it has just turned".
AFTER_DOING = re.compile(r"\b(\w+)(?:'m|\s+am|'re|\s+are|'s|\s+is)\s+after\s+(\w+ing)\b",
                         re.IGNORECASE)


def _just_done(match: re.Match[str]) -> str:
    lemma = verb_lemma(match.group(2).lower())
    if lemma is None:
        return match.group(0)
    have = "have" if match.group(1).lower() in ("i", "we", "you", "they") else "has"
    return f"{match.group(1)} {have} just {inflect(lemma, 'VBN')}"


# "No have music book": a learner's "no" before a verb is "I don't" (not "No, have a seat").
NO_VERB = re.compile(r"^\s*no\s+(?=(?:have|got|can|find|know|see|understand|like|work|want|"
                     r"speak)\b(?!\s+(?:a|an|some)\s+(?:seat|look|go|idea)\b))", re.IGNORECASE)
# "Gert annoying, this is.": the verdict said first, as "this is gert annoying".
SAID_FIRST = re.compile(r"^\s*((?:[a-z']+\s+){0,2}[a-z']+),\s+(this|that|it)\s+(is|was)"
                        r"\s*([.!]*)\s*$", re.IGNORECASE)
# "cos of the new shoes", "due to the wind": "because of".
BECAUSE_OF = re.compile(r"(?<![\w'])(?:cos|coz|cuz|'cause|due)\s+(?:of|to)\s+(?=(?:the|my|our|his|"
                        r"her|their|all|this|that|these|those|being|\w+ing)\b)", re.IGNORECASE)
TIS = re.compile(r"(?<![\w'])'tis\b", re.IGNORECASE)
# "My lower back aches": the parser takes "back" for an adverb; hyphened, it is one part.
UPPER_LOWER = re.compile(r"\b(lower|upper)\s+(back|lip|arms?|legs?|jaw|teeth|body|tummy|"
                         r"stomach|abdomen)\b", re.IGNORECASE)
# "It must've fallen out": the modal's "'ve" is "have" (the tagger reads "must've" as a word).
MODAL_HAVE = re.compile(r"\b(must|could|should|would|might|may)'ve\b", re.IGNORECASE)

# "The floor round the water feature is slippy": after a noun, the parser takes "round" for a
# verb; after a verb ("walk round the shops", data/lexicon.yaml `going_round`) it is read right
# and kept as said.
ROUND = re.compile(r"\b([a-z]+) round(?= (?:the|a|an|my|our|your|his|her|their|this|that|"
                   r"these|those)\b)", re.IGNORECASE)


def _around(match: re.Match[str]) -> str:
    word = match.group(1)
    return match.group(0) if word.lower() in lexicon().going_round else f"{word} around"


# "I'm frozen sat by this door", "chilled to the bone stood by the doors": the British
# participle says only where, and the parser takes it for a second verb.
STOOD_BY = re.compile(r"\b((?:i'm|i\s+am|we're|we\s+are|he's|she's|they're|you're)\b[^,.!?;]{0,40}?"
                      r"\b([\w']+)) (?:stood|sat|standing|sitting) (?=(?:by|at|in|near|next|"
                      r"outside|under|around|round|on|here|there)\b)", re.IGNORECASE)


def _where_only(match: re.Match[str]) -> str:
    # after a word that makes it the verb ("I've sat here", data/lexicon.yaml `standing`)
    return match.group(0) if match.group(2).lower() in lexicon().standing else \
        f"{match.group(1)} "


# "What I do is scrub the dark bits", "What you want to do is ...": the way, said as a cleft.
WHAT_I_DO = re.compile(r"^\s*what\s+(?:(?:i|you|we|i'd|you'd)\s+(?:do|did|would\s+do|'d\s+do|"
                       r"should\s+do|need\s+to\s+do|want\s+to\s+do|have\s+to\s+do|"
                       r"always\s+do|usually\s+do)|(?:works|helps|worked|helped)(?:\s+for\s+"
                       r"(?:me|us)|\s+best|\s+me)?)\s+is\s+(?:to\s+|just\s+)?", re.IGNORECASE)
# "If you go up to the café on the top floor it's much quieter": going there is the way.
IF_YOU_GO = re.compile(r"^\s*if\s+you\s+((?:go|head|pop|nip|move|sit|stand|wait)\b[^,]*?),?\s+"
                       r"(?:it'?s|it\s+is|it'll\s+be|it\s+will\s+be)\s+(?:much\s+|a\s+lot\s+|"
                       r"way\s+|loads\s+|far\s+)?(?:[a-z]+er|better)\b[^,.!?]*([.!?]*)\s*$",
                       re.IGNORECASE)
# Scots "nae" and "ower": "it'll nae go in", "nae cash", "ower big" are "not", "no", "too".
NAE_VERB = re.compile(r"\b((?:'ll|will|can|could|would|should|do|does|did|is|'s|are|'re|am|'m|"
                      r"was|were|have|has)\s+)nae\b", re.IGNORECASE)
NAE = re.compile(r"\bnae\b(?=\s+[a-z])", re.IGNORECASE)
OWER = re.compile(r"\bower\s+(?=(?:big|wee|small|heavy|hot|cold|long|short|far|much|many|dear|"
                  r"tight|loud|busy|full|late|early)\b)", re.IGNORECASE)
# "..., so I swapped it for a charged one", "..., so now I always eat first": what the speaker
# did about it; not what befell them ("so I'm late", "so I can't", "so I had to walk").
# "The food will taste of metal, so scrub it with steel wool": what it leads to, and what to do;
# after a condition ("When it snows, ..., so wear boots") it is a lesson (nlp/oneshot.py).
CONDITION_FIRST = re.compile(r"\b(?:when|whenever|if|as\s+soon\s+as|once)\b", re.IGNORECASE)
SO_DO = re.compile(r"^(?P<cause>.*?\w)\s*,?\s+so\s+(?:just\s+|then\s+|always\s+)?(?!(?:be|do|have|"
                   r"get|let|make|keep|go|say|see|that|what|much|many|far|yeah|yes|no|basically)\b)"
                   r"(?P<verb>[a-z]+)\b(?P<rest>[^.!?]*)[.!]*\s*$", re.IGNORECASE)
SO_I_DID = re.compile(
    r"^(?P<cause>.*?\w)\s*,?\s+so\s+(?:now\s+)?(?:i|we)\s+(?:always\s+|just\s+|usually\s+|"
    r"then\s+|now\s+)?(?!(?:can|could|couldn't|can't|cannot|won't|will|'ll|'m|am|was|were|have|"
    r"had|'ve|'d|need|must|might|may|would|should|get|got|feel|felt|keep|kept|end|lose|lost|"
    r"miss|missed|don't|didn't|do|did|never|think|thought|guess|reckon|know|knew|suppose|hope|"
    r"wonder|look|looked|seem|seemed|nearly|almost|wanted|want|wish|had)\b)"
    r"(?P<verb>[a-z]+)\b(?P<rest>[^.!?]*)[.!]*\s*$", re.IGNORECASE)
# "A rabbit bit him": the tagger takes "bit" before its object for a noun.
BIT = re.compile(r"(?<!\ba\s)(?<!\bA\s)\bbit(?=\s+(?:him|her|me|us|them|my|his|our|their|your)\b)")
# Keys that name nothing: a trouble said with only these is a complaint to ask about.
VAGUE = frozenset({"same", "thing", "stuff", "way", "lot", "much", "bit", "everything",
                   "something", "this", "that", "it", "the", "one", "annoy", "bother", "bug",
                   "irritate", "time", "every", "single", "plenty", "loads", "lots", "right"})
# "Pardon?", "Sorry?" before an answer: the question was not heard at first.
REPEAT_ASKED = re.compile(r"^\W*(?:pardon(?:\s+me)?|sorry|what|eh|huh|come\s+again|you\s+what|"
                          r"excuse\s+me)\W*$", re.IGNORECASE)
# "Oh no, what a day, honest.": a word at the end that only vouches for what was said.
HONEST_END = re.compile(r",\s*(?:honest|i swear)\s*([.!?]*)\s*$", re.IGNORECASE)
# "..., but that's half the fun", "..., but it's so worth it": a trouble taken gladly.
WORTH_IT = re.compile(r"\bbut\s+(?:that's|that\s+is|it's|it\s+is|it\s+was|that\s+was|"
                      r"they're|they\s+are|i\s+love\s+it,?)\s+(?:all\s+)?(?:half\s+the\s+fun|"
                      r"part\s+of\s+the\s+fun|the\s+fun\s+of\s+it|(?:so\s+|totally\s+|well\s+|"
                      r"definitely\s+|absolutely\s+)?worth\s+it)\b|,\s*(?:that's|that\s+is|it's|"
                      r"it\s+is)\s+the\s+(?:whole\s+)?point\b", re.IGNORECASE)
# "Why not ask at the desk?", "How about asking the staff?": a way to solve it, asked.
WHY_NOT = re.compile(r"^\s*why\s+not\s+(?=[a-z])", re.IGNORECASE)
HOW_ABOUT = re.compile(r"^\s*(?:how|what)\s+about\s+(\w+ing)\b", re.IGNORECASE)


def _done_as_told(match: re.Match[str]) -> str:
    lemma = verb_lemma(match.group(1).lower())
    return lemma if lemma else match.group(0)


# "..., that's what I'd do.": a tag that vouches for the way said before it.
WHAT_ID_DO = re.compile(r",?\s*(?:that's|that\s+is|that\s+was)\s+what\s+(?:i'd|i\s+would|i|"
                        r"we'd|we)\s*(?:do|did|'d\s+do)?\s*([.!]*)\s*$", re.IGNORECASE)

def _bare_is(match: re.Match[str]) -> str:
    """ "me phones dead" -> "me phone's dead"; "my glasses broken" stays."""
    word = match.group(2)
    if not is_known_word(word.lower()) or is_known_word(word.lower() + "s") and \
            not getAllLemmas(word.lower() + "s").get("NOUN"):
        return match.group(0)
    return f"{match.group(1)} {word}'s "


def _said_once(match: re.Match[str]) -> str:
    """A stammer's first saying goes: words said twice ("put a, put a pop filter"), or one word
    said twice where a sentence starts ("The, the microphone"); not "where am I, I don't know"."""
    said = match.group(1)
    before = match.string[:match.start()].rstrip()
    if " " in said.strip() or not before or before[-1] in ".!?,;":
        return ""
    return match.group(0)


def _mine(match: re.Match[str]) -> str:
    """ "The fabric I bought here has shrunk" -> "My fabric has shrunk": what one bought is
    one's own; before a bare verb the determiner stays ("The kettle already leaks": after "my"
    the parser takes "leaks" for a noun)."""
    said = match.group(0).split()[0]
    after = match.string[match.end():].split()[:1]
    if not after or after[0].lower() not in ("has", "have", "is", "are", "'s", "keeps", "keep",
                                             "was", "won't", "doesn't", "isn't"):
        return f"{said} {match.group(1)}"
    owner = "our" if match.group(2).lower() == "we" else "my"
    return f"{owner.capitalize() if said[0].isupper() else owner} {match.group(1)}"


def _it_gives(match: re.Match[str]) -> str:
    """ "give me headache" -> "it gives me headache"."""
    verb = match.group(1).lower()
    said = {"give": "gives", "make": "makes", "giving": "is giving", "making": "is making"}
    return f"it {said.get(verb, verb)} {match.group(2)} "


PLAIN_FORMS: tuple[tuple[re.Pattern[str], str | Callable[[re.Match[str]], str]], ...] = (
    (ONLY_GOT, r"\1 haven't got enough money\2"), (WILL_CLITIC, r"\1 will"), (BEST_BET, ""),
    (EXCUSING, r"\1"), (LOOK_HERE, ""), (HARD_TO, r"\1I can't "), (USED_TO, r"\1 fine with "),
    (DON_DONE, _done), (PACKED_UP, r"\1 is broken"), (BUST, r"\1 broken"), (TROUBLE_ING, _is_doing),
    (GONE_AND, r"\1 accidentally "), (H_DROPPED, r"h\1"),
    (THIS_THING, r"\1"), (HAVE_IT_DONE, r"\1get \2 "), (UPPER_LOWER, r"\1-\2"),
    (A_PROBLEM_BECAUSE, ""), (TIS, "it is"), (NOT_NOTHING, r"\1 \2 anything"),
    (GONE_WITHOUT, r"I've missed the \1"), (PRO_DROP, r"\1it \2 "),
    (RIP_OFF, r"\1 ripoff"), (MODAL_HAVE, r"\1 have"), (IT_IS_FROM, ""),
    (PLURAL_ACHE, r"\1 are aching"), (PLURAL_HURT, _hurting), (BECAUSE_OF, "because of "),
    (IF_YOU_DO, r"\1, \2\3"), (SAID_FIRST, r"\2 \3 \1\4"),
    (HELP_IF_YOU, r"\2, \1\3"), (NO_MORE, r"\1 "),
    (SO_IT_IS, r"\1"), (YE, "you"), (AFTER_DOING, _just_done), (NO_VERB, "I don't "),
    (TO_TOO, r"\1too"), (WHERE_WEAR, r"\1wear"), (NO_KNOW, r"\1 know"), (D_FOR_TH, _th),
    (ROUND, _around), (STOOD_BY, _where_only),
    (WHAT_I_DO, ""), (IF_YOU_GO, r"\1\2"), (WHAT_ID_DO, r"\1"), (WHY_NOT, ""),
    (HOW_ABOUT, _done_as_told),
    (HONEST_END, r"\1"), (NAE_VERB, r"\1not"), (NAE, "no"), (OWER, "too "),
    (BIT, "did bite"), (HAVE_A, r"\1've got "), (TOLD_TO, r"\1"),
    (PRO_DROP_GIVES, _it_gives), (BOUGHT_IT, _mine), (CANT_BELIEVE, r"\1"),
    (BARE_IS, _bare_is), (CROWD_IS, r"\1 is "), (NOBODY_AT, "there are no staff "),
    (GONE_PERSON, r"\1\2 lost"), (ALL_GONE, _none_left), (NOTHING_LEFT, r"\1 none left"),
    (MORE_THAN_I_HAVE, _more_than_i_have), (SOMEONE_ELSES, r"\1 \2 the wrong"),
    (NOW_GONE, _now_gone),
    (WONT_WANT, r"\1 won't"),
    (LL_NO, r"\1 not"), (DA, "the"), (NO_CAN, r"\1 can't"), (STAY_IS, r"\1 is "),
    (PAU, "is closed"), (FORGIVE_ME, ""), (CLIPPED_NT, r"\1't"), (THERE_DOING, _thing_doing),
    (SOMETHING_WRONG, lambda m: f"{m.group(1) or m.group(2)} is "),
    (GAVE_NO, _gave_none), (WHY_SO, _why_so), (HOW_MEANT, r"\1I can't \2."),
    (IS_THERE_NO, r"\1There is no \2."), (CROWD_WAITING, "the queue is too long, there are people"),
    (BARE_GONE, r"\1 \2 is "), (ISNT_IT_LOVELY, r"\1\2 is "))


def _ended_up(match: re.Match[str]) -> str:
    """ "'ll end up fainting" -> "'ll faint", "'ll end up soaked" -> "'ll be soaked"; the
    words as they were when the next word is neither."""
    word = match.group(3).lower()
    verb = verb_lemma(word) if word.endswith("ing") else None
    if verb:
        return f"{match.group(1)}{match.group(2)}{verb}"
    if word == "with":  # "I'll end up with a blister": I'll have one
        return f"{match.group(1)}{match.group(2)}have"
    if _a_state(word):
        return f"{match.group(1)}{match.group(2)}be {match.group(3)}"
    return match.group(0)


def _ended_up_now(match: re.Match[str]) -> str:
    """ "I end up overpaying" -> "I overpay", "she ends up late" -> "she is late"."""
    subject, often, third, word = match.group(1), match.group(2) or "", match.group(3), \
        match.group(4).lower()
    verb = verb_lemma(word) if word.endswith("ing") else "get" if word == "with" else None
    if verb:  # "I end up with blisters": I get them
        said = getInflection(verb, "VBZ")[0] if third and getInflection(verb, "VBZ") else verb
        return f"{subject}{often} {said}"
    if _a_state(word):
        return f"{subject} {BE_NOW.get(subject.lower(), 'is')}{often} {match.group(4)}"
    return match.group(0)


def _a_state(word: str) -> bool:
    """A word that says a state one can end up in ("late", "soaked", "in hospital")."""
    lemmas = getAllLemmas(word)
    return word in ("in", "at", "on", "back", "without") or "ADJ" in lemmas or (
        word.endswith(("ed", "en")) and "VERB" in lemmas)


ALL_THEM = re.compile(r"\ball them (?!(?:are|were|is|was|have|had|do|did|will|can|could|would|"
                      r"and|or|but|up|out|back|off|in|on)\b)(?=[a-z]{3,})", re.IGNORECASE)
# How food or drink tastes or smells when something is wrong with it.
OFF_TASTE = frozenset({"funny", "off", "weird", "strange", "odd", "dodgy", "metallic", "sour",
                       "musty", "wrong", "rank", "mouldy", "stale", "burnt"})
# "I forget my pen": a learner's present for "I forgot my pen".
FORGET_MY = re.compile(r"\b(i|we)\s+forget\s+(?=(?:my|our|the)\b)", re.IGNORECASE)
# "I need a wee", "bursting for a pee": the toilet ("wee" alone is also Scots for small).
A_WEE = re.compile(r"\b(needs?|needing|needed|for)\s+a\s+(?:wee|pee|piddle|widdle|wazz)\b",
                   re.IGNORECASE)
# "Them flashing lights are giving me a migraine": "them" opening a subject is "those".
THEM_THINGS = re.compile(r"^(\s*)them\s+(?=[a-z]+(?:\s+[a-z]+)?\s+(?:are|were|keep|have|"
                         r"'re|won't|don't|aren't|never)\b)", re.IGNORECASE)
SUBJECT_PRONOUNS = {"i": "do", "you": "do", "we": "do", "they": "do", "he": "does",
                    "she": "does", "it": "does"}
DETERMINERS = frozenset({"the", "this", "that", "my", "our", "your", "his", "her", "their"})


# "Me fingers are proper tacky", "I'm well dehydrated": British "proper" and "well" after a
# linking verb are "really" (the tagger takes them for the state).
PROPER = re.compile(r"\b(am|is|are|was|were|'m|'s|'re|feel|feeling|feels|look|looks|got|"
                    r"get|getting) (?:proper|well) (?!(?:thanks|thank|ta|cheers|and|but|enough|"
                    r"off|out|in|up|on)\b)(?=[a-z])", re.IGNORECASE)


def plain_not(text: str) -> str:
    """ "the machine it not give me ticket" said as "the machine does not give me ticket": a
    "not" straight after its subject, as people new to English say it, gets its "do"."""
    words = text.split(" ")
    for i in range(1, len(words) - 1):
        if words[i].lower() != "not":
            continue
        subject, verb = words[i - 1].lower(), words[i + 1].lower().strip(",.!?")
        lemmas = getAllLemmas(verb)
        if lemmas.get("VERB") != (verb,) or "ADJ" in lemmas:
            continue
        if subject in SUBJECT_PRONOUNS:
            do = SUBJECT_PRONOUNS[subject]
            if i >= 3 and words[i - 3].lower() in DETERMINERS and subject in ("it", "he", "she"):
                return plain_not(" ".join([*words[:i - 1], do, *words[i:]]))  # "the machine it"
            return plain_not(" ".join([*words[:i], do, *words[i:]]))
        if subject.isalpha() and i >= 2 and words[i - 2].lower() in DETERMINERS:
            return plain_not(" ".join([*words[:i], "does", *words[i:]]))  # "my card not work"
    return text


# What one says of an idea one has just taken back.
DISMISSED = (r"(?:that'?s|that is|it'?s|it was|that was)\s+(?:a\s+|an\s+)?(?:\w+\s+)?"
             r"(?:idea|wrong|silly|stupid|daft|rubbish|nonsense|mad)")


# A groan after what was said ("This line is so long, ugh."): the parser makes it the head.
GROAN = re.compile(r"[,;]\s*(?:ugh+|u+rgh+|argh+|sigh|meh|pfft|ffs)\s*([.!?]*)\s*$", re.IGNORECASE)
# Bad words that slang makes praise, when said of a thing ("These trainers are sick!").
SLANG_PRAISE = frozenset({"sick", "insane", "mental", "wicked", "mad", "nuts", "unreal", "killer",
                          "banging", "lush", "lit", "peng", "sinful", "naughty"})
# Words people use in jest, which laughter turns into a question ("I'm starving lol").
HYPERBOLE = frozenset({"die", "dying", "died", "dead", "kill", "killing", "killed", "murder",
                       "murdering", "insane", "death", "destroyed", "thrashed", "slaughtered",
                       "annihilated", "murdered"})
# Emoji of laughter, which say "joking" as "haha" does.
# Delight: what is said with it is good news ("omg just got the last one in my size 😍").
GLAD_EMOJI = frozenset("\U0001F60D\U0001F970\U0001F929\U0001F389\U0001F973\U0001F64C")
LAUGHING_EMOJI = frozenset("\U0001F602\U0001F923\U0001F606\U0001F639\U0001F480")  # 💀: "I'm dead"
# An eye-roll: exasperation at a trouble, sarcasm in advice ("just power through it 🙄").
EYE_ROLL = frozenset("\U0001F644")
# Emoji of distress (crying, weary, anguished, fearful, frowning): dismay without words.
SAD_EMOJI = frozenset("\U0001F62D\U0001F629\U0001F622\U0001F62B\U0001F61E\U0001F616"
                      "\U0001F623\U0001F631\U0001F641\U0001F61F\u2639\U0001F625\U0001F630")
# Terms of address that mean nothing else at the end of an utterance ("sick bro").
BARE_ADDRESS = ("bro", "dude", "fam", "hun", "babe", "luv")
SHOUTED = re.compile(r"\b[A-Z][A-Z']*[A-Z]\b")
# Contractions typed without their apostrophe ("ive", "dont", "cant"): read as written with it.
# Only forms that are not English words of their own ("ill", "were", "its" stay as they are).
BARE_CONTRACTIONS = {
    "ive": "I've", "im": "I'm", "dont": "don't", "cant": "can't", "wont": "won't",
    "didnt": "didn't", "doesnt": "doesn't", "isnt": "isn't", "arent": "aren't",
    "wasnt": "wasn't", "werent": "weren't", "havent": "haven't", "hasnt": "hasn't",
    "couldnt": "couldn't", "shouldnt": "shouldn't", "wouldnt": "wouldn't", "youre": "you're",
    "theyre": "they're", "thats": "that's", "whats": "what's",
    "youve": "you've", "weve": "we've", "theyve": "they've", "theres": "there's",
    "shes": "she's", "hes": "he's", "itll": "it'll", "youll": "you'll", "theyll": "they'll",
    "wouldve": "would've", "couldve": "could've", "shouldve": "should've", "aint": "ain't",
    # Scots: "I cannae get him tae stop"
    "cannae": "can't", "canna": "can't", "dinnae": "don't", "didnae": "didn't",
    "wouldnae": "wouldn't", "isnae": "isn't", "doesnae": "doesn't", "wasnae": "wasn't",
    "havnae": "haven't", "havenae": "haven't", "tae": "to", "oot": "out", "stannin": "standing",
    "willnae": "won't", "couldnae": "couldn't", "shouldnae": "shouldn't", "hasnae": "hasn't",
    "dinna": "don't", "didna": "didn't", "wouldna": "wouldn't", "couldna": "couldn't",
    # Geordie: "I cannit read the price tags", "it divvent work"
    "cannit": "can't", "divvent": "don't",
    "pls": "please", "plz": "please",
    # text speak: "wat time does the bowling shut", "shes rly pale"
    "wat": "what", "wot": "what", "rly": "really", "ppl": "people", "rn": "right now",
    "summat": "something", "outta": "out of",
    # "if ur phone is nearly dead u cant get a lift", "my eyebrows r uneven"
    "u": "you", "ur": "your", "r": "are", "b4": "before",
}
# "ill" where a clause starts, before a verb, is "I'll" typed bare ("ill lose my essay"); not
# "ill with flu", "ill people".
BARE_ILL = re.compile(r"(^|[.,!?;]\s*|\b(?:and|so|cos|coz|because|then|or|but|otherwise)\s+)"
                      r"ill\s+(?!with\b|health\b|effects?\b|people\b|patients?\b|in\b|at\b)",
                      re.IGNORECASE)
# "id just grab a bottle of water": "id" before what one would do is "I'd" ("my id card" stays).
BARE_ID = re.compile(r"(^|[.,!?;]\s*|\b(?:and|so|cos|but|honestly|personally|myself|tbh)\s+)"
                     r"id\s+(?=(?:just|probably|definitely|prob|rather|say|go|get|try|ask|buy|"
                     r"take|grab|use|put|pop|wear|love|like|prefer|recommend|suggest|bring|head|"
                     r"call|sit|have)\b)", re.IGNORECASE)
# "n" typed for "and" between two words, in lower case ("phone on 1% n i need to ring my mum");
# not "the N bus", "n/a".
# A word written with a hyphen that is one word without it ("light-headed", "ear-muffs").
HYPHENED = re.compile(r"\b([a-z]{2,})-([a-z]{2,})\b", re.IGNORECASE)


def _one_word(match: re.Match[str]) -> str:
    joined = match.group(1) + match.group(2)
    return joined if is_known_word(joined.lower()) else match.group(0)


# The Black Country "am" for "are" after a plural ("me feet am killin' me").
THEY_AM = re.compile(r"\b((?:my|our|the)\s+[a-z]+s|feet|teeth)\s+am\b", re.IGNORECASE)
# A dropped "g" written with an apostrophe ("killin' me", "waitin'"); and the Black Country
# "cor" for "can't" ("I cor find me car keys").
G_DROPPED = re.compile(r"\b([a-z]{2,})in'(?=[\s,.!?]|$)", re.IGNORECASE)
COR = re.compile(r"\b(I|we|you|they|he|she)\s+cor\b", re.IGNORECASE)
# Scots and Northern "ah" for "I" before a contracted verb ("Ah've", "Ah'm"); not "Ah, ...".
AH_I = re.compile(r"\bah(?='(?:ve|m|d|ll)\b)", re.IGNORECASE)


def _g_back(match: re.Match[str]) -> str:
    word = match.group(1) + "ing"
    return word if is_known_word(word.lower()) else match.group(0)


# A stammer written out ("I c-c-can't find the b-book"): the repeated start of a word goes.
STAMMER = re.compile(r"\b(?:([a-z]{1,3})-)+(?=\1[a-z'])", re.IGNORECASE)
# Words said twice over a stammer ("The, the microphone keeps popping", "put a, put a pop
# filter in front of it"): the first time goes.
SAID_TWICE = re.compile(r"\b((?:[a-z']+\s+){0,2}[a-z']+),\s+(?=\1\b(?!')\s+[a-z])",
                        re.IGNORECASE)  # not "Can, can.", a yes said twice
BARE_AND = re.compile(r"(?<=[\w%]) n (?=[a-z])")
# "its" before a word no noun follows it with is "it's" typed bare ("its not too loud", "its
# so cold"); "its wheel" stays.
BARE_ITS = re.compile(r"\bits\s+(?=(?:not|so|too|really|very|just|getting|gone|been|always|"
                      r"never|a|an|like|literally|absolutely|freezing|boiling|raining|pouring)\b)",
                      re.IGNORECASE)
# Words that make "I think" after them part of a question ("what do I think").
ASKING_END = re.compile(r"\b(?:do|did|does|would|should|could|can|will|why|what|how)\W*$",
                        re.IGNORECASE)
# A sound or an action written between asterisks ("I've got hiccups *hic*"): not words.
ACTED = re.compile(r"\*[^*\s][^*]{0,30}\*")
BARE = re.compile(r"\b(" + "|".join(BARE_CONTRACTIONS) + r")\b", re.IGNORECASE)
# Emoji and other pictographs say how one feels, not what about: they are not words.
PICTOGRAPHS = frozenset({"So", "Sk", "Co", "Cs"})
VARIATION = re.compile("[\u200d\ufe0e\ufe0f\U0001f3fb-\U0001f3ff]")


def _with_apostrophe(match: re.Match[str]) -> str:
    if match.group(0) in ("U", "R", "Ur", "UR"):
        return match.group(0)  # "the U block", "Level R": letters, not texting
    word = BARE_CONTRACTIONS[match.group(0).lower()]
    if match.group(0)[0].isupper() and not word.startswith("I"):
        word = word[0].upper() + word[1:]
    return word


def unshout(text: str) -> str:
    """Words written in capitals read as plain words: "I'M FREEZING" -> "I'm freezing"."""
    def lower(match: re.Match[str]) -> str:
        word = match.group(0).lower()
        if "'" not in word and not is_known_word(word):
            return match.group(0)  # an acronym ("ATM") stays as it is
        return "I" + word[1:] if word.startswith("i'") else word
    return SHOUTED.sub(lower, text)


PICTURE = "\ue000"  # where an emoji was, while the text is cleaned
BETWEEN_WORDS = re.compile(rf"(\w+)\s*{PICTURE}+\s*(?=[A-Za-z])")
# Words after which an emoji stands for a word, not a break ("the 🚗 is broken").
LEADING_WORDS = frozenset({"the", "a", "an", "my", "your", "our", "his", "her", "their", "this",
                           "that", "of", "to", "in", "on", "at", "for", "with", "and", "or"})


def _clause_break(match: re.Match[str]) -> str:
    word = match.group(1)
    return f"{word} " if word.lower() in LEADING_WORDS else f"{word}, "


def clean(text: str, limit: int) -> tuple[str, bool]:
    """Drop control characters, fold white space, cut at `limit` characters on a word boundary."""
    text = unshout(VARIATION.sub("", text.translate(TYPOGRAPHIC)))
    text = "".join(" " if unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp") else
                   PICTURE if unicodedata.category(ch) in PICTOGRAPHS else ch for ch in text)
    # An emoji between two clauses ends the first: "my nail just broke off 😭 it's all jagged".
    text = BETWEEN_WORDS.sub(_clause_break, text).replace(PICTURE, "")
    text = BARE_AND.sub(" and ", BARE.sub(_with_apostrophe, STAMMER.sub("", text)))
    text = SAID_TWICE.sub(_said_once, text)
    text = BARE_ITS.sub("it's ", BARE_ILL.sub(r"\1I'll ", text))
    text = BARE_ID.sub(r"\1I'd ", text)
    text = COR.sub(r"\1 can't", G_DROPPED.sub(_g_back, text))
    text = AH_I.sub("I", text)  # Scots "Ah've left ma specs": "I've"
    text = correct(HYPHENED.sub(_one_word, text))
    text = " ".join(ACTED.sub(" ", text).split()) or " ".join(text.split())  # "*hic*"
    if len(text) <= limit:
        return text, False
    cut = text[:limit]
    return (cut.rsplit(" ", 1)[0] if " " in cut else cut), True


def _pieces(doc: Doc) -> list[Span]:
    """The utterance cut at its stops and commas, without the punctuation."""
    pieces: list[Span] = []
    start = 0
    for token in [*doc, None]:
        if token is None or token.is_punct and token.text in ",;.!?-–…":
            end = token.i if token is not None else len(doc)
            if end > start:
                pieces.append(doc[start:end])
            start = end + 1
    return [p for p in pieces if any(not t.is_punct for t in p)]

# Verbs that take two objects: "give me hand cream" is no "my" ("burnt me thumb" is).
TWO_OBJECTS = "give|gave|get|got|pass|show|bring|brought|buy|bought|make|made|hand|lend|send|" \
    "sent|find|found|let|tell|told|offer|leave|left|want|need|is|are|was|were|to|for|owe|owed|" \
    "cost|charge|charged|pay|paid|save|saved|bet|win|won|wish|ask|asked|teach|taught|throw|" \
    "threw|cook|cooked|fetch|fetched|pour|poured|call|called"

# What one may be dizzy, shaking or bursting with and be glad: "dizzy with excitement".
JOY = frozenset({"excitement", "joy", "happiness", "delight", "pride", "anticipation", "glee",
                 "laughter", "exhilaration", "thrill", "thrills", "giggles", "love"})


def _with_joy(clause: Clause) -> bool:
    """ "My son is dizzy with excitement": a state that comes of joy is no trouble."""
    head = clause.head
    if head is None:
        return False
    states = [head, *(c for c in head.children if c.dep_ in ("acomp", "oprd"))]
    return any(c.dep_ == "prep" and c.lower_ == "with" and any(
        o.dep_ == "pobj" and o.lemma_.lower() in JOY for o in c.children)
        for s in states for c in s.children)

# Moods that, denied with nothing more, complain of it all ("I'm not happy, me.").
MOODS = frozenset({"happy", "pleased", "impressed", "amused", "chuffed", "thrilled", "satisfied",
                   "glad", "content", "best"})


def _displeased(clause: Clause) -> bool:
    """ "I'm not happy.", "Not impressed, me.": a mood of one's own denied, of nothing
    named ("I'm not happy with this coat" names what)."""
    head = clause.head
    if head is None or not clause.negated or clause.modality is not None or \
            clause.subject not in ("i", "we", None):
        return False
    mood = head if head.lower_ in MOODS else next(
        (c for c in head.children if c.dep_ == "acomp" and c.lower_ in MOODS), None)
    return mood is not None and not any(
        c.dep_ in ("prep", "xcomp", "ccomp", "advcl", "dobj") for t in {head, mood}
        for c in t.children)

# Words that say no: never a piece that says nothing ("No, thanks.").
NAYS = frozenset({"no", "nope", "nah", "not", "never", "nay"})
# Parts of speech that add nothing to a yes: "Yes, there is.", "Yes, it is, since you ask."
ECHO_POS = frozenset({"PRON", "AUX", "DET", "PART", "CCONJ", "SCONJ", "ADP", "INTJ"})

# How a leading sound or filler may hang on the sentence without being read as part of it.
LOOSE_DEPS = frozenset({"intj", "discourse", "punct", "advmod", "cc", "neg", "dep"})


def _tangled(doc: Doc, start: int) -> bool:
    """True when the parser took a leading filler into the sentence after it: as its head
    ("Och" the root of "Och, just pull it hard") or as one of its parts ("Meh" the subject of
    "rub" in "Meh, rub a pencil on the teeth")."""
    return any(t.is_alpha and (t.dep_ == "ROOT" and any(c.i >= start for c in t.children) or
                               t.head.i >= start and t.dep_ not in LOOSE_DEPS)
               for t in doc[:start])


class SemanticAnalyser:
    """Turns text into an `Analysis` with the spaCy pipeline and the patterns under data/."""

    def __init__(self, nlp: Language) -> None:
        self.nlp = nlp
        self.lexicon = lexicon()
        # What is bad to have: ailments, pests and a place's hassles (read once, not per clause).
        self._troubles = self.lexicon.ailments | self.lexicon.pests | self.lexicon.hassles
        self._phrases = PhraseMatcher(nlp.vocab, attr="LOWER")
        for kind, phrases in {**self.lexicon.answers, **self.lexicon.social}.items():
            self._phrases.add(kind, [nlp.make_doc(p) for p in phrases])
        # Padding: words around an answer or a formula that add nothing to it.
        self._padding = PhraseMatcher(nlp.vocab, attr="LOWER")
        for label in ("fillers", "softeners", "acknowledgements", "address"):
            self._padding.add(label, [nlp.make_doc(p) for p in getattr(self.lexicon, label)])
        self._questions = Matcher(nlp.vocab, validate=True)
        questions = patterns("questions")
        for label, pattern in questions:
            self._questions.add(label, [pattern])
        self._asking = Anchors(pattern for _, pattern in questions)  # else skip the Matcher
        self.screen = screen_for(nlp)
        self.idioms = IdiomReader(nlp)
        # Laughter is read as a mood, not as words of the concept ("My hubby is famished lol").
        laughs = "|".join(re.escape(word) for word in sorted(self.lexicon.laughter))
        self._laughter = re.compile(rf"\b(?:{laughs})\b", re.IGNORECASE)
        dismay = "|".join(re.escape(p) for p in sorted(self.lexicon.dismay, key=len, reverse=True))
        self._dismay_words = re.compile(rf"\b(?:{dismay})\b")
        # A hedge after what was said ("because of the new washing powder I think").
        hedges = "|".join(re.escape(p) for p in sorted(self.lexicon.softeners, key=len,
                                                       reverse=True) if p.startswith("i "))
        self._hedge_after = re.compile(rf"(?<=\w)[\s,]+(?:{hedges})\s*([.!?]*)\s*$",
                                       re.IGNORECASE) if hedges else None
        asides = "|".join(re.escape(word) for word in sorted(self.lexicon.asides))
        self._asides = re.compile(rf"[\s,]*\b(?:{asides})\b", re.IGNORECASE) if asides else None
        # A term of address closing the utterance: after a comma, or one that is only that.
        called = "|".join(re.escape(p) for p in sorted(self.lexicon.address, key=len,
                                                        reverse=True))
        self._addressed = re.compile(
            rf"(?:\s*,\s*(?:{called})|(?<!\bmy)(?<!\bthe)(?<!\ba)(?<!\byour)(?<!\bour)"
            rf"\s+(?:{'|'.join(BARE_ADDRESS)}))\s*([.!?]*)\s*$", re.IGNORECASE)
        # ... and between commas, in the middle ("I'm bricking it, bruv, I've got ...").
        self._addressed_between = re.compile(rf",\s*(?:{called})\s*,", re.IGNORECASE)
        # ... and opening it before a comma ("Dude, the e-bike battery died").
        self._addressed_first = re.compile(rf"^\s*(?:{called})\s*,\s*(?=\w)", re.IGNORECASE)
        # "me mam", "me dad": "me" for "my" before the name of someone close.
        kin = "|".join(re.escape(p) for p in sorted(
            self.lexicon.people | self.lexicon.body | self.lexicon.pets,
            key=len, reverse=True))  # "me ankles", "ma dog"
        self._dialect_my = re.compile(
            rf"(?:(?<=^)|(?<=[,.!?;] )|(?<=\band )|(?<=\bbut ))(?:m[ea]\s+(?=(?:{kin})\b|"
            # "me phone's banjaxed", "me case weighs a ton"
            r"(?!(?:and|or|too|neither)\b)\w+(?:'s|\s+is|\s+are|\s+am|\s+has|\s+have)\b)"
            r"|me\s+(?=(?!(?:and|or|too|neither)\b)\w+\s+[a-z]+s\b)"
            rf"|ma\s+(?=(?:{kin})\b))",  # Scots: "ma wean", "ma dog"
            re.IGNORECASE)
        # "rubbing me heel", "all over me hands", "the end of me tether": after a word that
        # never takes two objects, "me" before one's own is "my".
        body = "|".join(re.escape(p) for p in sorted(self.lexicon.body, key=len, reverse=True))
        self._dialect_my_after = re.compile(
            r"\b(of|on|in|over|down|at|from|with|off|under|round|into|onto)\s+m[ea]\s+"
            rf"(?=(?:{kin}|{MINE})\b)|\b(?!(?:{TWO_OBJECTS})\b)(\w+)\s+m[ea]\s+"
            rf"(?=(?:{body}|{MINE})\b)|\b(find|lost|left|forgot|got)\s+ma\s+"
            rf"(?=(?:wee\s+|auld\s+|new\s+)?(?:{body}|{MINE}|{kin}|specs|glasses|ticket)\b)",
            re.IGNORECASE)  # Scots "ma" is "my": "cannae find ma car park ticket"
        # Dismay opening a sentence without its comma ("omg my nail just broke off"): the
        # comma is put back, so the parser does not hang the sentence on the interjection.
        dismay = "|".join(re.escape(p) for p in sorted(
            (d for d in self.lexicon.dismay if d not in ("shoot", "typical", "great just great")),
            key=len, reverse=True))
        words = self.lexicon  # word sets the shape rules test on every statement, built once
        self._worn = words.body | WORN | SEEN_THROUGH
        self._failing = (words.failures | words.mishaps) - FIGURATIVE_FAILURES
        self._faults = words.negative | words.failures | words.mishaps | words.ailing
        self._dismay_opening = re.compile(  # "ow ow just scalded my tongue": said twice, once
            rf"^((?:{dismay})+)(?:\s+(?:{dismay})+)*\s+(?=[a-z])", re.IGNORECASE) \
            if dismay else None
        # Taking back what was just said, at its end ("Soak them in... no, forget it.").
        taken_back = "|".join(re.escape(p) for p in sorted(self.lexicon.retractions, key=len,
                                                             reverse=True))
        # ... also with a word against it after ("..., scrap that, that's a rubbish idea").
        self._retracted = re.compile(
            rf"(?:^|[\s,.;:!?-])(?:{taken_back})(?:[\s,.;:!?-]+{DISMISSED})?[\s.!?]*$",
            re.IGNORECASE) if taken_back else None

    def analyse(self, text: str, lessons: bool = True) -> Analysis:
        """Analyse one utterance; never raises on odd input, it reports kind empty/unclear.

        With `lessons`, a statement that teaches in one sentence carries its `Lesson`.
        """
        analysis = self._after_question(text, lessons) or self._analyse(text, lessons)
        if any(ch in LAUGHING_EMOJI or ch in EYE_ROLL for ch in text) or \
                self._laughter.search(text):
            analysis = replace(analysis, jesting=True)
        if analysis.jesting and (analysis.problem or analysis.maybe_problem) and \
                _dying_of_laughter(analysis):  # "I'm dead lol", "I'm dead 💀 that video is ..."
            return replace(analysis, problem=False, maybe_problem=False, content=None,
                           laughing=False)
        if (analysis.problem or analysis.lack) and analysis.person is None and \
                self._names_nothing(analysis):
            # "'Tis always the same with me", "This thing annoys me": nothing named; what is it?
            return replace(analysis, problem=False, lack=False, maybe_problem=False,
                           complaint=True, content=None, detail=None, negated=False)
        if (analysis.problem or analysis.maybe_problem) and not analysis.lack and any(
                ch in GLAD_EMOJI for ch in text):
            return replace(analysis, problem=False, maybe_problem=False, over=True)
        if analysis.problem and any(ch in LAUGHING_EMOJI for ch in text):
            # "The new ride is insane 😂": a joke? Asked about, as after "haha".
            return replace(analysis, problem=False, maybe_problem=True, laughing=True)
        if any(ch in SAD_EMOJI for ch in text) and analysis.kind in (
                "statement", "unclear", "empty"):
            if analysis.content is None and not analysis.question:
                return replace(analysis, kind="statement", complaint=True)  # "😭"
            if "\U0001F62D" not in text and not (  # 😭 is as often joy ("Just got engaged 😭")
                    analysis.problem or analysis.lack or analysis.negated or analysis.over
                    or analysis.advice):
                return replace(analysis, maybe_problem=True)  # "The cinema's sold out 😭"
        return analysis

    def _trait_first(self, span: Span) -> bool:
        """ "Being left-handed, my hand drags through the wet ink", "I'm left-handed so my hand
        drags ...": what the speaker is, said first, is where the trouble comes from (not a
        discomfort: "I'm tired so I can't walk" says what it leads to)."""
        words = [t for t in span if not t.is_punct]
        if len(words) < 4:
            return False
        first, second = words[0].lower_, words[1]
        if first == "being":
            trait = second
        elif first == "i" and second.lemma_ == "be" and any(
                t.lower_ == "so" and t.dep_ in ("cc", "mark", "advmod") for t in span):
            trait = words[2]
        else:
            return False
        return trait.pos_ in ("ADJ", "VERB") and trait.lower_ not in self.lexicon.discomfort \
            and trait.lower_ not in self.lexicon.negative

    def _names_nothing(self, analysis: Analysis) -> bool:
        """The trouble read names nothing: only vague words ("the same thing"), only a
        complaint ("this is so annoying"), or an order to someone else beside a complaint
        ("Jake, put that down. Oh for goodness' sake, this is a nightmare.")."""
        if analysis.content is None:
            return False
        words = set(analysis.content.key.split())
        if words - {"not"} <= VAGUE:
            return True
        if words <= self.lexicon.complaint_words and analysis.predicate in (None, "be") and \
                analysis.subject in (None, "it", "this", "that"):
            return True  # not "I feel awful"
        if analysis.complaint and words - {"be", "have"} <= self.lexicon.small_talk:
            return True  # "What an awful day.", "It's been an awful week."
        called = analysis.subject is not None and re.search(  # "Harvey, get down off there!"
            rf"(^|[.!?]\s+){re.escape(analysis.subject)},\s", analysis.text.strip(), re.I)
        return analysis.complaint and not analysis.lack and (
            analysis.subject is None and
            analysis.surface.lower().split()[:1] == [analysis.predicate] or called is not None) \
            and re.search(r"[.!?]\s+\S", analysis.text.strip()) is not None  # two sentences

    def _after_question(self, text: str, lessons: bool) -> Analysis | None:
        """A question, then the trouble behind it ("Which way is the lift? My mum can't manage
        the stairs.", "u got a charger? phone on 1%"): the trouble is what the robot takes up;
        None when nothing after the question is one."""
        asked, mark, rest = text.partition("?")
        rest = rest.lstrip("?!. ")
        if not mark or not asked.strip() or not any(ch.isalpha() for ch in rest) or \
                re.match(r"(?i)(because|cos|coz|'cause)\b", rest):
            return None  # "Why do robots never get hot? Because they're so cool!": a riddle
        after = self._analyse(rest, lessons)
        if REPEAT_ASKED.match(asked):
            return replace(after, text=text)  # "Pardon? Oh, yes, there is.": heard it now
        named = after.person is not None and not re.match(
            r"(?i)(my|our|me|the|his|her|their|he|she|they)\b", after.person)
        if not (after.problem or after.lack or after.maybe_problem) or after.kind != "statement" \
                or named or OFF_TOPIC.match(asked):
            # "Anyway, did you see the match? Newcastle were robbed.": small talk, no trouble
            # "Too cold for ice cream? Never!": the question stands, and asks; nothing to take up
            question = self._analyse(asked + "?", lessons)
            mine = re.search(r"(?i)\b(i|i'm|i've|we|we're|we've|my|our)\b", asked)
            return replace(question, text=text) if question.kind == "question" and not (
                question.problem or question.lack or mine) else None  # not "i've lost it??"
        return replace(after, text=text)

    def _analyse(self, text: str, lessons: bool) -> Analysis:
        text, truncated = clean(text, self.lexicon.max_chars)
        if not any(ch.isalnum() for ch in text):
            return Analysis(text=text, kind="empty" if not text else "unclear",
                            truncated=truncated)
        if len(SYMBOLS.findall(text)) > 0.25 * len(text.replace(" ", "")) or \
                JOKE.match(text) or any(pattern.search(text) for pattern in self.lexicon.code_like):
            return Analysis(text=text, kind="unclear", truncated=truncated)
        untagged = GROAN.sub("", self._laughter.sub("", untag(text)))
        untagged = self._addressed.sub(r"\1", untagged)  # "This burger is sick bro"
        untagged = self._addressed_between.sub(",", untagged)  # "I'm bricking it, bruv, I've"
        untagged = self._addressed_first.sub("", untagged)  # "Dude, the battery died"
        hedge = self._hedge_after.search(untagged) if self._hedge_after else None
        if hedge is not None and not ASKING_END.search(untagged[:hedge.start()]) and \
                untagged[:hedge.start()].strip(" ,.!").lower() not in self.lexicon.fillers:
            # "Oh, I should think so." stays: nothing but a filler is left before it
            untagged = untagged[:hedge.start()] + hedge.group(1)
        if self._asides is not None:  # "I'm dying to see it tbh"
            untagged = self._asides.sub("", untagged)
        untagged = self._dialect_my.sub("my ", untagged.strip(" ,"))  # "me mam" is "my mam"
        untagged = self._dialect_my_after.sub(  # "rubbing me heel", "all over me hands"
            lambda m: f"{m.group(1) or m.group(2) or m.group(3)} my ", untagged)
        untagged = THEY_AM.sub(r"\1 are", untagged)  # "my feet am killing me": "are"
        if self._dismay_opening is not None:
            untagged = self._dismay_opening.sub(r"\1, ", untagged)
        untagged = low_charge(untagged) or untagged  # "my phone's on 2 percent": low
        untagged = RAISING.sub(_raised, untagged)  # "the lift appears to be broken": it is
        untagged = END_UP.sub(_ended_up, untagged)  # "you'll end up fainting": you'll faint
        untagged = END_UP_NOW.sub(_ended_up_now, untagged)  # "I end up overpaying"
        untagged = AND_NO.sub(r"\1 I've got \2\3", untagged)  # "... and no scissors"
        for pattern, said in PLAIN_FORMS:  # "I've only got a tenner", "Best thing is to ..."
            untagged = pattern.sub(said, untagged)
        untagged = plain_not(untagged)  # "the machine it not give me ticket"
        untagged = PROPER.sub(r"\1 really ", untagged)  # "proper tacky", "well dehydrated"
        untagged = ALL_THEM.sub("all those ", untagged)  # "all them perfume testers"
        untagged = THEM_THINGS.sub(r"\1those ", untagged)  # "Them lights are ..."
        untagged = A_WEE.sub(r"\1 the toilet", untagged)  # "bursting for a wee"
        untagged = FORGET_MY.sub(r"\1 forgot ", untagged)  # "I forget my pen"
        doc = self.nlp(untagged if any(ch.isalnum() for ch in untagged) else text)
        if (kept := aside_to_others(doc)) is not None:  # "Yes, it is. Rufus, leave it!"
            doc = self.nlp(kept)
        if (seen := noticed(doc)) is not None:  # "I've just realised my purse is at home"
            doc = self.nlp(seen)
        if (clitic := verb_clitic(doc)) is not None:  # "My boy's starving": "'s" is "is"
            doc = self.nlp(clitic)
        if (left := left_at(doc) or went_without(doc)) is not None:
            doc = self.nlp(left)  # "my purse is at home", "I came out without his nappies"
        if (state := adverb_state(doc)) is not None:  # "My son is poorly": ill
            doc = self.nlp(state)
        if (unable := none_one_can(doc)) is not None:  # "there's nothing I can eat"
            doc = self.nlp(unable)
        if (had := given_me(doc)) is not None:  # "These boots have given me a blister"
            doc = self.nlp(had)
        if (gone := missing_from(doc)) is not None:  # "my purse isn't in my bag": missing
            doc = self.nlp(gone)
        if (lost := lost_someone(doc)) is not None:  # "I can't find my son": he is lost
            doc = self.nlp(lost)
        if (made := made_me(doc)) is not None:  # "the smell is making me want to throw up"
            doc = self.nlp(made)
        if (gone_off := carried_off(doc)) is not None:  # "My son's balloon floated away"
            doc = self.nlp(gone_off)
        unclosed = doc
        if lessons and (closed := comma_after_condition(doc)) is not None:
            doc = self.nlp(closed)  # "When the machine only takes coins you can't pay, so ..."
        if lessons and (anyone := advice_for_anyone(doc)) is not None:
            doc = self.nlp(anyone)  # "Anyone who's cold should ...": "If you're cold, ..."
        tokens = tuple((t.lower_, t.lemma_.lower()) for t in doc)
        unsafe = self.screen(doc)  # what must not be learned or repeated, as it was said
        if self._retracted is not None and self._retracted.search(untagged):
            return Analysis(text=text, kind="retracted", tokens=tokens, truncated=truncated,
                            unsafe=unsafe)
        plain = self.idioms.plain(doc)  # "I can't bear this noise": read as "I hate ..."
        if plain is not None:
            doc = self.nlp(plain)
            if (clitic := verb_clitic(doc)) is not None:  # "My car's dead": "'s" is "is"
                doc = self.nlp(clitic)
            tokens = tuple((t.lower_, t.lemma_.lower()) for t in doc)
        complained = self._complaint_among_asides(doc)  # before a subject is put in
        start = self._skip_fillers(doc)
        if 0 < start < len(doc) and _tangled(doc, start) and not self._dismay(doc, doc[start:]):
            # "Meh, rub a pencil on the teeth": a sound the parser took into the sentence
            doc = self.nlp(doc[start:].text)
            tokens, start = tuple((t.lower_, t.lemma_.lower()) for t in doc), 0
        if (verb := misread_imperative(doc, start) or causative_have(doc, start)) is not None:
            doc = self.nlp(verb)  # "Pop into the shoe shop and get ...": "Pop" is a verb
            tokens = tuple((t.lower_, t.lemma_.lower()) for t in doc)
        retag_imperative(doc, start)  # "Order from the tablet on the table"
        if (spoken := dropped_subject(doc, start)) is not None:
            doc = self.nlp(spoken)  # "Smashed my phone screen": "I smashed my phone screen"
            if (plain := self.idioms.plain(doc)) is not None:
                doc = self.nlp(plain)  # "Bursting for the loo": "I'm bursting for" is an idiom
            tokens = tuple((t.lower_, t.lemma_.lower()) for t in doc)
            start = self._skip_fillers(doc)
        if self._only_dismay(doc) or complained:
            # "Oh god. Oh god.", "Ouch!", "Mamma mia, what a disaster.": what is wrong?
            return Analysis(text=text, kind="statement", complaint=True, tokens=tokens,
                            truncated=truncated, unsafe=unsafe)
        if self._gibberish(doc[start:]):
            return Analysis(text=text, kind="unclear", tokens=tokens, truncated=truncated)
        kind, rest = self._fixed_phrase(doc, start)
        if kind == "yes" and rest is not None and (_only_degree(rest) or _something_is(rest)):
            rest = None  # "Yes, man, plenty.", "Aye, dead right.", "Yeah, bit of one.": a yes
        if kind == "help" and rest is not None and any(
                t.pos_ in ("NOUN", "PROPN", "VERB", "ADJ") for t in rest):
            kind = None  # "Help, my kid's stuck in the ball pit.": the trouble is what counts
        if kind in SOCIAL_KINDS and kind not in ("thanks", "greeting", "goodbye"):
            return Analysis(text=text, kind="social", social=kind, tokens=tokens,
                            truncated=truncated)
        # "Right, I'm off for a pint. See you later.": a "right" or "ok" before it is no yes
        leaving = self._leaving(doc, start) if kind is None or (
            kind == "yes" and rest is not None and len(rest) > 1) else None
        if leaving is not None:  # "Sorry, my bus is here. Bye!", "Great, I'll do that. Bye!"
            return Analysis(text=text, kind=leaving, tokens=tokens, truncated=truncated,
                            unsafe=unsafe, farewell=leaving == "thanks")
        question, topic = self._knowledge_question(doc)
        if question:
            return Analysis(text=text, kind="question", question=question, topic=topic,
                            tokens=tokens, truncated=truncated, unsafe=unsafe)
        if kind and rest is None:
            # "Thank you, bye!" is read as thanks; the goodbye in it is answered too.
            farewell = kind == "thanks" and any(
                self.nlp.vocab.strings[m] == "goodbye" for m, _s, _e in self._phrases(doc))
            return Analysis(text=text, kind=kind, tokens=tokens, truncated=truncated,
                            farewell=farewell, unsafe=unsafe)
        if kind == "yes" and rest is not None and _tangled(doc, rest.start):
            # "Aye, just give it a wipe": the parser took the yes for the subject
            doc = self.nlp(rest.text)
            rest = doc[:]
        span = rest if rest is not None else doc[start:]
        if self._means(span) or _order_then_aside(span):
            # "By asking the staff for the allergen menu, they all have one", "Maybe try the
            # repair counter on level one, they do it while you wait": the way, without why
            span = next((span.doc[span.start:t.i] for t in span if t.lower_ in (",", ";")
                         and t.i > span.start + 1), span)
        statement = self._statement(text, doc, span, kind, tokens, truncated)
        if statement.kind == "statement" and not (
                statement.problem or statement.lack or statement.maybe_problem or
                statement.complaint or statement.advice) and \
                (telegram := self._telegraphic(doc)) is not None:
            return replace(telegram, text=text, unsafe=unsafe, truncated=truncated)
        if statement.kind in ("statement", "question") and not text.rstrip().endswith("?") and \
                not (statement.problem or statement.lack or statement.maybe_problem or
                     statement.advice) and (named := THING_THAT.search(text)) is not None:
            # "Oh brilliant, just what I wanted, a toaster that won't even switch on."
            thing = self._piece(f"The {named.group(1)} {named.group(2)}.")
            if thing.problem or thing.lack:
                return replace(thing, text=text, unsafe=unsafe, truncated=truncated)
        if statement.kind == "statement" and not (
                statement.problem or statement.lack or statement.maybe_problem) and \
                (after := self._after_irony(doc)) is not None:
            # "Fantastic. They've sold out of the exact coat I came in for.": said with irony
            meant = self._piece(after)
            if meant.problem or meant.lack:
                return replace(meant, text=text, unsafe=unsafe, truncated=truncated)
        if statement.kind == "statement" and statement.content is not None and not (
                statement.problem or statement.lack or statement.advice) and \
                HELP_ASKED.search(text):
            # "I need a present for my dad and I know nothing about whisky, help.": asked for
            # help, it may well be a problem; the robot asks
            statement = replace(statement, maybe_problem=True)
        if statement.kind == "statement" and statement.content is not None and not (
                statement.problem or statement.lack or statement.advice or statement.over or
                statement.maybe_problem) and not text.rstrip().endswith("?") and \
                self._needing(span):
            # "We need somewhere quiet", "I need it for tomorrow": a want or a trouble; asked
            statement = replace(statement, maybe_problem=True)
        if statement.kind == "statement" and statement.content is not None and not (
                statement.problem or statement.lack or statement.advice or statement.over or
                statement.maybe_problem or statement.negated) and \
                not text.rstrip().endswith("?") and self._failing_somewhere(doc):
            # "The tablet for ordering keeps freezing": a failure the parse hung elsewhere
            statement = replace(statement, maybe_problem=True)
        if statement.kind == "statement" and self._time_complained(doc, statement):
            # "Tabarnak, this night is going nowhere.": what is wrong with the night?
            return Analysis(text=text, kind="statement", complaint=True, tokens=tokens,
                            truncated=truncated, unsafe=unsafe)
        if statement.kind == "statement" and WORTH_IT.search(text):
            # "This boss level is killing me, but that's half the fun": taken gladly
            statement = replace(statement, problem=False, maybe_problem=False, lack=False,
                                complaint=False)
        if statement.kind == "statement" and not (
                statement.problem or statement.lack or statement.maybe_problem or
                statement.advice) and (use := offered(doc, start)) is not None:
            # Said as what to do ("use the tweezers at the first aid point"), kept as the detail
            used = self._piece(use)
            statement = replace(statement, offer=True, detail=used.detail or used.content)
        if lessons and statement.kind == "statement" and (
                did := self._did_about_it(text)) is not None:
            return replace(did, unsafe=unsafe, truncated=truncated)
        if lessons and statement.kind == "statement":
            lesson = read_lesson(doc, self._piece) or (  # the comma put in misled the parser
                read_lesson(unclosed, self._piece) if unclosed is not doc else None)
            if lesson is not None:
                return replace(statement, unsafe=unsafe, lesson=lesson)
            stated = unconditional(doc)  # "If you're hungry, the café is upstairs."
            if stated is not None:
                return replace(self._piece(stated), text=text, unsafe=unsafe, truncated=truncated)
        return replace(statement, unsafe=unsafe)

    def _did_about_it(self, text: str) -> Analysis | None:
        """ "I can't see a thing, so I wipe them with an anti-fog cloth": what it leads to, and
        what the speaker does about it, read as the cause with its remedy kept beside it; None
        when what follows "so I" is what befell them ("so I'm late", "so I had to walk")."""
        match = SO_I_DID.match(text) or SO_DO.match(text)
        if match is None or (verb := verb_lemma(match.group("verb").lower())) is None:
            return None
        if match.re is SO_DO and (verb != match.group("verb").lower() or CONDITION_FIRST.search(
                match.group("cause"))):
            return None  # "..., so scrub it": an order in the verb's own form, not a lesson's
        cause = self._piece(match.group("cause"))
        way = self._piece(f"{verb}{match.group('rest')}")
        if not way.advice:  # the tagger reads a bare lower-case "put ..." as a noun phrase
            way = self._piece(f"{verb.capitalize()}{match.group('rest').rstrip()}.")
        if cause.content is None or not (cause.problem or cause.lack or cause.kind ==
                                         "statement") or way.content is None or not way.advice \
                or way.problem or way.lack or way.unsafe is not None:
            return None
        return replace(cause, text=text, remedy=way.detail or way.content)

    def _piece(self, text: str) -> Analysis:
        """One clause of a lesson, read as an utterance of its own."""
        return self.analyse(text, lessons=False)

    # -- pieces -----------------------------------------------------------------------------

    def _skip_fillers(self, doc: Doc) -> int:
        """Index of the first token after leading fillers, punctuation and interjections."""
        filler_ends = {s: e for match_id, s, e in self._padding(doc)
                       if self.nlp.vocab.strings[match_id] == "fillers"}
        for phrases in (True, False):  # "Oh no, I lost my keys"; but "Oh, no." is an answer
            i = 0
            while i < len(doc):
                if phrases and i in filler_ends:
                    i = max(filler_ends[i], i + 1)
                elif doc[i].lower_ in self.lexicon.fillers or doc[i].is_punct or (
                        doc[i].pos_ == "INTJ" and doc[i].lower_ not in ("yes", "no")
                        and self._phrases(doc[i:i + 1]) == []):
                    i += 1
                else:
                    break
            if i < len(doc):
                return i
        return 0

    def _gibberish(self, span: Span) -> bool:
        words = [t for t in span if t.is_alpha]
        if not words:
            return True
        known = [t for t in words if is_known_word(t.text) or t.is_stop
                 or is_known_word(t.lemma_.lower())  # "wo" of "won't", "gents"
                 or t.lower_ in self.lexicon.fillers or t.lower_ in self.lexicon.complaint_words
                 or self._phrases(span[t.i - span.start:t.i - span.start + 1])]
        return len(known) < 0.5 * len(words) or self._word_salad(words)

    def _word_salad(self, words: list[Token]) -> bool:
        """ "banana trampoline purple": three or more nouns and nothing else, none of them a
        trouble, a part of the body or a bad word, is no sentence and no answer."""
        if len(words) < 3 or len(words) != len(words[0].doc) or any(
                t.pos_ not in ("NOUN", "PROPN") or t.is_stop for t in words):
            return False
        bad = self._troubles | self.lexicon.burdens | self.lexicon.body | \
            self.lexicon.negative | self.lexicon.discomfort | self.lexicon.complaint_words
        return not any(t.lower_ in bad or t.lemma_.lower() in bad for t in words)

    def _fixed_phrase(self, doc: Doc, start: int) -> tuple[str | None, Span | None]:
        """A set phrase (answer or social formula) at the start; returns (kind, rest or None).

        A closing thanks or goodbye after an acknowledgement ("Good idea, thanks!", "Okay, see
        you later!") is that formula too.
        """
        closing = self._closing_formula(doc, start)
        if closing is not None:
            return closing, None
        best: tuple[int, int] | None = None
        for match_id, s, e in self._phrases(doc):
            if s != start:
                continue
            if best is None or e > best[1]:
                best = (match_id, e)
        if best is None:
            return None, None
        match_id, end = best
        kind = self.nlp.vocab.strings[match_id]
        if kind == "no" and end - start == 1 and end < len(doc) and _none_of(doc[end]):
            return None, None  # "no seats anywhere", "no one's coming": there is none
        if self._only_padding(doc, end, len(doc), kind) or \
                kind == "yes" and self._echoes(doc[end:]):
            return kind, None
        # A one-word answer may run on ("yes by wearing a coat"); a longer set phrase must stop.
        if end - start == 1 or doc[end].is_punct:
            return kind, doc[end:]
        return None, None

    def _echoes(self, rest: Span) -> bool:
        """The words after a yes only say the question again or hedge it ("Yes o, something is
        worrying me.", "Aye, happen it is.", "Yeah, go on."): pronouns, auxiliaries, particles
        and the lexicon's echoes, nothing negated and nothing asked."""
        words = [t for t in rest if not t.is_punct]
        if not words or rest[-1].text == "?" or len(words) > 8:
            return False
        covered = self._covered(rest.doc, ("yes",))
        return all(
            t.i in covered or t.lemma_.lower() in self.lexicon.echoes or
            t.lower_ in self.lexicon.echoes or t.pos_ in ECHO_POS and t.dep_ != "neg" and
            t.lower_ not in ("no", "never", "nothing", "none", "nobody") or
            len(t) <= 2 and t.is_alpha and not t.is_stop and t.pos_ in ("PROPN", "NOUN", "X")
            for t in words)

    def _covered(self, doc: Doc, kinds: tuple[str, ...]) -> set[int]:
        """Indexes of tokens inside a padding phrase or a set phrase of one of `kinds`."""
        covered: set[int] = set()
        for matcher in (self._padding, self._phrases):
            for match_id, s, e in matcher(doc):
                label = self.nlp.vocab.strings[match_id]
                if matcher is self._padding or label in kinds:
                    covered.update(range(s, e))
        return covered

    def _only_padding(self, doc: Doc, start: int, end: int, kind: str) -> bool:
        """True when doc[start:end] adds nothing to an answer of `kind` ("yes, of course")."""
        covered = self._covered(doc, (kind,)) | self._idle(doc)
        return all(t.is_punct or t.i in covered for t in doc[start:end])

    def _closing_formula(self, doc: Doc, start: int) -> str | None:
        """thanks or goodbye when the utterance ends with it after mere acknowledgements."""
        endings = [(s, e, self.nlp.vocab.strings[m]) for m, s, e in self._phrases(doc)
                   if self.nlp.vocab.strings[m] in ("thanks", "goodbye")]
        if not endings or all(s == start for s, _, _ in endings):
            return None  # a formula at the start is read the usual way
        covered = self._covered(doc, ("yes", "thanks", "goodbye")) | self._idle(doc)
        for s, _e, label in sorted(endings):
            if s > start and all(t.is_punct or t.i in covered for t in doc[start:]):
                thanked = any(k == "thanks" for _, _, k in endings) or self._agreed(doc, start)
                return "thanks" if thanked else label  # "Great, I'll do that. Bye!" thanks
        return "thanks" if self._thanks_after_remark(doc, start, endings, covered) else None

    def _agreed(self, doc: Doc, start: int) -> bool:
        """A yes that is more than an acknowledgement ("I'll do that", "good idea", not "ok")."""
        padding = {i for _, s, e in self._padding(doc) for i in range(s, e)}
        return any(self.nlp.vocab.strings[m] == "yes" and s >= start and
                   any(i not in padding for i in range(s, e))
                   for m, s, e in self._phrases(doc))

    def _thanks_after_remark(self, doc: Doc, start: int, endings: list[tuple[int, int, str]],
                             covered: set[int]) -> bool:
        """ "Good shout, thanks.", "That's really helpful, thanks.": the utterance ends with
        thanks after a remark that states no problem, gives no advice and asks nothing."""
        thanks = [s for s, e, label in endings if label == "thanks" and s > start and
                  all(t.is_punct or t.i in covered for t in doc[e:])]
        if not thanks or not doc[min(thanks) - 1].is_punct:
            return False  # "thanks" must close the utterance, after a comma or a stop
        before = self.analyse(doc[start:min(thanks)].text, lessons=False)
        return not (before.problem or before.lack or before.advice or before.means
                    or before.negated or before.maybe_problem
                    or before.kind in ("question", "unclear", "no", "dont_know"))

    def _leaving(self, doc: Doc, start: int) -> str | None:
        """The utterance ends with a goodbye sentence ("..., gotta go. Bye!") after words that
        neither teach a way to solve it nor state a problem: the person is leaving ("goodbye"),
        or taking what was said and leaving ("thanks": "Great, I'll do that. Bye!")."""
        sentences = [s for s in doc.sents if s.end > start]
        if len(sentences) < 2:
            return self._leaving_after_comma(doc, start)
        last = sentences[-1]
        if not self._only_goodbye(last.as_doc()):
            return None
        before = self.analyse(doc[start:last.start].text, lessons=False)
        if self._says_more(before):
            return None
        return "thanks" if before.kind == "thanks" or (
            before.kind == "yes" and self._agreed(doc[start:last.start].as_doc(), 0)) \
            else "goodbye"

    def _leaving_after_comma(self, doc: Doc, start: int) -> str | None:
        """ "oh sod it, that's my bus, gotta run, bye!": a goodbye after the last comma, after
        words that neither teach nor state a problem."""
        commas = [t.i for t in doc[start:] if t.text == ","]
        end = len(doc)
        while commas and self._only_goodbye(doc[commas[-1] + 1:end].as_doc()):
            end = commas.pop()  # "..., gotta run, bye!": each trailing piece a goodbye
        if end == len(doc) or end <= start:
            return None
        before = self.analyse(doc[start:end].text, lessons=False)
        if self._says_more(before) or before.kind in ("thanks", "yes"):
            return None  # "Thanks, bye!" is read as thanks, with its goodbye
        return "goodbye"

    @staticmethod
    def _says_more(before: Analysis) -> bool:
        """What comes before a goodbye teaches, states a problem or asks: it is not leaving."""
        return before.advice or before.means or before.problem or before.lack or \
            before.kind == "question"

    def _only_goodbye(self, piece: Doc) -> bool:
        """The piece is a goodbye phrase and padding ("bye!", "gotta run")."""
        goodbyes = [(s, e) for m, s, e in self._phrases(piece)
                    if self.nlp.vocab.strings[m] == "goodbye"]
        return bool(goodbyes) and min(s for s, _ in goodbyes) == 0 and self._only_padding(
            piece, max(e for _, e in goodbyes), len(piece), "goodbye")

    def _knowledge_question(self, doc: Doc) -> tuple[str | None, Concept | None]:
        matches = () if self._asking.absent(doc) else self._questions(doc)
        for match_id, _s, e in sorted(matches, key=lambda m: m[1] - m[2]):
            label = self.nlp.vocab.strings[match_id]
            rest = doc[e:]
            if label == "ask_everything":
                if all(t.is_punct for t in rest):
                    return label, None
                continue
            clause = _first_content(rest)
            if clause is not None and clause.content is not None:
                if clause.negated and (clause.modality in ("can", "could") or
                                       clause.predicate in self.lexicon.lacks):
                    # "What should I do if I can't sleep?" asks about the lack
                    return label, negate(clause.content,
                                         unable=clause.modality in ("can", "could"))
                return label, clause.content
        return None, None

    def _statement(self, text: str, doc: Doc, span: Span, answer: str | None,
                   tokens: tuple[tuple[str, str], ...], truncated: bool) -> Analysis:
        """The statement, with the other troubles said beside its main one."""
        main = self._main_statement(text, doc, span, answer, tokens, truncated)
        if answer is None and main.kind == "statement" and not (
                main.problem or main.lack or main.advice or main.complaint):
            later = (self._said_after_and(text, span) or self._pressed_after_and(text, span)
                     or self._before_coda(text, span)) if not main.over else None
            later = later or self._without_relative(text, span)  # its "last week" is not over
            if later is not None and (not main.maybe_problem or later.problem or later.lack):
                main = later  # "this chair don't go down far enough, me back's in agony"
        if not (main.problem or main.lack) or main.content is None or main.kind != "statement":
            return main
        heads = _clause_heads(span)
        if len(heads) < 2:
            return main
        others: list[Concept] = []
        for first in range(len(heads)):
            other = self._reading(text, doc, span, answer, tokens, truncated, True, first)
            ahead = other.modality in ("will", "would", "might", "could", "may")  # leads to
            if (other.problem or other.lack) and not other.over and not ahead and \
                    other.content is not None and other.content.key != main.content.key and \
                    other.content not in others:
                others.append(other.content)
        return replace(main, others=tuple(others)) if others else main

    def _said_after_and(self, text: str, span: Span) -> Analysis | None:
        """ "My shoe's let water in and my sock's soaked right through", "None of the hand
        dryers are working and my hands are dripping": when the whole reads as no trouble, a
        trouble of one's own after an "and" or a comma, read alone (the parser often hangs it
        inside what comes before); not after a good word or before a "but"."""
        if {t.lower_ for t in span} & (CONTRAST | {"if", "when", "fine", "ok", "okay", "nearly",
                                                  "almost", "near"}) or \
                span.text.lower().startswith(("that was", "that's", "that is")):
            return None  # not "That was unreal, I actually screamed!", "darn near brought a tear"
        cuts = [t.i for t in span if (t.lower_ == "and" or t.text in (",", ";")) and
                span.start < t.i < span.end - 3]
        for cut in cuts:
            rest = span.doc[cut + 1:span.end]
            if rest[0].lower_ in ("so", "then", "because", "cos", "coz"):
                continue  # "..., so I need freezer bags": what follows from it, or why
            if any(t.lower_ in self.lexicon.positive and t.pos_ in ("ADJ", "ADV", "INTJ") or
                   t.lemma_ in ("love", "like", "enjoy", "adore")
                   for t in span.doc[span.start:cut]):
                return None  # "The film was lovely and my feet are killing me": glad first
            if not any(t.pos_ in ("VERB", "AUX") or t.lower_ in ("'s", "'ve", "'re")
                       for t in rest):
                continue
            alone = self._piece(rest.text)
            own = alone.subject in ("i", "we") or alone.person is not None or any(
                t.lower_ in ("i", "we", "my", "our", "me", "us") for t in rest)
            if (alone.problem or alone.lack) and not alone.over and own and \
                    alone.kind == "statement" and alone.content is not None:
                person = alone.person
                if person in ("he", "she", "they"):  # "My boyfriend's jumper ... and he's
                    named = next((f"{t.nbor(-1).lower_} {t.lower_}" for t in  # mortified"
                                  span.doc[span.start:cut] if t.i > 0 and t.nbor(-1).lower_ in (
                                      "my", "our") and t.lemma_.lower() in self.lexicon.people),
                                 None)
                    person = named or person
                return replace(alone, text=text, person=person)
        return None

    def _before_coda(self, text: str, span: Span) -> Analysis | None:
        """ "The screen's frozen halfway through, typical", "The water tastes funny, kind of
        metallic": a trouble before a short remark with no verb after the last comma."""
        comma = next((t.i for t in reversed(span) if t.text == ","), None)
        if comma is None or comma - span.start < 3:
            return None
        coda = [t for t in span.doc[comma + 1:span.end] if not (t.is_punct or t.is_space)]
        if not coda or len(coda) > 4 or any(
                t.pos_ in ("VERB", "AUX") or t.lower_ in self.lexicon.positive - {"kind"}
                or t.lower_ in self.lexicon.ironic or t.lower_ in GLAD_CODA
                or t.lower_ in self.lexicon.laughter for t in coda):
            return None  # not "..., thanks", "..., ha ha", "..., bless her"
        before = self._piece(span.doc[span.start:comma].text)
        if (before.problem or before.lack) and not before.over:
            return replace(before, text=text)
        return None

    def _without_relative(self, text: str, span: Span) -> Analysis | None:
        """ "The bottle I wanted for my boss is sold out", "A wheel came off the pushchair I
        bought here last week": the trouble read without the clause that says which thing (its
        "wanted" or "last week" is not the speaker's gladness, nor long ago)."""
        plain = WHICH_ONE.sub(r"\1 \2", span.text)
        if plain != span.text:  # "The bottle I wanted for my boss is sold out"
            read = self._piece(plain)
            if (read.problem or read.lack) and not read.over:
                return replace(read, text=text)
        for said in span:
            if said.dep_ != "relcl" or said.head.pos_ not in ("NOUN", "PROPN") or not any(
                    c.dep_ == "nsubj" and c.lower_ in ("i", "we") for c in said.children):
                continue  # the speaker's own "I bought", not "every roast she ever made"
            which = {t.i for t in said.subtree}
            if span.root.i in which:
                continue  # the parser hung the whole sentence in it
            kept = " ".join(t.text for t in span if t.i not in which)
            read = self._piece(kept)
            if (read.problem or read.lack) and not read.over:
                return replace(read, text=text)
        return None

    def _pressed_after_and(self, text: str, span: Span) -> Analysis | None:
        """ "The queue goes right round the car park and I'm on my lunch break", "It only takes
        coins and I've only got my card on me": a fact, then the speaker's own hurry, state or
        little means after "and"; the fact is in their way. Not after a good word, nor when the
        fact is what the speaker did ("We went to the park and I'm on my lunch break")."""
        for cut in (t.i for t in span if t.lower_ == "and" and span.start + 2 < t.i < span.end - 2):
            rest = span.doc[cut + 1:span.end]
            before = span.doc[span.start:cut]
            if not _pressing(rest) or any(
                    t.lower_ in self.lexicon.positive and t.pos_ in ("ADJ", "ADV", "INTJ")
                    or t.lemma_ in ("love", "like", "enjoy", "adore") for t in before):
                continue
            first = self._piece(before.text)
            if first.kind == "statement" and first.content is not None and \
                    first.subject not in ("i", "we") and not (
                        first.over or first.advice or first.lesson or first.question):
                return replace(first, text=text, problem=True, maybe_problem=False)
        return None

    def _main_statement(self, text: str, doc: Doc, span: Span, answer: str | None,
                        tokens: tuple[tuple[str, str], ...], truncated: bool) -> Analysis:
        """The statement read with a clause spliced on before a comma first ("I've lost my
        boy, he was right here"); when that shows no problem, as the parser hung it."""
        spliced = self._reading(text, doc, span, answer, tokens, truncated, spliced=True)
        if (spliced.problem or spliced.lack) and _named_first(span):
            # "It's her dementia, it gets worse when it's noisy": what it is, named first
            comma = next(t.i for t in span if t.text == ",")
            named = self._piece(doc[span.start:comma].text)
            if named.content is not None and named.before:
                return replace(named, text=text)
        if spliced.problem or spliced.lack:
            return spliced
        if spliced.negated:  # "the cabbie says he doesn't take cards and I've got no cash"
            return next((later for first in range(1, len(_clause_heads(span)))
                         if (later := self._reading(text, doc, span, answer, tokens, truncated,
                                                    True, first)).problem and not later.over
                         and later.subject in ("i", "we") and later.content is not None and (
                             later.lack or bool(set(later.content.key.split())
                                                & self.lexicon.discomfort))), spliced)
        if spliced.over:  # "I ordered a cake last week and they've lost my order": now
            if any(t.lower_ in CONTRAST for t in span):
                return spliced  # "... but so worth it": set against the trouble
            heads = _clause_heads(span)
            return next((later for first in range(1, len(heads)) if _perfect(heads[first])
                         and (later := self._reading(text, doc, span, answer, tokens, truncated,
                                                     True, first)).problem and not later.over
                         and later.content != spliced.content), spliced)
        if _so_rooted(span):
            return spliced  # "It just switches itself off, so I prop it up on a book"
        plain = self._reading(text, doc, span, answer, tokens, truncated, spliced=False)
        if plain.problem or plain.lack:
            return plain
        if spliced.kind != "statement" or spliced.advice or spliced.means or spliced.helped:
            return spliced
        # "I love this shop but the changing rooms are filthy": the trouble in a later clause,
        # after a good one only with a "but" ("Lovely day, sun's cracking the flags" is good).
        good = any(t.lower_ in self.lexicon.good_states | self.lexicon.positive
                   and t.pos_ != "NOUN" and not (t.lower_ == "fine" and t.dep_ == "amod")
                   and not (t.dep_ == "amod" and t.head.dep_ in ("dobj", "pobj"))
                   for t in span)  # not "a fine on my card", "the fine bits", "his best card"
        contrast = any(t.lower_ in CONTRAST for t in span)
        suffered = next((piece for t in span if t.dep_ == "ccomp" and t.head.pos_ in ("ADJ", "ADV")
                         and (piece := self._suffered_after_so(t)) is not None), None)
        if suffered is not None:
            return replace(suffered, text=text)
        if good and not contrast and not any(  # "so quiet I can't make out a word"
                h.dep_ == "ccomp" and _unable_after_so(h) and not any(
                    t.lower_ in self.lexicon.positive or t.lemma_ in ("smile", "laugh", "grin")
                    for t in h.subtree)  # not "so lovely I can't stop smiling"
                for h in _clause_heads(span)):
            return spliced
        for first in range(1, len(_clause_heads(span))):
            later = self._reading(text, doc, span, answer, tokens, truncated, True, first)
            # "The film was brilliant but I've left my scarf in screen 4"; after what is only
            # so ("The film's about to start and I've left my glasses in the car"), one's own
            # lack or what may be a problem is the point too
            if (later.problem or later.maybe_problem and (contrast or later.person is None)
                    or later.lack and later.subject in ("i", "we")) and not later.over:
                return later
        return self._after_but(text, span) or self._before_comma(text, span) or \
            self._wrong_order(text) or self._after_need(text, span) or \
            self._not_in_time(text) or spliced

    def _not_in_time(self, text: str) -> Analysis | None:
        """ "The shoe repair bloke says it'll take two days but I need these for tomorrow":
        something takes longer than one can wait, read as "it won't be ready in time"."""
        if not (NEEDED_BY.search(text) and TAKES_LONG.search(text)):
            return None
        late = self._piece("It won't be ready in time.")
        return replace(late, text=text) if late.lack else None

    def _wrong_order(self, text: str) -> Analysis | None:
        """ "They gave me strawberry but I ordered pistachio", "I asked for ash blonde" after
        "The colour has come out orange": given other than what was asked for, read as "they
        got my order wrong"."""
        asked, given = ORDERED.search(text), GIVEN.search(text)
        if asked is None or given is None:
            return None
        between = text[min(asked.end(), given.end()):max(asked.start(), given.start())]
        words = set(re.findall(r"[a-z]+", text.lower()))
        if not re.search(r"\bbut\b|\binstead\b|,|\bnot\b", between) or \
                words & (self.lexicon.positive | self.lexicon.good_states):
            return None  # "I booked a table and they gave us the best one"
        wrong = self._piece("They got my order wrong.")
        return replace(wrong, text=text) if wrong.problem else None

    def _before_comma(self, text: str, span: Span) -> Analysis | None:
        """ "My laptop's running way too hot, I swear it's gonna melt": the trouble said before
        a comma, read alone, when what follows hid it from the parse; None when there is none,
        or when anything after it is set against it ("..., but it's fine now")."""
        comma = next((t.i for t in span if t.text == "," and t.i > span.start + 2), None)
        if comma is None or any(t.lower_ in CONTRAST for t in span) or \
                self._laughter.search(text):  # "I'm so hungry for a bargain today, haha."
            return None
        first = span.doc[span.start:comma]
        if not any(t.pos_ in ("VERB", "AUX") for t in first):
            return None
        piece = self._piece(first.text)
        if not (piece.problem or piece.lack) or piece.over or piece.kind != "statement":
            return None
        return replace(piece, text=text)

    def _suffered_after_so(self, clause: Token) -> Analysis | None:
        """ "The smell in here is so strong I've got a headache": after "so", the speaker's own
        trouble, said as a clause of its own; None when there is none."""
        if not any(c.lower_ in ("so", "such") for c in clause.head.children):
            return None
        piece = self._piece(clause.doc[clause.left_edge.i:clause.right_edge.i + 1].text)
        return piece if (piece.problem or piece.lack) and not piece.over and (
            piece.person is None or piece.person.startswith(("my ", "our "))) else None

    def _after_but(self, text: str, span: Span) -> Analysis | None:
        """ "There's nothing wrong with the lift but the stairs are blocked": when the parser
        hangs the clause after a "but" inside the one before, that clause read alone, if it
        states a trouble of now."""
        buts = [t.i for t in span if t.lower_ == "but" and t.i > span.start]
        if not buts or buts[-1] + 3 > span.end:
            return None
        rest = span.doc[buts[-1] + 1:span.end]
        if not any(t.pos_ in ("VERB", "AUX") or t.lower_ in ("'s", "'ve", "'re") for t in rest):
            return None  # "Not the lift but the stairs": nothing stated after it
        alone = self._piece(rest.text)
        if not (alone.problem or alone.lack) or alone.over or alone.content is None:
            return None
        return replace(alone, text=text)

    def _in_the_way(self, need: Token, span: Span) -> bool:
        """ "I need a tent for tomorrow and all the four-person ones are gone", "... and you
        close in five minutes": after a need, an "and" with what stands in its way."""
        ands = [t.i for t in span if t.lower_ == "and" and t.i > need.i + 1]
        if not ands or ands[0] + 3 > span.end:
            return False
        rest = span.doc[ands[0] + 1:span.end]
        said = [t.lower_ for t in rest]
        if any(w in ("nobody", "noone", "none", "gone") for w in said) or any(
                a in ("sold", "no") and b in ("out", "one") or a in ("close", "closes", "shut")
                and b == "in" or a == "only" and b in ("got", "have", "has", "had", "sell")
                for a, b in zip(said, said[1:], strict=False)):
            return True  # "... and nobody's got any", "... and they're all gone", "... and you
            # close in five minutes"
        return False

    def _after_need(self, text: str, span: Span) -> Analysis | None:
        """ "I need my glasses fixed before my flight and the repair counter's shut": after a
        need, a trouble of now after "and", read alone (the parser hung it inside the need)."""
        need = next((t for t in span if t.lemma_ == "need" and t.pos_ == "VERB"), None)
        ands = [t.i for t in span if need is not None and t.lower_ == "and" and t.i > need.i + 1]
        if not ands or ands[0] + 3 > span.end:
            return None
        alone = self._piece(span.doc[ands[0] + 1:span.end].text)
        if not (alone.problem or alone.lack) or alone.over or alone.content is None:
            return None
        return replace(alone, text=text)

    def _reading(self, text: str, doc: Doc, span: Span, answer: str | None,
                 tokens: tuple[tuple[str, str], ...], truncated: bool,
                 spliced: bool, first: int = 0) -> Analysis:
        """The statement read with its main clause the first with content from clause no.
        `first` on."""
        clauses = [read_clause(head) for head in _clause_heads(span, spliced)]
        complaint = any(c.evaluative and not c.negated for c in clauses) or any(
            t.lower_ in self.lexicon.complaint_words and t.pos_ in ("INTJ", "PROPN", "NOUN")
            and not any(d.lower_ in ("no", "any") for d in t.children)  # "not in any pain"
            or t.lower_ in self.lexicon.complaint_words and t.dep_ == "amod" and  # "an awful
            t.head.lemma_.lower() in self.lexicon.small_talk | {"time"}  # week it's been"
            for t in span)
        main = next((c for c in clauses[first:] if c.content is not None), None)
        unable = main is not None and main.negated and main.modality in ("can", "could")
        if main is not None and not unable and (main.negated or set(
                main.content.key.split()) & self.lexicon.good_states):  # type: ignore[union-attr]
            # "It's fine, I'm just tired"
            # "We didn't bring the buggy and my son is shattered": the discomfort is the point.
            # "Dogs aren't allowed in the shop and I've got nobody to hold him": so is a lack.
            main = next((c for c in clauses if c.content is not None and not c.negated
                         and (self._discomfort(c) or self._none(c)) and not _holds(c, main)),
                        main)
        elif main is not None and main.content.phrase.startswith("be to "):  # type: ignore[union-attr]
            # "There's nothing to do and I'm bored stiff": the discomfort is the point.
            main = next((c for c in clauses if c is not main and c.content is not None
                         and not c.negated and self._discomfort(c)), main)
        # A complaint asked as a question and said plainly ("Why is this floor so slippy?"
        # read as "This floor is so slippy.") is no question.
        asked = span.doc.text if any(q.match(text) for q in COMPLAINED_QUESTIONS) else text
        kind = answer or ("question" if _asks(asked, span, main.top if main else None)
                          else "statement")
        unwell = self._unwell(span) if kind == "statement" else None
        if unwell is not None and (main is None or main.content is None or set(
                main.content.key.split()) <= {"not", *LINKING}):  # "doesnt feel well"
            person = main.content.subject if main and main.content and about_person(
                main.content) else None
            return Analysis(text=text, kind=kind, problem=True, lack=True, negated=True,
                            content=unwell, detail=unwell, surface=unwell.phrase,
                            person=person, tokens=tokens, truncated=truncated)
        if main is None:
            return Analysis(text=text, kind=kind, complaint=complaint, tokens=tokens,
                            truncated=truncated, negated=any(c.negated for c in clauses))
        content = main.content
        words = set(content.key.split()) if content is not None else set()
        if kind == "statement" and _displeased(main):  # "I'm not happy.", "Not impressed."
            return Analysis(text=text, kind=kind, complaint=True, tokens=tokens,
                            truncated=truncated)
        no_good = any(t.lower_ == "no" and t.nbor(1).lower_ in NOT_GOOD for t in span[:-1])
        if kind == "statement" and (main.negated or no_good) and main.modality is None and \
                main.subject in (*SITUATION, None) and words and words - {"not"} <= NOT_GOOD:
            # "Oh dear, this isn't good.", "Not good.": a verdict on it all, as "It's annoying"
            return Analysis(text=text, kind=kind, complaint=True, tokens=tokens,
                            truncated=truncated)
        lack = main.negated and (main.modality in ("can", "could") or
                                 main.predicate in self.lexicon.lacks or _came_without(main) or
                                 # "My knife does not cut anymore": a thing past its use
                                 # ("My ankle doesn't hurt anymore" is good news)
                                 self._device(main) and _no_longer(span) and
                                 main.subject not in self.lexicon.body and
                                 main.predicate not in self.lexicon.negative) and not (
            main.modality is None and _not_till(main)) and not _declined(main, span) and not (
            main.predicate in ("have", "get") and main.modality is None and main.object in
            self._troubles | self.lexicon.discomfort)  # "I haven't had a cold all winter"
        # "I won't catch my flight": a negated action one will not manage is a failure, a lack.
        failure = (main.negated and not lack and main.modality in ("will", "would") and
                   content is not None and content.kind == "verb" and not self._discomfort(main)
                   and not self._reluctant(span) and not _declined(main, span)) or \
            never_came(main)  # "never turned up"
        # "I don't feel good", "The heating isn't working", "There aren't any trolleys left".
        broken = main.negated and not _not_till(main) and (
            bool(words & self.lexicon.good_states) or (
            main.head is not None and (main.head.lemma_ in WORKING or self._none(main, True) or (
                main.head.lemma_ in SERVING and self._device(main)) or (
                main.head.lemma_ in DOING and self._device(main) and not any(
                    t.lower_ in ("until", "till", "til", "before") for t in main.head.subtree)) or (
                main.head.lower_ == "going" and self._device(main)) or (  # "none of them are going"
                main.head.lemma_ == "do" and self._device(main) and any(
                    c.dep_ == "dobj" and c.lower_ in ("anything", "owt")
                    for c in main.head.children)))))  # "the remote doesn't do anything"
        # "It isn't warm enough in here", "the table's not big enough": short of what it needs
        broken = broken or main.negated and main.head is not None and \
            main.subject not in ("you",) and main.modality is None and any(
                t.lower_ == "enough" and t.head.pos_ == "ADJ" and t.head.i < t.i
                and t.head.lower_ not in self.lexicon.negative | self.lexicon.wrong_states
                and not (t.i + 1 < len(t.doc) and t.doc[t.i + 1].lower_ == "to")  # "... to worry"
                for t in main.head.subtree)
        # "The sparkling wine is not cold at all": food or drink not as it should be served
        broken = broken or main.negated and main.head is not None and \
            main.subject_token is not None and \
            main.subject_token.lemma_.lower() in SERVED and any(
                c.lower_ in ("cold", "chilled", "hot", "warm", "cooked", "fresh")
                for c in main.head.children if c.dep_ in ("acomp", "attr"))
        # "My bin was not collected for three weeks", "this engraving still isn't done": a
        # service not done, a thing still not ready.
        broken = broken or main.negated and main.head is not None and (
            main.head.lemma_ in UNDONE and main.head.tag_ == "VBN" and any(
                c.dep_ == "auxpass" for c in main.head.children) or
            main.head.lemma_ in ("come", "arrive") and main.subject not in ("i", "we", "you")
            and any(c.lower_ in ("in", "through", "back") and c.dep_ == "prt"
                    for c in main.head.children) or any(
                c.lower_ == "still" for c in main.head.children) and (
                main.head.lower_ in READY or any(c.lower_ in READY for c in main.head.children)
                or main.head.lemma_ in DOING_FOR_ONE | UNSERVED | AWAITED and main.subject not in (
                    "i", "we", "you")))  # "they still haven't called us in"
        # "Dogs aren't allowed in the shop": a rule in the way is a lack, not good news.
        barred = main.negated and main.head is not None and main.head.lemma_ in (
            "allow", "permit") and main.subject not in ("you",) and bool(
                words - {"allowed", "allow", "permitted", "permit", "not"})  # what is barred
        lack = lack or failure or broken or barred or self._none(main)
        if lack and NO_THANKS.search(text):
            lack = False  # "No sugar for me, thanks.": an offer declined
        maybe = over = liked = no_trouble = False
        if lack:
            # "I can't find my keys": the lack itself is the problem, unless it was put right
            # ("Car wouldn't start but my neighbour jumped it for us") or is far from here.
            over = _over(main, clauses) or _elsewhere(main, span) or _long_ago(
                span, _own_words(main, span)) or _habit_of_others(main) or \
                self._coda(span) == "glad" or _false_alarm(span) or \
                _trouble_denied(main)  # "back in the 90s this place had no lifts"
            problem = kind != "question" and not over
            content = negate(main.content, unable=main.modality in ("can", "could"))  # type: ignore[arg-type]
            if content.phrase.startswith("not no "):  # "There's no loo roll"
                content = make_concept(content.key, content.phrase[4:], content.kind,
                                       content.subject)
            if content.phrase.startswith("not be to "):  # "There's nowhere to park"
                content = make_concept(content.key, "not be able to " + content.phrase[10:],
                                       content.kind, content.subject)
        elif main.negated or (no_trouble := self._no_trouble(main)):
            # Polarity is kept: "I am not freezing" is the concept "not freezing".
            content = negate(main.content)  # type: ignore[arg-type]
            problem = False
            # "The helium machine isn't filling anything": a thing not doing what it does
            maybe = kind != "question" and not no_trouble and self._not_doing(main, span)
        else:
            shape = self._problem_shape(main, dismay=self._dismay(doc, span))
            head = main.head
            # "It's too bright in here": too much of anything, even of a good thing.
            excess = head is not None and any(  # not "too good", "too nice to miss"
                c.lower_ == "too" and c.dep_ == "advmod" and (c.i < t.i or t.lower_ in (
                    "far", "way", "much")) and not (
                    t.lower_ in self.lexicon.positive and t.lower_ in self.lexicon.good_states)
                for t in head.subtree for c in t.children)  # "way too tight round the waist"
            liked = head is not None and _having_fun(main) or \
                head is not None and not complaint and not excess and not _tastes_off(main) \
                and not _feels_off(main) \
                and not any(
                c.lower_ == "only" for c in head.children) and (  # "only work in one ear"
                head.lemma_ in POSITIVE or any(t.lower_ == "enough" for t in span)
                or bool((words - _subject_modifiers(main) - self._ironic_opening(span))
                        & self.lexicon.good_states)
                # "The staff are really friendly"; not "Our best man has gone missing"
                or pleasant(main) or eased(main)  # "It's warm and sunny", "The storm passed"
                or _warm_thing(main)  # "this coat's really warm"
                or (head.lemma_ in ENDING and any(c.dep_ == "xcomp" and c.lemma_ not in VITAL
                                                  for c in head.children)
                    and not self._device(main)  # not "The escalator has stopped moving"
                    and not (main.subject_token is not None and main.subject_token.lemma_.lower()
                             in self.lexicon.pets))  # nor "My budgie has stopped chirping"
                or (head.dep_ == "xcomp" and head.head.lemma_ in ENDING  # "It stopped raining"
                    and head.lemma_ not in VITAL))  # not "My rabbit's stopped eating"
            over = _over(main, clauses) or _enjoyed(main, clauses) or \
                _long_ago(span, _own_words(main, span)) or \
                _false_alarm(span) or _with_joy(main) or \
                _habit_of_others(main) or _in_the_news(main) or _elsewhere(main, span) or \
                _gossip(main) or _nothing_wrong(main, span) or _found_again(main) or \
                _timetable(main) or _was_then(main, span) or (
                    head is not None and head.tag_ == "VBD" and _averted(head))  # "almost slipped"
            # "i need somewhere quiet to breastfeed and theres nowhere": a need not met
            # "I need a tent for tomorrow and all the four-person ones are gone", "I need my
            # suit for tomorrow but they say it's only ready next week": a need set against
            unmet = main.top is not None and main.top.lemma_ == "need" and main.subject in (
                "i", "we") and (any(self._none(c) for c in clauses if c is not main) or any(
                    t.lower_ in ("but", "though") and t.i > main.top.i and t.i + 1 < len(doc)
                    and doc[t.i + 1].lower_ not in ("i", "we") for t in span)
                    or self._in_the_way(main.top, span))
            problem = kind != "question" and not liked and not over and \
                not _would_have_been(main, span) and (
                not _nobody(main) or shape == "problem") and (
                complaint or main.intensified or self._discomfort(main) or shape == "problem"
                or excess or unmet)
            maybe = kind != "question" and not problem and shape == "maybe" and \
                not _rescued(main, clauses) and not _long_ago(span, _own_words(main, span)) \
                and not (over and (any(t.lower_ in CONTRAST for t in span)  # "but it passed"
                                   or _nothing_wrong(main, span)))
        means = self._means(span)
        helped = main.helped or any(helping_noun(t) or (
            t.lemma_ in ("help", "work") and t.dep_ == "ROOT" and t.i > span.start
            and not main.negated and any(c.dep_ in ("nsubj", "csubj") for c in t.children)
            and not any(c.lower_ == "only" or c.dep_ == "neg"  # "only work in one ear"
                        for c in t.children)
            and not any(c.dep_ == "nsubj" and (
                c.lemma_.lower() in self.lexicon.people or c.pos_ in ("PRON", "PROPN")
                or c.lower_ in self.lexicon.people) for c in t.children))
            for t in span)
        if problem and self._praise(main):
            problem = False  # "These trainers are sick!", "That film was insane!"
        coda = self._coda(span) if not lack else None
        if coda == "glad":
            # "My little one fell asleep in the buggy, bliss.", "..., it was a lovely ride."
            problem, over, maybe = False, True, False
        elif coda == "ironic" and problem:
            problem, maybe = False, True  # "Lost my keys, brilliant.": ironic? Ask.
        elif coda == "complaint" and not (liked or over or main.advice):
            problem, complaint = kind != "question", True
        laughing = problem and self._laughter.search(text) is not None
        if laughing and main.head is not None and any(
                c.dep_ == "prep" and c.lower_ == "for" for t in (main.head, *main.head.children)
                if t.dep_ in ("acomp", "ROOT") or t == main.head for c in t.children):
            # "I'm so hungry for a bargain, haha.": hungry in a manner of speaking, no concept
            problem, laughing, content = False, False, None
        elif laughing and main.head is not None and main.head.lemma_ == "cry":
            problem, laughing, content = False, False, None  # "lol I'm crying": with laughter
        elif problem and HYPERBOLE & set(re.findall(r"[a-z]+", text.lower())) and any(
                t.lemma_ == "laugh" and t.tag_ == "VBG" for t in span):
            problem, laughing = False, False  # "This game is killing me, I'm laughing so hard"
        elif laughing and HYPERBOLE & set(re.findall(r"[a-z]+", text.lower())):
            problem, maybe = False, True  # "I'm starving lol": a joke? Ask.
        # else laughter is a mood: "I can't stop hiccuping lol" is still a problem
        if maybe and main.head is not None and self._laughter.search(text) and any(
                t.tag_ == "VBD" for t in (main.head, *main.head.children) if t.i <= main.head.i):
            maybe = False  # "I got killed by the zombies three times, ha ha": over, and fun
        if helped:
            problem = maybe = False  # "Drinking a hot tea helps" says what solves it
        advice = means or (main.advice and not main.negated and not complaint and
                           self._acts(main))
        if advice:
            problem = maybe = False  # "Drink hot tea." says what to do ("hot" is a discomfort)
        pest = self._pest(span) if kind == "statement" and not (
            lack or over or advice or helped or main.negated or main.subject == "you"
            or (content is not None and content.kind != "verb" and problem)
            or liked or main.head is not None and main.head.lemma_ in {"go", "leave"}) else None
        if pest is not None:  # "There's a wasp round our table": the creature is the trouble
            problem, maybe = True, False
            content = concept_from(pest, [*(c for c in pest.children if c.dep_ == "det"), pest])
        consequence = self._consequence(clauses, main) if problem else None
        person = self._whom(main)
        if person in ("he", "she", "they"):  # "My husband's feeling faint, he hasn't eaten"
            person = next((named for c in clauses if c is not main and c.content is not None
                           and (named := self._whom(c)) not in (None, "he", "she", "they")),
                          None) or self._named_before(span, main) or person
        elif person is None and problem and (main.subject_token is None or
                                             main.subject_token.lower_ not in ("i", "we")):
            # "My grandson is very upset", "My grandson's upset, he's lost his ticket"; "My
            # husband, his knee is paining", "My sister's with me and the chair's given her a
            # cramp": his or hers, of the one named before
            named = self._named(main.subject_token) if main.subject_token is not None else None
            person = named or (self._named_before(span, main) if main.subject in ("he", "she")
                               or _theirs(main) else None)
        if person is not None and person.endswith("'s"):
            person = person[:-2]  # "My daughter's in tears": the daughter
        return Analysis(
            text=text, kind=kind, complaint=complaint, problem=problem, lack=lack,
            advice=advice, means=means, maybe_problem=maybe, laughing=laughing, over=over,
            person=person,
            consequence=consequence,
            before=happened_before(main) or state_with_past(main, clauses) or
            self._trait_first(span),
            came_from=own_origin(main),
            helped=helped,
            negated=main.negated or no_trouble,
            subject=main.subject, predicate=main.predicate, object=main.object,
            modality=main.modality, content=content,
            surface=content.phrase if pest is not None and content else main.surface,
            detail=(negate(main.detail) if main.negated and main.detail else main.detail)
            if not lack else content,
            tokens=tokens, truncated=truncated)

    def _pest(self, span: Span) -> Token | None:
        """A creature that bothers people, present now ("There's a wasp round our table", "A
        wasp keeps landing on my lemonade"); not one gone, kept off or only talked about."""
        if any(t.dep_ == "neg" or t.lower_ in ("no", "never", "if", "when", "?") for t in span):
            return None
        return next((t for t in span if t.pos_ == "NOUN" and t.lemma_.lower() in
                     self.lexicon.pests and t.dep_ not in ("dobj", "pobj", "conj") and not (
                         t.dep_ == "compound" and t.head.dep_ in ("dobj", "pobj"))), None)

    def _only_dismay(self, doc: Doc) -> bool:
        """The utterance says nothing but dismay ("Oh no!", "Oh god. Oh god.", "Ouch!")."""
        start = self._skip_fillers(doc)  # "Well, that's just great.", "Honestly, what a day."
        said = " ".join(t.lower_ for t in doc if not t.is_punct).replace(" 's", "'s")
        bare = next((said.removeprefix(f"{o} ") for o in ("oh", "ah", "aw", "och", "ach")
                     if said.startswith(f"{o} ")), said)
        if bare in ("no", "nooo") and not doc.text.rstrip().endswith("!"):
            return False  # "Oh, no." answers a question; "Oh no!" is dismay
        if start >= len(doc) and self._covered(doc, ("yes",)):
            return False  # "Oh, I should think so.": a yes, all padding to the parser
        rest = " ".join(t.lower_ for t in doc[start:] if not t.is_punct).replace(" 's", "'s")
        if said.removeprefix("oh ") in EXASPERATED and not doc.text.rstrip().endswith("?"):
            return True  # "Oh, honestly.": said of what is happening, not of anything said
        return bool(doc) and not (self._dismay_words.sub(" ", said).strip(" oh") and
                                  self._dismay_words.sub(" ", rest).strip(" oh"))

    def _complaint_among_asides(self, doc: Doc) -> bool:
        """ "Mamma mia, what a disaster.", "Typical, innit. Bleedin' typical.", "Right.
        Marvellous. Just marvellous.": one or two pieces (between stops and commas) complain of
        nothing in particular and the others say nothing: fillers, a yes, a name, an aside,
        words of another language."""
        pieces = _pieces(doc)
        if len(pieces) < 2:
            return False
        idle = self._idle(doc, pieces, ("yes", "dont_know"))  # "Ooh, I don't know, it's ..."

        said = [p for p in pieces if p.start not in idle]
        if not 0 < len(said) <= 2:
            return False
        words = self.lexicon.complaint_words
        if all(any(t.lower_ in words for t in p) and all(
                t.lower_ in words | self.lexicon.intensifiers | self.lexicon.expletives or
                t.is_stop or t.is_punct for t in p) for p in said):
            return True  # "Typical. Bleedin' typical."
        # Read again only what stands beside something that says nothing and may complain.
        bad = words | self.lexicon.negative | self.lexicon.ironic
        return len(said) < len(pieces) and any(t.lower_ in bad for p in said for t in p) and (
            all(self._vague_complaint(p) for p in said) or
            self._vague_complaint(doc[said[0].start:said[-1].end]))

    def _idle(self, doc: Doc, pieces: list[Span] | None = None,
              kinds: tuple[str, ...] = ("yes",)) -> set[int]:
        """Indexes of the tokens in pieces that say nothing: padding, a set phrase of `kinds`,
        interjections, names, asides, words of another language ("Salamat po, thank you.")."""
        covered = self._covered(doc, kinds)
        idle: set[int] = set()
        for piece in pieces if pieces is not None else _pieces(doc):
            foreign = all(t.is_punct or t.pos_ in ("INTJ", "PROPN") or t.is_alpha and
                          not is_known_word(t.text) or t.lower_ in self.lexicon.expletives
                          for t in piece)  # "Salamat po", "Mamma mia", "flippin' 'eck"
            if all(t.lower_ not in NAYS and (t.i in covered or t.pos_ in ("INTJ", "PROPN")) or
                   t.lower_ in self.lexicon.asides | self.lexicon.expletives or t.is_punct
                   or t.is_alpha and not t.is_stop and not is_known_word(t.text) and (
                       foreign or len(t) <= 2)  # "Yes po": a particle, not "I am parky"
                   for t in piece):
                idle.update(t.i for t in piece)
        return idle

    def _telegraphic(self, doc: Doc) -> Analysis | None:
        """ "Bag... bench. One minute. Gone. Bags gone.", "Card... no. Machine say no. Pay...
        can't.": a trouble said in a few words at a time, by someone short of English; read as
        the thing first named and what became of it ("My bag is gone.")."""
        fragments = [f.strip() for f in re.split(r"\.{2,}|…|[.!?;]", doc.text) if f.strip()]
        if len(fragments) < 3 or any(len(f.split()) > 4 for f in fragments):
            return None
        said = " ".join(fragments).lower()
        if set(said.split()) & (self.lexicon.positive | self.lexicon.good_states):
            return None  # "Nice shop. Good prices. No queue."
        nouns = [t.text.lower() for t in doc if t.pos_ in ("NOUN", "PROPN") and
                 t.lower_ not in self.lexicon.fillers and is_known_word(t.lower_)]
        if not nouns:
            return None
        if re.search(r"\boff\b", said) and len(nouns) > 1:
            plain = f"The {nouns[-1]} has come off my {nouns[0]}."
        elif re.search(r"\b(gone|lost|missing|stolen)\b", said):
            plain = f"My {nouns[0]} is gone."
        elif re.search(r"\b(can't|cannot|no go|not go|no work|not work|broken|stuck|says? no)\b",
                       said) or "no" in (f.lower() for f in fragments):
            plain = f"The {nouns[0]} is not working."
        else:
            return None
        read = self._piece(plain)
        return read if read.problem or read.lack else None

    def _time_complained(self, doc: Doc, statement: Analysis) -> bool:
        """ "This night is going nowhere.", "Such bad luck tonight.", "Oh god. Just... today.":
        the day or the evening complained of, and nothing in it named (no cold, no queue);
        said with anything good in it ("What a lovely evening") it is no complaint."""
        words = {t.lower_ for t in doc} | {t.lemma_.lower() for t in doc}
        if not words & TIME_SPANS or statement.advice or statement.lesson is not None:
            return False
        lexicon = self.lexicon
        vague = VAGUE_SAYING | TIME_SPANS | lexicon.complaint_words | lexicon.expletives
        # "Oh dear, what an afternoon", "goodness me": words of dismay, no praise, nothing named
        dismayed = {"dear", "goodness"}
        pleasant = (lexicon.positive | lexicon.good_states) - dismayed
        if not statement.negated and any(
                t.lower_ in pleasant and t.lower_ != "honestly"
                and not (t.i > 0 and t.nbor(-1).lower_ in ("bad", "hard", "tough", "no"))
                for t in doc):
            return False  # "Good luck in the show tonight", not "such bad luck tonight"
        said = (set(lexicon.fillers) | lexicon.asides | vague | dismayed) - lexicon.people
        # Words of address only where they stand alone ("Oh, man. Tonight, honestly."): "I'll
        # have no flowers for tonight" names the flowers, "my brother says" his news.
        said |= {t.lower_ for t in doc if t.lower_ in lexicon.address and (
            t.i == 0 or t.nbor(-1).is_punct) and (t.i + 1 == len(doc) or t.nbor(1).is_punct)}
        # Words of another language or dialect say nothing here ("Tabarnak", "yinz"), but a
        # doing ("I've been vaping all morning") is what happened then.
        said |= {w for t in doc if not is_known_word(t.lower_) and t.pos_ != "VERB"
                 for w in (t.lower_, t.lemma_.lower())}
        if any(t.pos_ in ("NOUN", "VERB", "ADJ", "PROPN") and not t.is_stop and
               not {t.lower_, t.lemma_.lower()} & said for t in doc):
            return False  # "I've had a bad day, my car broke down": the car is the trouble
        key = statement.content.key.split() if statement.content is not None else []
        return (statement.problem or statement.lack or statement.complaint or bool(key)) and \
            all(w in said for w in key)

    def _vague_complaint(self, piece: Span) -> bool:
        """The piece, read alone, complains of nothing in particular ("what a palaver")."""
        if len(piece) == len(piece.doc):
            return False  # the whole utterance: read the usual way
        alone = self._piece(piece.text)
        return alone.complaint and alone.content is None and not (
            alone.problem or alone.lack or alone.maybe_problem or alone.advice)

    def _coda(self, span: Span) -> str | None:
        """ "glad" or "ironic" when a short glad remark closes what was said, after a comma
        ("..., bliss.", "..., best day ever.", "..., love the buzz."), "complaint" for a short
        complaint ("..., so embarrassing"); else None."""
        commas = [t.i for t in span if t.text in (",", ";", "-")]
        if not commas:
            return None
        words = [t for t in span.doc[commas[-1] + 1:span.end] if not t.is_punct]
        if not words or len(words) > 5 or len(words) == 5 and not (  # "..., it was a lovely ride"
                words[0].lower_ in ("it", "that") and words[1].lemma_ == "be"):
            return None
        said = {t.lower_ for t in words} | {t.lemma_.lower() for t in words}
        if said & self.lexicon.complaint_words and not any(t.dep_ == "neg" for t in words) or \
                " ".join(t.lower_ for t in words) in self.lexicon.dismay:
            return "complaint"  # "the dog has weed on the floor, so embarrassing", "..., oh no"
        if said >= {"no", "loss"} or said >= {"no", "harm"}:
            return "glad"  # "..., no loss", "..., no harm done"
        if any(t.dep_ == "neg" or t.lower_ in self.lexicon.negative for t in words):
            return None
        if "fun" in said:
            return "glad"  # "..., great fun though"
        if said >= {"thank", "god"} or said >= {"thank", "goodness"}:
            return "glad"  # "he didn't turn up, thank god"
        if said & {"thanks", "thank", "cheers", "please", "help"}:
            return None  # "I'm freezing, thanks.", "..., please help."
        if said & self.lexicon.ironic and len(words) < 5:  # "..., lovely." may be ironic;
            return "ironic"  # "..., it was a lovely ride." is not
        if said & (self.lexicon.relief | self.lexicon.positive):
            return "glad"
        return None

    def _after_irony(self, doc: Doc) -> str | None:
        """What follows a first sentence of nothing but words said with irony ("Fantastic.",
        "Oh great!"), or None."""
        sentences = list(doc.sents)
        if len(sentences) < 2:
            return None
        said = [t for t in sentences[0] if not t.is_punct]
        if not said or not any(t.lower_ in self.lexicon.ironic for t in said) or any(
                t.lower_ not in self.lexicon.ironic | {"oh", "ah", "just", "so", "really", "well"}
                for t in said):
            return None
        return doc[sentences[1].start:].text

    def _ironic_opening(self, span: Span) -> set[str]:
        """The words of an opening said with irony ("Oh brilliant, just brilliant, wax all down
        me good trousers"): before a comma, nothing but such words and "oh", "just"."""
        said: set[str] = set()
        for t in span:
            if t.text in (",", "!", ".", ";") and said:
                return said
            if t.lower_ not in self.lexicon.ironic | {"oh", "ah", "just", "how", "so", "really"}:
                return set()
            said |= {t.lower_, t.lemma_.lower()}
        return set()

    def _dismay(self, doc: Doc, span: Span) -> bool:
        """The utterance opens with dismay ("Oh no, ...", "Oops, ...")."""
        before = doc[:span.start].text.lower() if span.start else ""
        opening = " ".join(t.lower_ for t in doc[: span.start + 3] if not t.is_punct)
        return any(opening.startswith(d) or before.startswith(d) for d in self.lexicon.dismay)

    def _none(self, clause: Clause, negated: bool = False) -> bool:
        """ "There is no milk", "I have no money", "There's nowhere to sit": something needed
        is not there; with `negated`, "There aren't any trolleys left"."""
        head = clause.head
        if head is not None and not negated and head.dep_ == "ROOT" and head.pos_ == "NOUN" \
                and any(c.lower_ == "no" and c.dep_ == "det" for c in head.children):
            # "no seats anywhere in the food market": said without a verb
            return head.lower_ not in NO_FORMULA and head.lemma_.lower() not in self._troubles
        if head is not None and not negated and not clause.negated and \
                clause.content is not None and clause.content.phrase.startswith("be to ") and \
                none_to_do(head) is not None:
            return True  # "There's nothing to eat", "I've nowhere to sit", "nothing to drink"
        if head is None or head.lemma_ not in ("be", "have", "get") or clause.negated != negated:
            return False
        if negated:
            return any(c.dep_ == "expl" for c in head.children) or any(
                d.lower_ == "any" and c.lower_ != "more"  # "not hungry any more" is fine
                for c in head.children for d in c.children)
        if any(c.dep_ == "expl" for c in head.children) and any(
                t.lower_ in ("nowhere", "nothing", "nobody", "none") for t in head.subtree):
            return True
        if head.lemma_ in ("have", "get") and any(  # "I've got nobody to hold him"
                c.dep_ == "dobj" and c.lower_ in ("nobody", "nothing", "noone") and any(
                    v.lemma_ not in UNBURDENED and (v.dep_ in ("relcl", "acl") or (
                        v.dep_ == "advcl" and v.i > c.i and head.doc[c.i + 1].lower_ == "to"))
                    for v in (*c.children, *head.children)) for c in head.children):
            return True
        if any(c.dep_ in ("dobj", "attr") and c.lower_ == "none" for c in head.children):
            return True  # "the stall only takes cash and I've got none"
        if head.lemma_ in ("have", "get") and any(
                c.dep_ == "ccomp" and c.lower_ == "left" and any(
                    n.dep_ == "nsubj" and any(d.lower_ == "no" for d in n.children)
                    for n in c.children) for c in head.children):
            return True  # "we've got no nappies left"
        if head.lemma_ in ("have", "get") and self._device(clause) and any(
                c.dep_ == "dobj" and c.lower_ in ("charge", "battery", "power", "juice") and any(
                    d.lower_ == "no" for d in c.children) for c in head.children):
            return True  # "my phone has no charge": no charge left, not free of charge
        # Not a trouble that is not there: "It's no trouble", "I've no complaints".
        return any(c.dep_ in ("attr", "dobj") and any(  # "no more diapers": under "more"
            d.lower_ == "no" and d.dep_ in ("det", "neg") for d in (*c.children, *(
                g for m in c.children if m.lower_ == "more" for g in m.children)))
                   and c.lower_ not in self.lexicon.negative and c.lemma_.lower() not in
                   self._troubles for c in head.children)

    def _no_trouble(self, clause: Clause) -> bool:
        """ "There's no stain", "There are no wasps here", "no queue": a trouble not there."""
        head = clause.head
        return head is not None and head.lemma_ in ("be", "have", "get") and any(
            c.dep_ in ("attr", "dobj") and c.lemma_.lower() in self._troubles and
            any(d.lower_ == "no" for d in c.children)
            for c in head.children)

    def _consequence(self, clauses: list[Clause], main: Clause) -> Concept | None:
        """What a problem leads to, said in the same sentence ("It's pouring and I'll get
        soaked"): a later clause about what will happen."""
        later = clauses[clauses.index(main) + 1:]
        for clause in later:
            if clause.content is None or clause.advice or clause.modality not in (
                    "will", "would", "might", "could", "can"):
                continue
            subject = clause.subject_token
            if clause.subject in ("it", "this", "that") or subject is not None and \
                    subject.pos_ == "NOUN" and subject.lemma_.lower() not in self.lexicon.people \
                    or clause.subject == "they" and main.subject in ("i", "we"):
                # "My car battery is flat, it won't start", "I've got hiccups and they won't go
                # away": the trouble, said again
                continue
            if clause.negated and clause.predicate in ("find", "see", "spot") and \
                    clause.modality in ("can", "could"):
                continue  # "My son's wandered off, I can't see him anywhere": said again
            if clause.negated:
                return negate(clause.content, unable=clause.modality in ("can", "could"))
            return clause.content if clause.modality != "can" else None
        return None

    def _reluctant(self, span: Span) -> bool:
        """ "I'd rather not spend money", "I don't want to": not wanting, no failure."""
        return any(t.lower_ in ("rather", "sooner") or t.lemma_ in ("want", "prefer", "fancy")
                   for t in span)

    def _unwell(self, span: Span) -> Concept | None:
        """ "I don't feel well", "I'm not OK": a good state, negated, as a concept."""
        negated = any(t.dep_ == "neg" for t in span)
        good = next((t for t in span if t.lower_ in self.lexicon.good_states
                     and t.head.lemma_ in ("feel", "be", "look")), None)
        if not negated or good is None:
            return None
        return make_concept(" ".join(sorted([good.lower_, "not"])), f"not {good.lower_}", "state")

    def _problem_shape(self, clause: Clause, dismay: bool) -> str | None:
        """Whether the clause's structure shows a problem: "problem", "maybe" or None.

        A mishap of the speaker or someone with them ("I dropped my ice cream"), a state that is
        wrong ("The lift is broken", "out of order"), a lost or stolen thing, or anything said
        after dismay ("Oops, ...") is a problem; a past action on one's own things ("I left my
        umbrella on the bus") or a thing that keeps happening ("My phone keeps beeping") may be.
        """
        head, words = clause.head, self.lexicon
        if head is None or clause.content is None:
            return None
        if clause.subject_token is not None and clause.subject_token.lemma_.lower() in \
                words.showing and any(c.lower_ == "out" for c in head.children):
            return None  # "The sun popped out", "the new album came out"
        if head.lower_ in COME_APART and any(t.dep_ == "xcomp" and t.lemma_ == "come"
                                             for t in head.subtree):
            return "problem"  # "My laces keep coming undone" (the parser's root is "undone")
        if head.lemma_ == "come" and clause.subject != "you" and any(
                c.dep_ in ("acomp", "oprd", "xcomp") and c.lower_ in COMING_APART
                for c in head.children):
            return "problem"  # "The sleeve is coming unravelled", "my hem's come unstitched"
        if head.lemma_ in ("go", "get") and not clause.negated and any(
                c.dep_ == "advmod" and c.lower_ == "nowhere" for c in head.children) and (
                clause.subject in ("i", "we") if head.lemma_ == "get" else
                clause.subject_token is not None and clause.subject_token.pos_ == "NOUN"
                and clause.subject_token.lemma_.lower() not in words.people):
            return "problem"  # "The queue is going nowhere", "we're getting nowhere"
        if head.lemma_ == "lose" and any(c.dep_ == "dobj" and (
                c.like_num and not any(p.lower_ == "of" for p in c.children)
                or c.lemma_.lower() in CONTESTS) for c in head.children):
            return None  # "the lads have lost six on the bounce", "we lost the match"
        if _nobody(clause):  # "Nothing is missing", "Nobody got hurt"
            # but "no one's coming", "nothing in here fits me": no help, nothing that serves
            tried = head.lemma_ == "happen" and any(  # "I pull the trigger and nothing happens"
                t.lemma_ in TRIED for t in head.sent if t.i < head.i)
            taking = head.lemma_ not in ("take", "accept") or any(  # not "nothing takes long"
                c.dep_ == "dobj" for c in head.children) and clause.subject not in ("nothing",)
            helping = tried or head.lemma_ in UNSERVED and taking or any(  # "nobody can help"
                t.lemma_ in DOING_FOR_ONE and t.pos_ == "VERB"
                for t in head.subtree)  # "nobody will give up a seat", "nobody rang me back"
            return "problem" if helping and not clause.negated else None
        if head.pos_ == "VERB" and head.tag_ in ("VBD", "VBN") and (clause.subject in (
                "i", "we") or any(c.dep_ == "dobj" and any(
                    d.dep_ == "poss" and d.lower_ in ("my", "our") for d in c.children)
                    for c in head.children)) and _by_mistake(head):
            # "I scanned the milk twice by accident", "Someone's picked up my bag by mistake"
            return "problem"
        if any(t.lower_ == "booked" and any(c.lower_ in ("fully", "up", "solid") for c in
                                            t.children) for t in (head, *head.children)):
            return "problem"  # "the ice rink is fully booked till 6"
        if _tastes_off(clause):
            return "problem"  # "The water from the fountain tastes funny, kind of metallic"
        if _overcharged(clause):
            return "problem"  # "The app charged me twice for one trip"
        if _pet_ailing(clause):
            return "problem"  # "My dog is scratching all the time"
        if head.lemma_ in ("have", "get") and clause.subject != "you" and any(
                c.dep_ == "dobj" and c.lemma_.lower() in MESSES | SMEARS for c in head.children) \
                and any(p.dep_ == "prep" and p.lower_ in ("in", "on", "over", "down") and any(
                    d.lower_ in OWN and (o.lemma_.lower() in words.body | WORN)
                    for o in p.children for d in o.children if d.dep_ == "poss")
                    for t in (head, *head.children) for p in t.children):
            return "problem"  # "My daughter's got wax in her hair"
        if _flared_up(clause) or _kept_waiting(clause) or _had_done_to_mine(clause):
            return "problem"  # "My heartburn's started up", "on hold for forty minutes"
        if head.lemma_ == "run" and head.tag_ == "VBG" and clause.subject_token is not None and \
                clause.subject_token.lemma_.lower() in RUNNING_DYES:
            return "problem"  # "The colours are running since I washed it"
        if head.lemma_ == "keep" and any(
                c.tag_ == "VBG" and c.lemma_ == "come" and any(
                    d.lower_ in COME_APART | words.wrong_states for d in c.children)
                for c in head.children):
            return "problem"  # "My laces keep coming undone"
        if head.lemma_ == "make" and clause.subject not in ("i", "we", "you") and any(
                c.dep_ == "dobj" and (c.lower_ in ROWS or c.lemma_.lower() in SOUNDS and any(
                    d.lower_ in BAD_SOUND for d in c.children)) for c in head.children):
            return "problem"  # "The dimmer switch makes a horrible buzzing", "a racket"
        if clause.subject != "you" and not clause.negated and head.pos_ == "VERB" and any(
                c.lower_ == "wrong" and c.dep_ in ("oprd", "advmod", "acomp", "ccomp", "xcomp",
                                                   "dobj") for c in head.children):
            return "problem"  # "They got my order wrong", "they've spelt my name wrong"
        if not clause.negated and clause.subject_token is not None and \
                clause.subject_token.lemma_.lower() in words.holders and any(
                    t.lower_ == "empty" and t.dep_ in ("acomp", "ROOT", "attr")
                    for t in (head, *head.children)):
            return "problem"  # "My wallet's empty", "the hand sanitiser's empty"
        if head.lemma_ in ("knock", "spill", "tip", "slop", "splash") and \
                clause.subject in ("i", "we") and not any(
                    c.dep_ == "dobj" and c.lemma_.lower() in words.people
                    for c in head.children) and any(
                    t.lower_ == "all" and t.i + 1 < len(t.doc) and t.nbor(1).lower_ in (
                        "over", "down") or t.lower_ == "everywhere" for t in head.subtree):
            return "problem"  # "I've knocked my coffee all over the table"
        key = set(clause.content.key.split())
        shown = "out of " not in clause.content.phrase and clause.subject_token is not None \
            and (clause.subject_token.lemma_.lower() in words.showing or any(
                c.lower_ in ("new", "latest") for c in clause.subject_token.children)
                 )  # "the sun's out", "the new iPhone is out"
        if "out" in key and not shown and (
                clause.predicate in ("be", "run", "out") or clause.predicate == "go"
                and "out of " in clause.content.phrase):  # "gone out of stock"
            return "problem"  # "out of order", "out of cash"
        said = {head.lower_} | {c.lower_ for c in head.children if c.dep_ in ("acomp", "attr")}
        if (key | said) & words.wrong_states and (  # "is missing" keys as "miss"
                head.lemma_ == "be" or head.pos_ == "ADJ" or head.tag_ == "VBN"
                or clause.predicate in words.wrong_states or head.lemma_ in ("get", "go", "turn")
                and (said - {head.lower_}) & words.wrong_states) and not _fondly(head):
            return "problem"  # "The lift is broken", "My bag was stolen", "It's delayed"
        if head.lower_ in words.wrong_states and head.tag_ == "VBG" and \
                any(c.lemma_ == "be" and c.dep_ == "aux" for c in head.children):
            return "problem"  # "My ticket is missing"
        lemma = verb_lemma(head.lower_) if head.pos_ == "VERB" else None
        past = head.tag_ in ("VBD", "VBN") or any(c.dep_ == "aux" and c.lemma_ == "have"
                                                  for c in head.children) or (
            head.tag_ == "VBP" and lemma is not None and lemma != head.lower_)
        if head.pos_ == "VERB" and past and clause.subject != "you" and not visit(head) and (
                head.lemma_ in words.mishaps or lemma in words.mishaps) and \
                not _averted(head) and not any(c.dep_ in ("acomp", "oprd") and not (
                    c.lower_ == "open" and _body_object(head)) for c in head.children) \
                and (head.lemma_ not in BEFALLING or _owned(clause.subject_token)):
            # "I dropped my ice cream", "I spilt tea", "I forgot to buy milk" (not "I nearly
            # dropped it", nor "She fell asleep")
            return "problem"
        if head.pos_ == "VERB" and head.lemma_ == "run" and \
                any(c.lower_ == "out" for c in head.children):
            return "problem"
        if head.lemma_ in ("throw", "chuck", "bring") and clause.subject != "you" and any(
                c.dep_ == "prt" and c.lower_ == "up" for c in head.children) and not any(
                    c.dep_ == "dobj" for c in head.children):
            return "problem"  # "My son's just thrown up on his top"
        if head.lemma_ == "run" and any(t.lower_ in ("late", "behind") for t in head.subtree):
            return "problem"  # "The bus is running forty minutes late"
        if clause.subject in DISPENSERS and "empty" in key:
            return "problem"  # "the cash machine is empty"
        if clause.subject in RUNNING_LOW and "low" in key:
            return "problem"  # "my phone battery is low", "we're low on petrol" is a lack
        if _feels_off(clause):
            return "problem"  # "my stomach feels funny", "my arm's gone all weird"
        felt = _felt_state(head)
        if felt is not None and clause.subject != "you" and not clause.negated and \
                felt.lower_ not in words.good_states | words.positive:
            # "he's feeling really shaky", "I feel a bit wobbly": how one feels, not well
            strong = clause.intensified or any(c.lower_ in words.intensifiers and c.i < felt.i
                                               for c in felt.children)
            return "problem" if strong or felt.lower_ in words.negative else "maybe"
        if _long_wait(head) or (clause.subject in ("i", "we") and _waited_long(head)):
            return "problem"  # "the barber has a two hour wait", "the post office queue is ages"
        if self._urgent(clause):
            return "problem"  # "I need the loo", "The baby needs changing"
        if clause.subject != "you" and (head.lemma_ == "struggle" or (
                head.dep_ == "xcomp" and head.head.lemma_ == "struggle")):
            return "problem"  # "I'll struggle to walk round the shops": all but can't
        if head.lemma_ == "need" and any(c.dep_ == "dobj" and c.lemma_ == "drink"
                                         for c in head.children) and clause.subject != "you":
            # "he needs a drink" is thirst; "I need a drink" may be a wish for one: ask
            return "maybe" if clause.subject in ("i", "we") else "problem"
        if not clause.negated and clause.subject != "you" and not clause.advice and any(
                t.lower_ == "instead" and t.i + 1 < len(t.doc) and t.doc[t.i + 1].lower_ == "of"
                for t in head.subtree) and (head.tag_ in ("VBD", "VBN") or any(
                    c.dep_ == "aux" and c.lemma_ == "have" for c in head.children)):
            return "problem"  # "they've dyed my hair orange instead of blonde!!"
        if not clause.negated and clause.subject != "you" and any(
                t.lower_ == "wrong" and t.dep_ == "amod"
                for t in head.subtree):
            return "problem"  # "We got off at the wrong stop", "I bought the wrong size"
        if head.lemma_ in ("get", "have") and clause.subject in ("i", "we") and any(
                c.dep_ == "dobj" and (c.lemma_ in ("fine", "penalty") and any(
                    d.lower_ in ("a", "another") for d in c.children) or c.lemma_ == "ticket"
                    and any(d.lower_ in ("parking", "speeding") for d in c.children))
                for c in head.children):
            return "problem"  # "I got a parking ticket", "we've had a fine"
        if head.lemma_ == "come" and head.tag_ in ("VBD", "VBN") and any(
                c.lower_ in ("off", "apart", "loose", "undone", "unstuck", "unglued")
                and c.dep_ in ("prt", "prep", "advmod", "acomp") for c in head.children) and \
                clause.subject_token is not None and clause.subject_token.pos_ == "NOUN" and \
                clause.subject_token.lemma_.lower() not in words.people:
            return "problem"  # "A wheel came off the pushchair", "the handle's come loose"
        if head.lemma_ in GOING_OFF and head.tag_ in ("VBD", "VBN") and clause.subject not in (
                "i", "we", "you") and any(
                t.lower_ == "as" and t.i > 0 and t.doc[t.i - 1].lower_ in ("just", "right")
                and any(c.dep_ == "nsubj" and c.lower_ in ("i", "we") for c in t.head.children)
                for t in head.subtree):
            return "problem"  # "The bus pulled off just as I got to the stop"
        if head.lemma_ == "grow" and clause.subject != "you" and any(
                c.lower_ == "out" for c in head.children) and any(
                t.lower_ == "of" for t in head.subtree):
            return "problem"  # "My son's grown out of his shin pads"
        if dismay and clause.subject != "you":
            return "problem"
        if (head.lemma_ in ("have", "get") or head.lemma_ == "be" and any(
                c.dep_ == "expl" for c in head.children) or _done_to(head)) and \
                clause.subject != "you" and not clause.negated and \
                _smeared(head):  # "There's candle wax all down my jeans" too
            return "problem"  # "I've got gravy all down my new white trainers"
        if head.lemma_ == "get" and clause.subject != "you" and any(
                c.dep_ in ("dobj", "ccomp") for c in head.children) and any(
                (t.tag_ in ("VBN", "JJ") or t.tag_ == "VBD" and t.dep_ == "ccomp")
                and t.lower_ in CAUGHT_UP and not (  # "a caught fish"
                    t.dep_ == "amod" and t.head.dep_ == "dobj") for t in head.subtree):
            # "The dog's got his lead all tangled round the bench", "got gum stuck on my coat"
            return "problem"
        if head.lower_ in CAUGHT_UP and head.tag_ == "VBN" and clause.subject != "you" and any(
                c.dep_ == "auxpass" and c.lemma_ == "get" for c in head.children) and any(
                c.dep_ == "prep" and c.lower_ in ("in", "on", "under", "between", "round")
                for c in head.children) and not any(c.lower_ == "up" for c in head.children):
            return "problem"  # "My bag got caught in the door"; not "caught up in the film"
        if _pet_ate_something(head, clause):
            return "problem"  # "The dog's eaten something off the floor"
        if _mishap_of_the_day(head, clause) or _a_mess(head, clause) or \
                _turned_colour(head, clause):
            return "problem"
        subject = clause.subject_token
        thing = subject is not None and (subject.pos_ in ("NOUN", "PROPN") or subject.lower_ in (
            "everything", "all")) and subject.lemma_.lower() not in words.people and \
            subject.lower_ not in words.people and not _named_companion(subject)
        if thing and subject is not None and (subject.lower_ in words.body
                                              or subject.lemma_.lower() in words.body):
            return "problem"  # "My head is pounding", "My ears are ringing"
        # "My new tattoo is stinging like mad", "it's throbbing" (the -ing taken for a state)
        doing = [head, *(c for c in head.children if c.dep_ == "acomp" and c.lower_.endswith(
            "ing"))] if head.lemma_ == "be" or head.pos_ == "VERB" else []
        if any(t.lemma_ in PAINS or verb_lemma(t.lower_) in PAINS for t in doing if t.tag_ in (
                "VBG", "VBZ", "VBP", "JJ") and not any(c.dep_ == "xcomp" for c in t.children)) \
                and not clause.negated and clause.subject != "you":  # not "itching to go"
            return "problem"
        # "My goggles fog up": a verb the tagger took for a noun still has its subject; "My
        # icing slides off", "My tattoo sticks to my top": a subject it took for a modifier
        owner = _owned_modifier(head) if subject is None else None
        thing = thing or owner is not None and owner.lemma_.lower() not in words.people
        verb = head.pos_ == "VERB" or head.pos_ == "NOUN" and head.dep_ == "ROOT" and (
            owner is not None or any(c.dep_ == "nsubj" for c in head.children))
        if thing and head.lemma_ == "be" and any(  # "My bag of prawns is dripping everywhere"
                c.dep_ == "acomp" and c.lower_.endswith("ing") and c.tag_ == "JJ" and
                verb_lemma(c.lower_) in words.failures for c in head.children):
            return "problem"
        if thing and verb and (head.lemma_ in words.failures
                                              or lemma in words.failures or (
                                                  head.dep_ == "xcomp" and
                                                  head.head.lemma_ in ("stop", "quit"))):
            return "problem"  # "The escalator has stopped (moving)", "My ticket has expired"
        if head.lemma_ == "keep" and any(c.tag_ == "VBG" and c.dep_ in ("dobj", "xcomp") and
                                         c.lemma_ in words.failures for c in head.children):
            return "problem"  # "The screen keeps flickering" (the parser takes it for an object)
        if head.lemma_ == "run" and head.tag_ == "VBG" and clause.subject != "you" and \
                not clause.negated and any(
                c.dep_ in ("acomp", "advmod", "oprd") and c.lower_ in ("slow", "late", "low")
                for c in head.children):
            return "problem"  # "My watch is running slow", "we're running low on nappies"
        if head.dep_ == "xcomp" and head.tag_ == "VBG" and (head.head.lemma_ == "keep" or (
                thing and head.head.lemma_ in ("start", "begin"))):
            return "maybe"  # "it keeps beeping", "my hearing aid has started whistling"
        if thing and head.tag_ == "VBG" and head.lemma_ in NOISES and not clause.negated:
            return "maybe"  # "My hearing aid is whistling": a kettle's whistling is no trouble
        if head.pos_ == "VERB" and (head.lemma_ in words.negative or
                                    head.lower_ in words.negative) and clause.subject != "you" \
                and not any(t.lower_ in words.positive for t in head.subtree):
            return "problem"  # "The kids are screaming"; not "crying with laughter"
        possessed = any(c.dep_ == "dobj" and any(d.lower_ in ("my", "our") for d in c.children)
                        for c in head.children)
        taken_from = any(c.dep_ == "prep" and any(  # "taken money out of my account"
            d.lower_ in ("my", "our") for o in c.subtree for d in o.children)
            for c in head.children)
        if past and (possessed or taken_from) and clause.subject in ("someone", "somebody") and (
                head.lemma_ in ("take", "grab", "swipe", "pinch", "nick", "pocket", "move")
                or head.lemma_ in words.mishaps or lemma in words.mishaps):
            return "problem"  # "Somebody took my trolley", "Somebody's dinged my door"
        if thing and head.lemma_ in WORKING and not clause.negated and any(
                c.lower_ == "only" for c in head.children):
            return "problem"  # "my headphones only work in one ear"
        if thing and head.lemma_ == "come" and any(
                c.dep_ in ("prt", "prep", "advmod", "acomp") and c.lower_ in COME_APART
                for c in head.children):
            return "problem"  # "the sole's come off my shoe", "my laces have come undone"
        if thing and head.lemma_ in ("come", "turn") and any(
                c.dep_ in ("acomp", "oprd", "advcl", "xcomp", "advmod")
                and c.lower_ in words.wrong_states for c in head.children):
            return "problem"  # "The photocopies are all coming out smudged", "... all blurry"
        if thing and head.lemma_ == "dry" and not clause.negated and any(
                c.dep_ == "prt" and c.lower_ == "up" for c in head.children):
            return "problem"  # "My new fountain pen's dried up already"
        if clause.subject != "you" and not clause.negated and (head.lemma_ != "be" or any(
                c.dep_ == "acomp" and c.lower_.endswith("ing") and c.lemma_ not in ADORNING
                for c in head.children)) and head.lemma_ not in ADORNING and \
                _all_over_mine(head):
            # "Jam's squirted all down my best shirt"; "The sauce is dripping all down my
            # coat", its "dripping" parsed as an adjective
            return "problem"
        if (thing or head.lemma_ in ("have", "get") or any(
                c.dep_ == "expl" for c in head.children)) and any(
                c.dep_ == "prep" and c.lower_ == "in" and any(
                    o.lower_ in SENSITIVE and any(d.lower_ in OWN for d in o.children)
                    for o in c.children)
                for t in (head, *head.children) for c in t.children):
            return "problem"  # "my contact lens has folded up in my eye", "something in my eye"
        if any(c.dep_ == "expl" for c in head.children) and any(
                t.dep_ == "prep" and t.lower_ in ("on", "onto") and t.head.lower_.endswith("ing")
                and any(o.dep_ == "pobj" and _own_body_part(o, words.body) for o in t.children)
                for t in head.subtree):
            return "problem"  # "there's water dripping on my head from the ceiling"
        if head.lemma_ == "bring" and clause.subject != "you" and any(
                c.dep_ == "prt" and c.lower_ == "on" for c in head.children) and any(
                t.lemma_.lower() in words.ailments for t in head.subtree if t.pos_ == "NOUN"):
            return "problem"  # "The strobe lights are bringing on one of my migraines"
        if any(t.lower_ == "inside" and t.i + 1 < len(t.doc) and t.doc[t.i + 1].lower_ == "out"
               for t in head.subtree) and head.lemma_ == "turn":
            return "problem"  # "the wind's just turned my brolly inside out"
        if head.lemma_ == "cover" and head.tag_ == "VBN" and any(
                c.dep_ == "prep" and c.lower_ in ("in", "with") and any(
                    o.lemma_.lower() in MESSES for o in c.children) for c in head.children):
            return "problem"  # "the steps are covered in ice", "my seat's covered in gum"
        if thing and head.tag_ == "VBN" and head.lemma_ in ("take", "occupy") and any(
                c.dep_ == "auxpass" for c in head.children) and subject is not None and any(
                t.lemma_.lower() in OCCUPIED for t in (subject, *subject.conjuncts)):
            # "the parent and child spaces": the parser may make "parent" the subject
            return "problem"  # "all the parent and child spaces are taken"
        if (past or _coming(head)) and head.lemma_ in COMING_OFF and any(
                c.dep_ == "prt" and c.lower_ in COMING_OFF[head.lemma_] or _out_of_mine(c)
                for c in head.children) and \
                subject is not None and clause.subject not in ("i", "we", "you") and \
                subject.lemma_.lower() not in words.people | words.pets:
            return "problem"  # "one of my gel nails has popped off", "the heel came off"
        if past and clause.subject in ("someone", "somebody") and _made_off_with(head):
            return "problem"  # "someone's walked off with my shopping bag"
        if thing and past and head.lemma_ == "go" and head.tag_ == "VBN" and subject is not None \
                and any(d.lower_ in ("my", "our") for d in subject.children) and not any(
                    c.dep_ in ("prt", "prep", "advmod", "acomp") for c in head.children):
            return "problem"  # "My purse has gone" (not "my headache's gone off", "gone down")
        if thing and head.lemma_ == "be" and subject is not None and any(
                c.dep_ == "acomp" and c.lower_ == "gone" and not any(c.children)
                for c in head.children) and any(d.lower_ in ("my", "our")
                                                for d in subject.children) and \
                subject.lemma_.lower() not in self._troubles:
            return "problem"  # "my airpods case is gone, i literally just had it"
        placed = any(c.dep_ == "prep" and c.lower_ in ("on", "in", "at", "behind")
                     for c in head.children) or any(  # "I've left my passport in the car"
            p.dep_ == "prep" and any(o.lemma_.lower() in LEFT_BEHIND for o in p.children)
            for c in head.children if c.dep_ == "dobj" for p in c.children)
        companion = subject is not None and subject.lemma_.lower() in words.people and any(
            c.dep_ == "dobj" and any(d.lower_ in ("his", "her", "their") for d in c.children)
            for c in head.children)
        left_it = head.lemma_ == "leave" and any(  # "I've left it at home"
            c.dep_ == "dobj" and c.lower_ in ("it", "them") for c in head.children) and any(
            o.lemma_ in LEFT_BEHIND for p in head.children if p.dep_ == "prep"
            for o in p.children if o.dep_ == "pobj")
        things = [c for c in head.children if c.dep_ == "dobj" and c.pos_ == "NOUN"
                  and c.lemma_.lower() not in words.people | words.pets]
        left_behind = head.lemma_ == "leave" and bool(things) and any(
            # "I've left the changing bag in the car", "... on the kitchen table"
            o.lemma_.lower() in LEFT_BEHIND | {"table"} for t in (head, *things)
            for p in t.children if p.dep_ == "prep" for o in p.children if o.dep_ == "pobj")
        if past and (placed or left_behind) and head.lemma_ not in NOT_PLACING and (
                (possessed or left_it or left_behind) and clause.subject in ("i", "we")
                or companion):
            # "I left my umbrella on the bus", "my mam's left her stick on it", "I've left it
            # at home"
            return "maybe"
        if (past or head.tag_ == "VBG") and possessed and thing and head.lemma_ in SWALLOWING:
            # "The pay machine's swallowed my parking ticket", "it keeps eating my coins"
            return "problem"
        if past and possessed and thing and head.lemma_ not in RESOLVING:
            return "maybe"  # "The machine took my card" (not "the cobbler fixed my boots")
        if head.lemma_ == "go" and clause.subject != "you" and any(
                c.dep_ in ("acomp", "xcomp", "oprd") and c.lower_ in ("missing", "astray", "awol")
                for c in head.children):
            return "problem"  # "Our best man's gone missing"
        if thing and past and head.lemma_ == "go" and any(
                c.dep_ == "prep" and c.lower_ == "on" and any(
                    d.lower_ in OWN for o in c.children for d in o.children)
                for c in head.children):
            return "problem"  # "The zip's gone on my case": it has given way
        if clause.subject in ("i", "we") and _threatened(head, words.mishaps):
            return "problem"  # "At this rate I'm going to miss my bus"
        if head.lemma_ in ("poke", "dig", "stick", "jab", "cut", "rub") and \
                clause.subject != "you" and any(
                    c.dep_ == "prep" and c.lower_ in ("into", "in") and any(
                        _own_body_part(o, words.body) for o in c.children)
                    for c in head.children):
            return "problem"  # "a wire on my brace poking into my cheek"
        if thing and head.lemma_ in CHAFING and any(
                c.dep_ == "dobj" and _own_body_part(c, words.body) or c.dep_ == "prep" and
                c.lower_ in ("at", "on", "into", "against") and any(
                    _own_body_part(o, words.body) for o in c.children)
                for c in head.children):
            return "problem"  # "these shoes are pinching my toes", "chafing at the back of my
            # foot"
        if head.lemma_ in ("sound", "look") and clause.subject not in (
                "i", "we", "you", "that", "this", "it") and any(
                c.dep_ in ("acomp", "oprd", "advmod", "dobj") and (
                    c.lower_ in words.wrong_states or c.lower_ in SOUNDING_WRONG)
                for c in head.children):
            return "problem"  # "my vinyl sounds all crackly", "my voice sounds all echoey"
        if past and head.lemma_ in ("go", "turn") and clause.subject != "you" and any(
                c.lower_ in TURNED or (c.lemma_ in ("colour", "color") and any(
                    d.dep_ == "amod" for d in c.children))
                for c in head.children if c.dep_ in ("acomp", "attr", "oprd", "npadvmod", "dobj")):
            return "problem"  # "the screen's gone all black", "my lad's gone a funny colour"
        if thing and head.lemma_ == "be" and not clause.negated and any(
                c.dep_ in ("advmod", "acomp", "prt") and c.lower_ == "off" and not any(c.children)
                for c in head.children):
            # "the escalator's off again": not running; "the heating's off" may be in the way
            return "problem" if any(t.lower_ == "again" for t in head.subtree) else "maybe"
        if thing and head.lemma_ in LIMITED and not clause.negated and any(
                c.lower_ == "only" for c in head.children):
            return "maybe"  # "the parking machine only takes coins": is that in the way?
        found = shape(clause)  # "Our pushchair has a puncture", "I've been overcharged"
        if found is None and self._on_oneself(clause):
            return "maybe"  # "There's a big bubble on my heel", "There's hair down my collar"
        if found is None and head.dep_ == "xcomp" and head.head.lemma_ == "keep" and any(
                c.dep_ == "xcomp" and c.tag_ == "VBG" and c.i < head.i
                for c in head.head.children):
            return "maybe"  # "It keeps veering left" (the parser's head is "left")
        return found

    def _on_oneself(self, clause: Clause) -> bool:
        """ "There's a wire on my brace", "there's hair down the back of my collar": something
        there on one's body or what one wears (not "in my bag", where things are kept)."""
        head = clause.head
        if head is None or head.lemma_ != "be" or clause.negated or not any(
                c.dep_ == "expl" for c in head.children):
            return False
        worn = self._worn
        for prep in head.subtree:
            if prep.dep_ != "prep" or prep.lower_ not in ON_ONESELF:
                continue
            for place in (c for c in prep.children if c.dep_ == "pobj"):
                owner = place
                if place.lower_ in ("back", "front", "side", "inside", "top", "bottom"):
                    owner = next((g for p in place.children if p.lower_ == "of"
                                  for g in p.children if g.dep_ == "pobj"), place)
                if (owner.lemma_.lower() in worn or owner.lower_ in worn) and any(
                        c.dep_ == "poss" and c.lower_ in ("my", "our") for c in owner.children):
                    return True
        return False

    def _failing_somewhere(self, doc: Doc) -> bool:
        """A verb of a thing failing anywhere in the utterance ("it squeaks like anything",
        "it's starting to rip"), when nothing else was read as a trouble: not a figure of speech
        ("dying to", "cracking", "buzzing"), not under "if" or "nothing", not beside a good
        word, not in a clause that says which thing ("the show where the cake collapsed")."""
        words = self.lexicon
        if any(t.lower_ in NOT_NOW or t.lower_ in words.positive or t.lower_ in words.good_states
               for t in doc):
            return False
        failing = self._failing
        return any(
            t.pos_ == "VERB" and t.lemma_ in failing and t.lower_ not in ("buzzing", "torn")
            and t.dep_ not in ("relcl", "acl", "amod") and not any(
                c.dep_ == "neg" or (c.dep_ == "dobj" and t.lemma_ == "freeze")
                or c.dep_ == "aux" and c.lemma_ in ("will", "would", "might", "could", "may")
                for c in t.children) and _a_thing_at_hand(t)  # not "It'll rip": what may come
            for t in doc)

    def _needing(self, span: Span) -> bool:
        """ "I need a coat", "my nan needs her tablets": a need of the speaker or someone with
        them, said outright (not "so I need freezer bags", which says why; not "everything I
        need"; not "I need to go now", which is leaving)."""
        for need in span:
            if need.lemma_ != "need" or need.pos_ != "VERB" or need.dep_ not in ("ROOT", "conj") \
                    or _on_the_way(need) or any(c.dep_ == "neg" or c.lower_ in ("so", "if")
                                                for c in need.children):
                continue
            put_off = any(t.lower_ == "but" and t.i > need.i and any(
                c.lemma_ == "wait" for c in t.head.rights) for t in span)  # "but I'll wait"
            if not put_off and any(c.dep_ == "nsubj" and self._one_of_us(c)
                                   for c in need.children):
                return True
        return False

    def _one_of_us(self, subject: Token) -> bool:
        """The speaker, or someone with them ("I", "we", "my nan", "our Kayleigh")."""
        return subject.lower_ in ("i", "we") or _named_companion(subject) or (
            subject.lemma_.lower() in self.lexicon.people
            and any(c.dep_ == "poss" and c.lower_ in ("my", "our") for c in subject.children))

    def _urgent(self, clause: Clause) -> bool:
        """A need of the body that cannot wait, of the speaker or someone with them ("I need the
        loo", "Our little one needs changing", "My nan needs a sit down")."""
        head = clause.head
        if head is None or clause.subject in ("you", None):
            return False
        if head.dep_ == "xcomp" and head.head.lemma_ == "need" and head.tag_ == "VBG":
            return head.lemma_ in self.lexicon.urges  # "needs changing", not "to change it"
        return head.lemma_ == "need" and any(
            c.dep_ in ("dobj", "xcomp") and c.lemma_.lower() in self.lexicon.urges
            for c in head.children)

    def _named_before(self, span: Span, main: Clause) -> str | None:
        """Someone with the speaker, named before the main clause ("My mum's here with me,
        she lost her hair ...", "The music is too loud for my baby, she is covering her
        ears"), as said: whom "he" or "she" stands for."""
        end = main.head.i if main.head is not None else span.end
        return next((named for token in span if token.i < end and token.dep_ in (
            "nsubj", "nsubjpass", "pobj", "ROOT", "npadvmod", "dep", "poss")
            and (named := self._named(token))), None)

    def _named(self, token: Token) -> str | None:
        """ "my little boy", "me mam": someone with the speaker, named, as said."""
        words = self.lexicon
        known = words.people | words.pets | words.young | words.female | words.male
        if token.pos_ not in ("NOUN", "PROPN") or token.lemma_.lower() not in known or not any(
                c.dep_ in ("poss", "compound") and c.lower_ in ("my", "our", "me", "ma")
                for c in token.children):
            return None
        said = [t for t in token.subtree if t.i <= token.i and t.dep_ in (
            "poss", "amod", "compound") or t == token]
        return " ".join(t.lower_ for t in said)

    @staticmethod
    def _whom(clause: Clause) -> str | None:
        """Whom the clause is about when not the speaker ("my wife", "my girlfriend" for her
        phone, "he")."""
        content = clause.content
        if content is not None and about_person(content):
            return content.subject
        whose = owner(content) if content is not None else None
        return whose or (clause.subject if clause.subject in ("he", "she", "they") else None)

    def _not_doing(self, clause: Clause, span: Span) -> bool:
        """ "The lift doesn't go to the top floor", "my phone never holds its charge": a thing
        not doing what it is for, which may be in the way (not "it doesn't leak", "it doesn't
        cost much": a bad thing not done, a want not had)."""
        head = clause.head
        return head is not None and clause.negated and clause.modality is None and \
            head.pos_ == "VERB" and head.lemma_ not in UNDEMANDING and \
            head.lemma_ not in self._faults and self._device(clause) and \
            clause.subject_token is not None and \
            clause.subject_token.lemma_.lower() not in self.lexicon.body and \
            not _not_till(clause) and not _over(clause, [clause]) and \
            not any(t.lower_ in self.lexicon.positive for t in span)

    def _device(self, clause: Clause) -> bool:
        """The clause is about a thing, not a person, a pet or the weather's "it"."""
        subject = clause.subject_token
        return subject is not None and subject.pos_ in ("NOUN", "PROPN") and \
            subject.lemma_.lower() not in self.lexicon.people | self.lexicon.pets and \
            subject.lower_ not in self.lexicon.people and not _named_companion(subject)

    def _praise(self, clause: Clause) -> bool:
        """Slang that turns a bad word good, said of a thing: "This place is sick!", "That
        film was insane!" (of a person, a pet, a body part or what one puts up with it is
        meant: "My son is sick", "The traffic is insane")."""
        head, subject = clause.head, clause.subject_token
        meant = self.lexicon.body | self.lexicon.burdens | self.lexicon.hassles
        if head is not None and (head.lemma_ == "be" or head.i == 1) and not clause.negated and any(
                (t.lower_ in SLANG_PRAISE or t.tag_ == "JJS" and t.lemma_.lower() in SLANG_PRAISE)
                and t.dep_ in ("amod", "attr", "compound") and t.i < len(t.doc) - 1
                and (t.i == 0 or t.nbor(-1).lower_ in ("a", "an") or  # "the sickest ride ever"
                     t.tag_ == "JJS" and t.nbor(-1).lower_ == "the" and t.nbor(1).pos_ == "NOUN")
                and t.nbor(1).is_alpha and not {
                    t.nbor(1).lower_, t.nbor(1).lemma_.lower()} & (
                        meant | self.lexicon.people | self.lexicon.pets | self.lexicon.discomfort
                        | self.lexicon.ailments)
                for t in head.subtree):
            return True  # "That's a sick tattoo", "Sick trainers, these!" (not "he's a sick man")
        if head is None or subject is None or clause.negated:
            return False
        said = {head.lower_} | {c.lower_ for c in head.children if c.dep_ in ("acomp", "attr")}
        if subject.lower_ in ("it", "that", "this") and said & SLANG_PRAISE and any(
                t.lower_ in SLANG_PRAISE | self.lexicon.positive and t.i < subject.i
                for t in head.doc):
            return True  # "That toy is wicked, it's well sick!": praise said twice
        if not self._device(clause):
            return False
        return bool(said & SLANG_PRAISE) and not {subject.lemma_.lower(), subject.lower_} & meant

    def _means(self, span: Span) -> bool:
        """ "By wearing a coat.", "With an umbrella.": the means to an end, a way to solve it."""
        words = [t for t in span if not t.is_punct]
        if len(words) < 2 or words[0].lower_ not in ("by", "with", "using"):
            return False
        if words[0].lower_ == "by":
            return words[1].tag_ == "VBG"
        return not any(t.pos_ in ("VERB", "AUX") and t.tag_ != "VBG" for t in words[1:])

    def _acts(self, clause: Clause) -> bool:
        """True when an imperative names an action, not only a state ("Get cold." is a cause)."""
        words = set(clause.content.key.split()) if clause.content else set()
        done_to = clause.head is not None and any(  # "Freeze it with an ice cube"
            c.dep_ == "dobj" and c.lemma_.lower() not in self.lexicon.body and
            not c.lower_.endswith(("self", "selves")) for c in clause.head.children)
        return done_to or bool(words - self.lexicon.discomfort - BECOMING)

    def _discomfort(self, clause: Clause) -> bool:
        """True when the content names a discomfort, by its key or as it was said."""
        words = set(clause.content.key.split()) if clause.content else set()
        words |= {w.lower() for w in clause.surface.split()}
        head = clause.head
        # Another clause's words: one joined on, or one spliced on before ("The rain stopped,
        # we can look now"), not what one feels ("I feel like I'm freezing").
        joined = {t.i for c in head.children if (c.dep_ in ("conj", "advcl") or (
            c.dep_ == "ccomp" and c.i < head.i)) and c.pos_ in ("VERB", "AUX") and any(
                n.dep_ in ("nsubj", "nsubjpass", "expl") for n in c.children)
                  for t in c.subtree} if head is not None else set()
        if head is not None and not clause.advice:  # "I've got a stomach ache"
            words |= {t.lower_ for t in head.subtree if t.pos_ in ("NOUN", "ADJ")
                      and t.i not in joined}
            # "a full breakfast" is no discomfort; "a sore throat" is one
            words -= {t.lower_ for t in head.subtree if t.dep_ == "amod" and t.head.dep_ in (
                "dobj", "pobj") and t.lower_ in PLACE_STATES}
        for verb in head.subtree if head is not None else ():
            if verb.pos_ == "VERB" and any(c.dep_ == "dobj" and c.lemma_.lower() not in
                                           self.lexicon.body for c in verb.children):
                # Done to something: "I'm freezing some leftovers", "It's raining discounts".
                words -= {verb.lower_, verb.lemma_.lower()}
        return bool(words & self.lexicon.discomfort)


def _clause_heads(span: Span, spliced: bool = True) -> list[Token]:
    """The heads of the clauses in a span: its roots and their conjoined clauses, after an
    imperative spliced on before them ("Take a paracetamol, the pharmacy sells them.") and,
    with `spliced`, after a clause spliced on before a comma."""
    heads: list[Token] = []
    for token in span:
        if token.head == token or not (span.start <= token.head.i < span.end):
            heads.extend(c for c in token.lefts if _spliced_imperative(c, span))
            # "I'm not cold at all, thanks.", "I'm so cold, please help.": the parser makes
            # the thanks or the plea the root.
            # "..., I nearly went flying": the parser may hang the clause on an auxiliary.
            hosts = [token, *(a for a in token.lefts if a.dep_ in ("aux", "auxpass"))]
            for c in (c for h in hosts for c in h.children if c.i < token.i and (
                    (token.pos_ in ("NOUN", "INTJ") or token.lemma_ == "help")
                    and c.dep_ == "ccomp" and c.pos_ in ("VERB", "AUX")
                    or spliced and c.dep_ in ("ccomp", "advcl") and _spliced(c, token))):
                heads.extend([*(_spliced_within(c) if spliced else []), c, *_conjoined(c)])
            heads.append(token)
            heads.extend(_conjoined(token))
            # "some petrol car's parked in the EV bay so I can't charge": what follows "so"
            heads.extend(c for c in token.children if c.dep_ == "advcl" and c.i > token.i and
                         c.pos_ in ("VERB", "AUX") and _so_unable(c))
            # "someone's parked so close I cant get my door open": what one cannot do, after
            # "so"; "the cabbie says he doesn't take cards and I've got no cash": one's own
            heads.extend(c for c in token.subtree if c.i > token.i and c not in heads and (
                c.dep_ == "ccomp" and _unable_after_so(c) or
                c.dep_ == "conj" and c.head.dep_ == "ccomp" and _of_speaker(c)))
    return heads


def _spliced_within(clause: Token) -> list[Token]:
    """The clauses spliced on before a spliced clause, in order: "My little girl's wandered
    off" in "My little girl's wandered off, she's five, she's got a red coat on"."""
    found: list[Token] = []
    for c in clause.children:
        if c.i < clause.i and c.dep_ in ("ccomp", "advcl") and _spliced(c, clause):
            found += [*_spliced_within(c), c]
    return found


def _of_speaker(head: Token) -> bool:
    return any(c.dep_ in ("nsubj", "nsubjpass") and c.lower_ in ("i", "we") for c in head.children)


def _unable_after_so(clause: Token) -> bool:
    """ "... so close I can't get my door open": the speaker cannot do it, after "so"; not
    "so loud I can't hear myself think", which only says how loud."""
    if clause.lemma_ == "hear" and any(c.lower_ == "myself" for c in clause.subtree):
        return False
    return _of_speaker(clause) and any(c.dep_ == "neg" for c in clause.children) and any(
        c.dep_ == "aux" and c.lower_ in ("ca", "can", "could", "cannot")
        for c in clause.children) and any(
            (t.lower_ in ("so", "such") or t.lower_ == "that" and t.i + 1 < len(t.doc) and
             t.nbor(1).pos_ in ("ADJ", "ADV")) and t.i < clause.i  # "parked that close"
            for t in clause.doc)


def _perfect(head: Token) -> bool:
    """The clause is in the present perfect: what has happened and holds now ("they've lost
    my order")."""
    return head.tag_ == "VBN" and any(c.dep_ == "aux" and c.lower_ in ("'ve", "have", "has", "'s")
                                      for c in head.children)


def _so_unable(clause: Token) -> bool:
    """ "... so I can't charge": what one cannot do, said after "so"."""
    kids = {(c.dep_, c.lower_) for c in clause.children}
    return ("mark", "so") in kids and any(d == "neg" for d, _w in kids) and any(
        d == "aux" and w in ("ca", "can", "could", "cannot") for d, w in kids)


WH_TAGS = ("WP", "WRB", "WDT")
# Pronouns that are the subject after an inverted auxiliary, however the parser hung them.
QUESTION_SUBJECTS = frozenset({"that", "this", "it", "you", "i", "we", "they", "he", "she"})


ENDS = (".", "!", "?")  # the ends of sentences


def _segments(span: Span, marks: tuple[str, ...] = (",", ";", "-", "\u2013", "\u2014")
              ) -> list[Span]:
    """The span cut at its commas, semicolons and dashes (or the `marks` given)."""
    cuts = [t.i for t in span if t.lower_ in marks and t.i < span.end - 1]
    bounds = [span.start, *(i + 1 for i in cuts), span.end]
    return [span.doc[a:b] for a, b in zip(bounds, bounds[1:], strict=False) if b > a]


def _own_trouble_told(segment: Span) -> bool:
    """Said in the order of a statement, of the speaker or the speaker's own ("my date's really
    cold?", "the brakes don't really stop me?"): a rising tone, no question."""
    return any(t.dep_ in ("nsubj", "nsubjpass") and (t.lower_ in ("i", "we") or any(
        c.lower_ in ("my", "our") for c in t.children)) and t.i < t.head.i for t in segment) \
        or any(t.dep_ in ("dobj", "pobj") and (t.lower_ in ("me", "us") or any(
            c.lower_ in ("my", "our") for c in t.children)) for t in segment)


def _question_shaped(segment: Span, inverted: bool = True) -> bool:
    """A segment that opens as a question does: a question word or an inverted auxiliary
    ("where am I meant to change him", "have you seen them")."""
    words = [t for t in segment if not t.is_punct]
    if not words:
        return False
    lead = words[0]
    if lead.tag_ in WH_TAGS:
        return not opens_condition(lead) and not _exclamative(words)
    # "is the air con even on": the subject may come with its determiner and modifiers
    at = 1
    while at < len(words) - 1 and words[at].dep_ in ("det", "poss", "amod", "compound", "nummod"):
        at += 1
    if lead.pos_ != "AUX" or len(words) < 2 or words[at].dep_ not in ("nsubj", "expl") and not (
            lead.lemma_ == "be" and words[at].dep_ == "attr") and not (  # "is the heating on?"
            lead.lemma_ == "be" and words[at].lower_ == "there") and (  # "is there a loo?"
            words[at].lower_ not in QUESTION_SUBJECTS):  # "is that normal?", misparsed
        return False
    # Without a question mark only "did you ..." asks: "is it me or is it cold in here" does not.
    return inverted or words[at].lower_ in ("you", "ya", "u")


def _exclamative(words: list[Token]) -> bool:
    """ "What a day", "How annoying": an exclamation, not a question."""
    if len(words) < 2:
        return False
    lead, second = words[0], words[1]
    if lead.lower_ == "what":
        return second.lower_ in ("a", "an")
    return lead.lower_ == "how" and second.pos_ in ("ADJ", "ADV") and (
        len(words) == 2 or words[2].pos_ not in ("AUX", "VERB", "NOUN", "PRON", "DET"))


def _asks(text: str, span: Span, head: Token | None) -> bool:
    """Whether the clause of `head` asks something. A statement before a question after a
    comma stays a statement ("I'm freezing, what should I do?"), as does one after a question
    ("Where the hell are my keys, I've lost them") or an exclamation ("What a day, I've lost my
    keys"); "When it rains I get wet." asks nothing."""
    # cut at sentence ends too: "The lift is broken. Can you help?" states, then asks
    segments = [p for s in _segments(span) or [span] for p in _segments(s, ENDS)
                if any(t.is_alpha for t in p)] or [span]
    here = next((s for s in segments if head is not None and s.start <= head.i < s.end),
                segments[0])
    if untag(text).rstrip().endswith("?"):
        tail = segments[-1]
        if here == tail and not _question_shaped(here) and _own_trouble_told(here):
            return False  # "um so my date's like really cold and she didn't bring a coat?"
        if here != tail and _question_shaped(here) and ASKED_TAG.match(tail.text):
            return True  # "Is it going to rain later, do you know?"
        lead = next((t for t in tail if not t.is_punct), None)
        if here != tail and not _question_shaped(here) and _own_trouble_told(here) and \
                lead is not None and lead.pos_ != "AUX":
            return False  # "It won't fit in my truck, y'all got delivery?" (not "..., isn't it")
        return here == tail or not _question_shaped(tail)
    return _question_shaped(here, inverted=False)  # "is it me or is it cold in here"


# A tag after a question that only asks it again ("..., do you know?", "..., any idea?").
ASKED_TAG = re.compile(r"\s*(?:do\s+you\s+know|any\s+idea|d'you\s+know|you\s+know|do\s+you\s+"
                       r"think|would\s+you\s+say|does\s+anyone\s+know)\s*\?*\s*$", re.IGNORECASE)


def _so_rooted(span: Span) -> bool:
    """The parser made what one does about it the root, with the trouble hung under it ("It
    just switches itself off, so I prop it up on a book"): the clause before "so" is meant."""
    root = next((t for t in span if t.head == t), None)
    return root is not None and root.tag_ == "VBP" and any(
        c.dep_ == "advmod" and c.lower_ == "so" for c in root.children) and any(
        c.dep_ == "nsubj" and c.lower_ in ("i", "we") for c in root.children) and any(
        c.dep_ == "ccomp" and c.i < root.i for c in root.children)


def _spliced(clause: Token, root: Token) -> bool:
    """A clause of its own before a comma that the parser hung under the next one ("I've lost
    my little boy, he was right here", "The queue is ridiculous, I've been stood here")."""
    between = clause.doc[clause.right_edge.i:root.i]  # the comma may hang in the clause
    return any(t.lower_ in (",", ";", "-") for t in between) and any(
        c.dep_ in ("nsubj", "nsubjpass", "expl") for c in clause.children) and not any(
        c.dep_ == "mark" for c in clause.children)


# Adverbs that say a mishap did not happen ("I nearly dropped my phone, phew!").
AVERTED = frozenset({"nearly", "almost", "narrowly"})


# Noises a thing makes that may be its fault or its job ("my hearing aid is whistling").
NOISES = frozenset({"whistle", "beep", "buzz", "hum", "click", "bleep", "flash"})
# A noise a thing makes ("it makes a horrible buzzing", "the fan's making a racket"), and how
# one says it is a bad one.
SOUNDS = frozenset({"noise", "sound", "buzzing", "buzz", "humming", "hum", "clicking", "click",
                    "rattle", "rattling", "whine", "whining", "screech", "squeal", "grinding",
                    "puff", "pop", "popping", "hiss", "crackle", "crackling", "bang", "thud"})
ROWS = frozenset({"racket", "din", "row", "clatter", "racquet"})
BAD_SOUND = frozenset({"horrible", "awful", "terrible", "loud", "funny", "weird", "strange",
                       "odd", "horrendous", "dreadful", "grinding", "scary", "nasty", "high"})
# What a thing looks when it is spoilt ("the present looks a mess", "my room's a state").
SPOILT = frozenset({"mess", "state", "wreck", "tip", "pigsty", "bombsite"})


def _turned_colour(head: Token, clause: Clause) -> bool:
    """ "This cheap ring is turning my finger green": a part of one made a wrong colour."""
    return head.lemma_ in ("turn", "make") and not clause.negated and any(
        c.dep_ == "dobj" and c.lemma_.lower() in lexicon().body for c in head.children) and any(
        c.dep_ in ("oprd", "ccomp", "xcomp", "acomp") and c.lower_ in TURNED
        for c in head.children)


def _a_mess(head: Token, clause: Clause) -> bool:
    """ "The present looks a mess", "the car's a tip": one's thing spoilt to look at."""
    subject = clause.subject_token
    return head.lemma_ in ("be", "look") and not clause.negated and subject is not None and \
        subject.pos_ in ("NOUN", "PROPN", "ADJ") and \
        subject.lower_ not in ("place", "world") and any(
            c.dep_ in ("attr", "dobj", "oprd") and c.lemma_ in SPOILT and not any(
                d.dep_ == "prep" for d in c.children)  # "a state of the art ..."
            for c in head.children)


def _named_first(span: Span) -> bool:
    """ "It's her dementia, it gets worse ...": the clause before the first comma says what it
    is ("it's the ..."); the parser hangs it under the clause after."""
    comma = next((t.i for t in span if t.text == ","), None)
    if comma is None or span[0].lower_ not in ("it", "it's", "its"):
        return False
    return any(t.lemma_ == "be" and t.i < comma and it_is_the(t) for t in span)


def _order_then_aside(span: Span) -> bool:
    """An order, then after a comma what "they" or "it" do ("Try the repair counter, they do
    it while you wait"): the order is the way to solve it."""
    segments = _segments(span)
    if len(segments) < 2 or len(segments[0]) < 3:
        return False
    first = next((t for t in segments[0] if t.lower_ not in ("maybe", "perhaps", "just", "so")),
                 None)
    after = next((t for t in segments[1] if not t.is_punct), None)
    return first is not None and first.tag_ == "VB" and first.lemma_ not in HEEDING and \
        first.dep_ in ("ROOT", "ccomp", "advcl") and \
        after is not None and after.lower_ in ("they", "it", "that", "there")


# Verbs that only ask for attention before the point ("Look, it's broken again").
HEEDING = frozenset({"look", "listen", "see", "wait", "hang", "hold", "come", "excuse", "pardon",
                     "forgive", "guess", "believe", "imagine", "mind", "hear"})


def _done_to(head: Token) -> bool:
    """A thing done, not to be done: "she's knocked soy sauce all over her dress", and "I've
    got icing all down my jumper" with "got" parsed as an auxiliary."""
    done = head.tag_ == "VBD" or any(c.dep_ == "aux" and c.lemma_ in ("have", "get", "got")
                                     for c in head.children) and head.tag_ in ("VBN", "VBG")
    return done and (any(c.dep_ == "dobj" for c in head.children) or head.tag_ == "VBG")


def _smeared(head: Token) -> bool:
    """Something "all over" or "all down" one's things or body: a mess on them."""
    doc = head.doc
    return any(t.lower_ in ("over", "down") and t.i > head.i and doc[t.i - 1].lower_ == "all"
               and any(w.tag_ == "PRP$" or w.lower_ in ("me", "us", "him", "her")
                       for w in doc[t.i + 1:t.i + 5])  # "all down the back of my neck"
               for t in head.subtree)


# How a part leaves the thing it belongs to ("come off", "come undone").
COME_APART = frozenset({"off", "apart", "undone", "loose", "unstuck", "unstitched", "unglued",
                        "away"})
# How a made thing comes apart ("coming unravelled"), beside COME_APART's "off", "apart".
COMING_APART = frozenset({"unravelled", "unraveled", "unstitched", "unglued", "unstuck", "undone",
                          "apart", "loose", "unwound", "unpicked", "unthreaded"})
# Past doings with one's things somewhere that leave nothing behind ("I've done my donation in
# the van", "I bought my coat in the sale"), unlike "I left my umbrella on the bus".
NOT_PLACING = frozenset({"do", "buy", "have", "make", "bring", "wear", "see", "find", "eat",
                         "drink", "try", "enjoy", "take", "meet", "watch", "book", "order",
                         "spend", "pay", "use", "finish", "start", "win", "get", "give",
                         "show", "sign", "fill", "collect", "pick"})
# Whose: one's own or a companion's ("grit in my eye", "something in her eye").
OWN = frozenset({"my", "our", "his", "her", "their"})
# Failure verbs as often said of good things or in jest ("dying to see it", "a cracking day",
# "smashed it", "break a leg", "popped in", "the rain stopped").
FIGURATIVE_FAILURES = frozenset({"die", "stop", "break", "drop", "pop", "smash", "crack", "forget",
                                 "miss", "fall", "burn", "stick", "smoke", "ice", "sprain",
                                 "kill", "flood", "collapse"})
# What makes a trouble not one of now ("if it dies", "nothing broke", "when it rains").
NOT_NOW = frozenset({"nothing", "nobody", "no", "never", "if", "when", "whenever", "year", "ago"})
# What the speaker is that makes a thing in the way ("and I'm on crutches").
PRESSED = frozenset({"crutches", "wheelchair", "pregnant", "diabetic", "schedule", "hurry",
                     "rush", "miles", "nowhere", "break", "period", "deadline", "walker", "far",
                     "buggy", "pram", "twins"})
# What the speaker has due at a time ("my shift starts in twenty minutes", "a do tonight").
DUE = frozenset({"train", "flight", "plane", "bus", "shift", "appointment", "lift", "party",
                 "do", "wedding", "meeting", "exam", "interview", "class", "lesson", "match",
                 "show", "gig", "funeral", "ferry", "coach", "taxi", "booking", "reservation",
                 "dinner", "date"})
TIME_BOUND = re.compile(r"\b(?:in\s+(?:\w+\s+){0,2}(?:minutes?|mins?|hours?|hrs?|seconds?)|"
                        r"tonight|tomorrow|today|now|at\s+(?:\d|one|two|three|four|five|six|"
                        r"seven|eight|nine|ten|eleven|twelve|noon|midday)|by\s+\d|till\s+\w+|"
                        r"until\s+\w+|this\s+(?:afternoon|evening|morning))\b", re.IGNORECASE)
# A time that is close and fixed ("in ten minutes", "by four", "at 6").
SOON = re.compile(r"\b(?:in\s+(?:\w+\s+){0,2}(?:minutes?|mins?|hours?|hrs?)|by\s+\d|at\s+\d)",
                  re.IGNORECASE)
# What one sees through or wears on the face ("a smear on my glasses", "a wire on my brace").
SEEN_THROUGH = frozenset({"glasses", "lens", "lenses", "goggles", "brace", "braces", "visor",
                          "heel"})
# Where a thing there is on one's body or clothes ("a bubble on my heel", "hair down my collar").
ON_ONESELF = frozenset({"on", "in", "inside", "down", "over", "under", "behind", "round",
                        "around", "across", "between"})
# Where a thing that got in hurts ("grit in my eye").
SENSITIVE = frozenset({"eye", "eyes", "ear", "ears", "throat", "nose", "mouth", "tooth", "teeth",
                       "shoe", "shoes", "boot", "boots", "trainer", "trainers", "sock", "socks",
                       "tyre", "tyres", "tire", "tires"})
# Good words that, negated and said of the situation, are a verdict on it ("this isn't good").
NOT_GOOD = frozenset({"good", "great", "ideal", "right", "ok", "okay", "fine", "acceptable", "fair",
                      "nice", "funny", "fun", "brilliant", "clever", "cool", "on", "well"})
# What a thing has gone or turned that is wrong with it ("the screen's gone black").
TURNED = frozenset({"black", "blank", "dead", "dark", "fuzzy", "blurry", "funny", "weird", "pale",
                    "grey", "gray", "white", "green", "purple", "numb", "soft", "flat", "mouldy",
                    "moldy", "stale", "sour", "wonky", "blotchy", "puffy", "swollen", "manky",
                    "blue", "red", "shaky", "trembly", "clammy", "sweaty", "dizzy", "woozy",
                    "warm", "cold", "soggy", "hard", "lumpy", "runny"})  # "my pint's gone warm"
# What a thing may only do, in a way that may be in someone's way ("only takes coins").
LIMITED = frozenset({"take", "accept", "come", "go", "run", "open", "work"})
# What makes a thing covered in it a mess or a hazard ("covered in ice").
MESSES = frozenset({"ice", "water", "sick", "vomit", "mud", "oil", "grease", "glass", "puddle",
                    "poo", "wee", "snow", "gum", "sauce", "ketchup", "paint", "crumb", "litter",
                    "rubbish", "bird", "pee", "blood", "dirt", "dust"})
# What one wears, which a mess spoils ("paint on my new coat").
WORN = frozenset({"coat", "jacket", "shirt", "top", "dress", "jumper", "trouser", "jeans",
                  "skirt", "shoe", "trainer", "hair", "tie", "scarf", "blouse", "suit", "sleeve",
                  "collar", "hat", "outfit", "uniform", "boot", "glove", "sock", "leggings"})
# What sticks to one's hair or clothes and will not come off ("wax in her hair").
SMEARS = frozenset({"wax", "glue", "glitter", "chocolate", "jam", "icing", "ink", "tar", "sap",
                    "slime", "butter", "cream", "lipstick", "nail"})
# Nouns after "no" that make a set phrase, not a thing that is not there ("no worries").
NO_FORMULA = frozenset({"thanks", "thank", "worries", "worry", "problem", "problems", "way",
                        "idea", "chance", "bother", "rush", "clue", "need", "matter", "probs",
                        "prob", "joke", "kidding", "fear", "sir", "mate", "love", "dear"})


def _nobody(clause: Clause) -> bool:
    """The clause is about no one or nothing ("Nobody got hurt", "no one's coming")."""
    subject = clause.subject_token
    return clause.subject in NOBODY or subject is not None and subject.lower_ == "one" and any(
        c.lower_ == "no" for c in subject.children)


def _none_of(token: Token) -> bool:
    """The word after a leading "no" names what is not there ("no seats", "no one")."""
    if token.lower_ in ("one", "body", "-"):
        return token.lower_ != "-" and token.i + 1 < len(token.doc)
    return token.pos_ in ("NOUN", "PROPN") and token.lower_ not in NO_FORMULA and \
        token.lemma_.lower() not in NO_FORMULA and (token.i + 1 < len(token.doc) or
                                                    token.tag_ == "NNS")  # "no seats"


# What nobody doing is a trouble ("no one's coming", "nothing fits me"); not how one feels
# about others ("Nobody cares about me" is met with care, see nlp/safety.py).
# What others still have not done, and one waits for ("they still haven't called us in").
AWAITED = frozenset({"call", "fix", "deliver", "send", "reply", "arrive", "ring", "email", "text"})
# What nobody does for one that leaves one waiting ("nobody bring us the game we ask for").
DOING_FOR_ONE = frozenset({"help", "serve", "answer", "give", "offer", "move", "bring", "ring",
                           "call"})
UNSERVED = frozenset({"come", "answer", "serve", "fit", "work", "respond", "open", "tell", "take",
                      "accept", "hear"})


# What one needs enough of ("my battery is low").
RUNNING_LOW = frozenset({"battery", "charge", "petrol", "fuel", "credit", "signal", "ink",
                         "data", "money", "cash", "gas", "sugar", "sugars", "blood", "oxygen",
                         "pressure"})
# Waiting in a line, and how long it takes ("a two hour wait", "the queue is ages").
WAITS = frozenset({"wait", "queue", "line", "delay", "waiting"})
SPANS_OF_TIME = frozenset({"minute", "min", "mins", "minutes", "hour", "hours", "hr", "hrs"})
AGES = frozenset({"ages", "forever", "miles", "massive", "mental", "insane", "crazy"})


def _felt_state(head: Token) -> Token | None:
    """The adjective of "I feel X" / "he's feeling X", or None."""
    if head.pos_ == "ADJ" and head.dep_ == "acomp" and head.head.lemma_ == "feel":
        return head
    if head.lemma_ == "feel":
        return next((c for c in head.children if c.dep_ == "acomp" and c.pos_ == "ADJ"), None)
    return None


def _long_wait(head: Token) -> bool:
    """A wait or queue said with how long it is: a number of minutes or hours, or "ages"."""
    words = list(head.subtree)
    if not any(t.lemma_.lower() in WAITS and t.pos_ == "NOUN" for t in words) or any(
            t.lower_ in ("only", "just", "barely") for t in words):
        return False  # not "the wait was only five minutes"
    timed = any(t.lower_ in SPANS_OF_TIME and any(c.dep_ == "nummod" for c in t.children)
                for t in words)
    return timed or any(c.dep_ in ("attr", "acomp") and c.lower_ in AGES for c in head.children)


# Verbs of waiting one's turn, and the fewest minutes of them that make a long wait.
WAITING = frozenset({"wait", "queue", "stand", "stood", "sit", "hang"})
LONG_MINUTES = 15
NUMBERS = {"fifteen": 15, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
           "ninety": 90}


def _waited_long(head: Token) -> bool:
    """ "we've queued for forty minutes", "I've been waiting for an hour", "... for ages": one
    has waited long (not "for five minutes")."""
    if head.lemma_ not in WAITING and head.lower_ not in WAITING:
        return False
    auxes = {c.lower_ for c in head.children if c.dep_ == "aux"}
    if not auxes & {"'ve", "have", "has", "'s", "am", "'m", "are", "'re", "is", "been"} or \
            auxes & {"will", "'ll", "would", "'d", "can", "could", "might"}:
        return False  # still waiting: not "I waited ... and it was worth it", "I'll wait"
    spans = [o for c in head.children if c.dep_ == "prep" and c.lower_ == "for"
             for o in c.children if o.dep_ == "pobj"]
    spans += [c for c in head.children if c.dep_ in ("dobj", "npadvmod")]  # "queuing 20 mins"
    for span in spans:
        if span.lower_ in AGES:
            return True
        count = next((c for c in span.children if c.dep_ in ("nummod", "det")), None)
        if span.lemma_ in ("hour", "hr") and count is not None:
            return True  # "an hour", "two hours"
        if span.lemma_ in ("minute", "min") and count is not None:
            number = NUMBERS.get(count.lower_.split("-")[0]) or (
                int(count.text) if count.text.isdigit() else 0)
            return number >= LONG_MINUTES
    return False


def _by_mistake(head: Token) -> bool:
    """ "by accident", "by mistake", "accidentally": done without meaning to."""
    return any(c.lower_ in ("accidentally", "mistakenly") or c.lower_ == "by" and any(
        o.lower_ in ("accident", "mistake") for o in c.children) for c in head.children)


# Where one leaves a thing one then lacks ("I've left it at home", "... in the car").
# How a part of a thing comes away from it ("the heel has come off", "a button popped off").
COMING_OFF = {"come": {"off"}, "pop": {"off"}, "fall": {"off", "out"}, "break": {"off"},
              "snap": {"off"}}  # not "the sun came out"
# How a thing got caught up in something ("got his lead all tangled").
CAUGHT_UP = frozenset({"tangled", "knotted", "trapped", "wedged", "caught", "snagged", "jammed",
                       "stuck"})
# Places to sit or park that someone else may have taken ("the spaces are taken").
OCCUPIED = frozenset({"space", "seat", "table", "spot", "bay", "chair", "bench", "place",
                      "charger", "point", "locker", "cubicle", "pump", "machine", "trolley"})


# Mishaps that befall a thing by themselves: one's own thing ("my chocolate's melted", "the
# fabric I bought has shrunk"), not the snow or the prices.
BEFALLING = frozenset({"melt", "shrink", "leak"})


def _owned(subject: Token | None) -> bool:
    """The subject is someone's thing: "my ...", "the baby's ...", "the ... I bought"."""
    return subject is not None and any(
        c.dep_ == "poss" or c.dep_ == "relcl" and any(
            s.dep_ == "nsubj" and s.lower_ in ("i", "we") for s in c.children)
        for c in subject.children)


# What a thing does to a part of one's body that hurts ("these boots are rubbing my heel").
CHAFING = frozenset({"pinch", "chafe", "rub", "scratch", "dig", "squeeze", "crush", "hurt",
                     "poke", "stab", "sting", "nip", "bite", "itch", "irritate", "graze",
                     "jab", "prick", "cut", "burn", "blister", "squash", "squish", "press",
                     "strangle", "choke"})


def _own_body_part(noun: Token, body: frozenset[str]) -> bool:
    """ "my toes", "the back of my foot": a part of one's own body (or someone's with one)."""
    parts = [noun, *(o for c in noun.children if c.dep_ == "prep" and c.lower_ == "of"
                     for o in c.children if o.dep_ == "pobj")]
    return any((p.lower_ in body or p.lemma_.lower() in body) and any(
        d.lower_ in OWN for d in p.children) for p in parts)


def _coming(head: Token) -> bool:
    """What will or may happen ("my clothes will fall out"), not what one would like."""
    return any(c.dep_ == "aux" and c.lower_ in ("will", "'ll", "might", "may", "could")
               for c in head.children)


def _made_off_with(head: Token) -> bool:
    """ "walked off with my bag", "made off with our trolley": took a thing of mine."""
    return any(c.lower_ in ("off", "away") for c in head.children) and any(
        c.dep_ == "prep" and c.lower_ == "with" and any(
            o.dep_ == "pobj" and any(d.lower_ in ("my", "our") for d in o.children)
            for o in c.children) for c in head.children)


def _averted(head: Token) -> bool:
    """ "I almost slipped", "I was nearly out of charge": what nearly was, and was not."""
    return any(c.lower_ in AVERTED and c.dep_ == "advmod" for c in head.children) or \
        head.lemma_ == "be" and any(c.lower_ in AVERTED and c.dep_ == "advmod"
                                    for t in head.children if t.dep_ in ("prep", "acomp")
                                    for c in t.children)


def _would_have_been(main: Clause, span: Span) -> bool:
    """ "I was going to be late for my eye test but they squeezed me in anyway": a trouble
    that was coming, and then did not."""
    going = main.head.head if main.head is not None and main.head.dep_ == "xcomp" else None
    return going is not None and going.lower_ == "going" and any(
        c.lower_ in ("was", "were") and c.dep_ == "aux" for c in going.children) and any(
        t.lower_ == "but" and t.i > going.i for t in span)


def _holds(outer: Clause, inner: Clause) -> bool:
    """The outer clause's words hold the inner clause ("I'm not cold, thanks" under "thanks")."""
    return outer.head is not None and inner.head is not None and \
        outer.head.pos_ in ("NOUN", "INTJ", "VERB") and outer.head.lemma_ != "be" and \
        outer.head.is_ancestor(inner.head)


def _conjoined(token: Token) -> list[Token]:
    """The clauses conjoined to a clause head, along the chain ("I've sat down and they're
    fine now")."""
    found: list[Token] = []
    for c in token.children:
        if c.dep_ == "conj" and c.pos_ in ("VERB", "AUX", "ADJ"):
            found += [c, *_conjoined(c)]
    return found


# Subjects that say the trouble is nowhere.
NOBODY = frozenset({"nothing", "nobody", "none", "noone", "no one"})
# What a later clause says of a trouble that is over ("but it's gone", "I'm better now").
OVER = frozenset({"gone", "over", "better", "fine", "warm", "found", "worth", "asleep", "toasty",
                  "cosy", "comfy", "open"})


def _over(main: Clause, clauses: list[Clause]) -> bool:
    """A trouble in the past that a later clause says is over ("I was cold earlier but I'm
    warm now.", "We were lost but we've found the way.", "I had a headache but it's gone.")."""
    head = main.head
    if head is None:
        return False
    later = clauses[clauses.index(main) + 1:]
    # "Car wouldn't start", "I'd left my bag": the past too
    if not any(t.tag_ == "VBD" or (t.lower_ in ("would", "'d") and (
            main.negated or head.tag_ == "VBN")) or (t.lower_ == "could" and main.negated)
               for t in (head, *head.children) if t.i <= head.i or t.dep_ in ("aux", "auxpass")):
        return _relieved(main, later)
    if _rescued(main, clauses) or _then_not_now(head, later) or any(
            c.head is not None and not c.negated and _going_again(c.head) and
            _contrasted(c.head) for c in later):
        return True
    good = lexicon().good_states | OVER
    return any(c.head is not None and not c.negated and not _moved(c.head) and (
        c.head.tag_ != "VBD" and (
            pleasant(c) or eased(c) or c.head.lemma_ in ("go", "find", "pass", "stop", "work",
                                                         "ease", "dry")  # "it's eased off now"
            or c.head.lemma_ == "wear" and any(p.lower_ == "off" for p in c.head.children)
            or _settled(c.head) or bool(c.content is not None and
                                        set(c.content.key.split()) & good))
        or c.head.lemma_ in RESOLVING)  # "... but the AA sorted it"
        or c.head is not None and c.head.tag_ == "VBD" and _contrasted(c.head)
        and _recovered(c.head) or c.head is not None and not c.negated and _put_right(c.head)
        or (_dealt_with(c) or _back_here(c)) and not any(o.negated for o in later)
        and not any(t.lower_ in good for t in head.subtree)  # not "The film was brilliant"
        or c.head is not None and _but(c.head) and any(  # "I was worried about it but ..."
            t.lower_ in FEARED for t in (head, *head.children) if t.dep_ in ("acomp", "ROOT"))
        for c in later)


# A worry in the past: "I was worried about the alloys but ..." was a fear, now over.
FEARED = frozenset({"worried", "scared", "afraid", "concerned", "nervous", "anxious"})


def _but(head: Token) -> bool:
    """A "but" opens the clause of `head` (not "only": "I've only got a card on me")."""
    return any(t.lower_ in ("but", "though", "although", "however") and t.i < head.i
               for t in head.subtree) or any(c.dep_ == "cc" and c.lower_ == "but"
                                              for c in head.head.children if c.i < head.i)


def _back_here(later: Clause) -> bool:
    """ "..., but he's right here now", "but she's back": someone lost is with one again."""
    head = later.head
    return head is not None and head.lemma_ == "be" and _but(head) and any(
        c.dep_ == "advmod" and c.lower_ in ("here", "back") for c in head.children)


def _dealt_with(later: Clause) -> bool:
    """ "..., but I've charged it at the kiosk", "but I've just had a sandwich", "but the
    painkillers have kicked in": after a past trouble, what has been done since, itself no
    trouble (not "but I've lost the charger", "but it's still not working")."""
    head, words = later.head, lexicon()
    if head is None or later.negated or not _but(head) or head.tag_ != "VBN" or \
            later.subject == "you" or later.modality is not None:
        return False
    perfect = any(c.dep_ == "aux" and c.lemma_ == "have" and c.tag_ in ("VBP", "VBZ")
                  for c in head.children)
    lemma = verb_lemma(head.lower_) or head.lemma_
    troubled = bool({lemma, head.lemma_} & (words.mishaps | words.failures | words.negative)) \
        or any(t.lower_ in ("still", "again") or t.dep_ in ("acomp", "oprd") and (
            t.lower_ in words.discomfort | words.wrong_states) for t in head.subtree)
    return perfect and not troubled and lemma not in ("spend", "use", "miss")


# What one says of a good time just had: "That was unreal", "it was a cracking game".
GOOD_TIME = SLANG_PRAISE | frozenset({"heavenly", "amazing", "fun", "cracking", "incredible",
                                      "awesome", "class", "epic", "immense"})


def _good_time(head: Token) -> bool:
    """ "That was unreal", "but it was a cracking game": what was just done was good."""
    if head.lemma_ != "be" or head.tag_ != "VBD" or any(c.dep_ == "neg" for c in head.children) \
            or not any(c.dep_ == "nsubj" and c.lower_ in ("that", "it", "this")
                       for c in head.children):
        return False
    return any(c.dep_ in ("acomp", "attr") and (c.lower_ in GOOD_TIME or any(
        a.dep_ == "amod" and a.lower_ in GOOD_TIME for a in c.children))
        for c in head.children)


# What one has when one is enjoying oneself ("having a right laugh", "having a blast").
FUN = frozenset({"laugh", "blast", "ball", "fun", "giggle", "whale"})


def _having_fun(clause: Clause) -> bool:
    """ "I'm rubbish at this but I'm having a right laugh": a good time, whatever came before."""
    return clause.head is not None and not clause.negated and clause.modality is None and \
        clause.subject in ("i", "we") and clause.head.lemma_ == "have" and any(
            o.dep_ == "dobj" and o.lower_ in FUN for o in clause.head.children)


def _enjoyed(main: Clause, clauses: list[Clause]) -> bool:
    """A later clause that says the person loved it: "That escape room absolutely destroyed
    us and we loved every minute"; or a past trouble beside a good time: "That was unreal, I
    actually screamed!", "I lost on time, but it was a cracking game"."""
    head = main.head
    if head is not None and head.tag_ == "VBD" and any(
            _good_time(t) for t in head.sent if t.i != head.i):
        return True
    if any(c.head is not None and _having_fun(c) and _contrasted(c.head)
           for c in clauses[clauses.index(main) + 1:]):
        return True  # "I'm cold but we're having a laugh"
    return any(c.head is not None and not c.negated and c.subject in ("i", "we") and
               c.head.lemma_ in ("love", "enjoy", "adore") and c.modality is None and any(
                   o.dep_ in ("dobj", "npadvmod") and (o.lower_ in ("it", "that") or any(
                       d.lower_ in ("every", "all") for d in o.subtree))
                   for o in c.head.children)  # the trouble itself, not "I love these shoes"
               for c in clauses[clauses.index(main) + 1:])


# Said of a thing that is working again: "it's back up", "back on", "back open".
BACK_AGAIN = frozenset({"up", "on", "open", "online", "working", "running", "to"})
# What a trouble is now, when it is over: "it's plastered up now and fine".
NOW_WELL = frozenset({"fine", "ok", "okay", "better", "sorted", "good", "grand", "alright"})


def _put_right(head: Token) -> bool:
    """A later clause that says the trouble was put right: "but it's back up", "it's
    plastered up now and fine", "the kiosk put a new pin in" (not "it's fine, it's broken")."""
    words = [t.lower_ for t in head.subtree]
    if any(t.dep_ == "neg" or t.lower_ in ("still", "need", "want") for t in head.subtree):
        return False  # "it's still not back up", "I need it back on"
    if any(a == "back" and b in BACK_AGAIN for a, b in zip(words, words[1:], strict=False)):
        return True
    if "now" in words and set(words) & NOW_WELL or head.lemma_ == "be" and "all" in words and \
            set(words) & {"sorted", "fixed", "resolved", "good", "fine"}:
        return True  # "... it's plastered up now and fine", "so it's all sorted"
    if head.lemma_ in ("come", "put") and any(c.lower_ == "back" and c.dep_ in ("advmod", "prt")
                                              for c in head.children) and (
            head.lemma_ == "come" or _but(head)):
        return True  # "but it's come back now", "but the chap put it back in a second"
    return head.lemma_ in ("put", "fit", "give", "get", "buy") and head.tag_ == "VBD" and any(
        c.dep_ == "dobj" and any(d.lower_ == "new" for d in c.children) for c in head.children) \
        and _but(head)  # "... but I bought a new one"


# Words that put a past trouble at a time gone by, and a later one now.
THEN = frozenset({"yesterday", "earlier", "before"})
NOW = frozenset({"today", "now", "anymore", "tonight"})


def _then_not_now(head: Token, later: list[Clause]) -> bool:
    """ "the pharmacy queue was long yesterday but there's nobody there today": a trouble at a
    time gone by, and "but" now, not worse ("but it's even longer today") nor again."""
    clause = [t for t in head.subtree if t.i <= head.i or t.dep_ not in ("conj", "cc")]
    if not any(t.lower_ in THEN or (t.lower_ == "last" and t.head.lower_ in ("night", "time"))
               for t in clause):
        return False
    return any(c.head is not None and _contrasted(c.head) and
               any(t.lower_ in NOW for t in c.head.subtree) and
               not any(t.tag_ in ("JJR", "RBR") or t.lower_ in ("still", "again", "worse")
                       for t in c.head.subtree) for c in later)


def _going_again(head: Token) -> bool:
    """ "but it's going again", "but they've got it working again": running once more."""
    return any(t.lemma_ in ("go", "work", "run", "move") and t.tag_ == "VBG" and any(
        c.lower_ == "again" for c in t.children) and not any(
        c.dep_ in ("acomp", "oprd", "xcomp", "neg") for c in t.children)  # "going wrong again"
        for t in (head, *head.children))


def _fondly(head: Token) -> bool:
    """A state said beside a good one: "these trousers are loose and comfy" is how one likes
    them, no wrong state."""
    good = lexicon().good_states | lexicon().positive
    return any(t.dep_ == "conj" and t.lower_ in good for t in head.subtree)


def _recovered(head: Token) -> bool:
    """ "but it arrived today", "but security found him", "but it went through second time",
    "but came straight back", "but my neighbour jump-started it": it came right in the end."""
    if any(c.dep_ in ("xcomp", "neg") for c in head.children):
        return False  # "but it started raining"
    parts = {c.lower_ for c in head.children if c.dep_ in ("prt", "advmod", "prep")}
    if head.lemma_ == "find":
        return any(c.dep_ == "dobj" and c.pos_ == "PRON" for c in head.children)
    if head.lemma_ in ("show", "help", "direct"):  # "but a lady showed me"
        return any(c.dep_ in ("dobj", "dative") and c.lower_ in ("me", "us") for c in head.children)
    return head.lemma_ in ("arrive", "work", "start", "return", "reappear", "pass") or bool(
        RETURNS.get(head.lemma_, set()) & parts)


# Verbs that say a thing came back or through with these words ("came straight back").
RETURNS = {"come": {"back", "through"}, "go": {"through"}, "turn": {"up"}, "show": {"up"},
           "pop": {"up", "back"}, "hand": {"in", "back"}, "give": {"back"}, "bring": {"back"}}


def _moved(head: Token) -> bool:
    """Gone somewhere, not gone for good: "it's gone right under my nail"."""
    return head.lemma_ == "go" and any(d.dep_ in ("prep", "advmod") and
                                       d.lower_ not in GONE_FOR_GOOD for d in head.children)


# What a clause set against a trouble now says of the speaker or the place ("it's bitter
# outside but lovely and warm in here", "... but it's always been fine for me").
RELIEF = frozenset({"warm", "fine", "dry", "cosy", "comfy"})


def _relieved(main: Clause, later: list[Clause]) -> bool:
    """A trouble now, and a relief set against it with "but" ("... but lovely and warm in
    here", "the queue is long but we don't mind")."""
    if any(c.head is not None and c.head.lemma_ == "mind" and c.negated and
           c.subject in ("i", "we") and c.modality is None and _contrasted(c.head)
           for c in later):
        return True
    top = main.top if main.top is not None else main.head
    words = [set(c.content.key.split()) for c in later if c.head is not None and
             not c.negated and c.content is not None and _contrasted(c.head) and
             not any(t.lower_ == "still" for t in c.head.children)]  # "but it still works"
    if top is not None and any(c.dep_ == "cc" and c.lower_ == "but" for c in top.children):
        words += [{t.lower_ for t in c.subtree} for c in top.children
                  if c.dep_ == "conj" and c.pos_ == "ADJ"]  # "... but lovely and warm in here"
    return any(w & RELIEF for w in words)


def _contrasted(head: Token) -> bool:
    """A "but" or "though" opens the clause of `head`."""
    return any(t.lower_ in CONTRAST and t.i < head.i for t in head.subtree) or any(
        c.dep_ == "cc" and c.lower_ == "but" for c in head.head.children if c.i < head.i)


def _rescued(main: Clause, clauses: list[Clause]) -> bool:
    """A later clause says someone put it right for the speaker ("... but the waitress kept it
    behind the counter for me")."""
    return any(c.head is not None and _done_for_me(c.head)
               for c in clauses[clauses.index(main) + 1:])


# What someone gives one back that puts it right ("they gave me a refund").
MADE_GOOD = frozenset({"refund", "replacement", "voucher", "credit"})


def _done_for_me(head: Token) -> bool:
    """Someone else did something for the speaker ("my neighbour jumped it for us", "but they
    gave me a refund")."""
    subject = next((c for c in head.children if c.dep_ == "nsubj"), None)
    if head.tag_ != "VBD" or subject is None or subject.lower_ in ("i", "we"):
        return False
    if head.lemma_ == "give" and any(c.dep_ == "dative" and c.lower_ in ("me", "us")
                                     for c in head.children) and any(
            c.dep_ == "dobj" and c.lemma_ in MADE_GOOD for c in head.children):
        return True
    return any(c.dep_ in ("prep", "dative") and c.lower_ == "for" and any(
        o.lower_ in ("me", "us") for o in c.children) for c in head.children)


# How a trouble that has gone went ("it's gone now", "gone away").
GONE_FOR_GOOD = frozenset({"now", "away", "off", "completely", "finally", "totally"})


# Verbs of someone putting a trouble right ("Had a flat tyre but the AA sorted it").
RESOLVING = frozenset({"sort", "fix", "repair", "solve", "mend", "refill", "restock", "reset",
                       "patch", "unblock", "unjam", "swap", "replace", "exchange"})


def _settled(head: Token) -> bool:
    """ "It's died down now", "I've dried off", "He's calmed down": the trouble settled."""
    return head.lemma_ in ("die", "calm", "settle", "dry", "quiet", "clear", "warm") and any(
        c.dep_ == "prt" and c.lower_ in ("down", "off", "up") for c in head.children)


# Words that set a clause against the one before ("..., but ...").
CONTRAST = frozenset({"but", "though", "although", "except", "only", "however"})
# Adverbs of a habit ("He's forever losing his keys"): a trait, not a trouble now.
HABITUAL = frozenset({"forever", "always", "constantly", "continually", "perpetually"})


# What one does to a thing that should make it go ("I pressed the button and nothing happened").
TRIED = frozenset({"press", "pull", "push", "click", "tap", "turn", "put", "insert", "plug",
                   "switch", "flick", "try", "pay", "scan"})
# What one steps or sits in by mistake ("I've stepped in reindeer poo").
MESS = frozenset({"poo", "poop", "sick", "vomit", "gum", "puddle", "mess", "dung", "muck",
                  "mud", "chewing"})


# What a pet may have eaten that is not its food ("something off the floor").
SCAVENGED = frozenset({"something", "summat", "anything", "sock", "socks", "plastic", "rubbish",
                       "bone", "bones", "string", "battery", "tinsel", "bauble"})


def _pet_ate_something(head: Token, clause: Clause) -> bool:
    """ "The dog's eaten something off the floor", "the dog's got into a bin and eaten god
    knows what", "the cat swallowed some tinsel": what a pet ate, not its dinner."""
    subject = clause.subject_token
    if subject is None or subject.lemma_.lower() not in lexicon().pets or clause.negated or \
            head.lemma_ not in ("eat", "swallow", "chew", "gobble", "wolf") or \
            head.tag_ not in ("VBD", "VBN"):
        return False
    return any(c.dep_ in ("dobj", "ccomp") and (c.lower_ in SCAVENGED or
                                                c.lower_ in safety_data().pet_poisons or
                                                c.lower_ == "knows")
               for c in head.children) or any(
        c.dep_ == "prep" and c.lower_ in ("off", "from") and any(
            o.lower_ in ("floor", "ground", "bin", "pavement", "street", "table")
            for o in c.children) for c in head.children)


def _mishap_of_the_day(head: Token, clause: Clause) -> bool:
    """ "I've stepped in reindeer poo", "Someone's pushed in front of us", "my hip's playing
    up", "My pen's run dry": everyday mishaps said with plain verbs."""
    if clause.negated or clause.subject == "you":
        return False
    parts = {c.lower_ for c in head.children if c.dep_ in ("prt", "advmod", "acomp", "oprd")}
    if head.lemma_ in ("step", "tread", "sit", "kneel") and any(
            c.dep_ == "prep" and c.lower_ in ("in", "on") for c in head.children) and any(
            t.lemma_.lower() in MESS for t in head.subtree):
        return True
    if head.lemma_ == "push" and clause.subject in ("someone", "somebody", "they", "he", "she") \
            and ("in" in parts or any(c.lower_ == "in" and any(
                f.lower_ == "front" for f in c.children) for c in head.children)):
        return True  # someone jumped the queue in front of us
    if head.lemma_ in ("play", "act") and "up" in parts and head.tag_ == "VBG":
        return True
    return head.lemma_ == "run" and "dry" in parts


def _owned_modifier(head: Token) -> Token | None:
    """The thing of one's own or in view the parser hung on the root as a modifier, when it
    found no subject: "icing" in "My icing slides off" (read "my icing-slides"), "The ink
    smudges"."""
    if head.dep_ != "ROOT":
        return None
    owned = [c for c in (head, *head.children) if c.i < head.i or c is head]
    return next((c for c in head.children if c.dep_ in ("compound", "amod") and c.i < head.i
                 and any(d.dep_ in ("poss", "det") and d.lower_ in THE_THING and d.i < c.i
                         for o in owned for d in o.children)), None)


# The words before a thing named as the one in view or one's own ("the ink", "my icing").
THE_THING = frozenset({"my", "our", "the", "this", "that", "these", "those"})


# What having none of is having nothing wrong ("I'm not having any trouble with the bike").
TROUBLES = frozenset({"trouble", "problem", "problems", "issue", "issues", "difficulty",
                      "difficulties", "bother", "hassle"})


def _trouble_denied(main: Clause) -> bool:
    """ "I'm not having any trouble with the bike", "My eyesight hasn't got worse": no trouble
    had, nothing got worse; not a lack."""
    head = main.head
    if head is None or not main.negated:
        return False
    if head.lemma_ in ("have", "get") and any(
            c.dep_ == "dobj" and c.lower_ in TROUBLES for c in head.children):
        return True
    return head.lemma_ in ("get", "become", "go") and any(
        c.dep_ in ("acomp", "advmod", "oprd") and c.lower_ == "worse" for c in head.children)


def _nothing_wrong(main: Clause, span: Span) -> bool:
    """ "Nothing wrong with the machines, I'm just waiting for my duvet": a trouble denied, and
    what one is doing instead; or denied first and nothing said against it ("Nothing wrong
    with the ropes, the instructor checked them twice")."""
    head = main.head
    words = [t.lower_ for t in span.doc if not t.is_punct]
    if words[:2] in (["there", "'s"], ["there", "is"], ["oh", "there"]):
        words = words[2:]  # "There's nothing wrong with my hands, I already washed them."
    if words[:2] in (["nothing", "wrong"], ["nothing", "'s"], ["nowt", "wrong"]) and \
            "wrong" in words[:3] and not \
            any(w in ("but", "except", "apart", "though") for w in words):
        return True
    return head is not None and (any(c.lower_ == "just" for c in head.children) or any(
        t.lower_ == "just" for c in head.children if c.dep_ == "acomp" for t in c.subtree)) and any(
        t.lower_ == "nothing" and t.i < head.i and any(
            u.lower_ == "wrong" for u in span.doc[t.i + 1:t.i + 4]) for t in span.doc)


def _found_again(main: Clause) -> bool:
    """ "Found my husband, he was in the pub all along": what was lost is found."""
    head = main.head
    return head is not None and head.lemma_ == "find" and head.tag_ == "VBD" and \
        not main.negated and main.subject in (None, "i", "we") and not any(
            c.dep_ in ("oprd", "xcomp", "ccomp", "acomp") for c in head.children) and any(
            c.dep_ == "dobj" and any(d.lower_ in ("my", "our") for d in c.children)
            for c in head.children)


# The hours a place keeps: "The pool shuts at four", "it opens till ten".
HOURS = frozenset({"noon", "midday", "midnight", "half", "quarter", "ten", "eleven", "twelve"})


def _timetable(main: Clause) -> bool:
    """ "The pool shuts at four on Christmas Eve", "The bus stops here": when a place opens or
    shuts, where a bus stops, a fact."""
    head = main.head
    if head is None or head.tag_ not in ("VBZ", "VBP") or main.negated:
        return False
    if head.lemma_ == "stop":  # "The bus stops here", "the train stops at every station"
        return not any(c.dep_ == "aux" for c in head.children) and any(
            c.dep_ == "advmod" and c.lower_ in ("here", "there", "outside") or
            c.dep_ == "prep" and c.lower_ in ("at", "outside", "by", "near") and not any(
                o.like_num or o.lower_ in HOURS | TIME_NOUNS for o in c.children)
            for c in head.children)
    return head.lemma_ in ("shut", "close", "open") and any(
            c.dep_ == "prep" and c.lower_ in ("at", "till", "until") and any(
                o.like_num or o.lower_ in HOURS for o in c.children)
            for c in head.children)


def _habit_of_others(main: Clause) -> bool:
    """ "My brother's forever losing his keys", "My grandad never trusted cash machines": what
    someone else keeps doing or never did, no trouble of the one speaking now (their own habit,
    "I'm always losing my keys", still is)."""
    head, subject = main.head, main.subject_token
    person = subject is not None and (subject.lower_ in ("he", "she", "they") or subject.pos_ ==
                                      "PROPN" or subject.lemma_.lower() in lexicon().people)
    if head is None or not person:
        return False
    if head.tag_ == "VBG":
        return any(c.lower_ in HABITUAL and c.dep_ == "advmod" for c in head.children)
    # "My grandad never trusted cash machines", "My ex could never build flat-pack", "My late
    # husband always took his tea with three sugars"
    return any(c.lower_ in ("never", "always") for c in head.children) and any(
        t.tag_ == "VBD" or t.lower_ == "could" for t in (head, *head.children)
        if t.i <= head.i)


# Where people hear of strangers' troubles ("A bloke on the news got stuck in a lift").
# Who a story is about: not anyone here.
FICTION = frozenset({"character", "hero", "heroine", "villain", "protagonist", "narrator",
                     "baddie", "goodie"})
MEDIA = frozenset({"news", "telly", "tv", "radio", "paper", "papers", "facebook", "internet",
                   "tiktok", "youtube", "instagram", "twitter"})


def _warm_thing(clause: Clause) -> bool:
    """ "This coat's really warm": a thing in view said to be warm is a good thing."""
    subject, head = clause.subject_token, clause.head
    if head is not None and (head.lemma_ in ("go", "turn") or head.head.lemma_ in ("go", "turn")):
        return False  # "My pint has gone warm": a drink that went warm is spoilt
    return subject is not None and subject.pos_ == "NOUN" and clause.content is not None and \
        "warm" in clause.content.key.split() and any(
            c.lower_ in ("this", "these", "my") for c in subject.children)


def _in_the_news(main: Clause) -> bool:
    """The one it happened to is someone heard of, not here; or it is news of things in
    general, heard from others: "Apparently beards are going out of fashion this year"; or
    someone in a story ("The main character has a terrible problem with his landlord")."""
    subject = main.subject_token
    if subject is not None and subject.lemma_.lower() in FICTION:
        return True
    if subject is not None and subject.tag_ in ("NNS", "NNPS") and not any(
            c.dep_ in ("poss", "det") for c in subject.children) and main.head is not None and \
            any(t.lower_ in ("apparently", "reportedly", "supposedly") and (
                t.i < main.head.i or t.i > 0 and t.nbor(-1).text == "," and all(
                    u.is_punct for u in t.doc[t.i + 1:]))  # "..., apparently."
                for t in main.head.doc):
        return True
    return subject is not None and any(
        t.lower_ in MEDIA and t.dep_ == "pobj" and t.head.lower_ in ("on", "in", "from")
        for t in subject.subtree)


def _false_alarm(span: Span) -> bool:
    """ "I thought I'd lost my purse but it was in my other bag": a trouble that never was."""
    thought = any(t.lemma_ == "think" and t.tag_ == "VBD" and any(
        c.dep_ == "ccomp" for c in t.children) for t in span) or (  # "Thought I'd lost ..."
        len(span) > 2 and span[0].lower_ == "thought" and span[1].lower_ in ("i", "we"))
    if thought and any(u.lower_ == "but" for u in span):
        return True
    said = span.text.lower()
    return any(words in said for words in STOOD_DOWN)  # "oh wait, it's just yoghurt. Panic over."


# What one says when a trouble turns out to be none.
STOOD_DOWN = ("panic over", "false alarm", "oh wait, it's just", "oh wait it's just",
              "phew, it's just", "never mind, found", "never mind, it's", "no harm done",
              "thank goodness", "thank heavens", "and it washed off", "and it came off",
              "and it wiped off", "no damage done")


# Times long enough ago that a trouble then is none now ("last summer", "years ago").
LONG_AGO = frozenset({"week", "month", "year", "summer", "winter", "spring", "autumn", "fall",
                      "christmas", "easter", "holiday", "holidays", "weeks", "months", "years",
                      "ages", "decades"})
DECADES = frozenset({"fifties", "sixties", "seventies", "eighties", "nineties", "noughties",
                     "50s", "60s", "70s", "80s", "90s", "day",  # "back in the day"
                     "twenties", "thirties", "forties", "teens", "youth"})  # "in my twenties"
MONTHS = frozenset({"january", "february", "march", "april", "may", "june", "july", "august",
                    "september", "october", "november", "december", "spring", "summer"})
CHILDHOOD = frozenset({"little", "young", "kid", "child", "baby", "small", "younger", "teenager",
                       "uni", "university", "college", "school"})  # "when we were at uni"


# An offer declined: "No sugar for me, thanks.", "no milk for us thank you".
NO_THANKS = re.compile(r"^\W*(?:oh,?\s+)?no\s+[a-z]+(?:\s+[a-z]+)?\s+for\s+(?:me|us|him|her)\b"
                       r".*\b(?:thanks|thank you|ta|cheers)\b", re.IGNORECASE)
# Exasperation said alone ("Oh, honestly.", "Seriously!").
EXASPERATED = frozenset({"honestly", "seriously", "honestly though", "for real", "come on",
                         "ugh come on", "argh come on", "i'm telling you", "i am telling you"})
# What a hurt part of one does, whatever the parser takes for its subject.
PAINS = frozenset({"sting", "throb", "ache", "itch", "bleed", "smart", "pound"})
# What a living thing must keep doing ("my rabbit's stopped eating" is trouble).
VITAL = frozenset({"eat", "drink", "breathe", "move", "feed", "wee", "pee", "poo", "walk"})
# What one is, laughing ("I'm dead lol", "I'm dying 😂").
DYING = frozenset({"dead", "die", "dying"})


def _dying_of_laughter(a: Analysis) -> bool:
    return a.subject in ("i", "we") and a.content is not None and a.content.key in DYING


def _threatened(head: Token, mishaps: frozenset[str]) -> bool:
    """A mishap one is about to have: "I'm going to miss my bus", "we'll miss the start" (not
    "I'm going to miss you", what one will be sorry for)."""
    going = head.dep_ == "xcomp" and head.head.lemma_ == "go" and head.head.tag_ == "VBG" or any(
        c.dep_ == "aux" and c.lower_ in ("will", "'ll") for c in head.children)
    return going and head.lemma_ in mishaps and head.lemma_ in ("miss", "lose", "drop", "fall",
                                                                 "faint", "break", "spill") and \
        not any(c.dep_ == "dobj" and c.lower_ in ("you", "him", "her", "them", "it", "this")
                for c in head.children)


# "Yes, something is.", "Ar, yes, summat is.", "Yes na, something is disturbing me": a yes said
# again, to "Is something bothering you?"
SOMETHING_IS = frozenset({"something", "summat", "somethin", "there", "is", "'s", "be", "one",
                          "thing", "bothering", "disturbing", "troubling", "wrong", "me", "na",
                          "go", "on", "then", "i", "'m", "am", "afraid", "yes", "yeah"})


def _something_is(span: Span) -> bool:
    """What follows a yes only says yes again ("something is", "there is something")."""
    words = [t for t in span if not t.is_punct]
    return bool(words) and any(t.lower_ in ("something", "summat", "somethin") for t in words) \
        and all(t.lower_ in SOMETHING_IS or t.lower_ in lexicon().address for t in words)


def _only_degree(span: Span) -> bool:
    """What follows a yes says only how much ("plenty", "big time", "dead right", "a bit of
    one", "very"): no verb, and no noun but a vague one."""
    words = [t for t in span if not t.is_punct]
    return bool(words) and not any(t.pos_ in ("VERB", "AUX") for t in words) and all(
        t.lemma_.lower() in VAGUE or t.pos_ in ("ADV", "ADJ", "DET", "ADP", "INTJ", "CCONJ")
        and t.lower_ not in lexicon().discomfort and t.lower_ not in lexicon().negative
        or t.lower_ in lexicon().address for t in words)


def _subject_modifiers(clause: Clause) -> set[str]:
    """The words describing the subject ("best" of "our best man"), and the nouns naming a kind
    of thing ("cleaning" of "my dry cleaning ticket"), as keys have them."""
    subject = clause.subject_token
    synonyms = lexicon().synonyms
    kinds = {w for t in clause.head.subtree if t.dep_ == "compound" and t.pos_ == "NOUN"
             for w in (t.lemma_.lower(), verb_lemma(t.lower_) or "")} - {""} \
        if clause.head is not None else set()
    # "all down my best shirt", "me good trousers": what one's own things are like
    owned = {w for t in clause.head.subtree if t.dep_ == "amod" and (
        any(c.dep_ == "poss" for c in t.head.children) or t.i > 0 and t.nbor(-1).lower_ == "me")
        for w in (t.lower_, t.lemma_.lower(), synonyms.get(t.lemma_.lower(), ""))} - {""} \
        if clause.head is not None else set()
    kinds |= owned
    if subject is None:
        return kinds
    return kinds | {w for t in subject.subtree if t.dep_ == "amod" and t.i < subject.i
                    for w in (t.lower_, t.lemma_.lower(), synonyms.get(t.lemma_.lower(), ""))
                    } - {""}


def _no_longer(span: Span) -> bool:
    """ "anymore", "any more" at the end, "no longer": what used to be so is not now."""
    words = [t.lower_ for t in span if not t.is_punct]
    return "anymore" in words or "longer" in words and "no" in words or any(
        a == "any" and b == "more" for a, b in zip(words, words[1:], strict=False))


def _theirs(clause: Clause) -> bool:
    """The clause speaks of his or her body or belongings, or does something to him or her
    ("his knee is paining", "the chair's given her a cramp")."""
    return clause.head is not None and any(
        t.lower_ in ("his", "her", "him") and t.dep_ in ("poss", "dative", "dobj", "pobj")
        for t in clause.head.subtree)


def _a_thing_at_hand(verb: Token) -> bool:
    """The verb is said of a thing here ("it", "the chain", "my veil"), not of things in
    general ("Prices have shrunk")."""
    holder = verb.head if verb.dep_ in ("xcomp", "conj") else verb
    subject = next((c for c in (*verb.children, *holder.children)
                    if c.dep_ in ("nsubj", "nsubjpass")), None)
    if subject is None and verb.sent.root.pos_ == "NOUN":
        subject = verb.sent.root  # "The tablet for ordering keeps freezing", parsed as a noun
    return subject is not None and (subject.lower_ in ("it", "they", "this", "that") or any(
        c.dep_ in ("det", "poss") for c in subject.children))


def _pressing(rest: Span) -> bool:
    """ "and I'm on my lunch break", "and I've only got my card on me", "and my shift starts in
    twenty minutes": the speaker's own hurry, state or little means, said after a fact."""
    subject = next((t for t in rest if t.dep_ in ("nsubj", "nsubjpass", "expl")), None)
    head = subject.head if subject is not None else None
    if subject is None or head is None or any(c.dep_ == "neg" for c in head.children):
        return False
    words = {t.lower_ for t in rest}
    if subject.lower_ in ("i", "we"):
        if head.lemma_ in ("have", "get") and "only" in words:
            return True  # "and I've only got twenty quid", "I have only a note"
        if head.lemma_ == "be" and words & PRESSED:
            return True  # "and I'm on crutches", "we're miles from home"
        if head.lemma_ in ("have", "get") and words & DUE and TIME_BOUND.search(rest.text):
            return True  # "and I've got a do tonight"
        if head.lemma_ in ("have", "get") and any(c.dep_ == "xcomp" for c in head.children) and \
                SOON.search(rest.text):
            return True  # "and I've got to be back on my post in ten minutes"
        return False
    own = any(c.dep_ == "poss" and c.lower_ in ("my", "our") for c in subject.children)
    return own and subject.lemma_.lower() in DUE and TIME_BOUND.search(rest.text) is not None


def _on_the_way(need: Token) -> bool:
    """ "I need to go now", "we need to head off": leaving, which is no trouble said."""
    return any(c.dep_ == "xcomp" and c.lemma_ in ("go", "head", "leave", "dash", "run", "love",
                                                  "think", "check", "ask", "know")
               and not any(g.dep_ == "prep" or g.dep_ == "dobj" for g in c.children)
               for c in need.children)


def _named_companion(token: Token) -> bool:
    """ "Our Kayleigh", "my Dave": someone one is with, by name (not a thing said of)."""
    return token.pos_ == "PROPN" and any(c.dep_ == "poss" and c.lower_ in ("my", "our")
                                         for c in token.children)


def _not_till(main: Clause) -> bool:
    """ "My contract doesn't run out till March": not before a time, which says when (not "I
    can't get a table until 8", which is a lack: the modal is kept apart by the caller)."""
    return main.modality is None and main.head is not None and any(
        t.lower_ in ("till", "until", "til") and not (
            t.dep_ == "pobj" or any(c.dep_ == "det" for c in t.children))  # "on the till"
        for t in main.head.subtree)


def _declined(main: Clause, span: Span) -> bool:
    """ "I won't have one, thanks, I'm fine": an offer turned down, not a thing that failed."""
    return main.subject in ("i", "we") and main.predicate in ("have", "take", "need") and any(
        t.lower_ in ("thanks", "thank", "ta", "cheers") for t in span)


def _gossip(main: Clause) -> bool:
    """What happened to someone not with the speaker, who is named as a stranger ("A lad got
    hit by a rocket here", "One of the models tripped on the catwalk"): news, not a trouble
    of one's own (not "A kid just poked me in the eye")."""
    head, subject = main.head, main.subject_token
    if head is None or subject is None or not (head.tag_ == "VBD" or any(
            c.tag_ == "VBD" and c.dep_ in ("aux", "auxpass") for c in head.children)):
        return False
    stranger = any(c.dep_ == "det" and c.lower_ in ("a", "an") for c in subject.children) or (
        subject.lower_ == "one" and any(c.dep_ == "prep" and c.lower_ == "of" for c in
                                        subject.children))
    words = lexicon()
    if subject.lemma_.lower() not in words.people | STRANGERS and (
            head.lemma_ in words.failures | words.mishaps or any(
                c.lower_ in COME_APART for c in head.children)):
        return False  # "A wheel came off the pushchair": a thing that failed, no one's news
    return stranger and not any(t.lower_ in ("me", "my", "us", "our", "i", "we", "mine")
                                for t in head.subtree)


# A remark after a comma that takes the trouble back or laughs at it ("..., thanks").
GLAD_CODA = frozenset({"thanks", "thank", "cheers", "ta", "bless", "haha", "ha", "lol", "fun",
                       "worth", "promise", "honest"})
# What leaves or shuts just as one gets there ("the bus pulled off just as I got to the stop").
GOING_OFF = frozenset({"pull", "drive", "leave", "go", "close", "shut", "set", "depart", "sail",
                       "take", "run"})
# Strangers named with "a" whom the lexicon's people leave out ("a man", "a woman").
STRANGERS = frozenset({"man", "woman", "person", "guy", "girl", "boy", "model", "lady",
                       "gentleman", "one", "customer", "shopper", "driver"})
# News of someone else's trouble, told by phone ("My neighbour's cat has got fleas, she told me
# on the phone", "..., she was telling me on the phone last night").
PHONED_NEWS = re.compile(r"\b(?:told|telling|tells|said|says|texted|messaged|rang|called)\s+"
                         r"(?:me|us)\b[^.]*\bon\s+the\s+phone\b", re.IGNORECASE)


def _elsewhere(main: Clause, span: Span) -> bool:
    """The trouble is someone's far from here: "my brother in Australia has broken his leg",
    "she lives up north", "my uncle back home can't use his phone", "My son's flight is
    delayed in Dubai, he'll be home tomorrow"."""
    if main.subject in ("i", "we", None, "you"):
        return False
    if COMING_HOME.search(span.text) or PHONED_NEWS.search(span.text):
        return True  # "... he'll be home tomorrow", "... she told me on the phone"
    for token in span:
        if token.lemma_ == "live" and any(c.dep_ == "nsubj" and c.lower_ in ("he", "she", "they")
                                          for c in token.children):
            return True
        back_home = token.lower_ == "home" and token.i > 0 and \
            token.doc[token.i - 1].lower_ == "back"  # "my uncle back home", "... back home"
        back_in = token.pos_ == "PROPN" and token.dep_ == "pobj" and token.head.lower_ == "in" \
            and token.head.i > 0 and token.doc[token.head.i - 1].lower_ == "back"
        if back_in:  # "My dad's printer back in Swansea is always jamming"
            return True
        at_home = token.lower_ == "home" and token.head.lower_ == "at" and (
            token.head.head.lemma_ == "be" or token.head.head.tag_ == "VBD" and
            token.head.head.lemma_ not in ("leave", "forget")) and not any(
                # "my brother's at home with the flu", "my husband burnt the pies at home"
                t.lower_ in ("alone", "stuck", "locked") for t in span)
        far = token.lower_ in ("country", "village", "hometown") and token.head.lower_ == "in" \
            and any(c.lower_ in ("my", "our", "his", "her") for c in token.children)
        back_there = token.lower_ == "back" and token.i + 2 < len(token.doc) and \
            token.nbor(1).lower_ in ("on", "at", "in") and any(
                t.lemma_.lower() in FAR_PLACES for t in token.doc[token.i + 2:token.i + 5])
        if token.lower_ in ("abroad", "overseas") or back_home or at_home or far or back_there:
            return True  # "Many people in my country are hungry", "... back on the farm"
        if token.pos_ == "PROPN" and token.dep_ == "pobj" and token.head.lower_ == "in" and \
                token.head.head.dep_ in ("nsubj", "nsubjpass") and \
                token.head.head.lemma_.lower() in lexicon().people:
            return True  # a companion here is not named by where they are
    return False


# What a team or a player loses that is no lost thing ("we lost the match", "lost six").
CONTESTS = frozenset({"match", "game", "final", "race", "point", "set", "round", "bet", "league",
                      "cup", "semi", "tie", "fight", "battle", "argument", "election", "toss"})
# Where one has come from and left things behind ("One of our cows has got mastitis back on the
# farm").
FAR_PLACES = frozenset({"farm", "ranch", "house", "flat", "hotel", "office", "ward", "base",
                        "ship", "boat", "camp", "school", "uni", "village", "island", "yard"})
# Someone on their way here from far off ("he'll be home tomorrow").
COMING_HOME = re.compile(r"\b(?:he|she|they)(?:'ll| will)\s+be\s+(?:home|back)\s+"
                         r"(?:tomorrow|tonight|next|on|at|in|by|later)|"
                         # "..., but she already went home": no longer here
                         r"\b(?:he|she|they)(?:'s|'ve| has| have)?\s+(?:already\s+|just\s+)?"
                         r"(?:gone|went|left|headed)\s+(?:home|off home)\b", re.IGNORECASE)


def _long_gone_year(token: Token) -> bool:
    """A year before the last one ("1985")."""
    return token.like_num and len(token.text) == 4 and token.text.isdigit() and \
        1900 <= int(token.text) < date.today().year - 1


def _own_words(main: Clause, span: Span) -> set[int]:
    """The tokens of the main clause, without the clauses joined to it ("I ordered a cake last
    week and they've lost my order": "last week" is not of the losing) or said of its subject."""
    top = main.top if main.top is not None else main.head
    if top is None:
        return {t.i for t in span}
    while top.dep_ == "xcomp" and top.head.lower_ == "used":
        top = top.head  # "I used to get lost here": the habit is of the clause
    joined = {t.i for c in top.children if c.dep_ == "conj" and c.pos_ in ("VERB", "AUX")
              and c.i > (main.head.i if main.head is not None else top.i) for t in c.subtree}
    # "The grinder I bought here last week doesn't fit": when it was bought is not when it fails
    described = {t.i for s in top.children if s.dep_ in ("nsubj", "nsubjpass")
                 for c in s.children if c.dep_ in ("relcl", "acl") for t in c.subtree}
    own = {t.i for t in top.subtree} - joined if top.i < min(joined, default=len(span.doc)) \
        else {t.i for t in span}
    return own - described


def _body_object(head: Token) -> bool:
    """The verb is done to a part of one's body ("sliced my finger open")."""
    return any(c.dep_ == "dobj" and c.lemma_.lower() in lexicon().body for c in head.children)


# What lights and trimmings do all over one's things, no mess ("twinkling all over my tree").
ADORNING = frozenset({"twinkle", "twinkling", "sparkle", "sparkling", "shine", "shining", "glow",
                      "glowing", "hang", "hanging", "dangle", "dangling", "bloom", "blooming",
                      "flash", "flashing", "dance", "dancing"})


def _all_over_mine(head: Token) -> bool:
    """ "The bath bomb has fizzed all over the inside of my handbag", "icing sugar all down
    their Christmas jumpers": a mess spread over what is one's own."""
    people = lexicon().people
    return any(t.lower_ == "all" and t.i + 1 < len(t.doc) and t.nbor(1).lower_ in (
        "over", "down") and (any(
            d.lower_ in OWN | {"me"} or d.lemma_.lower() in people
            for o in t.nbor(1).subtree for d in o.children if d.dep_ == "poss") or (
            # "all down me best shirt": the parser takes dialect "me" for the object
            t.i + 3 < len(t.doc) and t.nbor(2).lower_ == "me" and
            t.nbor(3).pos_ in ("ADJ", "NOUN")))
        for t in head.subtree)


def _came_without(clause: Clause) -> bool:
    """ "I haven't brought my charger", "we didn't pack any nappies": a thing not brought (not
    "we didn't bring the kids", "I didn't bring it up")."""
    head, people = clause.head, lexicon().people | lexicon().pets
    return head is not None and head.lemma_ in ("bring", "pack") and not any(
        c.dep_ == "prt" for c in head.children) and any(
        c.dep_ == "dobj" and c.pos_ == "NOUN" and c.lemma_.lower() not in people
        for c in head.children)


# How a thing sounds when something is wrong with it ("my vinyl sounds all crackly").
SOUNDING_WRONG = frozenset({"crackly", "muffled", "tinny", "distorted", "echoey", "echoy",
                            "fuzzy", "scratchy", "muddy", "off", "wrong", "broken", "flat"})
# Food and drink whose temperature, said not to be what it should, is a trouble ("The sparkling
# wine is not cold at all").
SERVED = frozenset({"wine", "champagne", "prosecco", "beer", "lager", "cider", "drink", "coffee",
                    "tea", "soup", "food", "pie", "milk", "water", "juice", "coke", "chips",
                    "burger", "pizza", "dinner", "lunch", "meal", "bottle", "can"})
# A service one waits for, not done ("My bin was not collected"), and what a thing is when it
# is ready ("this engraving still isn't done").
UNDONE = frozenset({"collect", "deliver", "fix", "empty", "repair", "process", "refund",
                    "answer", "serve", "clean", "pay", "send", "post", "return", "replace",
                    "hand"})
READY = frozenset({"done", "ready", "finished", "fixed", "here", "back", "open", "working",
                   "sorted", "repaired", "answered", "delivered"})
# What runs when it should not ("the colours are running", "my mascara's running").
RUNNING_DYES = frozenset({"colour", "color", "dye", "ink", "mascara", "eyeliner", "paint",
                          "makeup", "foundation", "tights"})
# What one waits in or on, for long ("I've been on hold for forty minutes").
WAITING_IN = frozenset({"queue", "line", "hold", "phone", "lift", "traffic"})
# What was done to one's own thing, told with "have" ("My mate's had his card swallowed").
DONE_TO_MINE = frozenset({"swallow", "steal", "take", "nick", "damage", "break", "scratch",
                          "tow", "clamp", "cancel", "eat", "confiscate", "lose", "smash"})


def _flared_up(clause: Clause) -> bool:
    """An ailment that has come on: "My heartburn's started up", "my asthma's kicked in"."""
    head, subject = clause.head, clause.subject_token
    words = lexicon()
    return head is not None and subject is not None and not clause.negated and \
        head.lemma_ in ("start", "flare", "kick", "come", "act") and any(
            c.dep_ == "prt" and c.lower_ in ("up", "in", "on") for c in head.children) and (
            subject.lemma_.lower() in words.ailments | words.body or
            subject.lemma_.lower().endswith(("burn", "ache", "itis")) or
            subject.lemma_.lower() in ("asthma", "eczema", "migraine", "allergy", "hayfever"))


def _kept_waiting(clause: Clause) -> bool:
    """ "I've been in this queue for an hour", "on hold for forty minutes": kept waiting."""
    head = clause.head
    if head is None or head.lemma_ != "be" or clause.subject not in ("i", "we") or \
            not any(c.lower_ == "been" or c.lemma_ == "have" for c in (head, *head.children)):
        return False
    kept = any(c.dep_ == "prep" and c.lower_ in ("in", "on") and any(
        o.lemma_.lower() in WAITING_IN for o in c.children) for c in head.children)
    long = any(t.lower_ in ("hour", "hours", "ages", "forever", "days") or t.lower_ == "minutes"
               and t.i > 0 and (t.nbor(-1).lower_ in ("twenty", "thirty", "forty", "fifty") or
                                t.nbor(-1).text.isdigit() and int(t.nbor(-1).text) >= 15)
               for t in head.subtree)
    return kept and long


def _had_done_to_mine(clause: Clause) -> bool:
    """ "My mate's had his card swallowed by the betting terminal", "I've had my bag stolen"."""
    head = clause.head
    return head is not None and head.lemma_ == "have" and clause.subject != "you" and any(
        c.tag_ == "VBN" and c.lemma_ in DONE_TO_MINE and any(
            t.lower_ in OWN for t in head.subtree if t.dep_ == "poss")
        for c in head.subtree if c is not head)


def _pet_ailing(clause: Clause) -> bool:
    """A pet doing what tells something is wrong with it, or doing anything without end: "My
    dog is scratching all the time", "My parrot is squawking nonstop", "he keeps licking it"."""
    head, subject = clause.head, clause.subject_token
    words = lexicon()
    if head is None or subject is None or clause.negated or \
            subject.lemma_.lower() not in words.pets:
        return False
    if head.lemma_ == "stop" and any(c.tag_ == "VBG" for c in head.children):
        return True  # "My budgie has stopped chirping"
    if head.tag_ == "VBG" and head.lemma_ in ("pull", "pluck", "bite", "lick", "chew", "nibble",
                                              "scratch", "tear") and any(
            c.dep_ == "dobj" and (c.lemma_.lower() in words.body | {"feather", "fur", "hair"})
            and any(d.lower_ in ("his", "her", "its", "their") for d in c.children)
            for c in head.children):
        return True  # "My parrot is pulling out his feathers", "he's licking his paw"
    doing = head.lemma_ if head.tag_ == "VBG" else next(
        (c.lemma_ for c in head.children if c.tag_ == "VBG" and head.lemma_ == "keep"), None)
    endless = head.lemma_ == "keep" or any(
        t.lower_ in ("nonstop", "constantly", "continuously") or t.lower_ == "time"
                  and t.nbor(-1).lower_ == "the" and t.nbor(-2).lower_ == "all"
                  for t in head.subtree if t.i >= 2)
    return doing is not None and (doing in words.ailing or endless)


def _out_of_mine(prep: Token) -> bool:
    """ "out of my specs": a part come out of a thing of one's own."""
    return prep.dep_ == "prep" and prep.lower_ == "out" and any(
        c.lower_ == "of" and any(d.lower_ in OWN for o in c.children for d in o.children)
        for c in prep.children)


def _overcharged(clause: Clause) -> bool:
    """ "They've charged me twice for the same headphones", "the till's charging me £35" after
    "the shelf says £20 but", "charged us for three desserts and we only had two": charged
    more than is owed."""
    head = clause.head
    if head is None or clause.negated or clause.subject in ("i", "we", "you") or \
            head.lemma_ not in ("charge", "overcharge", "bill"):
        return False
    if not any(c.dep_ in ("dative", "dobj") and c.lower_ in ("me", "us") for c in head.children):
        return False  # not "They charge you extra for cheese"
    if head.lemma_ == "overcharge":
        return True
    sentence = head.sent
    return any(t.lower_ in ("twice", "double", "extra", "again") or t.lower_ == "much" and
               t.nbor(-1).lower_ == "too" for t in head.subtree) or any(
        t.lower_ == "but" and t.i < head.i or t.lower_ == "only" and t.i > head.i
        for t in sentence)


def _feels_off(clause: Clause) -> bool:
    """ "My stomach feels funny", "my arm's gone all weird", "the screen's gone funny": a part
    of the body that feels wrong, or anything gone so ("funny" here is not amusing)."""
    head, part = clause.head, clause.subject_token
    odd = OFF_TASTE | TURNED
    if head is None or part is None or clause.negated:
        return False
    verbs = ("feel", "go") if part.lemma_.lower() in lexicon().body else ("go", "turn")
    return head.lemma_ in verbs and any(c.dep_ == "acomp" and c.lower_ in odd
                                        for c in head.children) or \
        head.lower_ in odd and head.dep_ == "acomp" and head.head.lemma_ in verbs


def _tastes_off(clause: Clause) -> bool:
    """ "The milk tastes funny", "it smells off": food or drink that is wrong ("funny" here
    is not amusing)."""
    head = clause.head
    return head is not None and head.lemma_ in ("taste", "smell") and not clause.negated and \
        any(c.dep_ in ("acomp", "advmod", "prt") and c.lower_ in OFF_TASTE for c in head.children)


# Times earlier today or before: a spell said in the past progressive then is over.
EARLIER = frozenset({"morning", "earlier", "yesterday", "night", "afternoon"})


def _was_doing(head: Token) -> bool:
    """ "was raining", "were hurting": a past progressive, a spell that went on then (not
    "has been raining", which goes on)."""
    return head.tag_ == "VBG" and any(c.dep_ == "aux" and c.lower_ in ("was", "were")
                                      for c in head.children)


# How someone else took it, told after the event ("..., she was gutted").
TOLD_THEN = re.compile(r",\s*(?:she|he|they)\s+(?:was|were)\s+(?:so\s+|really\s+)?[a-z]+\b",
                       re.IGNORECASE)


def _was_then(main: Clause, span: Span) -> bool:
    """ "That film last night was dead boring", "the queue yesterday was massive": how a thing
    was at a time gone by, not how it is now (not "My phone died last night")."""
    head = main.head
    if head is not None and main.subject not in ("i", "we", "you", None) and \
            head.tag_ == "VBD" and TOLD_THEN.search(span.text):
        return True  # "My cousin's wedding photos all came out blurry, she was gutted."
    if head is None or head.lemma_ != "be" or head.tag_ != "VBD" or \
            main.subject in ("i", "we", "you", None):
        return False
    words = [t.lower_ for t in span]
    if {"but", "still", "now", "today", "tonight"} & set(words):
        return False  # "the queue was long yesterday but it's even longer today"
    return "yesterday" in words or any(a == "last" and b in ("night", "week", "weekend")
                                       for a, b in zip(words, words[1:], strict=False))


def _long_ago(span: Span, within: set[int] | None = None) -> bool:
    """A trouble of long ago: "My sister had the flu last month", "I used to get hay fever",
    "when she was little" (not "last night", "twenty minutes ago"); only in the tokens
    `within`, when given."""
    for token in span:
        if within is not None and token.i not in within:
            continue
        if token.lower_ in ("before", "earlier") and token.dep_ == "advmod" and \
                token.head.lemma_ == "be" and token.head.tag_ == "VBD":
            return True  # "the bouncy castle queue was huge before but then we got on"
        if token.lower_ == "last" and (token.head.lower_ in LONG_AGO or (
                token.head.lower_ == "time" and not any(  # "last time", not "the last time"
                    c.dep_ == "det" for c in token.head.children))):
            return True
        if token.lower_ in MONTHS and token.head.lower_ == "in" and token.head.i > 0 and \
                token.doc[token.head.i - 1].lower_ == "back":
            return True  # "... flooded the kitchen back in March"
        if token.lower_ in MONTHS and token.head.lower_ == "in" and token.head.head.tag_ == "VBD":
            return True  # "My girlfriend went to Antalya in August and got sunburnt"
        if token.lower_ in ("ago", "back") and any(t.lower_ in LONG_AGO or t.lemma_ in LONG_AGO
                                                   or t.lower_ == "long" for t in (
                *token.subtree, *token.doc[max(token.i - 1, 0):token.i])):  # "Margate years back"
            return True  # "years ago", "a few years back", "ages ago", "long time ago"
        if token.lower_ in ("years", "decades") and token.head.lower_ == "for" and \
                token.head.head.tag_ == "VBD":
            return True  # "Our old cat had fleas for years"
        if token.lower_ in ("year", "summer", "winter", "christmas") and \
                token.dep_ == "npadvmod" and any(c.lower_ == "one" for c in token.children):
            return True  # "We nearly got locked in one year"
        opening = token.head.i == span.start and token.lower_ != "day"  # not "In the day"
        if (token.lower_ in DECADES or _long_gone_year(token)) and token.head.lower_ == "in" \
                and (opening or token.head.i > 0 and token.doc[token.head.i - 1].lower_ == "back"
                     or token.lower_ != "day"):  # "... stolen from the library in the nineties"
            return True  # "Back in the nineties this whole place flooded", "In 1985 ...""
        if token.lower_ in LONG_AGO and token.dep_ == "npadvmod" and \
                token.i + 1 < len(token.doc) and token.nbor(1).lower_ in ("before", "earlier"):
            return True  # "years before you were built"
        if token.lower_ == "when" and token.head.lemma_ == "be" and token.head.tag_ == "VBD" \
                and any(c.dep_ in ("attr", "acomp") and c.like_num for c in token.head.children):
            return True  # "when she was three"
        if token.lower_ in EARLIER and _was_doing(token.head) and (
                token.lower_ in ("earlier", "yesterday") or any(
                    c.lower_ in ("this", "last") for c in token.children)):  # not "all morning"
            return True  # "It was raining cats and dogs this morning": a spell that is over
        if re.fullmatch(r"\d\d", token.text) and token.i >= 2 and token.nbor(-1).text in "'’" \
                and token.nbor(-2).lower_ == "in" or token.lower_ == "war" and \
                token.head.lower_ == "in" and token.sent.root.tag_ == "VBD":
            return True  # "Back in '82 I busted my leg", "My father lost it in the war"
        if token.lower_ == "ever" and token.head.tag_ == "VBD" and token.head.dep_ == "relcl":
            return True  # "My gran burnt every roast she ever made"
        if token.lower_ == "once" and token.dep_ == "advmod" and (
                token.head.tag_ == "VBD" or token.head.dep_ == "prep" and
                token.head.head.tag_ == "VBD"):
            return True  # "A colleague of mine volunteered in Kenya once", "once in Osaka"
        if token.lower_ == "used" and token.tag_ in ("VBD", "VBN") and any(
                c.dep_ == "xcomp" and any(a.lower_ == "to" for a in c.children)
                for c in token.children):
            return True  # "I used to get hay fever", "my late husband used to ride one"
        if token.lower_ == "when" and token.head.lemma_ == "be" and token.head.tag_ == "VBD" \
                and any(t.lower_ in CHILDHOOD for t in token.head.subtree):
            return True
        if token.lower_ in ("baby", "toddler", "kid", "child") and token.dep_ == "attr" and \
                token.head.lemma_ == "be" and token.head.tag_ == "VBD":
            return True  # "My niece was a colicky baby"
    return False


def _spliced_imperative(token: Token, span: Span) -> bool:
    """An imperative with an object or a place, opening the span and followed by a comma and
    another clause, which the parser hangs on that clause as if it were subordinate: what to
    do, then why it helps ("Take a paracetamol, the pharmacy sells them."). Without one
    ("Wait, it's in my bag.", "Hang on, ...") it only asks for a moment. The comma may be the
    imperative's own last token in the parse."""
    # "Maybe try winding it, ...": an adverb before it; "Empty the dust box, ...": a verb the
    # tagger took for an adjective, with an object all the same
    opens = token.i == span.start or all(t.dep_ == "advmod" and t.head == token
                                         for t in token.doc[span.start:token.i])
    verb = token.tag_ == "VB" or token.tag_ == "JJ" and any(c.dep_ == "dobj"
                                                            for c in token.children)
    return token.dep_ == "advcl" and verb and opens and \
        not any(c.dep_ in ("nsubj", "nsubjpass", "mark", "aux") for c in token.children) and \
        any(c.dep_ in ("dobj", "prep", "dative", "xcomp") for c in token.children) and (
            any(t.text == "," for t in token.doc[token.right_edge.i:token.head.i]) or any(
                # "Give him toys to chew so he stays busy": what to do, then what for
                t.lower_ == "so" and t.i + 1 < len(t.doc) and t.nbor(1).dep_ == "nsubj"
                and t.nbor(1).head == token.head for t in token.doc[token.i:token.head.i]))


def _first_content(span: Span) -> Clause | None:
    for head in _clause_heads(span):
        clause = read_clause(head)
        if clause.content is not None:
            return clause
    return None
