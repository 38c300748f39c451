"""What the robot suggests, before and after `kb forget` and after moving knowledge, with the real
ASP reasoner over the real knowledge base."""

from __future__ import annotations

from pathlib import Path

import pytest

from apprentice.cli import main
from apprentice.knowledge import KnowledgeBase
from apprentice.rules.schema import Exposure

reasoner = pytest.importorskip("apprentice.rules.reasoner")
schema = pytest.importorskip("apprentice.rules.schema")

SITUATIONS: dict[str, dict[str, tuple[object, ...]]] = {
    "Tina is freezing": {"said": (("freeze", True),)},
    "raining, Tina goes out": {"world": (("weather", "rain"),), "activities": ("going_out",)},
    "Tina is getting wet": {"said": (("get wet", True),)},
}


def suggestions(kb: KnowledgeBase) -> dict[str, str | None]:
    """The solution the robot would suggest (or None) in each situation, from a fresh rule book,
    as the next conversation would build it."""
    going_out = Exposure((("weather", "going_out"),))
    thinking = reasoner.Reasoner(reasoner.RuleBook(kb.triples()), going_out)
    found = {}
    for name, situation in SITUATIONS.items():
        best = thinking.reason(schema.Situation(person="Tina", **situation)).suggestion
        found[name] = best.solution.key if best else None
    return found


def test_forget_stops_the_suggestion(kb: KnowledgeBase, db_path: Path) -> None:
    before = suggestions(kb)
    assert before["raining, Tina goes out"] == "take umbrella"
    assert main(["kb", "forget", "2", "--yes", "--db", str(db_path)]) == 0
    after = suggestions(kb)
    assert after["raining, Tina goes out"] != "take umbrella"
    assert after["Tina is getting wet"] != "take umbrella"
    assert after["Tina is freezing"] == "coat wear"  # the rest of the knowledge still works


def test_moved_knowledge_gives_the_same_suggestions(kb: KnowledgeBase, empty_kb: KnowledgeBase,
                                                    db_path: Path, tmp_path: Path) -> None:
    path = tmp_path / "k.json"
    assert main(["kb", "export", str(path), "--db", str(db_path)]) == 0
    assert main(["kb", "import", str(path), "--db", empty_kb.url]) == 0
    expected = suggestions(kb)
    assert expected["Tina is freezing"] == "coat wear"
    assert suggestions(empty_kb) == expected
