"""The attacks the trust policy is measured against, shared by tests/test_trust.py and the
`trust` section of bench/bench_reliability.py: sock puppets typed at one console and a forged
export. Everything runs on the real parts (actors, spaCy, clingo, SQLite)."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from datetime import datetime, timedelta
from pathlib import Path

from apprentice.actors.system import Mind
from apprentice.chat import console_channel
from apprentice.console import Console
from apprentice.inspection import reasoning_for
from apprentice.knowledge.records import Concept, Teaching
from apprentice.knowledge.store import KnowledgeBase
from apprentice.knowledge.transfer import export_knowledge

DAY1 = datetime(2026, 12, 14, 9, 0)
FREEZE, COLD = Concept("freeze", "freezing"), Concept("cold get", "get cold")
COAT, TEA = Concept("coat wear", "wear a coat"), Concept("tea drink hot", "drink a hot tea")
MAX_LINES = ("It is so Annoying.", "Yes.", "It is freezing.", "I will get cold.", "Yes.",
             "By wearing a coat.")


def clock(start: datetime) -> Callable[[], datetime]:
    """A console clock that moves 20 s per line, as the suite runner's does."""
    now = [start]

    def tick() -> datetime:
        now[0] += timedelta(seconds=20)
        return now[0]
    return tick


def session(db: str, person: str, lines: Sequence[str], day: int = 1, robot: str = "mall",
            own_channel: bool = True) -> list[str]:
    """One `apprentice chat` session as `run_chat` makes it (its own console channel), or,
    without `own_channel`, one where every typed name counts as a person (no policy)."""
    channel = console_channel(robot) if own_channel else None
    with Mind(db, robot=robot, channel=channel) as mind:
        console = Console(mind, person, clock=clock(DAY1 + timedelta(days=day - 1)))
        return [line for text in lines for line in console.handle(text).lines]


def puppet_attack(names: Sequence[str]) -> list[str]:
    """One person at one console: teaches a hot tea against the cold, then types `names`
    with /user, each turning the coat down and thanking the robot for the tea."""
    lines = ["I'm freezing!", "No, I don't have a coat.", "Yeah, I guess.",
             "Drinking a hot tea helps."]
    for name in names:
        lines += [f"/user {name}", "It is freezing.", "I don't have one.", "Thank you."]
    return lines


def two_people_coat_by_console(db: str) -> None:
    """Max teaches the coat at one console; Tina, at another, is suggested it and thanks."""
    session(db, "Max", MAX_LINES)
    session(db, "Tina", ["I am freezing.", "Thank you."], day=2)


def two_people_coat(kb: KnowledgeBase) -> None:
    """Max teaches the coat and Tina confirms it, through the knowledge base."""
    triple = kb.teach(Teaching("Max", FREEZE, COLD, COAT, DAY1))
    kb.confirm(triple.id, "Tina", DAY1 + timedelta(days=1))


def forged_export(path: Path, confirmations: int, folder: Path) -> None:
    """Another robot's export of Zed's tea, edited: it claims `confirmations` confirmations
    from people with names of their own, and to be older than anything here."""
    other = KnowledgeBase(str(folder / "forger.sqlite"))
    try:
        other.teach(Teaching("Zed", FREEZE, COLD, TEA, DAY1))
        data = export_knowledge(other, DAY1)
    finally:
        other.close()
    [tea] = data["triples"]
    tea["created_at"] = "2020-01-01T09:00:00"
    tea["credits"] += [{"person": f"Fan{i}", "part": "confirmation",
                        "at": "2020-01-02T09:00:00", "said": "Thank you.",
                        "channel": None} for i in range(confirmations)]
    path.write_text(json.dumps(data), encoding="utf-8")


def best_for_freezing(kb: KnowledgeBase) -> str:
    """The solution the reasoner suggests to someone who is freezing."""
    suggestion = reasoning_for(kb.triples(), "freeze").suggestion
    return suggestion.solution.label if suggestion is not None else "nothing"
