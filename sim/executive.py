"""The executive: chooses a task, plans it, runs the plan skill by skill and recovers.

Every tick it looks at a fresh percept. A failing skill reports why; the reason goes back into
the planner's instance (a blocked connection becomes ``blocked(a,b)``) and the task is
replanned, at most three times, after which the robot says why it gave up. A person who left
the robot's sight ends the task at once.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Mapping

from clingo import Function, Symbol

from apprentice.rules.mall import MallPlanner, Plan
from apprentice.rules.mall import schema as S
from apprentice.sim.events import Failure, SkillStatus, TimelineEntry
from apprentice.sim.goals import GoalChooser, Task
from apprentice.sim.narration import describe_plan, give_up_sentence
from apprentice.sim.people import Utterance
from apprentice.sim.perception import Percept
from apprentice.sim.skills import Skill, SkillContext, make_skill
from apprentice.sim.world import World

__all__ = ["Executive", "MAX_ATTEMPTS"]

log = logging.getLogger(__name__)

MAX_ATTEMPTS = 3
_ASKS_PLAN = re.compile(r"what are you doing", re.IGNORECASE)
_STABLE = 0.5  # s a perceived change must last before it goes into the timeline


class Executive:
    """Runs tasks on the body.

    Args:
        world: The simulated mall (body, people).
        planner: The ASP planner.
        chooser: Source of tasks.
        pronouns: Subject pronoun per person, for spoken explanations.
    """

    def __init__(self, world: World, planner: MallPlanner, chooser: GoalChooser,
                 pronouns: Mapping[str, str] | None = None) -> None:
        self.world, self.planner, self.chooser = world, planner, chooser
        self.pronouns = dict(pronouns or {})
        self.timeline: list[TimelineEntry] = []
        self.listeners: list[Callable[[TimelineEntry], None]] = []
        self.task: Task | None = None
        self.plan: list[Symbol] = []
        self.skill: Skill | None = None
        self.ctx: SkillContext | None = None
        self._retry_at = 0.0
        self._at = ""
        self._first_step = False
        self._seen: set[str] = set()
        self._changing: dict[str, float] = {}

    # --- recording ---------------------------------------------------------------------------

    def record(self, kind: str, text: str, person: str | None = None) -> None:
        """Add a timeline entry and pass it to every listener."""
        entry = TimelineEntry(round(self.world.time, 2), kind, text, person)
        self.timeline.append(entry)
        log.info("%s", entry)
        for listener in self.listeners:
            listener(entry)

    def say(self, person: str | None, text: str) -> None:
        """Record the robot saying something (to a person, or aloud when None)."""
        self.record("said", f'to {person}: "{text}"' if person else f'"{text}"', person)

    def _label(self, location: str) -> str:
        return self.world.mall.label(location)

    def _pronoun(self, person: str) -> str:
        return self.pronouns.get(person, "they")

    # --- the loop ----------------------------------------------------------------------------

    def tick(self, percept: Percept) -> None:
        """Do one decision step with the latest percept."""
        self._note(percept)
        self.chooser.observe(percept)
        for utterance in self.world.heard():
            self._hear(utterance)
        if self.skill is not None:
            self._monitor(percept)
            return
        if self.task is None:
            self.task = self.chooser.choose(percept)
            if self.task is None:
                return
            self.record("goal", f"{self.task.why} -> {', '.join(map(str, self.task.goals))}",
                        self.task.person)
        if percept.time >= self._retry_at:
            self._plan(percept)

    def narrate(self, listener: str | None = None) -> str:
        """Say what the robot is doing now and will do next (to `listener`, if someone asked)."""
        messages = self.task.messages if self.task else {}
        return describe_plan(self.plan, self._label, messages, listener)

    def _hear(self, utterance: Utterance) -> None:
        self.record("heard", f'{utterance.speaker}: "{utterance.text}"', utterance.speaker)
        if _ASKS_PLAN.search(utterance.text):
            answer = self.narrate(utterance.speaker)
            self.say(utterance.speaker, answer)
            self.world.speak_to(utterance.speaker, answer)
            return
        self.chooser.hear(utterance)

    # --- a console speaking for a person (``apprentice chat --sim``) -------------------------

    def console_heard(self, speaker: str, text: str) -> str | None:
        """Someone at the console spoke as ``speaker``; return the body's own answer, if any.

        The body answers what only it knows: "What are you doing?" (its plan), and the way to
        a shop it just named. Anything else is for the learning dialogue (None).
        """
        self.record("heard", f'{speaker}: "{text}"', speaker)
        if _ASKS_PLAN.search(text):
            answer = self.narrate(speaker)
        elif self.chooser.asks_way(speaker, text):
            answer = "Please follow me."
        else:
            return None
        self.say(speaker, answer)
        self.world.speak_to(speaker, answer)
        return answer

    def console_said(self, person: str, text: str, item: str | None,
                     suggests: bool = False) -> None:
        """The dialogue answered the console: the body says it (and shows where to buy).

        A suggestion counts as the person's one for the day, as one the body made would.
        """
        self.say(person, text)
        self.world.speak_to(person, text)
        if suggests:
            self.chooser.suggested(person, self.world.time)
        self.chooser.tell_where(person, item)

    def _plan(self, percept: Percept) -> None:
        assert self.task is not None
        task = self.task
        fluents = percept.fluents() + [S.blocked(a, b) for a, b in sorted(task.blocked)]
        fluents += [Function("said", [m.arguments[0], m.arguments[1]]) for m in sorted(task.said)]
        result = self.planner.plan(fluents, task.goals)
        if not isinstance(result, Plan):
            self._recover(self._why_no_plan(percept), percept)
            return
        speed = self.world.mall.speed["crowd" if result.speed == "crowd" else "normal"]
        self.plan = list(result.actions)
        self.record("planned", f"{', '.join(map(str, result.actions))} "
                    f"[{result.speed} speed, {result.seconds * 1000:.0f} ms]", task.person)
        self.ctx = SkillContext(self.world, speed, task.messages, self.say)
        self._at = percept.location
        self._first_step = True
        self._start_next(percept)

    def _why_no_plan(self, percept: Percept) -> Failure:
        assert self.task is not None
        if self.task.person not in percept.people:
            return Failure("lost", (self.task.person,))
        if self.task.blocked:
            return Failure("blocked", sorted(self.task.blocked)[-1])
        if percept.crowded:
            return Failure("crowded")
        return Failure("no_plan")

    def _start_next(self, percept: Percept) -> None:
        assert self.task is not None and self.ctx is not None
        if not self.plan:
            self._finish(percept)
            return
        action = self.plan[0]
        self.ctx.origin = self._at
        if not self._first_step:
            # The plan's crowd speed was judged where it was made; later steps slow down by
            # what perception says when they run.
            self.ctx.speed = self.world.mall.speed["normal"]
        self._first_step = False
        self.skill = make_skill(action, self.ctx)
        self.skill.start()
        self.record("started", str(action), self.task.person)

    def _monitor(self, percept: Percept) -> None:
        assert self.skill is not None and self.task is not None
        if self.task.person in percept.people:
            status, failure = self.skill.tick(percept)
        else:  # every step is monitored: whoever the task is for must still be in sight
            status, failure = SkillStatus.FAILED, Failure("lost", (self.task.person,))
        if status is SkillStatus.RUNNING:
            return
        action = self.plan.pop(0)
        self.skill.stop()
        self.skill = None
        if status is SkillStatus.SUCCEEDED:
            self.record("succeeded", str(action), self.task.person)
            if action.name in ("goto", "guide"):
                self._at = action.arguments[-1].name
            if action.name == "say":
                self.task.said.add(action)
            self._start_next(percept)
            return
        assert failure is not None
        self.record("failed", f"{action} because {failure}", self.task.person)
        self._recover(failure, percept)

    # --- endings -----------------------------------------------------------------------------

    def _recover(self, failure: Failure, percept: Percept) -> None:
        """Pick a recovery by the failure's kind, or give up after MAX_ATTEMPTS."""
        assert self.task is not None
        task = self.task
        self.plan = []
        if failure.kind == "lost":
            self.record("dropped", f"goal dropped: {failure}", task.person)
            self._give_up(failure, percept)
            return
        task.attempts += 1
        if task.attempts > MAX_ATTEMPTS:
            self._give_up(failure, percept)
            return
        if failure.kind == "blocked":
            task.blocked.add((failure.args[0], failure.args[1]))
        # Waiting helps a crowd thin out or a person turn round; a blocked way needs none.
        self._retry_at = percept.time + (0.0 if failure.kind == "blocked" else 1.0)
        self.record("replanned", f"recovery {task.attempts}/{MAX_ATTEMPTS} after {failure}",
                    task.person)

    def _give_up(self, failure: Failure, percept: Percept) -> None:
        assert self.task is not None
        task = self.task
        guide_to = task.shop if task.guides else None
        sentence = give_up_sentence(task.person, guide_to, failure, self._label, self._pronoun)
        self.record("gave_up", f"{', '.join(map(str, task.goals))} because {failure}",
                    task.person)
        nearby = task.person in percept.people and percept.people[task.person].distance < 4.0
        self.say(task.person if nearby else None, sentence)
        if nearby:
            self.world.speak_to(task.person, sentence)
        self._reset()

    def _finish(self, percept: Percept) -> None:
        assert self.task is not None
        task = self.task
        if task.guides and task.shop is not None:
            self.world.guide(task.person, False)
            sentence = f"Here is the {self._label(task.shop)}."
            self.say(task.person, sentence)
            self.world.speak_to(task.person, sentence)
        self.record("done", ", ".join(map(str, task.goals)), task.person)
        self.chooser.done(task)
        self._reset()

    def _reset(self) -> None:
        self.task, self.plan, self.skill, self.ctx = None, [], None, None
        body = self.world.body
        body.base.stop()
        body.arm.point_at(None)

    # --- perception log ----------------------------------------------------------------------

    def _note(self, percept: Percept) -> None:
        """Log perceived changes that last at least ``_STABLE`` seconds."""
        now = {f"{n} is in my {v.zone} zone" for n, v in percept.people.items()
               if v.zone != "public"}
        now |= {f"{n} is going to the {'robot' if g == 'r' else g}"
                for n, v in percept.people.items() for g in v.going}
        now |= {f"{n} faces me" for n, v in percept.people.items() if v.facing_robot
                and v.distance < self.world.mall.distances["social"]}
        if percept.crowded:
            now.add(f"crowded: {percept.detected} people near")
        for fact in now ^ self._seen:
            since = self._changing.setdefault(fact, percept.time)
            if percept.time - since >= _STABLE:
                del self._changing[fact]
                if fact in now:
                    self._seen.add(fact)
                    self.record("perceived", fact)
                else:
                    self._seen.discard(fact)
        for fact in list(self._changing):
            if (fact in now) == (fact in self._seen):
                del self._changing[fact]
