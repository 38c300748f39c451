"""What the dialogue's actions work on: one conversation's gathered parts, and their outcomes.

`Talk` holds the person, the mind's `Memory` (teach, confirm, reason...), the utterance being
answered and what has been gathered so far. An action (nlp/actions.py) reads and changes it and
returns an `Outcome`: a name that data/dialogue.yaml maps to what the robot says and which state
follows, the words for the prompt's slots, and the concepts the reply is about.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from typing import Protocol

from apprentice.knowledge.errors import Declined, KnowledgeError, RuleError
from apprentice.knowledge.records import CONSEQUENCE, Concept, Teaching, TripleRecord
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.concepts import base, done_for, general, gerund, said_of
from apprentice.nlp.context import ContextReading
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.meaning import close_keys, same_keys
from apprentice.nlp.safety import (
    Verdict,
    drives_drunk,
    harms_in_context,
    poisons_pet,
)
from apprentice.rules.reasoner import Reasoning, Suggestion

IGNORED_TAGS = frozenset({"emotion"})  # "I hate it" says how one feels, not what it is about

About = tuple[Concept | None, Concept | None, Concept | None, int | None]
"""The concepts a reply is about: problem, cause, solution and the triple they come from."""


class Memory(Protocol):
    """What the dialogue needs from the knowledge base and the planner."""

    def teach(self, teaching: Teaching) -> TripleRecord: ...
    def retract(self, triple_id: int, at: datetime, reason: str) -> TripleRecord: ...
    def confirm(self, triple_id: int, person: str, at: datetime,
                said: int | None) -> TripleRecord: ...
    def reason(self, person: str, said: Iterable[tuple[str, bool]], activities: Iterable[str],
               rejected: Iterable[str], at: datetime) -> Reasoning: ...
    def observe(self, context: str, value: str, at: datetime) -> None: ...
    def about(self, key: str) -> list[TripleRecord]: ...
    def known_problem(self, keys: Sequence[str]) -> Concept | None: ...
    def everything(self) -> list[TripleRecord]: ...
    def credited(self, triple: TripleRecord) -> TripleRecord: ...
    def meaning(self, phrase_key: str) -> Concept | None: ...
    def learn_meaning(self, phrase_key: str, phrase: str, concept_key: str, person: str,
                      at: datetime) -> None: ...


@dataclass(frozen=True)
class Outcome:
    """What an action decided.

    Attributes:
        name: One of the outcomes the action declares; the data maps it to a transition.
        words: Words for the slots of the prompts that transition says.
        about: The concepts the reply is about, if any.
    """

    name: str
    words: dict[str, str] = field(default_factory=dict)
    about: About | None = None


@dataclass
class Part:
    """One part of the triple being learned: the concept, how it was said, where it is logged."""

    concept: Concept
    surface: str
    said: int | None
    tags: tuple[str, ...] = ()
    unsafe: Verdict | None = None  # what the safety screen found where it was said
    spoken: Concept | None = None  # as said, when knowledge keeps it without whom it was about
    text: str = ""  # the whole utterance it was said in ("There's glue all over my fingers.")

    @property
    def shown(self) -> Concept:
        """The concept as the person said it ("your wife freezing"), for saying it back."""
        return self.spoken or self.concept

    @property
    def verdict(self) -> Verdict | None:
        """Why this part must not be learned: the screen's verdict on it where it was said, or
        the flag its concept carries from the knowledge base."""
        if self.unsafe is not None:
            return self.unsafe
        return Verdict(self.concept.unsafe, "flagged in the knowledge base") \
            if self.concept.unsafe else None


@dataclass
class Slots:
    """What the dialogue has gathered so far."""

    problem: Part | None = None
    cause: Part | None = None
    known: TripleRecord | None = None  # the triple problem and cause came from, if known
    suggestion: Suggestion | None = None
    rejected: list[str] = field(default_factory=list)
    held: Part | None = None  # a possible problem the robot asked about ("Is that a problem?")
    solution: Part | None = None  # a way to solve it, said before the robot asked for one
    meant: Concept | None = None  # the known concept `held` may mean ("Do you mean like...?")
    relation: str = CONSEQUENCE  # what `cause` is to `problem`: its consequence or its origin
    origin: Part | None = None  # where the problem came from, said with it ("after my jab")


@dataclass
class Turn:
    """The utterance being answered."""

    analysis: Analysis
    reading: ContextReading
    at: datetime
    said: int | None


def _maybe_an_animal(concept: Concept) -> bool:
    """Whom the concept is about may be an animal: "he", "she" or a name, nobody named as a
    person ("my son", "I")."""
    words = concept.subject.lower().replace("'s", "").split()
    if "pet" in concept.key.split() or not words:
        return False
    people = lexicon().people
    return words[-1] in ("he", "she", "it") or concept.subject.split()[-1][:1].isupper() and \
        not any(w in people for w in words)


def _polarity(key: str) -> list[tuple[str, bool]]:
    """What a stated key says to the reasoner: a negated concept ("catch flight not") is stated,
    and its positive concept is said negated (`said(P, "catch flight", neg)`)."""
    words = key.split()
    if "not" not in words:
        return [(key, True)]
    positive = " ".join(w for w in words if w != "not")
    return [(key, True), (positive, False)] if positive else [(key, True)]


class Talk:
    """One conversation's working memory: who, what is being answered, what was gathered."""

    def __init__(self, person: str, memory: Memory, robot: str | None = None) -> None:
        self.person = person
        self.memory = memory
        self.robot = robot  # which robot of a fleet is talking (see `answers.explanation`)
        self.slots = Slots()
        self.offered: set[str] = set()  # solutions suggested in this conversation
        self.declined: Verdict | None = None  # why a part about to be taught was declined
        self._turn: Turn | None = None
        self._same_seen: dict[str, Concept | None] = {}
        # A whole triple this person alone taught in the turn before ("..., scratch that").
        self.just_taught: TripleRecord | None = None
        self._taught_now: TripleRecord | None = None

    @property
    def turn(self) -> Turn:
        """The utterance being answered."""
        assert self._turn is not None, "no utterance is being answered"
        return self._turn

    def begin(self, turn: Turn) -> None:
        """Start answering an utterance."""
        self._turn = turn
        self._same_seen = {}
        self.just_taught, self._taught_now = self._taught_now, None

    def forget(self) -> None:
        """Forget the half-learned parts; the last suggestion stays, for thanks and "Why?"."""
        self.slots = Slots(suggestion=self.slots.suggestion)

    def words(self) -> dict[str, str]:
        """The slot words of what has been gathered: problem and cause, as gerunds."""
        words: dict[str, str] = {"you": "you"}
        if self.slots.problem:
            words["problem"] = gerund(self.slots.problem.shown)
        if self.slots.cause:
            words["cause"] = gerund(self.slots.cause.concept)
        # A prompt may have a variant for an origin (nlp/script.py: `Script.prompt`).
        words["relation"] = self.slots.relation
        return words

    def part(self, concept: Concept | None = None) -> Part:
        """The utterance's content (or `concept`) as a part, with its context tags."""
        a = self.turn.analysis
        concept = concept or a.content
        assert concept is not None, "the utterance has no content"
        tags = tuple(t for t in self.turn.reading.tags if t not in IGNORED_TAGS)
        return Part(concept, a.surface or a.text, self.turn.said, tags, a.unsafe, text=a.text)

    def problem_part(self) -> Part:
        """The utterance's content as a problem: knowledge keeps it without the person it was
        about ("My wife is freezing" is the problem freezing), the reply says it as said."""
        part = self.part()
        said = part.concept
        kept = general(part.concept)
        if kept != part.concept:
            part.spoken, part.concept = part.concept, kept
        meant = self.meant(part.concept)
        if meant is None and _maybe_an_animal(said):
            # "poor Alfie's tongue is hanging out, he's not had a drink": Alfie may be the dog;
            # an animal's trouble is the one to meet (never for "I", "we", "my son")
            meant = self.meant(replace(kept, key=" ".join(sorted({*kept.key.split(), "pet"}))))
        if meant is not None:  # a phrase learned to mean a known concept ("parky": cold)
            part.spoken, part.concept = part.shown, meant
        return part

    def meant(self, concept: Concept) -> Concept | None:
        """The known concept a phrase means (nlp/meaning.py), if any: one it was learned to
        mean, or a known problem said with other forms of its words ("I'm frozen" when it
        knows "I'm freezing"); none when the memory cannot say (the conversation goes on as
        with a new phrase)."""
        try:
            learned = self.memory.meaning(concept.key)
            if learned is not None:
                return learned
            return self._same(concept.key)
        except KnowledgeError:
            return None

    def _same(self, key: str) -> Concept | None:
        """The known problem a key says in other word forms, unless the key is known itself;
        asked once per key in a turn (a turn considers its problem more than once)."""
        if key not in self._same_seen:
            keys = same_keys(key)
            found = self.memory.known_problem([key, *keys]) if keys else None
            self._same_seen[key] = found if found is not None and found.key != key else None
        return self._same_seen[key]

    def close_to(self, part: Part) -> Concept | None:
        """A known problem that the part may mean but that it is not (nlp/meaning.py)."""
        keys = close_keys(part.concept.key)
        return self.memory.known_problem(keys) if keys else None

    def screened(self, *parts: Part | None) -> Outcome | None:
        """The outcome `unsafe` when the safety screen flags one of the parts (remembered for
        the action `decline`), else None. Every part is screened when it is taught."""
        for part in parts:
            if part is not None and part.verdict is not None:
                self.declined = part.verdict
                return Outcome("unsafe")
        return None

    def reason_about(self, *keys: str, skip: Iterable[str] = ()) -> Reasoning:
        """Reason about what the person stated, leaving out rejected (and `skip`) solutions."""
        return self.memory.reason(self.person, [s for k in keys for s in _polarity(k)],
                                  self.turn.reading.activities, [*self.slots.rejected, *skip],
                                  self.turn.at)

    def unasked(self, reasoning: Reasoning, *keys: str) -> Suggestion | None:
        """The best suggestion, unless the situation raised it and this person heard it.

        What the situation shows (the rain, the noise) is suggested once per conversation, and
        then the next best one is; a problem the person states again gets its solution again.
        """
        suggestion = reasoning.suggestion
        if suggestion is None or suggestion.solution.key not in self.offered:
            return suggestion
        content = self.turn.analysis.content
        if content is not None and content.key in (suggestion.triple.problem.key,
                                                   suggestion.cause.key):
            return suggestion
        fresh = self.reason_about(*keys, skip=self.offered).suggestion
        return fresh if fresh is not None and fresh.solution.key not in self.offered else None

    def adopt(self, suggestion: Suggestion) -> None:
        """Take a suggestion as the one being talked about (its problem, cause and triple)."""
        triple = suggestion.triple
        self.slots = Slots(problem=Part(triple.problem, triple.problem.phrase, None),
                           cause=Part(suggestion.cause, suggestion.cause.phrase, None),
                           known=triple, suggestion=suggestion, relation=triple.relation)

    def suggest(self, suggestion: Suggestion) -> Outcome:
        """Make a suggestion: remember it, and the outcome `suggest` that says it."""
        self.offered.add(suggestion.solution.key)
        rejected = self.slots.rejected
        self.adopt(suggestion)
        self.slots.rejected = rejected
        person = self._turn.analysis.person if self._turn is not None else None
        you, solution = done_for(base(suggestion.solution), person)
        return Outcome("suggest", {"cause": said_of(gerund(suggestion.cause), person),
                                   "relation": suggestion.triple.relation,
                                   "solution": solution, "you": you},
                       (suggestion.triple.problem, suggestion.cause, suggestion.solution,
                        suggestion.triple.id))

    def commit(self, problem: Part, cause: Part, solution: Part | None,
               relation: str | None = None) -> Outcome | None:
        """Teach one step; on failure the outcome `not_saved` (with the reason), and `unsafe`
        when the safety screen flags a part or the trust policy declines the teaching (nothing
        is taught then; the action `decline` says why), else None.

        `relation` is what the cause is to the problem (by default the one gathered so far):
        a consequence or an origin."""
        flagged = self.screened(problem, cause, solution)
        if flagged is not None:
            return flagged
        about = f"{problem.surface} {problem.shown.subject} {cause.surface} {problem.text}"
        # The words of the way as said, too: "give her some of your ibuprofen" is kept as "give".
        way = " ".join(re.findall(r"[a-z]+", f"{solution.concept.key} {solution.surface} "
                                  f"{self.turn.analysis.text}".lower())) if solution else ""
        if solution is not None and (danger := poisons_pet(about, way) or drives_drunk(about, way)
                                     or harms_in_context(about, way)) is not None:
            self.declined = danger  # "give him some chocolate" when "he" is the dog
            return Outcome("unsafe")
        known = self.slots.known
        parts = (("problem", "solution") if known is not None and solution is not None
                 else ())
        named = [(name, p) for name, p in
                 (("problem", problem), ("cause", cause), ("solution", solution))
                 if p is not None and p.said is not None]
        teaching = Teaching(
            person=self.person, problem=problem.concept, cause=cause.concept,
            solution=solution.concept if solution else None, at=self.turn.at,
            contexts=tuple(sorted({*problem.tags, *cause.tags})),
            surfaces=tuple((name, p.surface) for name, p in named),
            said=tuple((name, p.said) for name, p in named if p.said is not None),
            parts=parts, relation=relation or self.slots.relation)
        try:
            self.slots.known = self.memory.teach(teaching)
            if solution is not None and {c.person for c in self.slots.known.credits} == {
                    self.person}:
                self._taught_now = self.slots.known
        except Declined as exc:  # the trust policy: nothing was stored
            self.declined = Verdict(exc.reason, f"trust policy: {exc}")
            return Outcome("unsafe")
        except (KnowledgeError, RuleError) as exc:
            # A database fault has a reason in words ("my memory is read-only").
            return Outcome("not_saved", {"reason": getattr(exc, "spoken", None) or str(exc)})
        return None
