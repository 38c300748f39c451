"""The goal chooser: turns suggestions and requests into prioritised tasks for the planner.

Priorities, highest first: answering what someone said to the robot (3), guiding someone who
asked the way (2), a proactive suggestion to someone passing by (1). Answers are the learning
dialogue's replies; proactive suggestions come from the learned rules. A person gets at most one
suggestion per simulated day (a suggestion the dialogue made in reply counts too).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from clingo import Symbol

from apprentice.rules.mall import schema as S
from apprentice.rules.mall.mallmap import MallMap
from apprentice.sim.people import Utterance
from apprentice.sim.perception import Percept
from apprentice.sim.suggestions import ConversationSource, SuggestionSource

__all__ = ["Task", "GoalChooser", "ANSWER", "GUIDE", "PROACTIVE", "DAY"]

ANSWER, GUIDE, PROACTIVE = 3, 2, 1
DAY = 86_400.0  # simulated seconds per day
_ASKS_WAY = re.compile(r"\bwhere\b|\bshow me\b|\bhow do i get\b", re.IGNORECASE)


@dataclass
class Task:
    """What the robot is trying to achieve for one person, with its planning state.

    Attributes:
        person: Who the task is for.
        goals: Goal terms for the planner (``deliver("Tina",m(1))``...).
        messages: Words of each message number used in ``goals``.
        priority: ANSWER, GUIDE or PROACTIVE.
        why: One line for the timeline ("suggest: take an umbrella").
        shop: The shop the task mentions or leads to, if any.
        attempts: Recovery attempts used so far (the executive gives up after three).
        blocked: Connections found blocked while executing, passed back to the planner.
        said: ``say`` actions already carried out, so a replan does not repeat them.
        suggests: True when the task offers a solution (it uses up the person's daily one).
        triple_id: The learned triple a proactive suggestion comes from.
    """

    person: str
    goals: tuple[Symbol, ...]
    messages: dict[int, str]
    priority: int
    why: str
    shop: str | None = None
    attempts: int = 0
    blocked: set[tuple[str, str]] = field(default_factory=set)
    said: set[Symbol] = field(default_factory=set)
    suggests: bool = False
    triple_id: int | None = None

    @property
    def guides(self) -> bool:
        """True if this task walks the person somewhere."""
        return any(g.name == "guide" for g in self.goals)


class GoalChooser:
    """Keeps the pending tasks and hands the executive the most important one.

    Args:
        mall: The map (which shop sells what).
        source: Proactive suggestions (the learned rules: ``LearnedSuggestions``).
        conversation: Answers to what people say (None: the robot only listens).
        day: The simulated day the run starts on.
    """

    def __init__(self, mall: MallMap, source: SuggestionSource,
                 conversation: ConversationSource | None = None, day: int = 1) -> None:
        self.mall, self.source, self.conversation = mall, source, conversation
        self.start_day = day
        self.activities: dict[str, set[str]] = {}
        self._suggested: set[tuple[str, int]] = set()
        self._told_where: dict[str, str] = {}
        # Proactive suggestions said to a person, so the dialogue can take their thanks.
        self._delivered: dict[str, int] = {}
        self._pending: list[Task] = []
        self._next_message = 1

    def day(self, now: float) -> int:
        """Return the simulated day at time ``now``."""
        return self.start_day + int(now // DAY)

    def observe(self, percept: Percept) -> None:
        """Update what each person is doing; someone walking to the exit is going out."""
        for view in percept.people.values():
            if "exit" in view.going:
                self.activities.setdefault(view.name, set()).add("going_out")

    def hear(self, utterance: Utterance) -> None:
        """Queue a guide request, or the dialogue's reply, for something a person said."""
        who, text = utterance.speaker, utterance.text
        if self.asks_way(who, text):
            return
        if self.conversation is None:
            return
        if who in self._delivered:
            self.conversation.adopt(who, self._delivered.pop(who), utterance.time)
        reply = self.conversation.answer(who, text, utterance.time)
        if reply is not None and reply.text:
            why = f"suggest: {reply.solution}" if reply.solution else f"answer {who}"
            self._pending.append(self._delivery(who, reply.text, reply.item, ANSWER, why,
                                                suggests=reply.solution is not None))

    def asks_way(self, who: str, text: str) -> bool:
        """If ``who`` was told where to buy something and now asks the way, queue guiding."""
        if who not in self._told_where or not _ASKS_WAY.search(text):
            return False
        shop = self._told_where.pop(who)
        self._pending.append(Task(who, (S.guide(who, shop),), {}, GUIDE,
                                  f"guide to the {self.mall.label(shop)}", shop))
        return True

    def suggested(self, who: str, now: float) -> None:
        """Someone got a suggestion another way (the console): none from the body today."""
        self._suggested.add((who, self.day(now)))

    def tell_where(self, who: str, item: str | None) -> bool:
        """Queue telling ``who`` where to buy ``item`` (after the console suggested it)."""
        shop = self.mall.shop_selling(item) if item else None
        if shop is None:
            return False
        self._pending.append(Task(who, (S.tell_where(who, shop),), {}, ANSWER,
                                  f"where to buy: {item}", shop))
        return True

    def _delivery(self, who: str, text: str, item: str | None, priority: int, why: str,
                  suggests: bool, triple_id: int | None = None) -> Task:
        key = self._next_message
        self._next_message += 1
        goals = [S.deliver(who, key)]
        shop = self.mall.shop_selling(item) if item else None
        if shop is not None:
            goals.append(S.tell_where(who, shop))
        return Task(who, tuple(goals), {key: text}, priority, why, shop, suggests=suggests,
                    triple_id=triple_id)

    def choose(self, percept: Percept) -> Task | None:
        """Return the most important task for someone the robot perceives, or None.

        A suggestion is counted against the person's daily allowance when chosen, so a dropped
        or failed one is not retried the same day.
        """
        self.observe(percept)
        world = {"weather": percept.weather}
        day = self.day(percept.time)
        candidates = [t for t in self._pending if t.person in percept.people]
        for name in sorted(percept.people, key=lambda n: percept.people[n].distance):
            if (name, day) in self._suggested:
                continue
            found = self.source.suggestions_for(name, world, sorted(self.activities.get(name, ())),
                                                percept.time)
            if found:
                first = found[0]
                candidates.append(self._delivery(name, first.text, first.item, PROACTIVE,
                                                 f"suggest: {first.solution}", suggests=True,
                                                 triple_id=first.triple_id))
                break
        if not candidates:
            return None
        task = max(candidates, key=lambda t: t.priority)
        if task in self._pending:
            self._pending.remove(task)
        if task.suggests:
            self._suggested.add((task.person, day))
        if task.triple_id is not None:  # the person's next words answer this suggestion
            self._delivered[task.person] = task.triple_id
        return task

    def done(self, task: Task) -> None:
        """Record a finished task (a person told where to buy may ask the way next)."""
        if task.shop is not None and not task.guides:
            self._told_where[task.person] = task.shop

