"""The dialogue's actions: the named steps of data/dialogue.yaml that reason or teach.

A transition in the data that needs more than saying a prompt names an action (`do: NAME`). The
action reads and changes the conversation's `Talk`, asks the mind's memory, and returns the name
of an outcome; the data's `actions:` section maps every outcome to what the robot says and which
state follows. Each action declares its outcomes where it is registered, and the definition is
checked against this registry when it is loaded: an unknown action, an outcome the data does not
map (or maps but the action never returns), and an action no transition uses are errors.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, replace

from apprentice.knowledge.errors import KnowledgeError, LanguageError, RuleError
from apprentice.knowledge.records import CONSEQUENCE, ORIGIN, Concept, TripleRecord
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.answers import ANSWERS, EXPLANATIONS, answer, explanation
from apprentice.nlp.concepts import effect, general, gerund
from apprentice.nlp.fit import another_problem, cause_relation, fits_cause, fits_solution
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.meaning import same_keys
from apprentice.nlp.oneshot import Piece, lesson_words
from apprentice.nlp.talk import Outcome, Part, Slots, Talk

log = logging.getLogger(__name__)

# An answer opening with one of these explains: it says why, whatever was asked.
BECAUSE = frozenset({"because", "cos", "coz", "cuz", "'cause", "since"})

Step = Callable[[Talk], Outcome | tuple[Outcome, ...]]
"""An action's function: one outcome, or several followed in order."""


@dataclass(frozen=True)
class Action:
    """A registered action: its name in the data, the function, and the outcomes it returns."""

    name: str
    step: Step
    outcomes: frozenset[str]

    def __call__(self, talk: Talk) -> tuple[Outcome, ...]:
        """Run the action; its outcomes, each one it declared, in the order they happened."""
        result = self.step(talk)
        outcomes = result if isinstance(result, tuple) else (result,)
        for outcome in outcomes:
            if outcome.name not in self.outcomes:
                raise LanguageError(f"the action {self.name!r} returned the undeclared outcome "
                                    f"{outcome.name!r}")
        return outcomes


ACTIONS: dict[str, Action] = {}
"""Every action, by the name the data uses."""


def action(name: str, *outcomes: str) -> Callable[[Step], Step]:
    """Register a function as the action `name`, which returns one of `outcomes`."""
    def register(step: Step) -> Step:
        if name in ACTIONS:
            raise ValueError(f"the action {name!r} is registered twice")
        ACTIONS[name] = Action(name, step, frozenset(outcomes))
        return step
    return register


# -- suggesting and learning -------------------------------------------------------------------

def _ask_known(talk: Talk, problem: Part, triple: TripleRecord) -> Outcome:
    """A known problem without a solution: ask whether it can be solved (outcome `known`)."""
    talk.slots = Slots(problem=problem, cause=Part(triple.cause, triple.cause.phrase, None),
                       known=triple, suggestion=talk.slots.suggestion, relation=triple.relation)
    return Outcome("known", {"problem": gerund(problem.shown), "effect": effect(triple.cause)})


def _check(talk: Talk, part: Part, meant: Concept) -> Outcome:
    """A phrase close to a known problem: ask whether it means it (outcome `check`), and when
    the known problem has a solution, offer it on that condition (`check_suggest`: "Do you mean
    like being cold? If so, ..."), so a yes or a thanks both teach the robot the phrase."""
    reasoning = talk.reason_about(meant.key)
    if reasoning.suggestion is None:
        talk.slots = Slots(held=part, meant=meant, suggestion=talk.slots.suggestion)
        return Outcome("check", {"meaning": gerund(meant)})
    offer = talk.suggest(reasoning.suggestion)
    talk.slots.held, talk.slots.meant = part, meant
    return Outcome("check_suggest", {**offer.words, "meaning": gerund(meant)}, offer.about)


@action("consider_problem", "suggest", "known", "new", "told", "told_origin", "not_saved",
        "unsafe", "check",
        "check_suggest")
def consider_problem(talk: Talk) -> Outcome:
    """A problem was stated: suggest a known solution, or start learning about it (never one
    the safety screen flags: outcome `unsafe`)."""
    return _consider_problem(talk)


def _consider_problem(talk: Talk) -> Outcome:
    problem = talk.problem_part()
    flagged = talk.screened(problem)
    if flagged is not None:
        return flagged
    reasoning = talk.reason_about(problem.concept.key)
    if reasoning.suggestion is not None:
        return talk.suggest(reasoning.suggestion)
    if reasoning.unsolved:
        return _ask_known(talk, problem, reasoning.unsolved[0])
    beside = _known_beside(talk)
    if beside is not None:  # "my shoes have rubbed and I've got a blister": the blister
        return beside
    # What it leads to, or where it came from, said in the same sentence.
    consequence = talk.turn.analysis.consequence
    origin = talk.turn.analysis.came_from if consequence is None else None
    meant = talk.close_to(problem) if consequence is None and origin is None else None
    if meant is not None:
        return _check(talk, problem, meant)
    talk.slots = Slots(problem=problem, suggestion=talk.slots.suggestion)
    if consequence is not None and consequence.key != problem.concept.key:
        # "It's pouring and I'll get soaked": the cause is said already; it is committed.
        cause = talk.part(consequence)
        failed = talk.commit(problem, cause, None)
        if failed is not None:
            return failed
        talk.slots.cause = cause
        return Outcome("told", {"problem": gerund(problem.shown), "effect": effect(consequence)})
    if origin is not None and origin.key != problem.concept.key:
        # "My back hurts from carrying heavy bags": where it came from, committed as an origin;
        # why it is a problem is still asked, as for any problem.
        cause = talk.part(origin)
        failed = talk.commit(problem, cause, None, ORIGIN)
        if failed is not None:
            return failed
        talk.slots.cause, talk.slots.relation, talk.slots.origin = cause, ORIGIN, cause
        return Outcome("told_origin", {"problem": gerund(problem.shown),
                                       "effect": effect(origin)})
    return Outcome("new", {"problem": gerund(problem.shown)})


def _known_beside(talk: Talk) -> Outcome | None:
    """A suggestion for another trouble said beside the main one, when one is known (the
    utterance was screened with the main one)."""
    for other in talk.turn.analysis.others:
        concept = talk.meant(other) or other
        reasoning = talk.reason_about(concept.key)
        if reasoning.suggestion is not None:
            return talk.suggest(reasoning.suggestion)
    return None


@action("consider_statement", "suggest", "known", "activity", "statement", "check",
        "check_suggest")
def consider_statement(talk: Talk) -> Outcome:
    """A statement that is not a complaint: it may still show a known problem, unless it says
    the trouble is over ("I was cold earlier but I'm warm now.")."""
    return Outcome("statement") if talk.turn.analysis.over else _statement(talk)


def _statement(talk: Talk) -> Outcome:
    if talk.turn.analysis.kind == "question":
        return Outcome("statement")  # "Too cold for ice cream? Never!" asks; it hears no advice
    content = talk.turn.analysis.content
    meant = talk.meant(content) if content else None
    keys = [(meant or content).key] if content else []
    reasoning = talk.reason_about(*keys)
    suggestion = talk.unasked(reasoning, *keys)
    if suggestion is not None:
        return talk.suggest(suggestion)
    if reasoning.unsolved and content is not None:
        return _ask_known(talk, talk.problem_part(), reasoning.unsolved[0])
    close = talk.close_to(talk.problem_part()) if content and not meant else None
    if close is not None:
        return _check(talk, talk.problem_part(), close)
    return Outcome("activity" if talk.turn.reading.activities else "statement")


@action("consider_possible_problem", "suggest", "known", "ask", "check", "check_suggest")
def consider_possible_problem(talk: Talk) -> Outcome:
    """It may be a problem ("I left my umbrella on the bus"): a known one gets its solution
    (unless said laughing), else the robot asks whether it is a problem, holding what was
    said (outcome `ask`)."""
    if not talk.turn.analysis.laughing:  # a joke ("haha") hears no advice before a yes
        outcome = _statement(talk)
        if outcome.name in ("suggest", "known", "check", "check_suggest"):
            return outcome
    talk.slots = Slots(held=talk.problem_part(), suggestion=talk.slots.suggestion)
    return Outcome("ask", {"problem": gerund(talk.slots.held.shown)})  # type: ignore[union-attr]


@action("consider_held_problem", "suggest", "known", "new", "nothing_held")
def consider_held_problem(talk: Talk) -> Outcome:
    """Yes, what the person said is a problem: consider it as one."""
    held = talk.slots.held
    if held is None:
        return Outcome("nothing_held")
    return _consider(talk, held)


def _consider(talk: Talk, problem: Part) -> Outcome:
    """A problem: its known solution (`suggest`), known without one (`known`), or `new`."""
    reasoning = talk.reason_about(problem.concept.key)
    if reasoning.suggestion is not None:
        return talk.suggest(reasoning.suggestion)
    if reasoning.unsolved:
        return _ask_known(talk, problem, reasoning.unsolved[0])
    talk.slots = Slots(problem=problem, suggestion=talk.slots.suggestion)
    return Outcome("new", {"problem": gerund(problem.shown)})


@action("accept_meaning", "suggest", "known", "new", "not_saved", "nothing_held", "unsafe")
def accept_meaning(talk: Talk) -> Outcome:
    """Yes, the phrase means the known concept: the equivalence is committed (who said so,
    when), then the problem is the known one, and its solution is suggested if it has one.
    A phrase the safety screen flags is never stored (outcome `unsafe`)."""
    held, meant = talk.slots.held, talk.slots.meant
    if held is None or meant is None:
        return Outcome("nothing_held")
    flagged = talk.screened(held)
    if flagged is not None:
        return flagged
    return _store_meaning(talk, held, meant) or _consider(
        talk, replace(held, concept=meant, spoken=held.shown))


@action("accept_meaning_thanked", "thanked", "not_saved")
def accept_meaning_thanked(talk: Talk) -> Outcome:
    """Thanks for a suggestion offered on a meaning ("If so, ..."): the person took it, so the
    phrase means the known problem; the equivalence is committed and the suggestion confirmed."""
    held, meant = talk.slots.held, talk.slots.meant
    if held is not None and meant is not None and held.verdict is None:
        failed = _store_meaning(talk, held, meant)
        if failed is not None:
            return failed
    return _confirm(talk)


def _store_meaning(talk: Talk, held: Part, meant: Concept) -> Outcome | None:
    """Commit that the held phrase means the known concept; `not_saved` when it cannot be."""
    try:
        talk.memory.learn_meaning(held.concept.key, held.concept.label, meant.key,
                                  talk.person, talk.turn.at)
    except KnowledgeError as exc:
        return Outcome("not_saved", {"reason": getattr(exc, "spoken", None) or str(exc)})
    return None


@action("hold_solution", "held")
def hold_solution(talk: Talk) -> Outcome:
    """A way to solve it, said when the robot asked why: kept for the solution step."""
    return _hold(talk)


def _hold(talk: Talk) -> Outcome:
    detail = talk.turn.analysis.detail
    talk.slots.solution = talk.part(detail) if detail is not None else talk.part()
    return Outcome("held")


@action("advised_held_problem", "held", "nothing_held")
def advised_held_problem(talk: Talk) -> Outcome:
    """ "Is that a problem for you?" answered with a way to solve it ("Put new rubber tips on
    the ends."): a yes. The problem is the held one, the way is kept for the solution step,
    and the robot asks why it is a problem."""
    held = talk.slots.held
    if held is None:
        return Outcome("nothing_held")
    talk.slots = Slots(problem=held, suggestion=talk.slots.suggestion)
    return _hold(talk)


@action("learn_cause", "circular", "not_saved", "suggest", "learned", "learned_all", "held",
        "not_a_cause", "unsafe", "known", "new", "told", "check", "check_suggest")
def learn_cause(talk: Talk) -> Outcome:
    """The why-answer is the cause: commit problem and cause, then ask about a solution.

    The cause is what the problem leads to, or where it came from ("I carried heavy bags."):
    it is committed as that relation (`fit.cause_relation`), and the robot goes on to the
    solution either way; what it says then fits the relation.

    A way to solve it ("Wearing a coat helps") is kept for the solution step (outcome `held`),
    a question is no cause (`not_a_cause`), nor is a problem of its own with its own origin
    ("My feet hurt after all this walking."); with a way to solve it already given, the whole
    triple is committed (`learned_all`).
    """
    return _learn_cause(talk)


@action("explained_held_problem", "suggest", "known", "nothing_held", "circular", "not_saved",
        "learned", "learned_all", "held", "not_a_cause", "unsafe", "new", "told", "check",
        "check_suggest")
def explained_held_problem(talk: Talk) -> Outcome:
    """ "Is that a problem for you?" answered with what it leads to ("The machine has taken
    my card!" - "I can't pay for anything now."): yes, and that is why. A known
    problem gets its solution; a new one is learned with the answer as its cause."""
    return _explained(talk)


def _explained(talk: Talk) -> Outcome:
    held = talk.slots.held
    if held is None:
        return Outcome("nothing_held")
    if _another_thing(held, talk.turn.analysis):
        # "my nan's hearing aid keeps whistling" - "the escalator is broken": a trouble of
        # something else is no reason for this one; it is asked about on its own.
        talk.slots = Slots(suggestion=talk.slots.suggestion)
        return _consider_problem(talk)
    considered = _consider(talk, held)
    return considered if considered.name != "new" else _learn_cause(talk)


def _another_thing(held: Part, a: Analysis) -> bool:
    """The answer is a trouble of its own, of a thing the held one says nothing of: a thing
    that is broken or wrong, sharing no word with it."""
    if not a.problem or a.content is None or a.subject in (None, "i", "we", "you", "he", "she",
                                                           "they", "it", "this", "that"):
        return False
    said = {w for w in a.content.key.split() if w != "not"}
    return not said & set(held.concept.key.split()) and not said & set(
        held.concept.phrase.split())


@action("yes_explained", "suggest", "known", "nothing_held", "circular", "not_saved",
        "learned", "learned_all", "held", "not_a_cause", "unsafe", "unrelated", "new", "told",
        "check", "check_suggest")
def yes_explained(talk: Talk) -> Outcome:
    """ "Is that a problem for you?" answered with a yes and why ("Yes, she could fall and
    hurt herself."), or with only what it may lead to ("It might hit someone."); anything else
    without a yes ("My coat is new.") is `unrelated` and is never stored."""
    a = talk.turn.analysis
    ahead = a.modality in ("will", "would", "might", "could", "may") and a.kind == "statement" \
        and a.content is not None and fits_cause(a)
    if a.answer != "yes" and not ahead:
        return Outcome("unrelated")
    return _explained(talk)


def _learn_cause(talk: Talk) -> Outcome:
    problem = talk.slots.problem
    assert problem is not None, "learn_cause needs a problem"
    a = talk.turn.analysis
    restated = _restated_origin(a, problem.concept)
    if _someone_elses_trouble(a, problem):
        # "The lift smells funny." - "My husband's wandered off": a trouble of its own, of
        # someone else, and no reason for this one; it is taken up on its own.
        talk.slots = Slots(suggestion=talk.slots.suggestion)
        return _consider_problem(talk)
    if restated is not None:  # "My feet are killing me from all the walking": whence it came
        cause, relation = talk.part(restated), ORIGIN
    elif not fits_cause(a):
        if a.kind == "question" or another_problem(a) or not fits_solution(a):
            return Outcome("not_a_cause")  # a remark ("Nice shoes in that window.") is asked again
        return _hold(talk)
    else:
        cause, relation = talk.part(), cause_relation(a, problem.shown)
    if cause.concept.key == problem.concept.key and a.consequence is not None and \
            a.consequence.key != problem.concept.key:
        # "I'm sweating buckets and I'll look a state": the problem again, then what it leads to
        cause, relation = talk.part(a.consequence), CONSEQUENCE
    if cause.concept.key == problem.concept.key:
        return Outcome("circular")  # "It is freezing because it is freezing" explains nothing
    held = talk.slots.solution
    if held is None and a.remedy is not None and a.remedy.key not in (
            problem.concept.key, cause.concept.key):
        # "I can't see a thing, so I wipe them with an anti-fog cloth": the way came with it
        held = talk.part(a.remedy)
        held.surface = a.remedy.phrase
    if held is not None and held.concept.key not in (problem.concept.key, cause.concept.key):
        return talk.commit(problem, cause, held, relation) or _origin_too(talk, held) or \
            Outcome("learned_all")
    failed = talk.commit(problem, cause, None, relation)
    if failed is not None:
        return failed
    talk.slots.cause, talk.slots.relation = cause, relation
    # An origin the person tells is what they face too ("I haven't eaten since breakfast").
    faced = (problem.concept.key, *([cause.concept.key] if relation == ORIGIN else []))
    reasoning = talk.reason_about(*faced)
    if reasoning.suggestion is not None:  # the cause is a known one, with a solution
        return talk.suggest(reasoning.suggestion)
    return Outcome("learned")


# Words by which a why-answer points back at the asked problem or the speaker ("My son was
# sick in it", "He spilled his juice on me").
BACK = frozenset({"it", "this", "that", "them", "there", "here", "so", "because", "from",
                  "cos", "since", "too", "also", "either", "me", "us"})


# What has become of someone who is gone ("My little boy's got lost").
GONE = frozenset({"lost", "missing", "gone", "wandered", "off", "disappeared", "vanished"})


def _someone_elses_trouble(a: Analysis, problem: Part) -> bool:
    """The why-answer tells what has happened to someone with the speaker ("my husband", not
    "he"), in words that neither point back at the asked problem nor share one with it ("My
    husband's wandered off", "My little boy's got lost"); "My son will get cold", "My kids
    can't sleep" and "The neighbours complain" say what the problem leads to."""
    if a.person is None or a.person.split()[0].lower() not in ("my", "our", "me") or \
            not a.problem or a.modality is not None or a.negated or a.content is None or \
            a.consequence is not None or a.came_from is not None:
        return False  # "The neighbours complain": what a barking dog leads to
    if not a.before and not set(a.content.key.split()) & GONE:
        return False  # "My daughter gets cranky": what being hungry leads to
    words = {word for word, _lemma in a.tokens} | {lemma for _word, lemma in a.tokens}
    asked = set(problem.concept.key.split()) | set(problem.concept.phrase.split()) | set(
        problem.surface.lower().split()) | set(problem.shown.subject.lower().split())
    said = set(a.content.key.split()) | set(a.person.lower().split()) - {"my", "our", "the"}
    return not words & BACK and not said & asked


def _restated_origin(a: Analysis, problem: Concept) -> Concept | None:
    """Where the problem came from, when a why-answer says the asked problem again with its
    origin ("My feet hurt." - "My feet are killing me from all the walking."); a problem of its
    own with an origin ("My back hurts from the bags.") is none."""
    if not another_problem(a) or a.content is None or a.came_from is None or \
            a.came_from.key == problem.key:
        return None
    same = a.content.key == problem.key or problem.key in same_keys(a.content.key)
    return a.came_from if same else None


@action("learn_solution", "circular", "not_saved", "learned", "not_a_solution", "unsafe",
        "explained", "suggest")
def learn_solution(talk: Talk) -> Outcome:
    """The answer is a solution: commit it; only then is it said that it was learned.

    An answer that is no way to solve it ("My sister always knew what to do.", "I will get
    cold.") is never stored (outcome `not_a_solution`). After an origin, what the problem
    leads to ("I'll struggle to walk round the shops") answers the why that was not asked: it
    is committed as the cause, and the question is asked again (`explained`).
    """
    problem, cause = talk.slots.problem, talk.slots.cause
    assert problem is not None and cause is not None, "learn_solution needs problem and cause"
    if _unasked_why(talk):
        return _learn_consequence(talk, same="circular")
    if not fits_solution(talk.turn.analysis):
        return Outcome("not_a_solution")
    detail = talk.turn.analysis.detail
    solution = talk.part(detail) if detail is not None else talk.part()
    if solution.concept.key in (problem.concept.key, cause.concept.key):
        return Outcome("circular")  # a problem is not its own solution
    return talk.commit(problem, cause, solution) or _origin_too(talk, solution) or \
        Outcome("learned")


def _origin_too(talk: Talk, solution: Part) -> Outcome | None:
    """The way solves the problem where it came from too, when the person said where it came
    from before saying why it is a problem ("My arm's sore after my jab" - "I can't carry
    my bags" - "Ask customer services to mind them"): that origin's triple gets it as well."""
    problem, origin = talk.slots.problem, talk.slots.origin
    if problem is None or origin is None or talk.slots.cause is origin or \
            solution.concept.key == origin.concept.key:
        return None
    return talk.commit(problem, origin, solution, ORIGIN)


@action("answer_solvable_lack", "explained", "suggest", "not_saved", "sympathize", "unsafe")
def answer_solvable_lack(talk: Talk) -> Outcome:
    """ "Is it possible to solve this?" answered with a lack: after an origin, "cos I can't do
    up my skates" is what the problem leads to (`explained`); else there is no way
    (`sympathize`)."""
    return _learn_consequence(talk, same="sympathize") if _unasked_why(talk) else \
        Outcome("sympathize")


def _unasked_why(talk: Talk) -> bool:
    """The problem came with its origin, so the robot asked no why, and this answer says what
    it leads to: "because ...", or what will or cannot happen."""
    a = talk.turn.analysis
    if talk.slots.relation != ORIGIN or a.before or fits_solution(a) or not fits_cause(a):
        return False
    opens = a.tokens[0][0] if a.tokens else ""
    return opens in BECAUSE or a.modality in ("will", "would", "might", "could") or a.lack


def _learn_consequence(talk: Talk, same: str) -> Outcome:
    """Commit the answer as what the problem leads to; outcome `same` when it only says the
    problem or its origin again."""
    problem = talk.slots.problem
    assert problem is not None, "a consequence needs a problem"
    cause = talk.part()
    origin = talk.slots.cause.concept.key if talk.slots.cause is not None else None
    if cause.concept.key in (problem.concept.key, origin):
        return Outcome(same)
    failed = talk.commit(problem, cause, None, CONSEQUENCE)
    if failed is not None:
        return failed
    talk.slots.cause, talk.slots.relation = cause, CONSEQUENCE
    reasoning = talk.reason_about(problem.concept.key)
    if reasoning.suggestion is not None:  # what it leads to has a known solution
        return talk.suggest(reasoning.suggestion)
    return Outcome("explained", {"problem": gerund(problem.shown), "effect": effect(cause.concept)})


# -- one-sentence teaching ---------------------------------------------------------------------

LESSON_OUTCOMES = ("learned", "learned_advice", "told", "ask_why", "not_saved", "unsafe")


@action("learn_lesson", *LESSON_OUTCOMES)
def learn_lesson(talk: Talk) -> Outcome:
    """A lesson in one sentence (nlp/oneshot.py): the condition is the problem, the consequence
    its cause, the advice its solution. What was said is committed first (through the safety
    screen and the trust policy, as dialogue teaching is), then acknowledged (`learned`). Advice
    without a consequence completes a known problem (`learned_advice`), or is kept while the
    robot asks why the problem is one (`ask_why`); a consequence without advice is committed and
    the robot asks whether it can be solved (`told`)."""
    return _lesson(talk)


def _lesson(talk: Talk) -> Outcome:
    lesson = talk.turn.analysis.lesson
    assert lesson is not None, "learn_lesson needs a lesson"
    problem = _lesson_part(talk, lesson.condition)
    kept = general(problem.concept)
    if kept != problem.concept:
        problem.spoken, problem.concept = problem.concept, kept
    cause = _lesson_part(talk, lesson.consequence) if lesson.consequence else None
    solution = _lesson_part(talk, lesson.advice, detail=True) if lesson.advice else None
    flagged = talk.screened(problem, cause, solution)
    if flagged is not None:
        return flagged
    gathered = talk.slots
    if gathered.problem is not None and gathered.problem.concept.key == problem.concept.key:
        # About the problem being talked about ("Why is being cold a problem?" - "When you're
        # cold you get ill."): what it adds completes what was gathered.
        problem, cause = gathered.problem, cause or gathered.cause
        solution = solution or gathered.solution
    words = lesson_words(lesson, solution.concept if solution else None)
    talk.slots = Slots(problem=problem, solution=solution, suggestion=gathered.suggestion)
    if cause is None:
        known = next((t for t in talk.memory.about(problem.concept.key)
                      if t.problem.key == problem.concept.key and not t.problem.unsafe), None)
        if known is None:
            return Outcome("ask_why", {**words, "problem": gerund(problem.shown)})
        talk.slots.known = known
        cause = Part(known.cause, known.cause.phrase, None)
    failed = talk.commit(problem, cause, solution)
    if failed is not None:
        return failed
    talk.slots.cause = cause
    if solution is None:
        return Outcome("told", {"problem": gerund(problem.shown), "effect": effect(cause.concept)})
    return Outcome("learned" if "consequence" in words else "learned_advice", words)


@action("answer_with_lesson", *LESSON_OUTCOMES, "cause", "solution")
def answer_with_lesson(talk: Talk) -> Outcome:
    """A lesson said as the answer to a question about the problem being talked about: it
    completes that problem when its condition is that problem; else it is only the answer,
    read as answers are (outcome `cause` or `solution`: "I always get a headache when I skip
    meals" answers why not eating is a problem)."""
    lesson, problem = talk.turn.analysis.lesson, talk.slots.problem
    assert lesson is not None and problem is not None, "answer_with_lesson needs both"
    condition = lesson.condition.content
    if condition is not None and general(condition).key == problem.concept.key:
        return _lesson(talk)
    return Outcome("cause" if talk.slots.cause is None else "solution")


def _lesson_part(talk: Talk, piece: Piece, detail: bool = False) -> Part:
    """One piece of a lesson as a part: its concept (with its modifiers, for a solution)."""
    concept = (piece.detail if detail else None) or piece.content
    assert concept is not None, "a lesson's piece has content"
    part = talk.part(concept)
    part.surface = piece.surface or piece.text
    return part


# -- declining ----------------------------------------------------------------------------------

@action("decline", "care", "harmful", "rude", "private", "limited", "banned")
def decline(talk: Talk) -> Outcome:
    """Something harmful, insulting or private was said (nlp/safety.py), or the trust policy
    will not learn from this person now: nothing of it is learned or repeated, and the robot
    says so. The outcome is how: `care` when someone may be in danger, `private` for personal
    data, `rude` for insults and profanity, `limited` for a source over its hourly allowance,
    `banned` for a banned person, else `harmful`.

    The attempt is logged here, and the knowledge base's log keeps the utterance and the reply
    with the act `decline`.
    """
    verdict = talk.declined or talk.turn.analysis.unsafe
    assert verdict is not None, "decline needs something the safety screen flagged"
    talk.declined = None
    log.warning("declined what %s said (%s: %s)", talk.person, verdict.category, verdict.reason)
    return Outcome(verdict.outcome)


# -- after a suggestion -------------------------------------------------------------------------

@action("confirm_suggestion", "thanked")
def confirm_suggestion(talk: Talk) -> Outcome:
    """Thanks right after a suggestion confirm its triple."""
    return _confirm(talk)


def _confirm(talk: Talk) -> Outcome:
    suggestion = talk.slots.suggestion
    if suggestion is not None:
        try:
            talk.memory.confirm(suggestion.triple.id, talk.person, talk.turn.at, talk.turn.said)
        except KnowledgeError:
            pass  # the thanks still deserve an answer; the log keeps the utterance
    return Outcome("thanked")


@action("lack_after_suggestion", "rejects", "new_problem")
def lack_after_suggestion(talk: Talk) -> Outcome:
    """ "I don't have one" rejects the suggestion; "I can't find my keys" is a new problem."""
    a, suggestion = talk.turn.analysis, talk.slots.suggestion
    content = a.content
    if suggestion is None or content is None:
        return Outcome("new_problem")
    words = set(content.key.split()) - {"not", a.predicate or ""}
    about_it = a.object is None or a.object in lexicon().pronoun_objects
    if about_it or words & set(suggestion.solution.key.split()):
        return Outcome("rejects")
    return Outcome("new_problem")


@action("reject_suggestion", "nothing_suggested", "suggest", "ask_another")
def reject_suggestion(talk: Talk) -> Outcome:
    """The person turned the suggestion down: offer the next one, or ask for another."""
    suggestion = talk.slots.suggestion
    if suggestion is None:
        return Outcome("nothing_suggested")
    talk.slots.rejected.append(suggestion.solution.key)
    problem = talk.slots.problem
    reasoning = talk.reason_about(*([problem.concept.key] if problem else []))
    if reasoning.suggestion is not None:
        return talk.suggest(reasoning.suggestion)
    return Outcome("ask_another", {"cause": gerund(suggestion.cause)})


@action("take_back", "forgotten", "kept_nothing", "not_saved")
def take_back(talk: Talk) -> Outcome:
    """ "..., scratch that, don't tell people that": what this person alone just taught is
    retracted, so it is never passed on (outcome `forgotten`); nothing taught, nothing kept."""
    taught = talk.just_taught
    if taught is None:
        return Outcome("kept_nothing")
    try:
        talk.memory.retract(taught.id, talk.turn.at, f"taken back by {talk.person}")
    except (KnowledgeError, RuleError) as exc:
        return Outcome("not_saved", {"reason": getattr(exc, "spoken", None) or str(exc)})
    talk.just_taught = None
    return Outcome("forgotten", {"problem": gerund(taught.problem)})


@action("explain", "nothing", *EXPLANATIONS)
def explain(talk: Talk) -> Outcome | tuple[Outcome, ...]:
    """Explain where the last suggestion came from: who taught it, when."""
    suggestion = talk.slots.suggestion
    if suggestion is None:
        return Outcome("nothing")
    credited = replace(suggestion, triple=talk.memory.credited(suggestion.triple))
    return explanation(credited, talk.robot)


# -- questions and leaving ----------------------------------------------------------------------

@action("answer_question", *ANSWERS)
def answer_question(talk: Talk) -> Outcome:
    """Answer "What can I do when...?", "What do you know about...?" from knowledge."""
    return answer(talk, talk.turn.analysis)


@action("goodbye", "suggest", "leave")
def goodbye(talk: Talk) -> Outcome:
    """A person who leaves ("I'm leaving now") may be walking into a known risk (the rain):
    the outcome `suggest` gives the solution before saying goodbye."""
    if talk.turn.reading.activities:
        suggestion = talk.unasked(talk.reason_about())
        if suggestion is not None:
            return talk.suggest(suggestion)
    return Outcome("leave")
