"""The knowledge-building dialogue: a state machine over the definition in data/dialogue.yaml.

`LearningDialogue` is a plain class: it holds the state of one conversation and talks to the
rest of the mind only through a `Memory` (teach, confirm, reason...). The dialogue actor gives it
one that asks other actors; tests give it one over a real knowledge base, without threads.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from datetime import datetime
from typing import Protocol

from apprentice.knowledge.records import Concept, Teaching, TripleRecord
from apprentice.knowledge.store import KnowledgeError
from apprentice.nlp.analysis import Analysis
from apprentice.nlp.answers import answer, explain_suggestion
from apprentice.nlp.concepts import base, effect, gerund
from apprentice.nlp.context import ContextReading
from apprentice.nlp.lexicon import lexicon
from apprentice.nlp.replies import Reply, ReplyBuilder
from apprentice.nlp.script import Script, Transition, script
from apprentice.rules.reasoner import Reasoning, RuleError, Suggestion

IGNORED_TAGS = frozenset({"emotion"})  # "I hate it" says how one feels, not what it is about


class Memory(Protocol):
    """What the dialogue needs from the knowledge base and the planner."""

    def teach(self, teaching: Teaching) -> TripleRecord: ...
    def confirm(self, triple_id: int, person: str, at: datetime,
                said: int | None) -> TripleRecord: ...
    def reason(self, person: str, said: Iterable[tuple[str, bool]], activities: Iterable[str],
               rejected: Iterable[str], at: datetime) -> Reasoning: ...
    def observe(self, context: str, value: str, at: datetime) -> None: ...
    def about(self, key: str) -> list[TripleRecord]: ...
    def everything(self) -> list[TripleRecord]: ...


@dataclass
class Part:
    """One part of the triple being learned: the concept, how it was said, where it is logged."""

    concept: Concept
    surface: str
    said: int | None
    tags: tuple[str, ...] = ()


@dataclass
class Slots:
    """What the dialogue has gathered so far."""

    problem: Part | None = None
    cause: Part | None = None
    known: TripleRecord | None = None  # the triple problem and cause came from, if known
    suggestion: Suggestion | None = None
    rejected: list[str] = field(default_factory=list)


@dataclass
class Turn:
    """The utterance being answered."""

    analysis: Analysis
    reading: ContextReading
    at: datetime
    said: int | None


class LearningDialogue:
    """One conversation with one person, turning complaints into knowledge and back."""

    def __init__(self, person: str, memory: Memory, definition: Script | None = None) -> None:
        self.person = person
        self.memory = memory
        self.script = definition or script()
        self.state = "idle"
        self.slots = Slots()
        self.offered: set[str] = set()  # solutions suggested in this conversation
        self._turn: Turn | None = None
        self.out = ReplyBuilder(self.script)

    # -- entry points ----------------------------------------------------------------------

    def respond(self, analysis: Analysis, reading: ContextReading, at: datetime,
                said: int | None = None) -> Reply:
        """The robot's reply to one analysed utterance."""
        self._turn = Turn(analysis, reading, at, said)
        self.out.reset()
        if analysis.truncated:
            self.out.say("truncated", limit=str(lexicon().max_chars))
        for context, value in reading.situation:
            self.memory.observe(context, value, at)
        self._follow(self.script.transition(self.state, self.event(analysis)))
        return self.out.build()

    def explain_last(self) -> Reply:
        """Explain the last suggestion (the console's /why)."""
        self.out.reset()
        self.explain()
        return self.out.build()

    def adopt(self, suggestion: Suggestion) -> None:
        """Another part of the robot (its body) made this suggestion: thanks now confirm it,
        "Why?" explains it and "No" rejects it, as if the dialogue had said it."""
        self.slots = Slots(problem=Part(suggestion.triple.problem,
                                        suggestion.triple.problem.phrase, None),
                           cause=Part(suggestion.cause, suggestion.cause.phrase, None),
                           known=suggestion.triple, suggestion=suggestion)
        self.state = "suggested"

    def event(self, a: Analysis) -> str:
        """The dialogue event an analysed utterance is."""
        if a.truncated:
            return "unclear"  # nothing is learned from a cut sentence; it is asked again
        if a.kind in ("empty", "unclear"):
            return a.kind
        if a.kind in ("thanks", "greeting", "goodbye") and not (a.content and a.problem):
            return a.kind  # "Thanks, but I don't have a coat" goes on to its content
        if a.kind == "social" and a.social:
            return a.social
        if a.kind == "question" and a.question:
            return a.question
        if a.answer and not (a.answer == "yes" and a.content is not None):
            return a.answer
        if a.content is None:
            return "complaint" if a.complaint else "other"
        if a.problem:
            return "lack" if a.lack else "problem"
        if a.advice:
            return "advice"
        return "negated" if a.negated else "content"

    # -- mechanics -------------------------------------------------------------------------

    def _follow(self, transition: Transition) -> None:
        if transition.do:
            getattr(self, transition.do)()
            return
        assert transition.say is not None
        self.out.say(transition.say, **self._slot_words())
        if transition.then:
            self._enter(transition.then)
        if transition.reprompt:
            self._reprompt()

    def _enter(self, state: str) -> None:
        self.state = state
        if state == "idle":
            self.slots = Slots(suggestion=self.slots.suggestion)

    def _reprompt(self) -> bool:
        name = self.script.state_prompts.get(self.state)
        if name is None:
            return False
        self.out.say(name, **self._slot_words())
        return True

    def _slot_words(self) -> dict[str, str]:
        words: dict[str, str] = {}
        if self.slots.problem:
            words["problem"] = gerund(self.slots.problem.concept)
        if self.slots.cause:
            words["cause"] = gerund(self.slots.cause.concept)
        return words

    @property
    def turn(self) -> Turn:
        assert self._turn is not None
        return self._turn

    def _part(self, concept: Concept | None = None) -> Part:
        a = self.turn.analysis
        concept = concept or a.content
        assert concept is not None
        tags = tuple(t for t in self.turn.reading.tags if t not in IGNORED_TAGS)
        return Part(concept, a.surface or a.text, self.turn.said, tags)

    def reason_about(self, *keys: str, skip: Iterable[str] = ()) -> Reasoning:
        """Reason about what the person stated, leaving out rejected (and `skip`) solutions."""
        return self.memory.reason(self.person, [(k, True) for k in keys],
                                  self.turn.reading.activities, [*self.slots.rejected, *skip],
                                  self.turn.at)

    def _unasked(self, reasoning: Reasoning, *keys: str) -> Suggestion | None:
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

    def _suggest(self, suggestion: Suggestion) -> None:
        self.offered.add(suggestion.solution.key)
        self.slots.suggestion = suggestion
        self.out.say("suggest", cause=gerund(suggestion.cause),
                      solution=base(suggestion.solution))
        self.out.concepts(suggestion.triple.problem, suggestion.cause, suggestion.solution,
                           suggestion.triple.id)
        self.state = "suggested"
        self.slots.problem = Part(suggestion.triple.problem, suggestion.triple.problem.phrase,
                                  None)
        self.slots.cause = Part(suggestion.cause, suggestion.cause.phrase, None)
        self.slots.known = suggestion.triple

    # -- actions (named in data/dialogue.yaml) ---------------------------------------------

    def clarify(self) -> None:
        """Say what was not understood and ask again, keeping the place in the dialogue."""
        a = self.turn.analysis
        if a.truncated:  # respond() has said that the message was too long
            self._reprompt()
            return
        symbols = a.kind == "unclear" and (
            any(p.search(a.text) for p in lexicon().code_like)
            or sum(not (ch.isalnum() or ch.isspace()) for ch in a.text) > len(a.text) / 4)
        if self.state in self.script.state_prompts:
            self.out.say("clarify_symbols" if symbols else "clarify")
            self._reprompt()
        else:
            self.out.say("clarify_symbols" if symbols else "clarify_idle")

    def thank(self) -> None:
        """Answer thanks; thanks right after a suggestion confirms its triple."""
        suggestion = self.slots.suggestion
        if self.state == "suggested" and suggestion is not None:
            try:
                self.memory.confirm(suggestion.triple.id, self.person, self.turn.at,
                                    self.turn.said)
            except KnowledgeError:
                pass  # the thanks still deserve an answer; the log keeps the utterance
        self.out.say("welcome")
        if self.turn.analysis.farewell:
            self.out.say("goodbye")
        self._enter("idle")

    def greet(self) -> None:
        """Greet back; in the middle of learning, greet and ask again."""
        if self.state in self.script.state_prompts:
            self.out.say("greet_again")
            self._reprompt()
        else:
            self.out.say("greet")

    def goodbye(self) -> None:
        """End the conversation politely and forget the half-learned parts.

        A person who leaves ("I'm leaving now") may be walking into a known risk (the rain):
        the robot suggests the solution before saying goodbye.
        """
        if self.turn.reading.activities:
            suggestion = self._unasked(self.reason_about())
            if suggestion is not None:
                self._suggest(suggestion)
        self.out.say("goodbye")
        self._enter("idle")

    def explain(self) -> None:
        """Explain where the last suggestion came from: who taught it, when."""
        suggestion = self.slots.suggestion
        if suggestion is None:
            if self.state in self.script.state_prompts:
                self.out.say("why_learning")
                self._reprompt()
            else:
                self.out.say("nothing_to_explain")
            return
        explain_suggestion(self.out, suggestion)

    def answer_question(self) -> None:
        """Answer "What can I do when...?", "What do you know about...?" from knowledge."""
        answer(self, self.turn.analysis)

    def consider_problem(self) -> None:
        """A problem was stated: suggest a known solution, or start learning about it."""
        problem = self._part()
        reasoning = self.reason_about(problem.concept.key)
        if reasoning.suggestion is not None:
            self._suggest(reasoning.suggestion)
        elif reasoning.unsolved:
            self._ask_known(problem, reasoning.unsolved[0])
        else:
            self.slots = Slots(problem=problem, suggestion=self.slots.suggestion)
            self.out.say("ask_why", problem=gerund(problem.concept))
            self.state = "ask_why"

    def consider_statement(self) -> None:
        """A statement that is not a complaint: it may still show a known problem."""
        content = self.turn.analysis.content
        keys = [content.key] if content else []
        reasoning = self.reason_about(*keys)
        suggestion = self._unasked(reasoning, *keys)
        if suggestion is not None:
            self._suggest(suggestion)
        elif reasoning.unsolved and content is not None:
            self._ask_known(self._part(), reasoning.unsolved[0])
        elif self.turn.reading.activities:
            self.out.say("nice_time")
        else:
            self.out.say("chat_statement")

    def _ask_known(self, problem: Part, triple: TripleRecord) -> None:
        self.slots = Slots(problem=problem, cause=Part(triple.cause, triple.cause.phrase, None),
                           known=triple, suggestion=self.slots.suggestion)
        self.out.say("ask_solvable_known", problem=gerund(problem.concept),
                      effect=effect(triple.cause))
        self.state = "ask_solvable"

    def learn_cause(self) -> None:
        """The why-answer is the cause: commit problem and cause, then ask about a solution."""
        assert self.slots.problem is not None
        cause = self._part()
        if cause.concept.key == self.slots.problem.concept.key:
            self.clarify()  # "It is freezing because it is freezing" explains nothing
            return
        if not self._commit(self.slots.problem, cause, None):
            return
        self.slots.cause = cause
        reasoning = self.reason_about(self.slots.problem.concept.key)
        if reasoning.suggestion is not None:  # the cause is a known one, with a solution
            self._suggest(reasoning.suggestion)
            return
        self.out.say("ask_solvable")
        self.state = "ask_solvable"

    def learn_solution(self) -> None:
        """The answer is a solution: commit it, and only then say that it was learned."""
        assert self.slots.problem is not None and self.slots.cause is not None
        detail = self.turn.analysis.detail
        solution = self._part(detail) if detail is not None else self._part()
        if solution.concept.key in (self.slots.problem.concept.key, self.slots.cause.concept.key):
            self.clarify()  # a problem is not its own solution
            return
        if self._commit(self.slots.problem, self.slots.cause, solution):
            self.out.say("learned")
            self._enter("idle")

    def lack_after_suggestion(self) -> None:
        """ "I don't have one" rejects the suggestion; "I can't find my keys" is a new problem."""
        a, suggestion = self.turn.analysis, self.slots.suggestion
        content = a.content
        if suggestion is None or content is None:
            self.consider_problem()
            return
        words = set(content.key.split()) - {"not", a.predicate or ""}
        about_it = a.object is None or a.object in lexicon().pronoun_objects
        if about_it or words & set(suggestion.solution.key.split()):
            self.reject_suggestion()
        else:
            self.consider_problem()

    def reject_suggestion(self) -> None:
        """The person turned the suggestion down: offer the next one, or ask for another."""
        suggestion = self.slots.suggestion
        if suggestion is None:
            self.out.say("chat_ok")
            self._enter("idle")
            return
        self.slots.rejected.append(suggestion.solution.key)
        problem = self.slots.problem
        reasoning = self.reason_about(*([problem.concept.key] if problem else []))
        if reasoning.suggestion is not None:
            self._suggest(reasoning.suggestion)
            return
        self.out.say("ask_another", cause=gerund(suggestion.cause))
        self.state = "ask_solvable"

    def _commit(self, problem: Part, cause: Part, solution: Part | None) -> bool:
        """Teach one step; on failure apologise, keep the state, and report False."""
        known = self.slots.known
        parts = (("problem", "solution") if known is not None and solution is not None
                 else ())
        teaching = Teaching(
            person=self.person, problem=problem.concept, cause=cause.concept,
            solution=solution.concept if solution else None, at=self.turn.at,
            contexts=tuple(sorted({*problem.tags, *cause.tags})),
            surfaces=tuple((name, p.surface) for name, p in
                           (("problem", problem), ("cause", cause), ("solution", solution))
                           if p is not None and p.said is not None),
            said=tuple((name, p.said) for name, p in
                       (("problem", problem), ("cause", cause), ("solution", solution))
                       if p is not None and p.said is not None),
            parts=parts)
        try:
            self.slots.known = self.memory.teach(teaching)
        except (KnowledgeError, RuleError) as exc:
            self.out.say("failed_save", reason=str(exc))
            return False
        return True
